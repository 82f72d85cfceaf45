"""The observers' door: an observer's readings into the executive, as POST /api/observed.

A reading counts once it is the same in K consecutive frames (`observe.steady`); it is then
posted when it differs from the reading posted before. Continuity (which look-alike block is
which) is with the camera's last posted reading, or the executive's state before the first:
the door keeps no state of the cell of its own. A frame where something hides the towers
yields no reading, and breaks the run of K.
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
        world, posted = executive.world, None
        steady = Steady(feed.steady_frames)
        while executive.status not in ("completed", "failed", "stopped"):
            last = executive.seen if executive.seen is not None else executive.state
            seen = await asyncio.to_thread(feed.look, last)
            if seen is None:
                say("camera: the source ended; the run goes on without it")
                return
            hit = steady.push(seen.reading.state, seen.frame.time)
            if hit is None or hit[0] == posted:
                continue
            state, since = hit
            b, p = vectors(world, state)
            seen_at = executive.elapsed() - (time.monotonic() - since) * executive.settings.speed
            try:
                await executive.observe(b, p, by="camera", seen_at=max(0.0, seen_at))
                posted = state
            except CellError:  # replanning or ended: read it again K frames on
                steady = Steady(feed.steady_frames)

    @contextlib.asynccontextmanager
    async def opened(executive: Executive, tasks: asyncio.TaskGroup) -> AsyncIterator[None]:
        watching = tasks.create_task(watch(executive))
        try:
            yield
        finally:
            watching.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await watching
            feed.close()

    return opened
