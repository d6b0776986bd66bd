"""User-facing errors: one line, non-zero exit, no traceback.

A ``UserError`` is raised for anything the user can fix (a bad config value,
a malformed input file).  Bugs raise ordinary exceptions and keep their
traceback.
"""


class UserError(Exception):
    """An error in the user's input; its message is printed as one line."""

    exit_code = 2


class ConfigError(UserError):
    """A config value that fails the schema or a range check."""


class InputError(UserError):
    """A missing or malformed input file."""


def one_line(message: str) -> str:
    return " ".join(str(message).split())
