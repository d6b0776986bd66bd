"""The Hydra configuration (a package so that an installed run.py finds it)."""
