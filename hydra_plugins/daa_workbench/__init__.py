"""Hydra plugins of the project (found by Hydra's plugin scan of the ``hydra_plugins`` namespace)."""
