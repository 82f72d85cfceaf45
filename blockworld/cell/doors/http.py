"""The HTTP door: the JSON API, server-sent events and the operator screen's static files.

Thin: every request passes the one guard (`doors.guard`: Host, origin, token, content type,
and the security headers on every answer) before any route; each route reads its body
through `doors.body` (one place for size, depth, numbers and text), calls the executive and
returns its state. The executive validates; `run.errors` map to status codes in `_refused`,
the one place. The connections are bounded in `doors.clients` (a whole request within 10 s,
a cap on connections and on event streams). Starlette + uvicorn: asyncio-native (the
executive's loop serves the page, the SSE streams and the OPC UA server), small, well kept,
and StreamingResponse is all SSE needs.
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
import socket
import ssl
from collections.abc import AsyncIterator, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

from starlette.applications import Starlette
from starlette.middleware import Middleware
from starlette.requests import ClientDisconnect, Request
from starlette.responses import FileResponse, JSONResponse, Response, StreamingResponse
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from ...errors import UsageError
from ..pages import SCREEN, TWIN
from ..pages.scene import scene as cell_scene
from ..run.errors import BadRequest, CellError
from .body import MAX_BODY, agent_name, parse_object, step_index
from .clients import BACKLOG, ClientLimits, protocol, quiet_accept_errors
from .guard import WILDCARDS, AccessGuard, HostPolicy

if TYPE_CHECKING:
    from ..run.executive import Executive

KEEPALIVE = 15.0  # seconds between SSE comments on a quiet run (proxies drop idle streams)
LOOPBACK = ("127.0.0.1", "::1", "localhost")
STOP_WAIT = 5.0  # seconds the server gets to finish its requests once told to stop
_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Tls:
    """A certificate chain and its private key (PEM files) for https."""

    cert: str
    key: str

    def check(self) -> None:
        """Load them once now, so a wrong file is a one-line error before anything starts."""
        try:
            ssl.create_default_context(ssl.Purpose.CLIENT_AUTH).load_cert_chain(self.cert, self.key)
        except (OSError, ssl.SSLError) as err:
            reason = getattr(err, "strerror", None) or getattr(err, "reason", None) or str(err)
            raise UsageError(f"--tls-cert {self.cert} --tls-key {self.key}: {reason}") from None


def _refused(request: Request, err: Exception) -> Response:
    status = err.status if isinstance(err, CellError) else 400
    return JSONResponse({"error": str(err)}, status_code=status)


def _gone(request: Request, err: Exception) -> Response:
    """A client that left before its request was read whole: one line, not a traceback (the
    answer goes nowhere; nothing changed, the body was never parsed)."""
    client = request.client
    who = f"{client.host}:{client.port}" if client else "a client"
    _log.warning(
        "HTTP: %s left during %s %s before its body was read", who, request.method, request.url.path
    )
    return Response(status_code=400)


class _Counted:
    """An answer that holds one of a bounded number of places while it is sent."""

    def __init__(self, answer: Response, places: set[object]) -> None:
        self.answer, self.places = answer, places

    async def __call__(self, scope: Any, receive: Any, send: Any) -> None:
        try:
            await self.answer(scope, receive, send)
        finally:
            self.places.discard(self)


async def _body(request: Request) -> dict[str, Any]:
    """The request's JSON object; no body at all is an empty one (a Done that names nothing
    is then 428, from the executive, like one that sends {})."""
    raw = b""
    async for chunk in request.stream():  # read no more than the limit, whatever is sent
        raw += chunk
        if len(raw) > MAX_BODY:
            raise BadRequest(f"body larger than {MAX_BODY} bytes")
    return parse_object(raw) if raw else {}


async def _vectors(request: Request) -> dict[str, Any]:
    """The body of a state a door was told (POST /api/observed, /api/placed): B, P and what
    it names (seq, plan_version), which the executive checks."""
    data = await _body(request)
    if "B" not in data or "P" not in data:
        raise BadRequest('body must be {"B": [...], "P": [...], "seq": N}')
    return data


def make_app(
    executive: Executive,
    token: str,
    hosts: HostPolicy | None = None,
    limits: ClientLimits = ClientLimits(),
) -> Starlette:
    """The door's app. `hosts`: which Host headers it answers (default: a loopback server's);
    `limits.streams`: the event streams open at once (one more is 503)."""
    streams: set[object] = set()

    async def page(request: Request) -> Response:
        return FileResponse(SCREEN / "index.html", headers={"Cache-Control": "no-store"})

    async def state(request: Request) -> Response:
        return JSONResponse(executive.snapshot())

    async def done(request: Request) -> Response:
        index = step_index(request.path_params["index"])
        data = await _body(request)
        agent = agent_name(data)
        return JSONResponse(await executive.done(index, data.get("plan_version"), agent=agent))

    async def refuse(request: Request) -> Response:
        index = step_index(request.path_params["index"])
        data = await _body(request)
        agent = agent_name(data)
        return JSONResponse(
            await executive.refuse(
                index, data.get("plan_version"), data.get("allocation_version"), agent
            )
        )

    async def take(request: Request) -> Response:
        index = step_index(request.path_params["index"])
        data = await _body(request)
        agent = agent_name(data, required=True)
        return JSONResponse(
            await executive.take(
                index, agent, data.get("plan_version"), data.get("allocation_version")
            )
        )

    async def problem(request: Request) -> Response:
        index = step_index(request.path_params["index"])
        data = await _body(request)
        return JSONResponse(
            await executive.problem(index, data.get("reason"), data.get("plan_version"))
        )

    async def observed(request: Request) -> Response:
        data = await _vectors(request)
        return JSONResponse(await executive.observe(data["B"], data["P"], data.get("seq")))

    async def twin(request: Request) -> Response:
        return FileResponse(TWIN / "index.html", headers={"Cache-Control": "no-store"})

    async def scene(request: Request) -> Response:
        return JSONResponse(cell_scene(executive.world, executive.cell))

    async def placed(request: Request) -> Response:
        data = await _vectors(request)
        return JSONResponse(
            await executive.placed(data["B"], data["P"], data.get("plan_version"), data.get("seq"))
        )

    async def events(request: Request) -> Response:
        if len(streams) >= limits.streams:
            return JSONResponse(
                {
                    "error": f"{limits.streams} event streams are open, the most this server "
                    "serves: close one, or read GET /api/state"
                },
                status_code=503,
                headers={"Retry-After": "10"},
            )

        async def stream() -> AsyncIterator[str]:
            async for item in executive.subscribe(keepalive=KEEPALIVE):
                if item is None:
                    yield ": keep-alive\n\n"
                    continue
                kind = item["event"]["event"] if item["event"] else "state"
                yield f"event: {kind}\ndata: {json.dumps(item['state'], separators=(',', ':'))}\n\n"

        counted = _Counted(
            StreamingResponse(
                stream(), media_type="text/event-stream", headers={"X-Accel-Buffering": "no"}
            ),
            streams,
        )
        streams.add(counted)
        return counted  # type: ignore[return-value]  # an ASGI app, as Starlette takes it

    routes = [
        Route("/", page),
        Route("/api/state", state),
        Route("/api/steps/{index}/done", done, methods=["POST"]),
        Route("/api/steps/{index}/problem", problem, methods=["POST"]),
        Route("/api/steps/{index}/refuse", refuse, methods=["POST"]),
        Route("/api/steps/{index}/take", take, methods=["POST"]),
        Route("/api/observed", observed, methods=["POST"]),
        Route("/api/events", events),
        Route("/api/scene", scene),
        Route("/api/placed", placed, methods=["POST"]),
        Route("/twin", twin),
        Mount("/static", StaticFiles(directory=SCREEN), name="static"),
        Mount("/twin/static", StaticFiles(directory=TWIN), name="twin"),
    ]
    guard = Middleware(AccessGuard, token=token, hosts=hosts or HostPolicy("127.0.0.1"))
    return Starlette(
        routes=routes,
        middleware=[guard],
        exception_handlers={CellError: _refused, ClientDisconnect: _gone},
    )


def bind(host: str, port: int) -> socket.socket:
    """A listening TCP socket (port 0: a free one); OSError is the caller's.

    Made with IPPROTO_TCP so that asyncio sets TCP_NODELAY on every connection it accepts
    (it only does for sockets whose protocol says TCP): without it each keep-alive answer
    after the first waits for the client's delayed ACK (Nagle), about 40 ms."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM, socket.IPPROTO_TCP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    sock.bind((host, port))
    sock.listen(128)
    sock.setblocking(False)
    return sock


def reachable_host(host: str) -> str:
    """An address another machine can use for a server bound to `host`: `host` itself, or for
    a wildcard (0.0.0.0, ::) the address of the interface that routes outwards (no packet is
    sent: connecting a UDP socket only picks the route), else the host name's address."""
    if host not in WILDCARDS:
        return host
    family, probe = (
        (socket.AF_INET6, "2001:db8::1") if host == "::" else (socket.AF_INET, "192.0.2.1")
    )
    try:
        with socket.socket(family, socket.SOCK_DGRAM) as udp:
            udp.connect((probe, 9))
            return str(udp.getsockname()[0])
    except OSError:
        pass
    try:
        return socket.gethostbyname(socket.gethostname())
    except OSError:
        return "::1" if host == "::" else "127.0.0.1"


def address(sock: socket.socket, host: str | None = None) -> str:
    """HOST:PORT of a listening socket (`host`: the name to show instead of the bound one)."""
    bound, port = sock.getsockname()[:2]
    host = host or bound
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


class Listening(Protocol):
    """The uvicorn server `make_server` gives (its class is made there: uvicorn is imported
    only when a server starts), as `serving` drives it."""

    listening: asyncio.Event  # set once the socket accepts connections
    should_exit: bool

    async def serve(self, sockets: list[socket.socket] | None = None) -> None: ...


def make_server(
    executive: Executive,
    token: str,
    sock: socket.socket,
    hosts: HostPolicy | None = None,
    tls: Tls | None = None,
    limits: ClientLimits = ClientLimits(),
) -> Listening:
    """A uvicorn server for the app (`serving` runs it), its clients bounded by `limits`.
    Signals stay with the caller (it closes the log first)."""
    import uvicorn

    class Server(uvicorn.Server):
        def __init__(self, config: uvicorn.Config) -> None:
            super().__init__(config)
            self.listening = asyncio.Event()

        @contextlib.contextmanager
        def capture_signals(self) -> Iterator[None]:
            yield

        async def startup(self, sockets: list[socket.socket] | None = None) -> None:
            await super().startup(sockets=sockets)
            self.listening.set()

    bound = sock.getsockname()[0]
    config = uvicorn.Config(
        make_app(executive, token, hosts or HostPolicy(bound), limits),
        http=protocol(limits),
        backlog=BACKLOG,
        log_level="warning",
        access_log=False,
        lifespan="off",
        timeout_graceful_shutdown=1,
        ssl_certfile=tls.cert if tls else None,
        ssl_keyfile=tls.key if tls else None,
    )
    return Server(config)


@contextlib.asynccontextmanager
async def serving(
    server: Listening, sock: socket.socket, tasks: asyncio.TaskGroup
) -> AsyncIterator[Listening]:
    """Run `server` on `sock` as a task of `tasks`; inside, it listens; on the way out it is
    told to stop and given STOP_WAIT seconds to finish its requests."""
    restore = quiet_accept_errors(asyncio.get_running_loop())
    serve = tasks.create_task(server.serve(sockets=[sock]))
    listening = tasks.create_task(server.listening.wait())
    await asyncio.wait({serve, listening}, return_when=asyncio.FIRST_COMPLETED)
    listening.cancel()
    if serve.done():
        restore()
        raise UsageError(f"the HTTP server did not start: {serve.exception() or 'it ended'}")
    try:
        yield server
    finally:
        server.should_exit = True
        await asyncio.wait({serve}, timeout=STOP_WAIT)
        serve.cancel()
        restore()
