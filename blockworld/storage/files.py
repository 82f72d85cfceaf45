"""Writing the files a user asked for: whole or not at all (temporary file, then rename); reading
an input file no larger than its kind allows, as UTF-8 with positioned errors."""

from __future__ import annotations

import os
import stat
from pathlib import Path

from ..errors import InputError, OutputError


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


BOM = b"\xef\xbb\xbf"  # the UTF-8 byte-order mark some Windows editors write


def size_text(limit: int) -> str:
    """A byte count as the messages give it: 8 MB, 64 KB."""
    return f"{limit // 2**20} MB" if limit >= 2**20 else f"{limit // 2**10} KB"


def too_large(source: str, limit: int, what: str = "file") -> InputError:
    return InputError(
        f"{what} is larger than {size_text(limit)}, the most bwplan reads (is it the right file?)",
        source,
    )


def read_bounded(path: str | Path, limit: int, what: str = "file") -> bytes:
    """The file's bytes; InputError when it holds more than `limit`, found by reading at most
    limit + 1 bytes whatever it is (a device such as /dev/zero, a pipe, a huge file). An
    OSError passes to the caller, which names what it could not read."""
    with open(path, "rb") as handle:
        data = handle.read(limit + 1)
    if len(data) > limit:
        raise too_large(str(path), limit, what)
    return data


def decode_utf8(data: bytes, source: str) -> str:
    """`data` as UTF-8 text, a leading byte-order mark dropped; an invalid byte is an
    InputError at its LINE:COL (the column in characters)."""
    data = data.removeprefix(BOM)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        line_start = data.rfind(b"\n", 0, err.start) + 1
        column = len(data[line_start : err.start].decode("utf-8", "replace")) + 1
        raise InputError(
            f"invalid UTF-8 byte 0x{data[err.start]:02x}", source, line, column
        ) from None
