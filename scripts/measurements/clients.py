"""The HTTP door under slow and many clients (docs/security.md#slow-and-many-clients): a real
`bwplan execute` whose descriptor limit is set low (`resource.setrlimit` in the server's
process, before it starts), flooded with idle connections that each send half a request;
meanwhile the operator's requests (GET /api/state, a fresh connection each, then a problem
report) are timed against the same requests before the flood (the reference, same run). Then
event streams past the cap, POSTs that stop mid-body, and how long a half-sent request stays
open."""

from __future__ import annotations

import asyncio
import os
import re
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from .core import PROBLEMS, Figure, Result, Results, count, largest, markdown, median, say

TOKEN = "http-clients-measurement-0123456789"
TIMEOUT = 30.0  # s: the bound on any one request of the operator
PHASES = ("held", "reconnecting")  # the flood holds its connections; reconnects when closed


def http_clients(
    idle: int = 1000,
    files: int = 1024,
    requests: int = 50,
    streams: int = 40,
    aborts: int = 100,
    half_sent: int = 3,
    ramp: float = 3.0,
) -> Result:
    """`idle` clients against a server with `files` descriptors; `requests` operator requests
    a phase; `streams` event streams asked for; `aborts` POSTs stopped mid-body; `half_sent`
    half-sent requests timed; `ramp` s for the flood to open."""
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    need = idle + streams + 64  # this process holds the clients' side
    if soft < need:
        if hard != resource.RLIM_INFINITY and hard < need:
            raise RuntimeError(f"the descriptor limit is {hard}: {need} needed (ulimit -n)")
        resource.setrlimit(resource.RLIMIT_NOFILE, (need, hard))
    with tempfile.TemporaryDirectory() as folder:
        proc, port, stderr = _start(Path(folder), files)
        try:
            return asyncio.run(
                _measure(proc.pid, port, stderr, idle, requests, streams, aborts, half_sent, ramp)
            )
        finally:
            proc.terminate()
            proc.wait(30)


def _start(folder: Path, files: int) -> tuple[subprocess.Popen[str], int, Path]:
    """`bwplan execute` (every step the operator's: the state changes only on a Done) with
    RLIMIT_NOFILE = `files`; its process, port and stderr file."""

    def limit() -> None:  # runs in the server's process, before bwplan starts
        resource.setrlimit(resource.RLIMIT_NOFILE, (files, files))

    stderr = folder / "stderr.txt"
    proc = subprocess.Popen(
        [sys.executable, "-m", "blockworld", "execute", str(PROBLEMS / "experiment.pddl"),
         "--policy", "human", "--speed", "1000", "--http", "127.0.0.1:0",
         "--log", str(folder / "run.jsonl")],
        stdout=subprocess.PIPE, stderr=stderr.open("w"), text=True, preexec_fn=limit,
        env={**os.environ, "BWPLAN_TOKEN": TOKEN},
    )  # fmt: skip
    assert proc.stdout is not None
    for line in proc.stdout:  # bounded: the process prints the address or ends
        if line.startswith("operator screen: "):
            found = re.search(r":(\d+)/", line)
            if found:
                return proc, int(found.group(1)), stderr
    raise RuntimeError(f"bwplan execute ended without an address: {stderr.read_text()[-500:]}")


def _head(port: int, method: str = "GET", path: str = "/api/state", extra: str = "") -> bytes:
    return (
        f"{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
        f"Authorization: Bearer {TOKEN}\r\n{extra}"
    ).encode()


async def _ask(port: int, method: str = "GET", path: str = "/api/state", body: bytes = b"") -> int:
    """One request on a fresh connection, as a browser may open one: its status (0: none)."""
    async with asyncio.timeout(TIMEOUT):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        extra = "Connection: close\r\n"
        if method == "POST":
            extra += f"Content-Type: application/json\r\nContent-Length: {len(body)}\r\n"
        writer.write(_head(port, method, path, extra) + b"\r\n" + body)
        answer = await reader.read()
        writer.close()
    return int(answer.split(b" ", 2)[1]) if answer else 0


async def _operator(port: int, requests: int) -> list[float]:
    """`requests` timed GET /api/state: the seconds of each one answered 200."""
    times = []
    for _ in range(requests):
        start = time.perf_counter()
        try:
            status = await _ask(port)
        except (OSError, TimeoutError):
            status = 0
        if status == 200:
            times.append(time.perf_counter() - start)
    return times


class _Flood:
    """`count` clients that each open a connection, send half a request and wait; when the
    server closes it, they open another (`reconnect`) or stop."""

    def __init__(self, port: int, reconnect: bool) -> None:
        self.port, self.reconnect = port, reconnect
        self.opened = self.closed = self.failed = 0
        self.stop = asyncio.Event()

    async def one(self) -> None:
        while not self.stop.is_set():
            try:
                reader, writer = await asyncio.open_connection("127.0.0.1", self.port)
            except OSError:
                self.failed += 1
                await asyncio.sleep(0.1)
                continue
            self.opened += 1
            writer.write(b"GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n")  # and never the rest
            waiting = asyncio.ensure_future(reader.read())
            stopping = asyncio.ensure_future(self.stop.wait())
            await asyncio.wait({waiting, stopping}, return_when=asyncio.FIRST_COMPLETED)
            if waiting.done():
                self.closed += 1
            waiting.cancel()
            stopping.cancel()
            writer.close()
            if not self.reconnect:
                await self.stop.wait()


def _files(pid: int) -> int:
    return len(os.listdir(f"/proc/{pid}/fd"))


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


async def _flooded(
    pid: int, port: int, idle: int, requests: int, ramp: float, reconnect: bool, name: str
) -> tuple[dict[str, Figure], int]:
    """The operator's requests while `idle` clients hold idle connections: the figures, and
    the status of the operator's problem report."""
    flood = _Flood(port, reconnect)
    clients = [asyncio.create_task(flood.one()) for _ in range(idle)]
    await asyncio.sleep(ramp)  # every client has opened (and some reopened)
    peak = {"files": _files(pid), "rss": _rss_mb(pid)}

    async def sample() -> None:
        while not flood.stop.is_set():
            peak["files"] = max(peak["files"], _files(pid))
            peak["rss"] = max(peak["rss"], _rss_mb(pid))
            await asyncio.sleep(0.2)

    sampler = asyncio.create_task(sample())
    times = await _operator(port, requests)
    report = await _ask(
        port, "POST", "/api/steps/1/problem", b'{"reason": "measuring", "plan_version": 1}'
    )
    flood.stop.set()
    await asyncio.gather(*clients, sampler)
    ms = [t * 1000 for t in times]
    figures = {
        f"{name}: operator served": count(len(times), requests),
        f"{name}: connections opened": Figure(flood.opened, 1, "", "total"),
        f"{name}: closed by the server": Figure(flood.closed, 1, "", "total"),
        f"{name}: connections refused": Figure(flood.failed, 1, "", "total"),
        f"{name}: server descriptors": Figure(peak["files"], 1, "", "max"),
        f"{name}: server memory": Figure(round(peak["rss"], 1), 1, "MB", "max"),
    }
    if ms:
        figures[f"{name}: operator"] = median(ms, "ms", reference="operator alone")
        figures[f"{name}: operator max"] = largest(ms, "ms")
    return figures, report


async def _measure(
    pid: int,
    port: int,
    stderr: Path,
    idle: int,
    requests: int,
    streams: int,
    aborts: int,
    half_sent: int,
    ramp: float,
) -> Result:
    figures: dict[str, Figure] = {
        "operator alone": median((t * 1000 for t in await _operator(port, requests)), "ms"),
        "server memory before": Figure(round(_rss_mb(pid), 1), 1, "MB", "total"),
    }
    notes: dict[str, Any] = {}
    for name in PHASES:
        found, report = await _flooded(
            pid, port, idle, requests, ramp, name == "reconnecting", name
        )
        figures.update(found)
        notes[f"{name}: problem report status"] = report
        await asyncio.sleep(1.0)  # the server sees the clients' connections close
        say(f"http-clients: {name} done")

    opened: list[asyncio.StreamWriter] = []
    answers: dict[int, int] = {}
    for _ in range(streams):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(_head(port, path="/api/events") + b"\r\n")
        try:
            line = await asyncio.wait_for(reader.readline(), TIMEOUT)
        except OSError:
            line = b""
        status = int(line.split(b" ", 2)[1]) if line else 0  # 0: closed unanswered
        answers[status] = answers.get(status, 0) + 1
        opened.append(writer)  # open, never read further
    await asyncio.sleep(1.0)
    figures["streams served"] = count(answers.get(200, 0), streams)
    figures["streams refused 503"] = count(answers.get(503, 0), streams)
    figures["server memory with the streams"] = Figure(round(_rss_mb(pid), 1), 1, "MB", "total")
    notes["operator status with the streams open"] = await _ask(port)
    for writer in opened:
        writer.close()

    before = stderr.read_bytes()
    for _ in range(aborts):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(
            _head(port, "POST", "/api/observed")
            + b'Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n{"B": ['
        )
        await writer.drain()
        await asyncio.sleep(0.05)
        writer.close()
    await asyncio.sleep(1.0)
    added = stderr.read_bytes()[len(before) :]
    figures["aborted POSTs: stderr lines"] = count(added.count(b"\n"), aborts)
    figures["aborted POSTs: stderr bytes"] = Figure(len(added), aborts, "B", "total")

    closed_after = []
    for _ in range(half_sent):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(b"GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n")
        start = time.monotonic()
        await asyncio.wait_for(reader.read(), 120)
        closed_after.append(time.monotonic() - start)
        writer.close()
    if closed_after:
        figures["half-sent request closed after"] = median(closed_after, "s")
    text = stderr.read_bytes()
    figures["stderr bytes"] = Figure(len(text), 1, "B", "total")
    figures["stderr tracebacks"] = Figure(text.count(b"Traceback"), 1, "", "total")
    return Result(figures, notes=notes)


def http_clients_table(results: Results) -> str:
    f, params = results.of("http-clients"), results.params("http-clients")
    files = f"{params['files']:,}"
    alone = f("operator alone")["runs"]
    rows = [
        [
            "before the flood (reference)",
            f"{alone} of {params['requests']}",
            f.show("operator alone"),
            "",
            "",
        ]
    ]
    for name, what in (
        ("held", f"{params['idle']:,} idle connections held"),
        ("reconnecting", f"{params['idle']:,} clients reconnecting as fast as they are closed"),
    ):
        rows.append(
            [
                what
                if name == "held"
                else f"{what} ({f.plain(f'{name}: connections opened')} connections in all)",
                f.show(f"{name}: operator served").replace("/", " of "),
                f"{f.show(f'{name}: operator')} ({f.ratio(f'{name}: operator')})",
                f.show(f"{name}: operator max"),
                f"{f.plain(f'{name}: server descriptors')} of {files}",
            ]
        )
    header = ["", "operator's requests served", "median", "most", "server's descriptors at most"]
    return markdown(header, rows)
