"""Stage cache: each stage's result stored under a key computed from what it used.

The key of one stage call is the SHA-256 of

* the stage's name and function;
* a *code fingerprint*: the source of the stage's module and of every project
  module it imports, transitively, found by parsing the import statements
  (:func:`pipeline.cache.keys.import_closure`) -- nobody maintains a dependency list;
* the call's inputs, hashed by value (:func:`pipeline.cache.keys.value_hash`: every leaf on its own, so an
  object handed on from a computed stage and the same object loaded from the cache give
  one key whatever their memory layout or shared references);
* the SHA-256 of the bytes of every existing file named by a string or path
  anywhere in those inputs (an Imazu CSV, a GeoTIFF), so editing an input file
  recomputes the stages that read it;
* the SHA-256 of the source file of any input object whose class is the user's own code
  (a plug-in resolver, :func:`pipeline.cache.keys.foreign_source`).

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

import errno
import hashlib
import hmac
import io
import logging
import os
import re
import stat
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

import joblib

from config.errors import InputError
from pipeline.cache.keys import PROJECT_ROOT, stage_key
from reports.io import writable_dir

log = logging.getLogger("pipeline")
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
# the store


def key_file() -> Path:
    """Where the user's cache key lives: ``$DAA_CACHE_KEY_FILE``, else the user's config dir
    (``$XDG_CONFIG_HOME`` when it is absolute, as the XDG spec asks; else ``~/.config``)."""
    env = os.environ.get("DAA_CACHE_KEY_FILE")
    if env:
        return Path(env).expanduser()
    xdg = os.environ.get("XDG_CONFIG_HOME")
    base = Path(xdg) if xdg and Path(xdg).is_absolute() else Path.home() / ".config"
    return base / "daa-workbench" / "cache.key"


class CacheKeyError(InputError):
    """The user's cache key cannot be used safely: the run goes on uncached, with one warning naming it."""


KEY_MAX_BYTES = 4096


def _key_refused(path: Path, why: str) -> CacheKeyError:
    return CacheKeyError(f"cache key {path}: {why}")


def _checked_key_file(path: Path, st: os.stat_result) -> None:
    """A key is used only when it is the user's own regular file, readable by nobody else, in a folder
    nobody else may write: anyone who can read it can sign entries that run code when loaded."""
    if stat.S_ISLNK(st.st_mode):
        raise _key_refused(path, "is a symbolic link; expected the key file itself")
    if not stat.S_ISREG(st.st_mode):
        raise _key_refused(path, "is not a regular file (a folder, device or FIFO)")
    if st.st_uid != os.getuid():
        raise _key_refused(path, f"is owned by uid {st.st_uid}, not by you ({os.getuid()})")
    if st.st_mode & 0o077:
        raise _key_refused(path, f"mode {stat.S_IMODE(st.st_mode):04o} lets others read or write it; chmod 600 it")
    _checked_key_folder(path)


def _checked_key_folder(path: Path) -> None:
    parent = path.parent
    pst = os.stat(parent)
    if pst.st_mode & 0o022:
        raise _key_refused(path, f"its folder {parent} (mode {stat.S_IMODE(pst.st_mode):04o}) lets others write it")


def secret() -> bytes:
    """The user's cache key (32 random bytes, hex), created with mode 0600 when missing; a key that
    cannot be used safely (:func:`_checked_key_file`), read or decoded raises :class:`CacheKeyError`."""
    path = key_file()
    try:
        try:
            st = os.lstat(path)
        except FileNotFoundError:
            return _new_key(path)
        _checked_key_file(path, st)
        with open(path, "rb") as fh:
            raw = fh.read(KEY_MAX_BYTES + 1)
    except CacheKeyError:
        raise
    except OSError as exc:
        raise _key_refused(path, f"cannot be used ({exc.strerror or exc})") from None
    if len(raw) > KEY_MAX_BYTES:
        raise _key_refused(path, f"holds more than {KEY_MAX_BYTES} bytes; expected the 64 hex digits it was made with")
    try:
        text = raw.decode("ascii").strip()
    except UnicodeDecodeError:
        raise _key_refused(path, "is not text; expected the 64 hex digits it was made with") from None
    if len(text) < 32 or any(c not in "0123456789abcdefABCDEF" for c in text):
        raise _key_refused(path, f"a key of {len(text)} characters; expected the 64 hex digits it was made with")
    return text.encode()


def _new_key(path: Path) -> bytes:
    path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
    _checked_key_folder(path)
    text = os.urandom(32).hex()
    fd, tmp = tempfile.mkstemp(prefix=".cache.key.", dir=path.parent)  # mode 0600
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text + "\n")
        os.link(tmp, path)  # atomic, and never over a key another job made first
    except FileExistsError:
        return secret()
    finally:
        os.unlink(tmp)
    return text.encode()


def signature(payload: bytes) -> bytes:

    return hmac.new(secret(), payload, hashlib.sha256).hexdigest().encode()


def verified_payload(data: bytes) -> bytes:
    """The payload of an entry's bytes, after checking its HMAC under the user's key."""

    head, sep, payload = data.partition(b"\n")
    if not (sep and head.startswith(MAGIC)):
        raise ValueError("not a cache entry of this format (never unpickled)")
    if not hmac.compare_digest(signature(payload), head[len(MAGIC) :]):
        raise ValueError("HMAC does not match (changed on disk, or not written with this user's key; never unpickled)")
    return payload


_KEY_WARNED: set = set()


def _key_usable() -> bool:
    """Whether the user's cache key can be used; if not, one warning naming it (once per key file and
    process) and the run goes on uncached."""
    try:
        secret()
        return True
    except CacheKeyError as exc:
        if str(exc) not in _KEY_WARNED:
            _KEY_WARNED.add(str(exc))
            log.warning("%s; the run goes on uncached", exc)
        return False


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
        return stage_key(name, func, args, kwargs)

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
        use = self.enabled and _key_usable()
        if use:
            path = self._path(name, key)
            hit, result = self._load(name, key, path)
        if not hit:
            result = func(*args, **kwargs)
            if use:
                self._store(name, path, key, result)
        dt = time.perf_counter() - t0
        self.records.append(Record(name, key, hit, dt))
        log.info("[%s] %s in %.3f s", name, "cache hit" if hit else "computed", dt)
        return result
