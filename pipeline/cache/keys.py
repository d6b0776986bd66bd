"""The stage cache's keys (:mod:`pipeline.cache.store`): what one stage call used, hashed -- the stage's
name and function, the code fingerprint of its module's import closure, its inputs by value, the
bytes of every input file they name and the source of any user class among them."""

from __future__ import annotations

import ast
import dataclasses
import functools
import hashlib
import re
import sys
import sysconfig
from functools import lru_cache
from pathlib import Path

import joblib
import numpy as np

from config.errors import PROJECT_PACKAGES

PROJECT_ROOT = Path(__file__).resolve().parents[2]


def stage_key(name: str, func, args: tuple, kwargs: dict) -> str:
    """The SHA-256 key of one stage call (the module docstring of :mod:`pipeline.cache.store`)."""
    h = hashlib.sha256()
    for part in (name, func.__module__, func.__qualname__, code_version(func.__module__)):
        h.update(part.encode() + b"\0")
    value_hash((args, kwargs), h)
    for path, digest in sorted(input_files((args, kwargs)).items()):
        h.update(f"file {path} {digest}".encode())
    return h.hexdigest()


# --------------------------------------------------------------------------
# code fingerprint from the import graph


def _module_file(name: str, root: Path) -> Path | None:
    parts = name.split(".")
    if parts[0] not in PROJECT_PACKAGES:
        return None
    base = root.joinpath(*parts)
    for cand in (base.with_suffix(".py"), base / "__init__.py"):
        if cand.is_file():
            return cand
    return None


def _imports(path: Path, name: str, root: Path) -> set[str]:
    """Project modules named by the import statements of one source file
    (top level and inside functions: lazy imports count too)."""
    tree = ast.parse(path.read_bytes(), filename=str(path))
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            found.add(mod)
            found.update(f"{mod}.{a.name}" for a in node.names)  # ``from models import bands``
    out = set()
    for mod in found:
        parts = mod.split(".")
        for k in range(1, len(parts) + 1):  # a module imports its parent packages too
            sub = ".".join(parts[:k])
            if _module_file(sub, root) is not None:
                out.add(sub)
    return out


def import_closure(module_name: str, root: Path = PROJECT_ROOT) -> dict[str, Path]:
    """Every project module ``module_name`` imports, directly or not (itself included)."""
    seen: dict[str, Path] = {}
    todo = [module_name]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        path = _module_file(name, root)
        if path is None:
            continue
        seen[name] = path
        todo.extend(_imports(path, name, root) - seen.keys())
    return dict(sorted(seen.items()))


@lru_cache(maxsize=None)
def code_version(module_name: str) -> str:
    """Hash of the source of a module and of every project module it imports, transitively."""
    h = hashlib.sha256()
    for name, path in import_closure(module_name).items():
        h.update(name.encode() + b"\0")
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


# --------------------------------------------------------------------------
# input files named by the inputs


_PATHLIKE = re.compile(r"[/\\.]")


def _file_digest(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def input_files(obj, _depth=0) -> dict[str, str]:
    """``{path: sha256}`` of every existing file named by a string or Path inside ``obj``."""
    out: dict[str, str] = {}
    if _depth > 12:
        return out
    if isinstance(obj, (str, Path)):
        text = str(obj)
        if isinstance(obj, Path) or (0 < len(text) < 4096 and _PATHLIKE.search(text)):
            p = Path(text).expanduser()
            if p.is_file():
                out[str(p.resolve())] = _file_digest(p)
        return out
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        items = (getattr(obj, f.name) for f in dataclasses.fields(obj))
    elif isinstance(obj, dict):
        items = list(obj.keys()) + list(obj.values())
    elif isinstance(obj, (list, tuple)):
        items = obj
    else:
        return out
    for item in items:
        out.update(input_files(item, _depth + 1))
    return out


# --------------------------------------------------------------------------
# inputs by value


def value_hash(obj, h) -> None:
    """Feed ``obj`` into the hash ``h`` by value: containers and dataclasses field by field, arrays
    as dtype + shape + C-order bytes, any other leaf through :func:`joblib.hash`.  Unlike hashing
    one pickle of everything, neither memory layout (strides of size-1 axes) nor which objects
    happen to be shared between inputs changes the result."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        h.update(f"dc {type(obj).__module__}.{type(obj).__qualname__}".encode())
        for f in dataclasses.fields(obj):
            h.update(f.name.encode())
            value_hash(getattr(obj, f.name), h)
    elif isinstance(obj, (list, tuple)):
        h.update(f"{type(obj).__name__} {len(obj)}".encode())
        for item in obj:
            value_hash(item, h)
    elif isinstance(obj, dict):
        h.update(f"dict {len(obj)}".encode())
        for k, v in obj.items():
            value_hash(k, h)
            value_hash(v, h)
    elif isinstance(obj, np.ndarray) and obj.dtype != object:
        arr = np.array(obj, order="C", copy=True)
        h.update(f"nd {arr.dtype.str} {arr.shape}".encode())
        h.update(arr.tobytes())
    elif type(obj).__name__ in ("DataFrame", "Series") and type(obj).__module__.startswith("pandas"):
        import pandas as pd  # block layout differs between a built and an unpickled frame: hash the values

        frame = obj.to_frame() if isinstance(obj, pd.Series) else obj
        h.update(f"pd {list(frame.columns)} {list(map(str, frame.dtypes))}".encode())
        try:
            h.update(pd.util.hash_pandas_object(frame, index=True).to_numpy().tobytes())
        except TypeError:  # unhashable cells (lists): by pickle
            h.update(joblib.hash(frame).encode())
    else:
        h.update(joblib.hash(obj).encode())
    foreign = foreign_source(obj)
    if foreign is not None:
        h.update(f"src {foreign}".encode())


_LIBRARY_ROOTS = tuple(
    str(Path(p).resolve()) for p in {sysconfig.get_paths()[k] for k in ("stdlib", "purelib", "platlib")}
)


@lru_cache(maxsize=None)
def _source_digest(module: str) -> str | None:
    mod = sys.modules.get(module)
    path = getattr(mod, "__file__", None)
    if not path or not path.endswith(".py"):
        return None
    resolved = str(Path(path).resolve())
    if resolved.startswith(_LIBRARY_ROOTS) or Path(resolved).is_relative_to(PROJECT_ROOT):
        return None  # installed libraries: versioned; project modules: the stage's code fingerprint
    return hashlib.sha256(Path(resolved).read_bytes()).hexdigest()


def foreign_source(obj) -> str | None:
    """SHA-256 of the source file of ``obj``'s class (of ``obj`` itself when it is a class, of its
    function when it is a ``functools.partial``) when that is the user's own code (a plug-in
    resolver or planner on PYTHONPATH: neither an installed library nor a project module), so that
    editing that file changes the key of every stage it is an input of."""

    if isinstance(obj, functools.partial):  # a plug-in class or function given with its arguments
        obj = obj.func
    cls = obj if isinstance(obj, type) else type(obj)
    if cls.__module__ in ("builtins", "__main__") or cls.__module__.split(".")[0] in PROJECT_PACKAGES:
        return None
    return _source_digest(cls.__module__)
