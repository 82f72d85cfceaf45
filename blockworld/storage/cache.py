"""The user's private cache folder for bwplan (a leaf: the standard library only).

Never the shared temp dir: what is cached there is read back as trusted (lark unpickles its
tables), and anyone can plant a file in /tmp.
"""

from __future__ import annotations

import os


def private_folder() -> str | None:
    """~/.cache/bwplan (or $XDG_CACHE_HOME/bwplan), mode 0700 and this user's; None otherwise."""
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    folder = os.path.join(base, "bwplan")
    try:
        os.makedirs(folder, mode=0o700, exist_ok=True)
        info = os.stat(folder)
    except OSError:
        return None
    if info.st_uid != os.getuid() or info.st_mode & 0o022:
        return None
    return folder


def write_private(path: str, text: str) -> None:
    """Write a cache file whole (through a temporary file, mode 0600); a failure only costs
    the next run the time the cache would have saved."""
    temporary = f"{path}.{os.getpid()}.tmp"
    try:
        descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        with os.fdopen(descriptor, "w") as handle:
            handle.write(text)
        os.replace(temporary, path)
    except OSError:
        try:
            os.unlink(temporary)
        except OSError:
            pass
