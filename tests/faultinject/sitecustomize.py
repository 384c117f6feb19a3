"""Fault injection for the CLI subprocesses of tests/test_fault_harness.py, never for src/.

On ``PYTHONPATH`` of a ``peda`` subprocess, with ``PEDA_FAULT_ERRNO`` (an errno name such as
``ENOSPC``) and ``PEDA_FAULT_DIR`` (a directory) set, every write that Python makes under that
directory fails as the operating system would fail it on a full disk, a read-only file
system or a directory it may not write: ``open`` for writing (the builtin, ``io.open``,
``os.open``), ``os.replace`` / ``os.rename`` onto it and ``os.mkdir`` of a directory that does
not exist yet raise ``OSError(errno.X)``. Root ignores file modes, so this stands in for the
real conditions there; writes that HDF5 or safetensors make in native code meet the fault
at the rename that moves their temporary file into place. With ``PEDA_FAULT_HDF5_CLOSE`` set,
the first flush or close of an HDF5 file open for writing fails inside HDF5 instead, as on
a disk that filled after the writer checked its room (below).
"""

import os

if os.environ.get("PEDA_FAULT_ERRNO") and os.environ.get("PEDA_FAULT_DIR"):
    import builtins
    import errno
    import io

    _code = getattr(errno, os.environ["PEDA_FAULT_ERRNO"])
    _root = os.path.realpath(os.environ["PEDA_FAULT_DIR"])

    def _under(path) -> bool:
        try:
            p = os.path.realpath(os.fsdecode(path))
        except (TypeError, ValueError):
            return False  # a file descriptor, not a path
        return p == _root or p.startswith(_root + os.sep)

    def _fail(path):
        raise OSError(_code, os.strerror(_code), os.fsdecode(path))

    _open, _os_open, _replace, _rename, _mkdir = (builtins.open, os.open, os.replace,
                                                  os.rename, os.mkdir)

    def open(file, mode="r", *args, **kwargs):  # noqa: A001 - the builtin it stands in for
        if any(c in mode for c in "wax+") and _under(file):
            _fail(file)
        return _open(file, mode, *args, **kwargs)

    def os_open(path, flags, *args, **kwargs):
        if flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT) and _under(path):
            _fail(path)
        return _os_open(path, flags, *args, **kwargs)

    def replace(src, dst, *args, **kwargs):
        if _under(dst):
            _fail(dst)
        return _replace(src, dst, *args, **kwargs)

    def rename(src, dst, *args, **kwargs):
        if _under(dst):
            _fail(dst)
        return _rename(src, dst, *args, **kwargs)

    def mkdir(path, *args, **kwargs):
        if _under(path) and not os.path.exists(path):
            _fail(path)
        return _mkdir(path, *args, **kwargs)

    builtins.open = io.open = open
    os.open, os.replace, os.rename, os.mkdir = os_open, replace, rename, mkdir

if os.environ.get("PEDA_FAULT_HDF5_CLOSE"):
    # The disk fills between a writer's room check and HDF5's flush or close of the file:
    # the first flush or close of an HDF5 file open for writing meets the file size limit
    # at the file's current size (SIGXFSZ ignored), so whatever HDF5 still holds unwritten
    # fails with EFBIG inside its native code; then the limit is lifted again, as a disk
    # with room freed would be.
    import resource
    import signal

    import h5py

    _limit = resource.getrlimit(resource.RLIMIT_FSIZE)
    _state = {"done": False}

    def _filling(original):
        def call(self, *args, **kwargs):
            if _state["done"] or not self.id.valid or self.mode != "r+":
                return original(self, *args, **kwargs)
            _state["done"] = True
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            size = os.path.getsize(self.filename)
            resource.setrlimit(resource.RLIMIT_FSIZE, (size, _limit[1]))
            try:
                return original(self, *args, **kwargs)
            finally:
                resource.setrlimit(resource.RLIMIT_FSIZE, _limit)
        return call

    h5py.File.flush = _filling(h5py.File.flush)
    h5py.File.close = _filling(h5py.File.close)
