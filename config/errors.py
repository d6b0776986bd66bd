"""User-facing errors: one line, non-zero exit, no traceback.

A ``UserError`` is raised for anything the user can fix (a bad config value,
a malformed input file).  Bugs raise ordinary exceptions and keep their
traceback.
"""

import os
import signal
import sys
import threading
import traceback


class UserError(Exception):
    """An error in the user's input; its message is one line (whitespace runs folded)."""

    exit_code = 2

    def __init__(self, message="", *args):
        super().__init__(" ".join(str(message).split()), *args)


class ConfigError(UserError):
    """A config value that fails the schema or a range check."""


class InputError(UserError):
    """A missing or malformed input file."""


def one_line(message: str) -> str:
    return " ".join(str(message).split())


class ResultError(UserError):
    """A computation gave a non-finite or implausible value: reported, never turned into a verdict."""


def require_finite(path: str, values) -> None:
    """Raise ResultError unless every value is finite (a NaN distance is never 'no collision')."""
    import numpy as np  # lazy: start-up (numpy about 0.1 s to import), only this path needs it

    arr = np.asarray(values, dtype=float)
    if not np.isfinite(arr).all():
        raise ResultError(
            f"{path}: got a non-finite value ({arr[~np.isfinite(arr)][:3].tolist()}); expected finite "
            "numbers -- the inputs reached the computation unchecked"
        )


class Terminated(KeyboardInterrupt):
    """SIGTERM (what SLURM and most schedulers send first), handled as Ctrl-C is: exit status 143."""

    signal_name, exit_code = "SIGTERM", 143


def signal_of(exc: BaseException | None) -> tuple[str, int]:
    """The signal behind an interruption and its exit status: (SIGTERM, 143) or (SIGINT, 130)."""
    return (exc.signal_name, exc.exit_code) if isinstance(exc, Terminated) else ("SIGINT", 130)


class Interrupted(KeyboardInterrupt):
    """Ctrl-C (SIGINT) as this project's tools raise it: exit status 130.

    A subclass, not KeyboardInterrupt itself: CPython marks an interpreter for death by SIGINT when a
    KeyboardInterrupt -- that exact type -- leaves code run from a source string (``exec`` of a
    string, as numba and other libraries run generated code), even when the tool catches it further
    up; the tool then printed its one line and was still killed with status -2 instead of exiting
    with 130.  A subclass unwinds the same way and is caught by every ``except KeyboardInterrupt``."""

    signal_name, exit_code = "SIGINT", 130


def _raise_terminated(signum, frame):
    raise Terminated()


def _raise_interrupted(signum, frame):
    raise Interrupted()


def terminate_as_interrupt() -> None:
    """SIGTERM raises :class:`Terminated` and SIGINT :class:`Interrupted` in this process (the main
    thread), so both unwind as Ctrl-C does; a SIGINT that is ignored here (a sweep's worker) stays so."""

    signal.signal(signal.SIGTERM, _raise_terminated)
    if signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
        signal.signal(signal.SIGINT, _raise_interrupted)


PROJECT_PACKAGES = ("models", "config", "formats", "reports", "stages", "pipeline")  # the project's own code


class PluginError(UserError):
    """A user's plug-in (a resolver, a planner) raised: one line naming it, the exception and where."""


def plugin_call(who: str, obj, method: str, *args):
    """``obj.method(*args)`` for a plug-in named ``who`` in the config (``solver.resolver``).  When the
    object is the user's own code, an exception it raises becomes one line — the plug-in, the method,
    the exception and the innermost three frames as file:line — instead of the driver's traceback; the
    project's own resolvers and planners keep their tracebacks (a bug of ours is a bug)."""

    fn = getattr(obj, method)
    target = getattr(obj, "func", obj)  # a functools.partial of a plug-in class: the class
    own = str(getattr(target, "__module__", None) or type(target).__module__).split(".")[0] in PROJECT_PACKAGES
    name = getattr(target, "name", None)  # a resolver's own name, as its proposal checks call it
    name = target.__name__ if isinstance(target, type) else name if isinstance(name, str) else type(target).__name__
    what = "building it" if isinstance(target, type) else f"{method}()"
    try:
        return fn(*args)
    except (UserError, KeyboardInterrupt):
        raise
    except Exception as exc:
        if own:
            raise
        frames = traceback.extract_tb(exc.__traceback__)[1:]  # from the plug-in's method inwards
        at = " <- ".join(f"{os.path.basename(f.filename)}:{f.lineno} in {f.name}" for f in reversed(frames[-3:]))
        raise PluginError(
            f"{who} ({name}): {what} raised {type(exc).__name__}: {exc}"
            f"{' at ' + at if at else ''}; expected it to return normally (the error is in the plug-in)"
        ) from exc


class DeferredInterrupts:
    """SIGINT and SIGTERM held while a library's compiled code runs, raised between its calls.

    A solver that polls Python's signals itself (CasADi's interrupt check during an NLP solve) turns
    Ctrl-C into a failed solve and clears it, so the loop around it went on as if nothing had been
    pressed.  Inside ``with DeferredInterrupts() as stop:`` a signal is only recorded; ``stop.check()``
    (between two solves, and on leaving the block) raises it as ``KeyboardInterrupt`` / :class:`Terminated`.
    A second signal before the check raises at once (a solve that never returns can still be stopped).
    Outside the main thread (where handlers cannot be set) the block changes nothing.
    """

    def __init__(self):
        self.pending = None  # the signal number received and not yet raised

    def _record(self, signum, frame):
        if self.pending is not None:
            self.check()
        self.pending = signum

    def check(self) -> None:
        """Raise the signal received since the last check, if any."""

        signum, self.pending = self.pending, None
        if signum == signal.SIGTERM:
            raise Terminated()
        if signum is not None:
            raise Interrupted()

    def __enter__(self):

        self._old = {}
        if threading.current_thread() is threading.main_thread():
            for s in (signal.SIGINT, signal.SIGTERM):
                if signal.getsignal(s) is signal.SIG_IGN:  # ignored here (a sweep's worker): stays ignored
                    continue
                self._old[s] = signal.getsignal(s)
                signal.signal(s, self._record)
        return self

    def __exit__(self, kind, exc, tb):

        for s, handler in self._old.items():
            signal.signal(s, handler)
        if kind is None:
            self.check()
        return False


def cli_main(action) -> int:
    """A command-line tool's body: print what ``action()`` returns (exit status 0); a UserError is
    one line ``error: ...`` on stderr and exit status 2; Ctrl-C or SIGTERM one line and 130 / 143
    (outputs are written atomically: a stopped tool leaves none half-written)."""

    terminate_as_interrupt()
    try:
        print(action())
    except UserError as exc:
        sys.stderr.write(f"error: {exc}\n")
        return 2
    except KeyboardInterrupt as exc:
        return stopped(exc, "nothing was written")
    return 0


def ignore_further_interrupts() -> None:
    """From now on SIGINT and SIGTERM are ignored: a tool that is already stopping must not be cut
    short by a second signal, nor by the first one delivered late.  One Ctrl-C reaches the whole
    process group: a forked worker can hand its KeyboardInterrupt back before the tool's own signal
    is handled, and a second KeyboardInterrupt raised while the tool exits killed it with SIGINT
    (status -2) after its one line was written."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)


def stopped(exc: BaseException, what_is_left: str) -> int:
    """The one line of a tool that Ctrl-C or SIGTERM stopped, and its exit status (130 / 143)."""
    ignore_further_interrupts()

    name, code = signal_of(exc)
    sys.stderr.write(f"error: interrupted ({name}); {what_is_left}\n")
    return code
