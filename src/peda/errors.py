"""The error types and messages every layer shares, kept at the bottom of the import stack
(docs/architecture.md, "Layers") so that a library module can raise a user error without
importing the command line.

* :class:`CLIError`: a user error, printed by ``peda`` as one line with exit status 2;
* :class:`ConfigKeyError`: a bad value of one named config key, the key carried as data;
* :func:`import_failure`: the one line naming the file at fault for a failed import.
"""

from __future__ import annotations


class CLIError(Exception):
    """A user error: printed as one line, exit status 2."""


class ConfigKeyError(ValueError):
    """A bad value of the config key ``key`` (a field of a method's config): ``str(e)`` is
    the one-line message, ``e.key`` the field, so a caller can say which config entry set
    it without reading the message."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


def import_failure(e: BaseException, file: str) -> str:
    """One line for a module that failed to import: the file at fault, the error, the line.

    A syntax error names the file that holds it (which may be a helper the module
    imports); any other error names the module's file and the deepest frame's line.
    """
    if isinstance(e, SyntaxError):
        return (f"{e.filename or file}, line {e.lineno}: {type(e).__name__}: "
                f"{e.msg}")
    import traceback

    frames = traceback.extract_tb(e.__traceback__)
    where = file
    if frames:
        last = frames[-1]
        where = (f"{file}, line {last.lineno}" if last.filename == file
                 else f"{file} (via {last.filename}, line {last.lineno})")
    return f"{where}: {type(e).__name__}: {e}".replace("\n", " ")


def _size(n_bytes: float) -> str:
    for unit in ("B", "KB", "MB", "GB", "TB", "PB"):
        if n_bytes < 1000 or unit == "PB":
            return f"{n_bytes:,.0f} {unit}" if unit == "B" else f"{n_bytes:,.1f} {unit}"
        n_bytes /= 1000
    return ""


def check_size(name: str, value: int, maximum: int, bytes_each: float, what: str,
               unit: str = "") -> None:
    """Refuse a size ``value`` of ``name`` above ``maximum`` in one line that says what it
    would have cost: at least about ``value * bytes_each`` bytes of ``what``
    (docs/faults.md)."""
    if value > maximum:
        u = f" {unit}" if unit else ""
        raise ValueError(f"{name} is too large: {value:,}{u} (at most {maximum:,}) would need "
                         f"at least about {_size(value * bytes_each)} of {what}")
