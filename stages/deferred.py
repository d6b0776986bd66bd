"""A stage function named by module and name and imported at its first call.

A chain hands one to the stage cache (``store.run(name, func, ...)``) so that a cache hit never
imports the stage's libraries (the figures' matplotlib: 0.5 s of every warm job).  The cache keys a
call by the function's ``__module__`` / ``__qualname__`` and the module's source, so a deferred
function has the key of the function itself."""

from __future__ import annotations

import importlib


class Deferred:
    """``module.name``, imported when called."""

    def __init__(self, module: str, name: str):
        self.__module__, self.__qualname__ = module, name

    def __call__(self, *args, **kwargs):
        return getattr(importlib.import_module(self.__module__), self.__qualname__)(*args, **kwargs)
