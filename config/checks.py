"""Range checks shared by the config schemas: each raises ConfigError naming the field."""
import numpy as np

from config.errors import ConfigError


def expect(cond: bool, path: str, value, expected: str):
    if not cond:
        raise ConfigError(f"{path}: got {value!r}; expected {expected}")


def positive(path, value):
    expect(value is not None and np.isfinite(value) and value > 0, path, value, "a positive number")


def non_negative(path, value):
    expect(value is not None and np.isfinite(value) and value >= 0, path, value, "a number >= 0")


def optional_positive(path, value):
    if value is not None:
        positive(path, value)
