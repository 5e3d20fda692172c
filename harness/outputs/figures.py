"""The run's figures by name, in the order they are listed (no matplotlib: the background
plotter's parent reads this without importing the plotting stack)."""

FIGURE_ORDER = ("errors", "track", "field")
"""The run's figures in the order they are listed (``field`` for the AAPF-PID only)."""
