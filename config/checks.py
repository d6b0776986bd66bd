"""Checks shared by the config schemas -- ranges, finiteness, types and unknown keys: each raises
ConfigError naming the field."""

import dataclasses
import enum
import math
import typing
from collections.abc import Mapping
from dataclasses import fields, is_dataclass
from typing import List, get_args, get_origin, get_type_hints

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


def finite_everywhere(obj, path: str, allow_inf=("alt_max_ft",)):
    """Every float of a config object (dataclasses, lists) is finite -- NaN never passes a range
    check into a verdict; ``+inf`` only where a field means 'no upper bound' (``allow_inf``)."""

    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        for f in dataclasses.fields(obj):
            finite_everywhere(getattr(obj, f.name), f"{path}.{f.name}" if path else f.name, allow_inf)
    elif isinstance(obj, (list, tuple)):
        for k, item in enumerate(obj):
            finite_everywhere(item, f"{path}[{k}]", allow_inf)
    elif isinstance(obj, dict):
        for k, item in obj.items():
            finite_everywhere(item, f"{path}.{k}", allow_inf)
    elif isinstance(obj, float) and not math.isfinite(obj):
        if not (obj == math.inf and path.rsplit(".", 1)[-1] in allow_inf):
            raise ConfigError(f"{path}: got {obj!r}; expected a finite number")


MAX_SEED = 2**32 - 1  # the 32-bit range every numpy generator (and an int64 parquet column, after mixing) takes


def seeds_non_negative(obj, path: str):
    """Every integer field named ``seed`` / ``*_seed`` is in [0, MAX_SEED] (numpy seeds must be >= 0; a seed of
    2**64 used to run the whole job and then overflow the int64 ``seed`` column of the results)."""

    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        for f in dataclasses.fields(obj):
            value, where = getattr(obj, f.name), f"{path}.{f.name}" if path else f.name
            if (f.name == "seed" or f.name.endswith("_seed")) and isinstance(value, int):
                expect(0 <= value <= MAX_SEED, where, value, f"a seed >= 0 and <= {MAX_SEED}")
            else:
                seeds_non_negative(value, where)


def count(path, value, low=0):
    expect(isinstance(value, int) and value >= low, path, value, f"a whole number >= {low}")


def types_match(obj, path: str):
    """Every field holds a value of its declared type (numbers, strings, booleans, lists of them):
    OmegaConf leaves a few through -- a list inside a ``List[float]`` -- that the range checks
    would then trip over."""

    if not (dataclasses.is_dataclass(obj) and not isinstance(obj, type)):
        return
    hints = typing.get_type_hints(type(obj))
    for f in dataclasses.fields(obj):
        value, where = getattr(obj, f.name), f"{path}.{f.name}" if path else f.name
        _match(value, hints[f.name], where)


def _match(value, hint, where):

    origin, args = typing.get_origin(hint), [a for a in typing.get_args(hint) if a is not type(None)]
    if origin is typing.Union:
        if value is None:
            return
        hint, origin, args = args[0], typing.get_origin(args[0]), list(typing.get_args(args[0]))
    if hint is typing.Any:
        return
    if origin in (list, tuple):
        expect(isinstance(value, (list, tuple)), where, value, "a list")
        for k, item in enumerate(value):
            if args:
                _match(item, args[0], f"{where}[{k}]")
        return
    if origin is dict:
        expect(isinstance(value, dict), where, value, "a mapping")
        return
    if dataclasses.is_dataclass(hint):
        expect(dataclasses.is_dataclass(value), where, value, f"a mapping of {hint.__name__} values")
        types_match(value, where)
        return
    if hint is float:
        expect(isinstance(value, (int, float)) and not isinstance(value, bool), where, value, "a number")
    elif hint is int:
        expect(isinstance(value, int) and not isinstance(value, bool), where, value, "a whole number")
    elif hint is bool:
        expect(isinstance(value, bool), where, value, "true or false")
    elif hint is str:
        expect(isinstance(value, str), where, value, "a string")
    elif isinstance(hint, type) and issubclass(hint, enum.Enum):
        expect(isinstance(value, hint), where, value, "one of " + ", ".join(m.value for m in hint))


# --------------------------------------------------------------------------
# physical plausibility of states that readers and configs accept (SI)
#
# Beyond these no aircraft or ship in the project's scope moves; a value past them is a typo or a
# unit error, and flown through the models it ends in a wrong verdict (a 1e20 fpm intruder has no
# conflict band, a 1e300 kt ownship no alert), so it is refused where it is read.

KT, FPM, FT = 1852.0 / 3600.0, 0.3048 / 60.0, 0.3048
PLAUSIBLE = {
    # quantity: (low, high, SI unit factor of the message, unit name)
    "aircraft ground speed": (0.0, 2000.0 * KT, KT, "kt"),
    "aircraft vertical speed": (-20000.0 * FPM, 20000.0 * FPM, FPM, "fpm"),
    "aircraft altitude": (-2000.0 * FT, 100000.0 * FT, FT, "ft"),
    "ship speed": (0.0, 100.0 * KT, KT, "kn"),
    "ship position": (-100e3, 100e3, 1.0, "m"),  # from the encounter's origin: a harbour approach, not an ocean
    "heading": (0.0, 360.0, 1.0, "deg"),
}


def implausible(values, quantity: str):
    """Index of the first value outside ``PLAUSIBLE[quantity]`` (or not finite), else None."""
    lo, hi, _, _ = PLAUSIBLE[quantity]
    v = np.asarray(values, dtype=float)
    bad = ~(np.isfinite(v) & (v >= lo) & (v <= hi))
    return int(np.flatnonzero(bad)[0]) if bad.any() else None


_SI_UNIT = {"kt": "m/s", "kn": "m/s", "fpm": "m/s", "ft": "m"}


def plausible_range(quantity: str, si: bool = False) -> str:
    """``"an aircraft vertical speed in [-20000, 20000] fpm"`` for error messages; ``si``: the SI
    range first, for values given in SI (``"a ship speed in [0, 51.4444] m/s (0-100 kn)"``)."""
    lo, hi, f, unit = PLAUSIBLE[quantity]
    article = "an" if quantity[0] in "aeiou" else "a"
    if si and unit in _SI_UNIT:
        return f"{article} {quantity} in [{lo:g}, {hi:g}] {_SI_UNIT[unit]} ({lo / f:g} to {hi / f:g} {unit})"
    return f"{article} {quantity} in [{lo / f:g}, {hi / f:g}] {unit}"


def expect_plausible(path: str, value_si: float, quantity: str):
    """ConfigError naming ``path`` unless the SI value is plausible for ``quantity``."""
    expect(implausible([value_si], quantity) is None, path, value_si, plausible_range(quantity, si=True))


def no_nested_targets(spec, prefix: str) -> None:
    """Refuse a ``_target_`` anywhere below the plug-in's own: Hydra would instantiate it (any
    importable callable, ``builtins.open`` included) while the config is validated.  Configs are
    code only where a plug-in is expected; its arguments are plain values."""

    def walk(node, path):
        if isinstance(node, Mapping):
            for k, v in node.items():
                if k == "_target_" and path != prefix:
                    raise ConfigError(
                        f"{path}._target_: got {v!r}; expected plain values below {prefix} "
                        f"(only {prefix}._target_ is instantiated)"
                    )
                walk(v, f"{path}.{k}")
        elif isinstance(node, (list, tuple)) or type(node).__name__ == "ListConfig":
            for i, v in enumerate(node):
                walk(v, f"{path}.{i}")

    walk(spec, prefix)


def check_keys(data, cls, path="", kind=None):
    """Reject keys that the schema does not define (also ones added with ``+``)."""
    if not (isinstance(data, dict) and is_dataclass(cls)):
        return
    hints = get_type_hints(cls)
    names = [f.name for f in fields(cls)]
    for key, value in data.items():
        where = f"{path}.{key}" if path else str(key)
        if key not in names:
            of = f" of the '{kind}' scenario kind's {cls.__name__}" if kind else ""
            raise ConfigError(f"{where}: unknown key{of}; allowed keys: {', '.join(names)}")
        hint = hints[key]
        args = [a for a in get_args(hint) if a is not type(None)]
        if is_dataclass(hint):
            check_keys(value, hint, where, kind)
        elif get_origin(hint) in (list, List) and args and is_dataclass(args[0]) and isinstance(value, list):
            for i, item in enumerate(value):
                check_keys(item, args[0], f"{where}[{i}]", kind)
        elif args and is_dataclass(args[0]):
            check_keys(value, args[0], where, kind)


def allowed_keys(node) -> list[str]:
    """Field names of a schema dataclass (for error messages)."""
    return [f.name for f in fields(node)] if is_dataclass(node) else []
