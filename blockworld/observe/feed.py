"""What an observer plugin gives: an open `Feed` of observations (the camera's `Camera` is one).

The cell's observer door reads a feed; the observer knows nothing of the door.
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
