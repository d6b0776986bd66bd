"""Domain mathematics: SI units, numpy arrays, no configuration framework."""
