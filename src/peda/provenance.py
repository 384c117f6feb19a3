"""Atomic writes, content hashes and provenance sidecars for every artifact.

Nothing is half-written: files go to a temporary name in the same directory and are
renamed into place. Each stage records what it was made from (input hashes, the config
slice, the code version) next to its output.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import platform
import socket
import subprocess
import shutil
import sys
import tempfile
import time
from pathlib import Path


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # EPERM: another user's live process
        return True
    return True


def remove_stale_tmp(path: str | os.PathLike) -> list[Path]:
    """Delete the temporary files ``.NAME.PID[.X].tmp`` next to ``path`` whose writer
    process ``PID`` no longer runs (a ``kill -9`` gave it no chance to delete them).

    Files of a live process (this one, or a concurrent writer) are left alone; returns the
    files removed."""
    path = Path(path)
    prefix = f".{path.name}."
    removed = []
    if not path.parent.is_dir():
        return removed
    for f in path.parent.iterdir():
        name = f.name
        if not (name.startswith(prefix) and name.endswith(".tmp")):
            continue
        pid = name[len(prefix):-len(".tmp")].split(".", 1)[0]
        if not pid.isdigit() or int(pid) == os.getpid() or _pid_alive(int(pid)):
            continue
        try:
            f.unlink()
            removed.append(f)
        except FileNotFoundError:
            pass
    return removed


#: What to do about each operating-system error a stage can meet on its paths.
_OS_ERROR_ADVICE = {
    "ENOSPC": "no space left on the device: free space there or choose an output on "
              "another file system",
    "EDQUOT": "the disk quota is exceeded: free space or choose another output",
    "EFBIG": "the file is larger than the process may write (ulimit -f): raise the limit "
             "or choose smaller sizes",
    "EROFS": "the file system is read-only: choose an output on a writable one",
    "EACCES": "permission denied: choose an output you may write (or read an input you "
              "may read)",
    "EPERM": "operation not permitted: choose an output you may write",
    "EISDIR": "it is a directory: give a file path",
    "ENOTDIR": "a part of the path is a file, not a directory: choose another path",
    "EEXIST": "it already exists: remove it or choose another path",
    "EMFILE": "too many open files in this process: raise the limit (ulimit -n)",
    "ENFILE": "too many open files on this system: close other programs or raise the limit",
    "ENOENT": "no such file or directory: check the path",
    "ENAMETOOLONG": "the file name is too long: choose a shorter path",
    "EIO": "an input/output error of the device: check the disk",
}


def errno_of(e: OSError) -> int | None:
    """The errno of ``e``; h5py's errors may carry it inside their text only
    (``... errno = 28, error message = 'No space left on device' ...``)."""
    import re

    code = e.errno
    if code is None:
        m = re.search(r"errno = (\d+)", str(e))
        code = int(m.group(1)) if m else None
    if code == errno.EEXIST and e.filename is not None and os.path.isfile(e.filename):
        # A directory to be made where a plain file is: a path through a file.
        code = errno.ENOTDIR
    return code


def path_os_error(e: OSError, path: str | os.PathLike) -> OSError:
    """``e`` as a plain ``OSError`` of its errno naming ``path`` (the final output, not the
    temporary file HDF5 was writing), or ``e`` itself where it has no errno."""
    code = errno_of(e)
    if code is None:
        return e
    return OSError(code, os.strerror(code), str(path))


def os_error_message(e: OSError) -> str:
    """One line for an operating-system error: the path it names, the cause and what to
    do (docs/faults.md)."""
    code = errno_of(e)
    text = " ".join(str(e.strerror or e).split())
    name = errno.errorcode.get(code) if code is not None else None
    what = _OS_ERROR_ADVICE.get(name) if name else None
    where = e.filename if e.filename is not None else None
    head = f"cannot use {where}: " if where is not None else ""
    if what is None:
        return f"{head}{text}"
    if where is None:
        return f"{what} ({text})"
    return f"{head}{what}"


def check_writable(path: str | os.PathLike) -> Path:
    """Make sure a file can be written at ``path`` before a long stage starts, without
    creating anything: writes and removes a probe file in the deepest directory of
    ``path`` that exists (named like a temporary file, ``.NAME.PID.probe.tmp``). An
    ``OSError`` naming ``path`` propagates: a directory at ``path`` (``EISDIR``), a plain
    file where a directory is needed (``ENOTDIR``), a read-only, full or unwritable place."""
    path = Path(path)
    if path.is_dir():
        raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR), str(path))
    child, parent = path, path.parent
    while not parent.exists() and parent != parent.parent:
        child, parent = parent, parent.parent
    if not parent.is_dir():
        raise NotADirectoryError(errno.ENOTDIR, os.strerror(errno.ENOTDIR), str(path))
    probe = parent / f".{child.name}.{os.getpid()}.probe.tmp"
    try:
        try:
            with open(probe, "wb") as f:
                f.write(b"0")
        except OSError as e:
            raise path_os_error(e, path) from None
    finally:
        if os.path.lexists(probe):
            os.unlink(probe)
    return path


def _inside(child: Path, parent: Path) -> bool:
    return child == parent or parent in child.parents


def refuse_output_over_input(outputs, inputs) -> None:
    """Refuse, before any work, an output path that resolves to one of the stage's inputs
    or into an input artifact directory (docs/faults.md): ``outputs`` are ``(flag, path)``
    pairs, ``inputs`` ``(flag, path, artifact)`` with ``artifact`` false for an input that
    is a tree of many artifacts, where only the same path is refused."""
    ins = [(flag, Path(p).resolve(), artifact) for flag, p, artifact in inputs]
    for oflag, out in outputs:
        o = Path(out).resolve()
        for iflag, i, artifact in ins:
            if o == i or (artifact and i.is_dir() and _inside(o, i)):
                rel = "is" if o == i else "is inside"
                raise ValueError(f"{oflag} {out} {rel} the input {iflag} {i}: an output "
                                 f"never replaces an input; choose another {oflag}")


def _staged(path: Path, data: bytes) -> str:
    """``data`` in a temporary file beside ``path``, ready to be renamed onto it. An
    operating-system error names ``path`` (the output the user asked for), not the
    temporary file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    remove_stale_tmp(path)
    # The writer's pid in the name: a later run can tell a dead writer's leftover.
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.{os.getpid()}.",
                                   suffix=".tmp")
    except OSError as e:  # a full disk or a directory one may not write meets the creation
        raise path_os_error(e, path) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o644)  # mkstemp creates 0600; artifacts are meant to be shared
    except BaseException as e:
        if os.path.exists(tmp):
            os.unlink(tmp)
        if isinstance(e, OSError):
            raise path_os_error(e, path) from None
        raise
    return tmp


def write_bytes_atomic(path: str | os.PathLike, data: bytes) -> Path:
    return write_files_atomic([(path, data)])[0]


def write_files_atomic(items) -> list[Path]:
    """Write several files as one change: each ``(path, data)`` goes to a temporary file
    first, then all are renamed into place; if a rename fails, the files already renamed get
    their earlier contents back (or are removed where there were none), so a failed write
    leaves every earlier output as it was (docs/faults.md)."""
    items = [(Path(p), d) for p, d in items]
    staged: list[tuple[Path, str]] = []
    backups: list[str] = []
    renamed: list[tuple[Path, str | None]] = []   # (path, its earlier contents' backup)
    try:
        for path, data in items:
            staged.append((path, _staged(path, data)))
        for path, tmp in staged:
            backup = None
            if len(staged) > 1 and os.path.isfile(path):
                backup = f"{tmp}.old"
                try:
                    os.link(path, backup)
                except OSError:   # a file system without hard links
                    shutil.copy2(path, backup)
                backups.append(backup)
            try:
                os.replace(tmp, path)
            except OSError as e:
                raise path_os_error(e, path) from None
            renamed.append((path, backup))
    except BaseException:
        for path, backup in renamed:
            if backup is not None:
                os.replace(backup, path)
            elif os.path.lexists(path):
                os.unlink(path)
        for _, tmp in staged:
            if os.path.lexists(tmp):
                os.unlink(tmp)
        raise
    finally:
        for backup in backups:
            if os.path.lexists(backup):
                os.unlink(backup)
    return [path for path, _ in items]


def write_text_atomic(path: str | os.PathLike, text: str) -> Path:
    return write_bytes_atomic(path, text.encode("utf-8"))


def json_bytes(obj) -> bytes:
    """``obj`` as this project writes every JSON artifact (indented, keys in order)."""
    return (json.dumps(obj, indent=2, sort_keys=False, default=json_default) + "\n").encode()


def write_json_atomic(path: str | os.PathLike, obj) -> Path:
    return write_bytes_atomic(path, json_bytes(obj))


def json_default(o):
    """``json.dumps``' ``default`` for numpy scalars and arrays and paths."""
    import numpy as np

    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def read_json(path: str | os.PathLike, what: str, error: type[Exception] = ValueError,
              missing: type[Exception] = FileNotFoundError):
    """Parse a JSON file; a missing or unparsable one raises ``missing`` / ``error`` with a
    one-line message naming ``what`` and the path."""
    path = Path(path)
    if not path.is_file():
        raise missing(f"{what} not found: {path}")
    try:
        return json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise error(f"corrupt {what} {path}: not valid JSON ({e})") from None


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def sha256_file(path: str | os.PathLike) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def sha256_json(obj) -> str:
    """Hash of a JSON-able object, independent of key order."""
    return sha256_bytes(json.dumps(obj, sort_keys=True, default=json_default).encode())


def code_version() -> dict:
    """The package version and, when run from a git checkout, the commit and dirtiness."""
    from peda.version import __version__

    info = {"peda": __version__}
    root = Path(__file__).resolve().parents[2]
    try:
        commit = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                                text=True, timeout=5)
        if commit.returncode == 0:
            info["git_commit"] = commit.stdout.strip()
            dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--", "src"],
                                   capture_output=True, text=True, timeout=5)
            info["src_dirty"] = bool(dirty.stdout.strip())
    except (OSError, subprocess.SubprocessError):
        pass
    return info


def _torch_version() -> str | None:
    """torch's version without importing it (~1.3 s) in the stages that never use it:
    from the running module where it is loaded, else from its installed metadata (the same
    string, e.g. ``2.13.0+cpu``)."""
    torch = sys.modules.get("torch")
    if torch is not None:
        return torch.__version__
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("torch")
    except PackageNotFoundError:
        return None


def provenance(command: list[str] | None = None, inputs: dict | None = None,
               config: dict | None = None, run_specific: bool = True, **extra) -> dict:
    """A provenance record: command line, input hashes, config slice, code, machine.

    ``run_specific=False`` leaves out the time and host name, for records stored inside an
    artifact whose bytes must not change when it is made again from the same inputs (a
    re-collected dataset, docs/faults.md).
    """
    import numpy as np

    record = {
        "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "command": command if command is not None else sys.argv,
        "code": code_version(),
        "python": sys.version.split()[0],
        "numpy": np.__version__,
        "platform": platform.platform(),
        "host": socket.gethostname(),
    }
    if not run_specific:
        del record["created_utc"], record["host"]
    torch_version = _torch_version()
    if torch_version is not None:
        record["torch"] = torch_version
    if inputs:
        record["inputs"] = {str(k): (sha256_file(v) if Path(v).is_file() else None)
                            for k, v in inputs.items()}
    if config is not None:
        record["config"] = config
        record["config_sha256"] = sha256_json(config)
    record.update(extra)
    return record
