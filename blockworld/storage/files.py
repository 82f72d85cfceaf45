"""Writing the files a user asked for: whole or not at all (temporary file, then rename)."""
from __future__ import annotations

import os
import stat
from pathlib import Path

from ..errors import OutputError


def _umask() -> int:
    current = os.umask(0)
    os.umask(current)
    return current


def write_atomic(path: str | Path, data: str | bytes) -> None:
    """Write `data` to `path` whole or not at all; OutputError when it cannot be written."""
    import tempfile  # here: most runs write no file, and its imports cost ~4 ms

    path = Path(path)
    if path.is_symlink():
        path = path.resolve()  # rewrite the file the link names, and keep the link
    mode = "wb" if isinstance(data, bytes) else "w"
    try:
        permissions = stat.S_IMODE(path.stat().st_mode)  # a file rewritten keeps its mode
    except OSError:
        permissions = 0o666 & ~_umask()  # a new file gets the mode an ordinary open() gives
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or ".")
    except OSError as err:
        raise _cannot_write(path, err) from None
    try:
        os.fchmod(fd, permissions)  # mkstemp makes the file owner-only
        with os.fdopen(fd, mode) as handle:
            handle.write(data)
        os.replace(tmp, path)
    except BaseException as err:
        os.unlink(tmp)
        if isinstance(err, OSError):
            raise _cannot_write(path, err) from None
        raise


def check_writable(path: str | Path) -> None:
    """OutputError now when `path` plainly cannot be written (its folder missing or read-only,
    a folder in its place): a command checks its outputs before a search whose result would
    otherwise be lost. `write_atomic` still reports what only the write can tell (a full disk)."""
    import errno

    path = Path(path)
    folder = path.parent
    if path.is_dir():
        code = errno.EISDIR
    elif not folder.exists():
        code = errno.ENOENT
    elif not folder.is_dir():
        code = errno.ENOTDIR
    elif not os.access(folder, os.W_OK | os.X_OK):
        code = errno.EACCES
    else:
        return
    raise _cannot_write(path, OSError(code, os.strerror(code)))


def _cannot_write(path: Path, err: OSError) -> OutputError:
    return OutputError(f"cannot write '{path}': {err.strerror or err}")
