"""Test-only injection of an operating-system error on a stage's write path.

Put this directory first on ``PYTHONPATH`` of a ``peda`` subprocess and set
``PEDA_TEST_OS_FAULT=ERRNO:DIR`` (e.g. ``EROFS:/tmp/x/out``): every open for writing,
``os.open`` with a write flag, ``os.replace`` / ``os.rename`` and ``os.mkdir`` of a path
under ``DIR`` then raises ``OSError(errno.ERRNO)``, as a read-only file system, a full disk
or a directory the user may not write would. Python-level calls only: HDF5 opens its files
itself (the real mechanisms, ``RLIMIT_FSIZE`` and friends, cover it). Never part of src/.
"""

import builtins
import errno
import io
import os

_spec = os.environ.get("PEDA_TEST_OS_FAULT")
if _spec:
    _name, _, _dir = _spec.partition(":")
    _code = getattr(errno, _name)
    _root = os.path.realpath(_dir)

    def _under(path) -> bool:
        try:
            p = os.path.realpath(os.fsdecode(path))
        except (TypeError, ValueError):
            return False
        return p == _root or p.startswith(_root + os.sep)

    def _fail(path):
        raise OSError(_code, os.strerror(_code), os.fsdecode(path))

    _open, _io_open, _os_open = builtins.open, io.open, os.open
    _replace, _rename, _mkdir = os.replace, os.rename, os.mkdir

    def _writing(mode) -> bool:
        return any(c in str(mode) for c in "wax+")

    def open(file, mode="r", *args, **kwargs):
        if not isinstance(file, int) and _writing(mode) and _under(file):
            _fail(file)
        return _io_open(file, mode, *args, **kwargs)

    def os_open(path, flags, *args, **kwargs):
        if flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT) and _under(path):
            _fail(path)
        return _os_open(path, flags, *args, **kwargs)

    def replace(src, dst, *args, **kwargs):
        if _under(dst) or _under(src):
            _fail(dst)
        return _replace(src, dst, *args, **kwargs)

    def rename(src, dst, *args, **kwargs):
        if _under(dst) or _under(src):
            _fail(dst)
        return _rename(src, dst, *args, **kwargs)

    def mkdir(path, *args, **kwargs):
        if _under(path):
            _fail(path)
        return _mkdir(path, *args, **kwargs)

    builtins.open = io.open = open
    os.open, os.replace, os.rename, os.mkdir = os_open, replace, rename, mkdir
