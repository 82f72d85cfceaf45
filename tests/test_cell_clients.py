"""Slow and many HTTP clients against the real server (uvicorn on a free loopback port, the
executive in process), with small limits: a half-sent request is closed, a request read
whole is answered however long it streams, idle connections beyond the cap make room for
the operator's, a stream beyond the cap is 503, and a client that leaves mid-request is one
short line. The measurement `http-clients` (scripts/measure.py) takes the same at full size (1,000
connections)."""

import asyncio
import contextlib
import json
import logging

import pytest

from aids.doors import TOKEN, StillRobot, make_executive
from blockworld.cell.doors import clients
from blockworld.cell.doors.clients import ClientLimits, connection_cap
from blockworld.cell.doors.http import bind, make_server, serving

WAIT = 20.0  # s: the bound on every wait here (the limits below are well under it)


@contextlib.asynccontextmanager
async def served(tmp_path, limits):
    executive = make_executive(tmp_path / "run.jsonl", robot=StillRobot())
    sock = bind("127.0.0.1", 0)
    server = make_server(executive, TOKEN, sock, limits=limits)
    try:
        async with asyncio.TaskGroup() as tasks:
            async with serving(server, sock, tasks):
                try:
                    yield server, sock.getsockname()[1], executive
                finally:
                    await executive.close()
    finally:
        sock.close()


def head(port, method="GET", path="/api/state", extra=""):
    return (
        f"{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
        f"Authorization: Bearer {TOKEN}\r\n{extra}"
    ).encode()


async def closed(reader):
    """True once the server closed the connection (bounded by WAIT)."""
    async with asyncio.timeout(WAIT):
        while await reader.read(65536):
            pass
    return True


async def ask(port, method="GET", path="/api/state", body=None):
    """One request on a fresh connection: (status, JSON answer)."""
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    extra = "Connection: close\r\n"
    if body is not None:
        extra += f"Content-Type: application/json\r\nContent-Length: {len(body)}\r\n"
    writer.write(head(port, method, path, extra) + b"\r\n" + (body or b""))
    await writer.drain()
    async with asyncio.timeout(WAIT):
        answer = await reader.read()
    writer.close()
    status = int(answer.split(b" ", 2)[1])
    return status, json.loads(answer.partition(b"\r\n\r\n")[2] or b"null")


def run(coroutine):
    return asyncio.run(asyncio.wait_for(coroutine, 120))


def test_a_half_sent_request_is_closed_and_a_whole_one_answered_as_long_as_it_streams(tmp_path):
    limits = ClientLimits(request_timeout=0.5)

    async def main():
        async with served(tmp_path, limits) as (server, port, executive):
            results = {}
            # nothing sent; half a head; a whole head and half its body
            silent = await asyncio.open_connection("127.0.0.1", port)
            half_head = await asyncio.open_connection("127.0.0.1", port)
            half_head[1].write(head(port))
            half_body = await asyncio.open_connection("127.0.0.1", port)
            half_body[1].write(
                head(port, "POST", "/api/observed")
                + b'Content-Type: application/json\r\nContent-Length: 100\r\n\r\n{"B":'
            )
            # a stream: its request read whole, then open for as long as the client reads
            stream = await asyncio.open_connection("127.0.0.1", port)
            stream[1].write(head(port, path="/api/events") + b"\r\n")
            # after an answer, a keep-alive connection sends its next request in time too
            # (one that trickles in: uvicorn's own keep-alive timer stops at its first byte)
            kept = await asyncio.open_connection("127.0.0.1", port)
            kept[1].write(head(port) + b"\r\n")
            await asyncio.wait_for(kept[0].readuntil(b"}"), WAIT)  # the answer
            kept[1].write(b"GET /api/state HTTP/1.1\r\n")
            for name, (reader, _) in (
                ("silent", silent),
                ("half head", half_head),
                ("half body", half_body),
                ("kept alive", kept),
            ):
                results[name] = await closed(reader)
            await asyncio.sleep(2 * limits.request_timeout)  # well past the timeout
            first = await asyncio.wait_for(stream[0].readuntil(b"\n\n"), WAIT)
            results["stream open"] = first.startswith(b"HTTP/1.1 200") and not stream[0].at_eof()
            running = asyncio.create_task(executive.run())  # a change: step 1 dispatched
            async with asyncio.timeout(WAIT):
                while b"event: dispatched" not in await stream[0].readuntil(b"\n\n"):
                    pass
            results["stream told"] = True
            running.cancel()
            for _, writer in (silent, half_head, half_body, stream, kept):
                writer.close()
            return results

    assert run(main()) == {
        "silent": True,
        "half head": True,
        "half body": True,
        "kept alive": True,
        "stream open": True,
        "stream told": True,
    }


def test_idle_connections_past_the_cap_make_room_for_the_operator(tmp_path):
    limits = ClientLimits(request_timeout=WAIT, connections=8)

    async def main():
        async with served(tmp_path, limits) as (server, port, executive):
            idle = [await asyncio.open_connection("127.0.0.1", port) for _ in range(30)]
            for _, writer in idle[::2]:
                writer.write(b"GET / HTTP/1.1\r\n")  # a slow one among the silent ones
            await asyncio.sleep(0.2)
            answers = [await ask(port) for _ in range(5)]
            open_now = len(server.server_state.connections)
            for _, writer in idle:
                writer.close()
            return answers, open_now

    answers, open_now = run(main())
    assert [status for status, _ in answers] == [200] * 5
    assert all(body["status"] == "running" for _, body in answers)
    assert open_now <= 8


def test_a_stream_past_the_cap_is_503_and_the_operator_still_served(tmp_path):
    limits = ClientLimits(streams=2)

    async def main():
        async with served(tmp_path, limits) as (server, port, executive):
            streams = []
            for _ in range(2):
                reader, writer = await asyncio.open_connection("127.0.0.1", port)
                writer.write(head(port, path="/api/events") + b"\r\n")
                await asyncio.wait_for(reader.readuntil(b"\n\n"), WAIT)  # its first event
                streams.append((reader, writer))
            refused = await ask(port, path="/api/events")
            state = await ask(port)
            problem = await ask(
                port, "POST", "/api/steps/1/problem", b'{"reason": "x", "plan_version": 1}'
            )
            streams.pop()[1].close()  # one closes: its place is free again
            async with asyncio.timeout(WAIT):
                while True:
                    reader, writer = await asyncio.open_connection("127.0.0.1", port)
                    writer.write(head(port, path="/api/events") + b"\r\n")
                    line = await reader.readline()
                    writer.close()
                    if line.startswith(b"HTTP/1.1 200"):
                        break
                    await asyncio.sleep(0.05)  # the server has not seen the close yet
            for _, writer in streams:
                writer.close()
            return refused, state, problem, line

    refused, state, problem, line = run(main())
    assert refused[0] == 503 and "2 event streams" in refused[1]["error"]
    assert state[0] == 200 and problem[0] == 409  # served (step 1 waits: the run not started)
    assert line.startswith(b"HTTP/1.1 200")


class Lines(logging.Handler):
    def __init__(self):
        super().__init__(logging.DEBUG)
        self.records = []

    def emit(self, record):
        self.records.append(record)


def test_a_client_that_leaves_mid_request_is_one_short_line(tmp_path):
    lines = Lines()
    loggers = [logging.getLogger(n) for n in ("uvicorn", "uvicorn.error", "blockworld", "asyncio")]
    for logger in loggers:
        logger.addHandler(lines)

    async def main():
        async with served(tmp_path, ClientLimits()) as (server, port, executive):
            for _ in range(3):
                reader, writer = await asyncio.open_connection("127.0.0.1", port)
                writer.write(
                    head(port, "POST", "/api/observed")
                    + b'Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n{"B": ['
                )
                await writer.drain()
                await asyncio.sleep(0.1)  # the route is reading the body
                writer.close()
            async with asyncio.timeout(WAIT):
                while len([r for r in lines.records if "left during" in r.getMessage()]) < 3:
                    await asyncio.sleep(0.02)
            return await ask(port)

    try:
        status, _ = run(main())
    finally:
        for logger in loggers:
            logger.removeHandler(lines)
    assert status == 200
    messages = [r.getMessage() for r in lines.records if r.levelno >= logging.WARNING]
    assert len(messages) == 3, messages
    for record in lines.records:
        assert record.exc_info is None and "\n" not in record.getMessage()
    assert all(
        m.startswith("HTTP: 127.0.0.1:")
        and m.endswith("left during POST /api/observed before its body was read")
        for m in messages
    )
    assert all(len(m) < 100 for m in messages)


def test_the_connection_cap_stays_below_the_descriptor_limit(monkeypatch):
    room = clients.RESERVED_FILES + clients.BURSTS * clients.BACKLOG  # kept for all else
    monkeypatch.setattr(clients.resource, "getrlimit", lambda which: (4096, 4096))
    assert connection_cap(ClientLimits()) == 512  # the configured cap, well below
    monkeypatch.setattr(clients.resource, "getrlimit", lambda which: (1024, 4096))
    assert connection_cap(ClientLimits()) == 512 < 1024 - room
    monkeypatch.setattr(clients.resource, "getrlimit", lambda which: (600, 4096))
    assert connection_cap(ClientLimits()) == 600 - room
    monkeypatch.setattr(
        clients.resource, "getrlimit", lambda which: (clients.resource.RLIM_INFINITY,) * 2
    )
    assert connection_cap(ClientLimits(connections=99)) == 99


@pytest.mark.slow
def test_the_measurement_with_small_numbers(tmp_path):
    """The measurement `http-clients` as docs/security.md runs it, smaller: a real `bwplan
    execute` with 400 descriptors (a cap of 80 connections), 150 idle clients held, then
    reconnecting; then its docs table from the results."""
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "scripts" / "measure.py"
    out = tmp_path / "results.json"
    result = subprocess.run(
        [sys.executable, str(script), "run", "http-clients", "-p", "idle=150", "-p", "files=400",
         "-p", "requests=5", "-p", "streams=20", "-p", "aborts=3", "-p", "half_sent=0",
         "-p", "ramp=1.0", "--out", str(out)],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr[-2000:]
    measured = json.loads(out.read_text())["measurements"]["http-clients"]
    figures, notes = measured["figures"], measured["notes"]
    for name in ("held", "reconnecting"):
        assert figures[f"{name}: operator served"]["value"] == 5, (name, figures)
        assert 0 < notes[f"{name}: problem report status"] < 500, notes  # answered
        assert figures[f"{name}: closed by the server"]["value"] > 0  # past the cap: displaced
        assert figures[f"{name}: server descriptors"]["value"] < 400  # never at the limit
    assert figures["streams served"]["value"] == 16
    assert figures["streams refused 503"]["value"] == 4
    assert notes["operator status with the streams open"] == 200
    assert figures["aborted POSTs: stderr lines"]["value"] == 3  # one short line each
    assert figures["aborted POSTs: stderr bytes"]["value"] < 3 * 100
    assert figures["stderr tracebacks"]["value"] == 0
    table = subprocess.run(
        [sys.executable, str(script), "table", "http-clients", str(out)],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert table.returncode == 0, table.stderr
    lines = table.stdout.splitlines()
    assert lines[0].startswith("|  | operator's requests served |") and len(lines) == 5
    assert "150 idle connections held" in lines[3] and "of 400 |" in lines[3]
