"""How many HTTP clients, and for how long: the door stays up for the operator however many
slow or idle connections others open.

- **A request in time.** A connection gets `ClientLimits.request_timeout` seconds to send a whole
  request (head and body) from the moment it waits for one: when it opens, and after each
  answer. A half-sent request is closed then; a request read whole is answered however long
  that takes (an event stream, for hours).
- **A cap on connections** (`connection_cap`: `ClientLimits.connections`, or fewer when the
  descriptor limit leaves less room). At the cap a new connection displaces the one that has
  waited longest for its request (idle, or sending it slowly); when every connection is busy
  answering, the new one is closed. The operator's request comes at once: its connection is
  displaced only if a cap's worth of newer connections is accepted before asyncio reads it
  (a few loop turns of at most `BACKLOG` accepts each), so it is served with the cap reached,
  even while others reconnect as fast as they are closed (the measurement `http-clients`,
  scripts/measurements/clients.py).
- **A cap on event streams** (`ClientLimits.streams`): the door answers one more 503.
- **Few accepts at once.** asyncio accepts up to the listen backlog's number of connections
  each time the socket is ready, before any of them is made a connection (and counted); the
  door listens with a backlog of `BACKLOG`, not uvicorn's 2,048. Should accept() still run out
  of descriptors (another door, the log), asyncio's error is one line a minute
  (`quiet_accept_errors`): CPython 3.11 reports it once for every accept it goes on trying
  in that turn, each with a traceback.

Why these bound the door: every connection holds one descriptor and at most one request
being read; a connection that sends no whole request within `request_timeout` is closed, and
connections past the cap close others, so the connections hold at most `connection_cap`
descriptors, plus the ones accepted but not yet made connections or closed but not yet
released, at most `BURSTS` accept turns of `BACKLOG` each (a connection is made, and the one
it displaces closed, within the loop's next turns); the cap leaves those and
`RESERVED_FILES` (the log, the robot, the other doors, the answers' files) below the
descriptor limit. A stream holds one subscriber queue, of bounded length
(`Executive.subscribe`), and the transport's buffer, bounded by flow control: the streams
cost at most `streams` of each.

The connections are uvicorn's own h11 protocol (`uvicorn.protocols.http.h11_impl`), with
four of its methods extended: `connection_made`, `data_received`, `connection_lost` (the
asyncio protocol interface) and `on_response_complete` (uvicorn's). Whether a request is
being waited for is h11's `their_state` (IDLE: no request yet; SEND_BODY: its body still
coming), read from the protocol's `conn`: uvicorn private parts, hence the pinned uvicorn
version (pyproject.toml) that tests/test_cell_clients.py runs against.
"""

from __future__ import annotations

import asyncio
import logging
import resource
import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

_log = logging.getLogger(__name__)
RESERVED_FILES = 64  # descriptors kept for everything but the HTTP connections
BACKLOG = 64  # the listen queue, and the most connections asyncio accepts in one turn
BURSTS = 4  # accept turns whose connections may be open beyond the cap at once
NOTICE_PERIOD = 60.0  # s between two lines about the same kind of event


@dataclass(frozen=True)
class ClientLimits:
    """The HTTP door's bounds on its clients."""

    request_timeout: float = 10.0  # s to send a whole request
    connections: int = 512  # open connections, at most (and below the descriptor limit)
    streams: int = 16  # event streams open at once (GET /api/events)


def connection_cap(limits: ClientLimits) -> int:
    """`limits.connections`, or fewer when the descriptor limit leaves less room."""
    soft, _ = resource.getrlimit(resource.RLIMIT_NOFILE)
    if soft == resource.RLIM_INFINITY:
        return limits.connections
    return max(1, min(limits.connections, soft - RESERVED_FILES - BURSTS * BACKLOG))


class Notices:
    """One short line for a kind of event, then at most one a `NOTICE_PERIOD` with the count
    since: a flood of slow clients writes a few lines, not one per connection."""

    def __init__(self) -> None:
        self._last: dict[str, float] = {}
        self._count: dict[str, int] = {}

    def note(self, kind: str, line: str) -> None:
        self._count[kind] = self._count.get(kind, 0) + 1
        now = time.monotonic()
        if now - self._last.get(kind, -NOTICE_PERIOD) >= NOTICE_PERIOD:
            count, self._count[kind] = self._count[kind], 0
            self._last[kind] = now
            _log.warning("HTTP: %s%s", line, f" ({count} since the last such line)" * (count > 1))


_notices = Notices()


def quiet_accept_errors(loop: asyncio.AbstractEventLoop) -> Callable[[], None]:
    """Make asyncio's "accept() out of system resource" one line a minute on `loop` (other
    errors as before); the function that puts the loop's handler back."""
    previous = loop.get_exception_handler()

    def handler(loop: asyncio.AbstractEventLoop, context: dict[str, Any]) -> None:
        if context.get("message") == "socket.accept() out of system resource":
            error = context.get("exception")
            reason = getattr(error, "strerror", None) or str(error)
            _notices.note("accept", f"cannot accept a connection: {reason} (it waits)")
        elif previous is not None:
            previous(loop, context)
        else:
            loop.default_exception_handler(context)

    loop.set_exception_handler(handler)
    return lambda: loop.set_exception_handler(previous)


def protocol(limits: ClientLimits) -> type[asyncio.Protocol]:
    """A connection class for one server (its own count of connections): uvicorn's h11
    protocol with the request timeout and the connection cap. uvicorn is imported here, when a
    server is made."""
    import h11
    from uvicorn.protocols.http.h11_impl import H11Protocol

    cap = connection_cap(limits)
    waiting: OrderedDict[Bounded, None] = OrderedDict()  # awaiting a request, longest first
    opened: set[Bounded] = set()
    notices = _notices

    class Bounded(H11Protocol):
        _deadline: asyncio.TimerHandle | None = None

        def connection_made(self, transport: Any) -> None:
            super().connection_made(transport)
            if len(opened) >= cap and waiting:
                next(iter(waiting))._close()
                notices.note(
                    "displaced",
                    f"{cap} connections open (the cap): closed the one waiting longest "
                    "for its request",
                )
            if len(opened) >= cap:
                notices.note("refused", f"{cap} connections open, all busy: refused one")
                transport.close()
                return
            opened.add(self)
            self._follow()

        def data_received(self, data: bytes) -> None:
            super().data_received(data)
            self._follow()

        def on_response_complete(self) -> None:
            super().on_response_complete()
            self._follow()

        def connection_lost(self, exc: Exception | None) -> None:
            opened.discard(self)
            self._stop_waiting()
            super().connection_lost(exc)

        def _follow(self) -> None:
            """Wait for a request (the deadline armed once) or not, as h11 says."""
            if self.transport.is_closing():
                self._stop_waiting()
            elif self.conn.their_state in (h11.IDLE, h11.SEND_BODY):
                if self._deadline is None:
                    self._deadline = asyncio.get_running_loop().call_later(
                        limits.request_timeout, self._late
                    )
                    waiting[self] = None
            else:
                self._stop_waiting()

        def _stop_waiting(self) -> None:
            if self._deadline is not None:
                self._deadline.cancel()
                self._deadline = None
            waiting.pop(self, None)

        def _late(self) -> None:
            self._deadline = None
            notices.note(
                "late",
                f"closed a connection that sent no whole request within "
                f"{limits.request_timeout:g} s",
            )
            self._close()

        def _close(self) -> None:
            self._stop_waiting()
            opened.discard(self)
            self.transport.close()

    return Bounded
