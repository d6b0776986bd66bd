"""The NMPC's NLP functions compiled to C (CasADi code generation), built once per problem.

IPOPT spends about half of a warm-started solve evaluating the NLP's functions (the
Lagrangian's Hessian, the constraint Jacobian); CasADi's SX virtual machine interprets
them.  ``library`` writes the same expression graphs as C (``generate_dependencies``),
compiles them with the system C compiler into a shared library and returns its path;
``nlpsol(name, "ipopt", path, opts)`` then evaluates compiled code.  The operations and
their order are the graph's own, and IEEE double arithmetic without ``-ffast-math``
(and without FMA contraction: the default x86-64 target has no FMA) gives the same bits
as the virtual machine — the closed loop's trajectories are identical (tested).

Libraries are kept in ``library_dir`` (default: ``casadi-nmpc-<uid>`` in the temporary
directory, shared by every run and stage cache of the machine) under the SHA-256 of the
generated source, the compiler's version line and the flags: a library is only ever used
for the exact source it was built from, a problem is compiled once per machine, and
parallel jobs share it (a lock file serialises the build, the result is renamed into
place).  Compile time grows with the horizon and the number of obstacles (about 26 s at
-O1 for N = 60 and three obstacles on the 2-core reference machine; -O2 takes minutes
for little more speed).
"""

from __future__ import annotations

import fcntl
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from functools import lru_cache
from pathlib import Path

LEVELS = ("O0", "O1", "O2", "O3")  # gcc -O levels a config may name; "off" interprets


def compiler() -> str | None:
    """The C compiler: ``$CC``, else ``cc``/``gcc`` found on PATH; None when there is none.

    Returns
    -------
    str or None
        The compiler's command.
    """
    for name in (os.environ.get("CC"), "cc", "gcc"):
        if name and shutil.which(name):
            return name
    return None


@lru_cache(maxsize=None)
def warn_no_compiler(level: str) -> None:
    """One warning line per process: ``codegen`` asked for, no C compiler, so CasADi interprets.

    The compiled and the interpreted functions give the same bits (module docstring), so the
    fallback changes the speed of a solve, never its result.

    Parameters
    ----------
    level : str
        The code generation level the config asked for.

    Returns
    -------
    None
        The warning is written to standard error, once per level and process.
    """
    print(
        f"warning: solver.codegen={level}: no C compiler (cc/gcc on PATH or $CC); the NMPC's functions "
        "are interpreted (same results, slower)",
        file=sys.stderr,
    )


@lru_cache(maxsize=None)
def _version(cc: str) -> str:
    out = subprocess.run([cc, "--version"], capture_output=True, text=True, check=False)
    return out.stdout.splitlines()[0] if out.stdout else cc


def default_dir() -> Path:
    """Where the compiled libraries are kept by default: one folder per user under the temporary folder.

    Returns
    -------
    pathlib.Path
        ``$TMPDIR/casadi-nmpc-<uid>``.
    """
    return Path(tempfile.gettempdir()) / f"casadi-nmpc-{os.getuid() if hasattr(os, 'getuid') else 'user'}"


def library(solver, level: str, library_dir=None) -> str:
    """Path of the compiled shared library of ``solver``'s NLP functions (built if absent).

    Parameters
    ----------
    solver : casadi.Function
        The NLP solver whose functions are generated.
    level : str
        The gcc optimisation level, one of :data:`LEVELS`.
    library_dir : path-like, optional
        The folder of the libraries (default :func:`default_dir`).

    Returns
    -------
    str
        The shared library's path.
    """
    if level not in LEVELS:
        raise ValueError(f"code generation level {level!r}: expected one of {', '.join(LEVELS)}")
    cc = compiler()
    if cc is None:
        raise RuntimeError("NMPC code generation needs a C compiler (cc/gcc on PATH, or $CC)")
    out_dir = Path(library_dir) if library_dir is not None else default_dir()
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
        src_name = "nmpc_nlp.c"
        cwd = os.getcwd()
        os.chdir(tmp)  # generate_dependencies writes into the working directory
        try:
            solver.generate_dependencies(src_name)
        finally:
            os.chdir(cwd)
        src = Path(tmp) / src_name
        flags = ["-fPIC", "-shared", f"-{level}"]
        h = hashlib.sha256(src.read_bytes())
        h.update(("\0".join([_version(cc), *flags])).encode())
        target = out_dir / f"nmpc_{h.hexdigest()[:32]}.so"
        if target.is_file():
            return str(target)
        with open(out_dir / f"{target.stem}.lock", "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # another job may be building the same library
            if not target.is_file():
                built = Path(tmp) / "nmpc_nlp.so"
                res = subprocess.run([cc, *flags, str(src), "-o", str(built), "-lm"], capture_output=True, text=True)
                if res.returncode != 0:
                    msg = (res.stderr or res.stdout).strip().splitlines()
                    raise RuntimeError(f"compiling the NMPC with {cc} failed: {msg[0] if msg else res.returncode}")
                os.replace(built, target)
    return str(target)
