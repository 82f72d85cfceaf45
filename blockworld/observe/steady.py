"""The K-frames rule: a state counts once it is read the same in K consecutive frames.

An unsure frame (a hand over the towers, markers hidden) breaks the run: what is posted has
been seen, unhidden, K times in a row.
"""

from __future__ import annotations

from ..task.world import State


class Steady:
    def __init__(self, frames: int):
        self.frames = frames
        self._state: State | None = None
        self._count = 0
        self._since = 0.0

    def push(self, state: State | None, t: float) -> tuple[State, float] | None:
        """Feed one frame's state (None: unsure) read at time t; (state, the time its run of
        equal frames began) on the K-th frame of that run, once; None otherwise."""
        if state is None:
            self._state, self._count = None, 0
            return None
        if state == self._state:
            self._count += 1
        else:
            self._state, self._count, self._since = state, 1, t
        return (state, self._since) if self._count == self.frames else None
