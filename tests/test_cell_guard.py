"""The HTTP door's guard and body checks, in process: Host, token on every route (one
that is added later too), the page's cookie, and bodies that once ended in a 500."""

import asyncio
import json
import logging
import socket

import pytest
from starlette.responses import PlainTextResponse
from starlette.routing import Mount, Route

from aids.doors import TOKEN, StillRobot, asgi, make_executive, stable
from blockworld.cell.doors.guard import HostPolicy, split_host, token_bits
from blockworld.cell.doors.http import make_app

AUTH = {"authorization": f"Bearer {TOKEN}"}


@pytest.fixture
def door(tmp_path):
    loop = asyncio.new_event_loop()
    executive = make_executive(tmp_path / "run.jsonl", robot=StillRobot())
    app = make_app(executive, TOKEN)
    yield loop, executive, app, tmp_path / "run.jsonl"
    loop.run_until_complete(executive.close())
    loop.close()


def test_host_must_name_this_server(door):
    loop, executive, app, _ = door
    codes = {
        host: loop.run_until_complete(asgi(app, "GET", "/api/state", {**AUTH, "host": host}))[0]
        for host in (
            "127.0.0.1:8080",
            "localhost:8080",
            "LOCALHOST",
            "[::1]:8080",
            "127.0.0.2",
            "evil.example",
            "evil.example:8080",
            "127.0.0.1.evil.example",
            "",
            "10.0.0.5",
        )
    }
    assert codes == {
        "127.0.0.1:8080": 200,
        "localhost:8080": 200,
        "LOCALHOST": 200,
        "[::1]:8080": 200,
        "127.0.0.2": 200,
        "evil.example": 400,
        "evil.example:8080": 400,
        "127.0.0.1.evil.example": 400,
        "": 400,
        "10.0.0.5": 400,
    }
    status, _, body = loop.run_until_complete(
        asgi(app, "GET", "/api/state", {**AUTH, "host": "evil.example"})
    )
    assert "--allow-host" in json.loads(body)["error"]


def test_host_policy_names_and_wildcard_binds():
    lab = HostPolicy("10.1.2.3", ("cell.lab", "*.twins.example"))
    assert (
        lab.allows("cell.lab:8080") and lab.allows("a.twins.example") and lab.allows("10.1.2.3:80")
    )
    assert (
        not lab.allows("twins.example.evil")
        and not lab.allows("10.1.2.4")
        and not lab.allows("lab")
    )
    every = HostPolicy("0.0.0.0")
    assert (
        every.allows("192.168.7.7:8080")
        and every.allows("[fe80::1]")
        and not every.allows("intranet")
    )
    assert split_host("[::1]:80") == "::1" and split_host("Example.COM.:1") == "example.com"


def test_every_route_needs_the_token_even_one_added_later(door):
    loop, executive, app, _ = door

    async def twin_page(request):
        return PlainTextResponse("the twin")

    app.router.routes.append(Route("/twin", twin_page))  # as another part adds one
    app.router.routes.append(Mount("/twin/static", PlainTextResponse("asset")))
    for path in (
        "/",
        "/api/state",
        "/api/events",
        "/static/screen.js",
        "/twin",
        "/twin/static/x.js",
        "/nosuch",
    ):
        for headers in ({}, {"authorization": "Bearer wrong"}, {"cookie": "bwplan-token-8080=abc"}):
            status, _, body = loop.run_until_complete(asgi(app, "GET", path, headers))
            assert status == 401 and "token" in json.loads(body)["error"], (path, headers)
    assert loop.run_until_complete(asgi(app, "GET", "/twin", AUTH))[0] == 200


def test_the_page_sets_a_cookie_its_own_files_load_with(door):
    loop, executive, app, _ = door
    status, headers, _ = loop.run_until_complete(
        asgi(app, "GET", "/", query=f"token={TOKEN}".encode())
    )
    assert status == 200
    cookie = headers["set-cookie"]
    assert (
        cookie.startswith("bwplan-token-8080=")
        and "HttpOnly" in cookie
        and "SameSite=Strict" in cookie
    )
    assert TOKEN not in cookie  # its hash, not the token
    value = cookie.split(";")[0]
    status, _, script = loop.run_until_complete(
        asgi(app, "GET", "/static/screen.js", {"cookie": value})
    )
    assert status == 200 and b"EventSource" in script
    tampered = value[:-1] + ("0" if value[-1] != "0" else "1")
    assert (
        loop.run_until_complete(asgi(app, "GET", "/static/screen.js", {"cookie": tampered}))[0]
        == 401
    )


@pytest.mark.parametrize(
    "path, body",
    [
        ("/api/observed", b'{"B": ' + b"[" * 1000 + b"]" * 1000 + b', "P": []}'),
        ("/api/steps/1/problem", b'{"reason": ' + b"[" * 1000 + b"]" * 1000 + b"}"),
        ("/api/steps/1/problem", b'{"reason": "\\ud800"}'),
        ("/api/steps/1/problem", b'{"reason": "ok", "x": "\\udfff"}'),
        ("/api/observed", b'{"B": [' + b"7" * 5000 + b'], "P": []}'),
        ("/api/observed", b'{"B": NaN, "P": []}'),
        ("/api/observed", b'{"B": [1e999], "P": []}'),
        ("/api/steps/" + "1" * 5000 + "/done", b""),
        ("/api/steps/" + "1" * 5000 + "/problem", b'{"reason": "x"}'),
        ("/api/steps/-1/done", b""),
        ("/api/steps/1.0/done", b""),
    ],
)
def test_bodies_that_broke_the_door_are_400_and_change_nothing(door, path, body, caplog):
    loop, executive, app, log = door
    before, log_before = stable(executive.snapshot()), log.read_bytes()
    with caplog.at_level(logging.WARNING):
        status, _, answer = loop.run_until_complete(asgi(app, "POST", path, AUTH, body))
    assert status == 400, answer
    error = json.loads(answer)["error"]
    assert "\n" not in error and len(error) < 200
    assert stable(executive.snapshot()) == before and log.read_bytes() == log_before
    assert not [r for r in caplog.records if r.levelno >= logging.ERROR]


def test_a_lone_surrogate_never_reaches_the_log_or_the_state(door):
    loop, executive, app, log = door
    with pytest.raises(Exception, match="surrogate"):
        loop.run_until_complete(executive.problem(1, "\ud800", executive.schedule.version))
    status, _, _ = loop.run_until_complete(asgi(app, "GET", "/api/state", AUTH))
    assert status == 200
    log.read_bytes().decode("ascii")  # the log is plain ASCII


def test_token_strength():
    assert token_bits("a") < 128 and token_bits("0123456789abcdef" * 2) == 128
    import secrets

    assert token_bits(secrets.token_urlsafe(16)) >= 128 and token_bits(secrets.token_hex(16)) >= 128
    assert token_bits("a" * 100) < 128 and token_bits("abababab" * 20) < 128


def test_the_server_sets_tcp_nodelay_on_each_connection(tmp_path):
    """Without TCP_NODELAY each keep-alive answer after the first waits for a delayed ACK."""
    from blockworld.cell.doors.http import bind, make_server, serving

    async def main():
        executive = make_executive(tmp_path / "run.jsonl", robot=StillRobot())
        sock = bind("127.0.0.1", 0)
        server = make_server(executive, TOKEN, sock)
        try:
            async with asyncio.TaskGroup() as tasks:
                async with serving(server, sock, tasks):
                    reader, writer = await asyncio.open_connection(*sock.getsockname()[:2])
                    writer.write(
                        "GET /api/state HTTP/1.1\r\nHost: localhost\r\n"
                        f"Authorization: Bearer {TOKEN}"
                        "\r\n\r\n".encode()
                    )
                    await writer.drain()
                    assert (await reader.readline()).startswith(b"HTTP/1.1 200")
                    options = [
                        c.transport.get_extra_info("socket").getsockopt(
                            socket.IPPROTO_TCP, socket.TCP_NODELAY
                        )
                        for c in server.server_state.connections
                    ]
                    writer.close()
                    await executive.close()
        finally:
            sock.close()
        return options

    options = asyncio.run(asyncio.wait_for(main(), 60))
    assert options and all(options), options
