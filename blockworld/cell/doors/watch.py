"""The observers' door: an observer's readings into the executive, as POST /api/observed.

A reading counts once it is the same in K consecutive frames (`observe.steady`); it is then
posted when it differs from the reading posted before, naming the executive's state (`seq`)
when its run of K frames began: a reading that lags behind a change the run made meanwhile
(a robot's move reported done) and contradicts it is refused as stale, not taken for a
deviation, and read again. Continuity (which look-alike block is which) is with the camera's
last posted reading, or the executive's state before the first: the door keeps no state of
the cell of its own. A frame where something hides the towers yields no reading, and breaks
the run of K.

Every frame's verdict goes to the camera's status (`Executive.camera_frame`), which the
screens show once there has been no reading for a while, with the reader's reason. No
observer error ends the run: a frame that raises (in the source or the reader) is no reading
with its reason, said once (and again when it changes); a source that ends leaves the run to
go on without it.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
from collections.abc import AsyncIterator, Callable
from typing import TYPE_CHECKING

from ...errors import UsageError
from ...hrc.cellfile import CellFile
from ...observe.feed import Feed
from ...observe.steady import Steady
from ...registry.entries import OBSERVERS
from ...task.world import State, World
from ..run.errors import CellError
from ..run.state import vectors
from .door import Door

if TYPE_CHECKING:
    from ..run.executive import Executive

START_TIMEOUT = 30.0  # seconds --start-from waits for a steady reading
FAILED_PAUSE = 0.5  # seconds after a frame that raised, before the next (no busy loop)
TICK = 0.25  # seconds between checks of the camera's status (it goes stale between frames)


def open_observer(spec: str, world: World, cell: CellFile) -> Feed:
    """`camera:SOURCE` -> the observer's open feed (UsageError, InputError before anything runs)."""
    name, sep, source = spec.partition(":")
    if not sep or not source:
        raise UsageError(
            f"--observe {spec}: give OBSERVER:SOURCE, such as camera:0 (a device), "
            "camera:rtsp://HOST/stream or camera:FOLDER (frames read in name order)"
        )
    feed: Feed = OBSERVERS.get(name).open(source, world, cell)
    return feed


def first_state(feed: Feed, last: State, timeout: float = START_TIMEOUT) -> State:
    """The first reading seen in K consecutive frames (--start-from camera); UsageError when
    the source ends or `timeout` passes without one (with the last frame's reason)."""
    steady, deadline, reason = Steady(feed.steady_frames), time.monotonic() + timeout, "no frame"
    while time.monotonic() < deadline:
        seen = feed.look(last)
        if seen is None:
            break
        reason = seen.reading.reason or reason
        hit = steady.push(seen.reading.state, seen.frame.time)
        if hit is not None:
            return hit[0]
    raise UsageError(f"--start-from camera: no steady reading of the cell ({reason})")


def door(feed: Feed, say: Callable[[str], None]) -> Door:
    """A door for `serve_and_run`: `door(executive, tasks)` is an async context manager whose
    watch runs as a task of `tasks` until the run ends or the source does (the run then goes
    on without it); leaving it stops the watch and closes the feed."""

    async def watch(executive: Executive) -> None:
        world, posted, said = executive.world, None, None
        steady = Steady(feed.steady_frames)
        shown: State | None = None  # the reading of the current run of frames
        since_seq = executive.seq  # the executive's state when that run began
        while executive.status not in ("completed", "failed", "stopped"):
            last = executive.seen if executive.seen is not None else executive.state
            seq = executive.seq
            try:
                seen = await asyncio.to_thread(feed.look, last)
            except Exception as err:  # an observer's failure is a frame without a reading
                reason = f"the camera failed: {_one_line(err)}"
                executive.camera_frame(None, reason)
                if reason != said:
                    say(f"camera: {reason}; the run goes on")
                    said = reason
                steady, shown = Steady(feed.steady_frames), None
                await asyncio.sleep(FAILED_PAUSE)
                continue
            if seen is None:
                say("camera: the source ended; the run goes on without it")
                executive.camera_ended("the camera's source ended")
                return
            state = seen.reading.state
            executive.camera_frame(state, seen.reading.reason)
            if state != shown:
                shown, since_seq = state, seq
            hit = steady.push(state, seen.frame.time)
            if hit is None or hit[0] == posted:
                continue
            state, since = hit
            b, p = vectors(world, state)
            seen_at = executive.elapsed() - (time.monotonic() - since) * executive.settings.speed
            try:
                await executive.observe(b, p, since_seq, by="camera", seen_at=max(0.0, seen_at))
                posted = state
            except CellError:  # stale, replanning, ended, the log held: read it again
                steady, shown = Steady(feed.steady_frames), None

    async def tick(executive: Executive) -> None:
        while True:
            await asyncio.sleep(TICK)
            executive.camera_tick()

    @contextlib.asynccontextmanager
    async def opened(executive: Executive, tasks: asyncio.TaskGroup) -> AsyncIterator[None]:
        executive.attach_camera()
        watching = tasks.create_task(watch(executive))
        ticking = tasks.create_task(tick(executive))
        try:
            yield
        finally:
            for task in (watching, ticking):
                task.cancel()
                with contextlib.suppress(asyncio.CancelledError):
                    await task
            feed.close()

    return opened


def _one_line(err: BaseException) -> str:
    text = str(err).strip().splitlines()
    return f"{type(err).__name__}: {text[0][:200]}" if text else type(err).__name__
