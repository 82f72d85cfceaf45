"""The camera's status as the doors show it: whether its last frame gave a reading, how long
since the last reading and why there is none, and the B and P of the last reading.

A status, not an event: frames come many a second and none is logged (a steady reading
reaches the log as an observation). The screens are told when the camera has given no
reading for more than `STALE_SECONDS`, when the reason for that changes, and when readings
come back (`news`); in between, a screen counts the seconds itself.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypedDict

from ...task.world import State, World

STALE_SECONDS = 2.0  # no reading for longer than this: the screens say so, and why
RETELL_SECONDS = 0.5  # a reason that changes while stale is told at most this often


class CameraView(TypedDict):
    reading: bool  # the last frame gave a reading
    seconds_since: float  # wall seconds since the last reading (or since the camera started)
    reason: str | None  # why the last frame gave none (the reader's words), else None
    B: list[int] | None  # the last reading (None before the first)
    P: list[int] | None


@dataclass
class CameraStatus:
    since: float  # time.monotonic() of the last reading, or of the start
    frame_at: float  # of the last frame
    reading: bool = False
    reason: str | None = "no frame from the camera yet"
    last: State | None = None
    over: str | None = None  # why no frame will come (the source ended)
    told: tuple[bool, str | None] | None = None  # what the screens were last told
    told_at: float = 0.0

    def frame(self, state: State | None, reason: str | None, now: float) -> None:
        """One frame: its reading (a state), or None and why not."""
        self.frame_at = now
        if state is None:
            self.reading, self.reason = False, reason or "no reading"
        else:
            self.reading, self.reason, self.last, self.since = True, None, state, now

    def end(self, reason: str, now: float) -> None:
        """No frame will come any more."""
        self.over, self.reading, self.reason, self.frame_at = reason, False, reason, now

    def _now(self, now: float) -> tuple[bool, str | None]:
        """(reading, reason) at `now`: frames that stopped coming are no reading either."""
        if self.over is not None:
            return False, self.over
        if now - self.frame_at > STALE_SECONDS:
            return False, f"no frame from the camera for {now - self.frame_at:.0f} s"
        return self.reading, self.reason

    def stale(self, now: float) -> bool:
        return now - self.since > STALE_SECONDS

    def news(self, now: float) -> bool:
        """Whether the screens must hear of it now: it went stale, came back, or its reason
        changed while stale (frames that stopped count as one reason, whatever the
        seconds)."""
        stale = self.stale(now)
        reason = self._now(now)[1] if stale else None
        if reason is not None and reason.startswith("no frame from the camera for"):
            reason = "no frame"
        if (stale, reason) == self.told:
            return False
        if self.told is not None and stale == self.told[0] and now - self.told_at < RETELL_SECONDS:
            return False
        self.told, self.told_at = (stale, reason), now
        return True

    def view(self, world: World, now: float) -> CameraView:
        reading, reason = self._now(now)
        entries = None if self.last is None else list(world.decode(self.last))
        return {
            "reading": reading,
            "seconds_since": round(now - self.since, 1),
            "reason": reason,
            "B": None if entries is None else entries[: world.n],
            "P": None if entries is None else entries[world.n :],
        }
