"""The HTTP door: the JSON API, server-sent events and the operator screen's static files.

Thin: each route checks the token, parses the body, calls the executive and returns its
state. The executive validates; `cell.errors` map to status codes in `_refused`, the one
place. Starlette + uvicorn: asyncio-native (the executive's loop serves the page, the SSE
streams and, later, the OPC UA server), small, well kept, and StreamingResponse is all SSE needs.
"""
from __future__ import annotations

import contextlib
import json
import secrets
import socket
from pathlib import Path

from starlette.applications import Starlette
from starlette.requests import Request
from starlette.responses import FileResponse, JSONResponse, Response, StreamingResponse
from starlette.routing import Mount, Route
from starlette.staticfiles import StaticFiles

from .errors import BadRequest, CellError, Unauthorized

SCREEN = Path(__file__).with_name("screen")
TWIN = Path(__file__).with_name("twin")     # the digital twin's page, its scripts, three.js, iwer
MAX_BODY = 64 * 1024
KEEPALIVE = 15.0  # seconds between SSE comments on a quiet run (proxies drop idle streams)


def _refused(request: Request, err: CellError) -> Response:
    return JSONResponse({"error": str(err)}, status_code=err.status)


def make_app(executive, token: str) -> Starlette:
    def authorize(request: Request) -> None:
        given = request.query_params.get("token", "")
        header = request.headers.get("authorization", "")
        if header.lower().startswith("bearer "):
            given = header[7:].strip()
        if not secrets.compare_digest(given.encode(), token.encode()):
            raise Unauthorized("missing or wrong token: send Authorization: Bearer TOKEN or ?token=TOKEN")

    async def body(request: Request) -> dict:
        raw = b""
        async for chunk in request.stream():  # read no more than the limit, whatever is sent
            raw += chunk
            if len(raw) > MAX_BODY:
                raise BadRequest(f"body larger than {MAX_BODY} bytes")
        try:
            data = json.loads(raw)
        except (ValueError, UnicodeDecodeError) as err:
            raise BadRequest(f"body is not JSON: {err}") from None
        if not isinstance(data, dict):
            raise BadRequest("body must be a JSON object")
        return data

    async def page(request: Request) -> Response:
        authorize(request)
        return FileResponse(SCREEN / "index.html", headers={"Cache-Control": "no-store"})

    async def state(request: Request) -> Response:
        authorize(request)
        return JSONResponse(executive.snapshot())

    async def done(request: Request) -> Response:
        authorize(request)
        return JSONResponse(await executive.done(request.path_params["index"]))

    async def problem(request: Request) -> Response:
        authorize(request)
        data = await body(request)
        return JSONResponse(await executive.problem(request.path_params["index"], data.get("reason")))

    async def observed(request: Request) -> Response:
        authorize(request)
        data = await body(request)
        if "B" not in data or "P" not in data:
            raise BadRequest('body must be {"B": [...], "P": [...]}')
        return JSONResponse(await executive.observe(data["B"], data["P"]))

    async def twin(request: Request) -> Response:
        authorize(request)
        return FileResponse(TWIN / "index.html", headers={"Cache-Control": "no-store"})

    async def scene(request: Request) -> Response:
        authorize(request)
        return JSONResponse(executive.scene())

    async def placed(request: Request) -> Response:
        authorize(request)
        data = await body(request)
        if "B" not in data or "P" not in data:
            raise BadRequest('body must be {"B": [...], "P": [...]}')
        return JSONResponse(await executive.placed(data["B"], data["P"]))

    async def events(request: Request) -> Response:
        authorize(request)

        async def stream():
            async for item in executive.subscribe(keepalive=KEEPALIVE):
                if not item:
                    yield ": keep-alive\n\n"
                    continue
                kind = item["event"]["event"] if item["event"] else "state"
                yield f"event: {kind}\ndata: {json.dumps(item['state'], separators=(',', ':'))}\n\n"

        return StreamingResponse(stream(), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-store", "X-Accel-Buffering": "no"})

    routes = [
        Route("/", page),
        Route("/api/state", state),
        Route("/api/steps/{index:int}/done", done, methods=["POST"]),
        Route("/api/steps/{index:int}/problem", problem, methods=["POST"]),
        Route("/api/observed", observed, methods=["POST"]),
        Route("/api/events", events),
        Route("/api/scene", scene),
        Route("/api/placed", placed, methods=["POST"]),
        Route("/twin", twin),
        Mount("/static", StaticFiles(directory=SCREEN), name="static"),
        Mount("/twin/static", StaticFiles(directory=TWIN), name="twin"),
    ]
    return Starlette(routes=routes, exception_handlers={CellError: _refused})


LOOPBACK = ("127.0.0.1", "::1", "localhost")


def bind(host: str, port: int) -> socket.socket:
    """A listening socket (port 0: a free one); an InputError-free OSError is the caller's."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind((host, port))
    sock.listen(128)
    sock.setblocking(False)
    return sock


def address(sock: socket.socket) -> str:
    host, port = sock.getsockname()[:2]
    return f"[{host}]:{port}" if ":" in host else f"{host}:{port}"


def make_server(executive, token: str, sock: socket.socket):
    """A uvicorn server for the app; `await server.serve(sockets=[sock])` runs it and
    `server.should_exit = True` stops it. Signals stay with the caller (it closes the log)."""
    import uvicorn

    class Server(uvicorn.Server):
        @contextlib.contextmanager
        def capture_signals(self):
            yield

    config = uvicorn.Config(make_app(executive, token), log_level="warning", access_log=False,
                            lifespan="off", timeout_graceful_shutdown=1)
    return Server(config)
