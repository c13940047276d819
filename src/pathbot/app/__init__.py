"""The desktop editor and simulator (pygame + pygame_gui)."""
