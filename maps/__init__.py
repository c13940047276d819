"""The bundled maps, installed with the package as ``pathbot.bundled_maps`` (pyproject.toml)."""
