"""User-facing errors: one line, non-zero exit, no traceback.

A ``UserError`` is raised for anything the user can fix (a bad config value,
a malformed input file).  Bugs raise ordinary exceptions and keep their
traceback.
"""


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
    import numpy as np

    arr = np.asarray(values, dtype=float)
    if not np.isfinite(arr).all():
        raise ResultError(
            f"{path}: got a non-finite value ({arr[~np.isfinite(arr)][:3].tolist()}); expected finite "
            "numbers -- the inputs reached the computation unchecked"
        )


def cli_main(action) -> int:
    """A command-line tool's body: print what ``action()`` returns (exit status 0); a UserError is
    one line ``error: ...`` on stderr and exit status 2."""
    import sys

    try:
        print(action())
    except UserError as exc:
        sys.stderr.write(f"error: {exc}\n")
        return 2
    return 0
