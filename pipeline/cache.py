"""Stage cache: each stage's result stored under a key computed from what it used.

The key of one stage call is the SHA-256 of

* the stage's name and function;
* a *code fingerprint*: the source of the stage's module and of every project
  module it imports, transitively, found by parsing the import statements
  (:func:`import_closure`) -- nobody maintains a dependency list;
* the call's inputs, hashed by value (:func:`value_hash`: every leaf on its own, so an
  object handed on from a computed stage and the same object loaded from the cache give
  one key whatever their memory layout or shared references);
* the SHA-256 of the bytes of every existing file named by a string or path
  anywhere in those inputs (an Imazu CSV, a GeoTIFF), so editing an input file
  recomputes the stages that read it;
* the SHA-256 of the source file of any input object whose class is the user's own code
  (a plug-in resolver, :func:`foreign_source`).

Entries are ``<dir>/<stage>/<key>.pkl``: a header line (format tag and the HMAC-SHA256 of the
payload under the user's cache key) followed by the payload, the :func:`joblib.dump` bytes of
``{key, result}``; written to a temp file and renamed, so parallel multirun jobs can share one
directory.  Loading checks the payload's HMAC before unpickling it, so an entry written by anyone
without the key (a forged pickle in a shared cache, an entry of the older, hash-only format) is
never unpickled: it, an entry whose bytes changed on disk (bit rot, a truncated copy), one that
cannot be read, or one that holds another key is recomputed with one warning line.  The key is
32 random bytes in ``$DAA_CACHE_KEY_FILE`` or ``~/.config/daa-workbench/cache.key``, created
with mode 0600 on first use: users share a cache only when they share that file.  An entry that cannot be written (a full
disk) is skipped with one warning line; the run goes on uncached.  A cache folder the user may read but not write (a
read-only shared cache, :func:`usable_dir`) serves its hits and takes no entries: one warning at the start of the run.

Location: ``cache.dir`` from the config (made absolute), overridden by the
environment variable ``PIPELINE_CACHE_DIR``; default ``<project>/.cache/pipeline``.
"""

from __future__ import annotations

import ast
import dataclasses
import errno
import hashlib
import io
import logging
import os
import re
import sys
import sysconfig
import tempfile
import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import joblib
import numpy as np

from config.errors import PROJECT_PACKAGES

log = logging.getLogger("pipeline")
PROJECT_ROOT = Path(__file__).resolve().parent.parent
MAGIC = b"daa-cache-v3 hmac-sha256="  # entry header: MAGIC + hex HMAC of the payload + newline


def cache_dir(configured: str | None) -> Path:
    """``$PIPELINE_CACHE_DIR``, else ``cache.dir``, else ``.cache/pipeline`` in the checkout (in the
    working directory for an installed package)."""
    env = os.environ.get("PIPELINE_CACHE_DIR")
    home = PROJECT_ROOT if (PROJECT_ROOT / "pyproject.toml").is_file() else Path.cwd()
    raw = env or configured or str(home / ".cache" / "pipeline")
    return Path(raw).expanduser().resolve()


_READ_ONLY: set[Path] = set()  # cache folders found readable but not writable in this process


def usable_dir(configured: str | None) -> Path:
    """The cache folder of a run: one it can write into (made if missing).  An existing folder it can
    read but not write is used for its hits alone, with one warning; a file, or a folder that can be
    neither made nor read, is a one-line error naming the setting."""
    from config.errors import InputError
    from reports.io import writable_dir

    d = cache_dir(configured)
    what = "cache dir (PIPELINE_CACHE_DIR or cache.dir)"
    existed = d.is_dir()
    try:
        return writable_dir(d, what)
    except InputError:
        if not (existed and os.access(d, os.R_OK | os.X_OK)):
            raise
    if d not in _READ_ONLY:
        _READ_ONLY.add(d)
        log.warning("cache dir %s is read-only: its entries are read, no new ones are written", d)
    return d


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
    import functools

    if isinstance(obj, functools.partial):  # a plug-in class or function given with its arguments
        obj = obj.func
    cls = obj if isinstance(obj, type) else type(obj)
    if cls.__module__ in ("builtins", "__main__") or cls.__module__.split(".")[0] in PROJECT_PACKAGES:
        return None
    return _source_digest(cls.__module__)


# --------------------------------------------------------------------------
# the store


def key_file() -> Path:
    """Where the user's cache key lives: ``$DAA_CACHE_KEY_FILE``, else the user's config dir."""
    env = os.environ.get("DAA_CACHE_KEY_FILE")
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
    return Path(base) / "daa-workbench" / "cache.key"


def secret() -> bytes:
    """The user's cache key (32 random bytes, hex), created with mode 0600 when missing."""
    path = key_file()
    try:
        text = path.read_text().strip()
    except FileNotFoundError:
        path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
        text = os.urandom(32).hex()
        fd, tmp = tempfile.mkstemp(prefix=".cache.key.", dir=path.parent)  # mode 0600
        try:
            with os.fdopen(fd, "w") as fh:
                fh.write(text + "\n")
            os.link(tmp, path)  # atomic, and never over a key another job made first
        except FileExistsError:
            text = path.read_text().strip()
        finally:
            os.unlink(tmp)
    if len(text) < 32:
        from config.errors import InputError

        raise InputError(f"{path}: a cache key of {len(text)} characters; expected the 64 hex digits it was made with")
    return text.encode()


def signature(payload: bytes) -> bytes:
    import hmac

    return hmac.new(secret(), payload, hashlib.sha256).hexdigest().encode()


def verified_payload(data: bytes) -> bytes:
    """The payload of an entry's bytes, after checking its HMAC under the user's key."""
    import hmac

    head, sep, payload = data.partition(b"\n")
    if not (sep and head.startswith(MAGIC)):
        raise ValueError("not a cache entry of this format (never unpickled)")
    if not hmac.compare_digest(signature(payload), head[len(MAGIC) :]):
        raise ValueError("HMAC does not match (changed on disk, or not written with this user's key; never unpickled)")
    return payload


@dataclass
class Record:
    """One stage call of a run: what the manifest lists."""

    stage: str
    key: str
    hit: bool
    seconds: float


@dataclass
class Cache:
    """Runs stage functions through the on-disk store and records each call."""

    enabled: bool = True
    configured_dir: str | None = None
    records: list[Record] = field(default_factory=list)
    timings: dict = field(default_factory=dict)  # other wall-clock measurements a chain reports

    @property
    def dir(self) -> Path:
        return cache_dir(self.configured_dir)

    def key(self, name: str, func, args: tuple, kwargs: dict) -> str:
        h = hashlib.sha256()
        for part in (name, func.__module__, func.__qualname__, code_version(func.__module__)):
            h.update(part.encode() + b"\0")
        value_hash((args, kwargs), h)
        for path, digest in sorted(input_files((args, kwargs)).items()):
            h.update(f"file {path} {digest}".encode())
        return h.hexdigest()

    def _path(self, name: str, key: str) -> Path:
        return self.dir / re.sub(r"[^A-Za-z0-9_.-]", "_", name) / f"{key}.pkl"

    def _load(self, name: str, key: str, path: Path):
        """(True, result) for an intact, readable entry of this key; (False, None) otherwise."""
        if not path.is_file():
            return False, None
        try:
            entry = joblib.load(io.BytesIO(verified_payload(path.read_bytes())))
            if not (isinstance(entry, dict) and entry.get("key") == key and "result" in entry):
                raise ValueError("entry holds another key")
            return True, entry["result"]
        except Exception as exc:  # noqa: BLE001 - any unreadable entry is recomputed
            log.warning(
                "[%s] cache entry %s unreadable (%s: %s); recomputing",
                name,
                path.name,
                type(exc).__name__,
                " ".join(str(exc).split())[:120],
            )
            return False, None

    def _store(self, name: str, path: Path, key: str, result) -> None:
        """Write the entry atomically; a cache that cannot take it (full, read-only) is skipped
        with one warning, never a failed run; a read-only cache (:func:`usable_dir`) warned once already."""
        if self.dir in _READ_ONLY:
            return
        buf = io.BytesIO()
        joblib.dump({"key": key, "result": result}, buf)
        payload = buf.getvalue()
        tmp = None
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{path.stem[:16]}.", suffix=".tmp", dir=path.parent)
            with os.fdopen(fd, "wb") as fh:
                fh.write(MAGIC + signature(payload) + b"\n")
                fh.write(payload)
            os.replace(tmp, path)
        except OSError as exc:
            if tmp is not None:
                Path(tmp).unlink(missing_ok=True)
            why = errno.errorcode.get(exc.errno, type(exc).__name__) if exc.errno else type(exc).__name__
            log.warning(
                "[%s] cache entry not written (%s: %s); the run goes on uncached", name, why, exc.strerror or exc
            )
        except BaseException:
            if tmp is not None:
                Path(tmp).unlink(missing_ok=True)
            raise

    def run(self, name: str, func, *args, **kwargs):
        """``func(*args, **kwargs)`` from the store when its key is there, else computed and stored."""
        t0 = time.perf_counter()
        key = self.key(name, func, args, kwargs)
        hit, result = False, None
        if self.enabled:
            path = self._path(name, key)
            hit, result = self._load(name, key, path)
        if not hit:
            result = func(*args, **kwargs)
            if self.enabled:
                self._store(name, path, key, result)
        dt = time.perf_counter() - t0
        self.records.append(Record(name, key, hit, dt))
        log.info("[%s] %s in %.3f s", name, "cache hit" if hit else "computed", dt)
        return result
