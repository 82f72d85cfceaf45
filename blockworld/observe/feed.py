"""What an observer gives the cell: a `Feed` of observations, one frame at a time.

An observer plugin's `open(source, world, cell)` returns one (the camera's `Camera`); the
cell's watch door reads it and posts the steady readings to the executive.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Protocol

from ..task.world import State

if TYPE_CHECKING:
    from .camera import Observation


class Feed(Protocol):
    """What an observer's `open(source, world, cell)` gives (the camera's `Camera`)."""

    steady_frames: int  # K: equal readings in a row before one counts

    def look(self, last: State) -> Observation | None:
        """The next frame's observation (blocks until it comes); None when the source ends."""

    def close(self) -> None: ...
