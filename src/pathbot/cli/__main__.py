"""``python -m pathbot.cli``: the same as the ``pathbot`` command."""

import sys

from . import main

sys.exit(main())
