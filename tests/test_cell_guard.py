"""The HTTP door's guard and body checks, in process: Host, token on every route (one
that is added later too), the page's cookie, and bodies that once ended in a 500."""

import asyncio
import hashlib
import json
import logging
import socket

import pytest
from starlette.datastructures import Headers
from starlette.responses import PlainTextResponse
from starlette.routing import Mount, Route

from aids.doors import TOKEN, StillRobot, asgi, make_executive, stable
from blockworld.cell.doors.guard import HostPolicy, split_host, token_bits
from blockworld.cell.doors.http import make_app

AUTH = {"authorization": f"Bearer {TOKEN}"}
JSON = {"content-type": "application/json"}
DONE = b'{"plan_version": 1}'  # a whole Done: what the guard passes reaches the executive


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
        for headers in (
            {},
            {"authorization": "Bearer wrong"},
            {"cookie": "bwplan-session-8080=abc"},
        ):
            status, _, body = loop.run_until_complete(asgi(app, "GET", path, headers))
            assert status == 401 and "token" in json.loads(body)["error"], (path, headers)
    assert loop.run_until_complete(asgi(app, "GET", "/twin", AUTH))[0] == 200


def run(loop, *args, **kwargs):
    return loop.run_until_complete(asgi(*args, **kwargs))


def test_the_page_sets_a_session_cookie_that_reads_and_never_writes(door):
    loop, executive, app, log = door
    status, headers, _ = run(loop, app, "GET", "/", query=f"token={TOKEN}".encode())
    assert status == 200
    cookie = headers["set-cookie"]
    value = cookie.split(";")[0]
    assert value.startswith("bwplan-session-8080=")
    assert {"Path=/", "HttpOnly", "SameSite=Strict"} <= {p.strip() for p in cookie.split(";")}
    session = value.split("=", 1)[1]
    assert len(session) >= 40 and TOKEN not in session
    assert session != hashlib.sha256(TOKEN.encode()).hexdigest()
    other = make_app(executive, TOKEN)  # another run with the same token: another session
    assert run(loop, other, "GET", "/", query=f"token={TOKEN}".encode())[1]["set-cookie"] != cookie
    for path in ("/", "/static/screen.js", "/api/state", "/api/scene", "/twin"):
        assert run(loop, app, "GET", path, {"cookie": value})[0] == 200, path
    before, log_before = stable(executive.snapshot()), log.read_bytes()
    json_body = {"cookie": value, "content-type": "application/json"}
    for path, body in (
        ("/api/steps/1/done", DONE),
        ("/api/observed", b'{"B": [0,0,0,0,0,0,0,0,0], "P": [1,2,3,4,5], "seq": 0}'),
        ("/api/steps/1/problem", b'{"reason": "x", "plan_version": 1}'),
    ):
        status, _, answer = run(loop, app, "POST", path, json_body, body)
        assert status == 401 and "Authorization" in json.loads(answer)["error"], path
        status, _, _ = run(loop, app, "POST", path + f"?token={TOKEN}", json_body, body)
        assert status == 401, path  # ?token= reads only too
    assert stable(executive.snapshot()) == before and log.read_bytes() == log_before
    tampered = value[:-1] + ("A" if value[-1] != "A" else "B")
    assert run(loop, app, "GET", "/static/screen.js", {"cookie": tampered})[0] == 401
    elsewhere = value.replace("-8080=", "-9090=")  # another port's cookie name
    assert run(loop, app, "GET", "/static/screen.js", {"cookie": elsewhere})[0] == 401


def test_a_write_must_be_json_and_is_refused_before_its_body_is_read(door):
    loop, executive, app, log = door
    before, log_before = stable(executive.snapshot()), log.read_bytes()
    for kind in (
        None,
        "text/plain",
        "application/x-www-form-urlencoded",
        "multipart/form-data",
        "application/jsonx",
        "text/json",
    ):
        headers = {**AUTH, "content-type": kind} if kind else AUTH
        read = []

        async def receive(read=read):
            read.append(1)
            return {"type": "http.request", "body": DONE, "more_body": False}

        status, _, answer = run(loop, app, "POST", "/api/steps/1/done", headers, receive=receive)
        assert status == 415 and "application/json" in json.loads(answer)["error"], kind
        assert read == [], kind  # the body was never read
    assert stable(executive.snapshot()) == before and log.read_bytes() == log_before
    typed = {**AUTH, "content-type": "Application/JSON; charset=utf-8"}
    assert run(loop, app, "POST", "/api/steps/1/done", typed, DONE)[0] == PASSED


ORIGIN = "http://127.0.0.1:8080"
PASSED = 409  # a Done that reached the executive: the run is not started, step 1 is waiting


@pytest.mark.parametrize(
    "method, headers, status",
    [
        ("GET", {"origin": ORIGIN}, 200),
        ("GET", {"sec-fetch-site": "same-origin"}, 200),
        ("GET", {"sec-fetch-site": "none"}, 200),  # an address the user opened
        ("GET", {"origin": "http://127.0.0.1:8081"}, 403),  # another port: another origin
        ("GET", {"origin": "null"}, 403),
        ("GET", {"sec-fetch-site": "same-site"}, 403),
        ("GET", {"sec-fetch-site": "cross-site"}, 403),
        ("POST", {"origin": ORIGIN, "sec-fetch-site": "same-origin"}, PASSED),
        ("POST", {"origin": "HTTP://127.0.0.1:8080"}, PASSED),
        ("POST", {"origin": "http://127.0.0.1:8081"}, 403),
        ("POST", {"origin": "http://localhost:8080"}, 403),  # Host 127.0.0.1: another origin
        ("POST", {"origin": "https://127.0.0.1:8080"}, 403),
        ("POST", {"origin": "null"}, 403),  # a sandboxed frame, a file, a form under no-referrer
        ("POST", {"origin": ORIGIN, "sec-fetch-site": "same-site"}, 403),
        ("POST", {"sec-fetch-site": "none"}, 403),  # a write no page of this server made
        ("POST", {"sec-fetch-site": "cross-site"}, 403),
    ],
)
def test_origin_and_sec_fetch_site_name_this_server_or_403(door, method, headers, status):
    loop, executive, app, log = door
    before, log_before = stable(executive.snapshot()), log.read_bytes()
    path = "/api/steps/1/done" if method == "POST" else "/api/state"
    sent = {**AUTH, "content-type": "application/json", **headers}
    got, answer_headers, answer = run(loop, app, method, path, sent, DONE)
    assert got == status, answer
    if status == 403:
        assert "origin" in json.loads(answer)["error"].lower()
        assert stable(executive.snapshot()) == before and log.read_bytes() == log_before
    assert not [k for k in answer_headers if k.startswith("access-control-")]


def test_an_origin_with_the_default_port_left_out_is_this_server():
    from blockworld.cell.doors.guard import foreign

    def scope(scheme):
        return {"scheme": scheme, "method": "POST"}

    def headers(host, origin):
        return Headers({"host": host, "origin": origin})

    assert foreign(scope("http"), headers("cell.lab", "http://cell.lab:80")) is None
    assert foreign(scope("https"), headers("cell.lab:443", "https://cell.lab")) is None
    assert foreign(scope("http"), headers("[::1]:8080", "http://[::1]:8080")) is None
    assert foreign(scope("https"), headers("cell.lab", "http://cell.lab")) is not None


def test_options_is_never_a_cors_preflight(door):
    loop, executive, app, _ = door
    preflight = {
        "origin": "http://127.0.0.1:8081",
        "access-control-request-method": "POST",
        "access-control-request-headers": "authorization, content-type",
    }
    for headers, status in ((preflight, 403), ({}, 405), (AUTH, 405)):
        got, answer_headers, _ = run(loop, app, "OPTIONS", "/api/steps/1/done", headers)
        assert got == status
        assert not [k for k in answer_headers if k.startswith("access-control-")]


def test_every_answer_carries_the_security_headers(door):
    from blockworld.cell.doors.guard import CSP

    loop, executive, app, _ = door
    json_auth = {**AUTH, "content-type": "application/json"}
    requests = [
        ("GET", "/", AUTH, b""),
        ("GET", "/twin", AUTH, b""),
        ("GET", "/api/state", AUTH, b""),
        ("GET", "/api/scene", AUTH, b""),
        ("GET", "/static/screen.js", AUTH, b""),
        ("GET", "/twin/static/twin.js", AUTH, b""),
        ("GET", "/twin/static/vendor/three.module.js", AUTH, b""),
        ("GET", "/nosuch", AUTH, b""),
        ("HEAD", "/api/state", AUTH, b""),
        ("GET", "/api/state", {"host": "evil.example"}, b""),
        ("GET", "/api/state", {}, b""),
        ("GET", "/api/state", {**AUTH, "origin": "http://evil.example"}, b""),
        ("POST", "/api/steps/1/done", AUTH, DONE),
        ("POST", "/api/steps/9/done", json_auth, DONE),
        ("POST", "/api/steps/1/done", json_auth, DONE),
        ("POST", "/api/observed", json_auth, b"[1]"),
        ("PUT", "/api/state", json_auth, b"{}"),
        ("OPTIONS", "/", {}, b""),
    ]
    statuses = set()
    for method, path, headers, body in requests:
        status, answer, _ = run(loop, app, method, path, headers, body)
        statuses.add(status)
        assert answer["content-security-policy"] == CSP, (method, path)
        assert "default-src 'self'" in CSP and "frame-ancestors 'none'" in CSP
        assert answer["x-frame-options"] == "DENY", (method, path)
        assert answer["x-content-type-options"] == "nosniff", (method, path)
        assert answer["referrer-policy"] == "no-referrer", (method, path)
        static = path.startswith(("/static/", "/twin/static/"))
        assert answer["cache-control"] == ("no-cache" if static else "no-store"), (method, path)
    assert statuses == {200, 400, 401, 403, 404, 405, 409, 415}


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
        status, _, answer = run(loop, app, "POST", path, {**AUTH, **JSON}, body)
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
