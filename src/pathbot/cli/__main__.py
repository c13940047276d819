"""``python -m pathbot.cli``: the same as the ``pathbot`` command."""

import sys

from . import main

if __name__ == "__main__":  # the planning process imports this module too: it must not run
    sys.exit(main())
