"""A one-line progress display on stderr for searches that last more than a second."""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Callable, Iterator
from typing import TextIO

_QUIET_FOR = 1.0  # seconds: short searches print nothing


class ProgressLine:
    """Rewrites one stderr line in place; `clear` removes it before the results print."""

    def __init__(self, stream: TextIO) -> None:
        self.stream = stream
        self.shown = False

    def __call__(self, expanded: int, seconds: float) -> None:
        if seconds < _QUIET_FOR:
            return
        self.stream.write(f"\rbwplan: searching, {expanded:,} expanded, {seconds:.1f} s ")
        self.stream.flush()
        self.shown = True

    def clear(self) -> None:
        if self.shown:
            self.stream.write("\r\033[K")
            self.stream.flush()
            self.shown = False


@contextlib.contextmanager
def progress_line(
    enabled: bool, stream: TextIO | None = None
) -> Iterator[Callable[[int, float], None] | None]:
    """A progress callback for `Limits(progress=...)` when enabled and stderr is a terminal."""
    stream = stream or sys.stderr
    if not enabled or not stream.isatty():
        yield None
        return
    line = ProgressLine(stream)
    try:
        yield line
    finally:
        line.clear()
