"""The HTTP door under slow and many clients: a real `bwplan execute` whose descriptor limit
is set low (`resource.setrlimit` in the server's process, before it starts), flooded with
idle connections that each send half a request and reconnect when closed; meanwhile the
operator's requests (GET /api/state, a fresh connection each, then a Done) are timed against
the same requests before the flood (the reference, same run). Then event streams past the
cap, POSTs that stop mid-body, and how long a half-sent request stays open. Prints a table;
`--json FILE` writes the figures.

    python scripts/http_clients.py          # 1,000 clients, a limit of 1,024 descriptors
    python scripts/http_clients.py --idle 300 --files 512 --requests 10 --streams 30 --aborts 5
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXPERIMENT = ROOT / "problems" / "experiment.pddl"
TOKEN = "http-clients-measurement-0123456789"
TIMEOUT = 30.0  # s: the bound on any one request of the operator


def start_server(folder: Path, files: int) -> tuple[subprocess.Popen[str], int, Path]:
    """`bwplan execute` (every step the operator's: the state changes only on Done) with
    RLIMIT_NOFILE = `files`; its process, port and stderr file."""

    def limit() -> None:  # runs in the server's process, before bwplan starts
        resource.setrlimit(resource.RLIMIT_NOFILE, (files, files))

    stderr = folder / "stderr.txt"
    proc = subprocess.Popen(
        [sys.executable, "-m", "blockworld", "execute", str(EXPERIMENT), "--policy", "human",
         "--speed", "1000", "--http", "127.0.0.1:0", "--log", str(folder / "run.jsonl")],
        stdout=subprocess.PIPE, stderr=stderr.open("w"), text=True, preexec_fn=limit,
        env={**os.environ, "BWPLAN_TOKEN": TOKEN},
    )  # fmt: skip
    deadline = time.monotonic() + 60
    assert proc.stdout is not None
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            raise SystemExit(f"bwplan execute ended: {stderr.read_text()}")
        if line.startswith("operator screen: "):
            port = int(re.search(r":(\d+)/", line).group(1))  # type: ignore[union-attr]
            return proc, port, stderr
    raise SystemExit("bwplan execute printed no address within 60 s")


def head(port: int, method: str = "GET", path: str = "/api/state", extra: str = "") -> bytes:
    return (
        f"{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
        f"Authorization: Bearer {TOKEN}\r\n{extra}"
    ).encode()


async def ask(port: int, method: str = "GET", path: str = "/api/state", body: bytes = b"") -> int:
    """One request on a fresh connection, as a browser may open one: its status."""
    async with asyncio.timeout(TIMEOUT):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        extra = "Connection: close\r\n"
        if method == "POST":
            extra += f"Content-Type: application/json\r\nContent-Length: {len(body)}\r\n"
        writer.write(head(port, method, path, extra) + b"\r\n" + body)
        answer = await reader.read()
        writer.close()
    return int(answer.split(b" ", 2)[1]) if answer else 0


async def operator(port: int, requests: int) -> tuple[list[float], int]:
    """`requests` timed GET /api/state: (seconds of each served, how many were served)."""
    times, served = [], 0
    for _ in range(requests):
        start = time.perf_counter()
        try:
            status = await ask(port)
        except (OSError, TimeoutError):
            status = 0
        if status == 200:
            times.append(time.perf_counter() - start)
            served += 1
    return times, served


class Flood:
    """`count` clients that each open a connection, send half a request and wait; when the
    server closes it, they open another (`reconnect`) or stop."""

    def __init__(self, port: int, count: int, reconnect: bool) -> None:
        self.port, self.count, self.reconnect = port, count, reconnect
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


def server_files(pid: int) -> int:
    return len(os.listdir(f"/proc/{pid}/fd"))


def server_rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    return 0.0


async def flooded(args: argparse.Namespace, pid: int, port: int, reconnect: bool) -> dict:
    """The operator's requests while `args.idle` clients hold idle connections."""
    flood = Flood(port, args.idle, reconnect)
    clients = [asyncio.create_task(flood.one()) for _ in range(args.idle)]
    await asyncio.sleep(args.ramp)  # every client has opened (and some reopened)
    peak = {"files": server_files(pid), "rss": server_rss_mb(pid)}

    async def sample() -> None:
        while not flood.stop.is_set():
            peak["files"] = max(peak["files"], server_files(pid))
            peak["rss"] = max(peak["rss"], server_rss_mb(pid))
            await asyncio.sleep(0.2)

    sampler = asyncio.create_task(sample())
    times, served = await operator(port, args.requests)
    done = await ask(port, "POST", "/api/steps/1/problem", b'{"reason": "measuring"}')
    flood.stop.set()
    await asyncio.gather(*clients, sampler)
    return {
        "operator": {
            "served": served,
            "median_ms": round(statistics.median(times) * 1000, 2) if times else None,
            "max_ms": round(max(times) * 1000, 2) if times else None,
            "post_status": done,
        },
        "opened": flood.opened,
        "closed_by_server": flood.closed,
        "connect_failed": flood.failed,
        "server_files_max": peak["files"],
        "server_rss_mb_max": round(peak["rss"], 1),
    }


async def measure(args: argparse.Namespace, pid: int, port: int, stderr: Path) -> dict:
    figures: dict = {"files": args.files, "idle": args.idle, "requests": args.requests}
    reference, _ = await operator(port, args.requests)
    figures["reference_ms"] = round(statistics.median(reference) * 1000, 2)
    figures["rss_mb_before"] = round(server_rss_mb(pid), 1)

    for name, reconnect in (("held", False), ("reconnecting", True)):
        figures[name] = await flooded(args, pid, port, reconnect)
        median = figures[name]["operator"]["median_ms"]
        figures[name]["operator"]["ratio"] = (
            round(median / figures["reference_ms"], 1) if median else None
        )
        await asyncio.sleep(1.0)  # the server sees the clients' connections close

    streams, answers = [], {}
    for _ in range(args.streams):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(head(port, path="/api/events") + b"\r\n")
        try:
            line = await asyncio.wait_for(reader.readline(), TIMEOUT)
        except OSError:
            line = b""
        status = int(line.split(b" ", 2)[1]) if line else 0  # 0: closed unanswered
        answers[status] = answers.get(status, 0) + 1
        streams.append(writer)  # open, never read further
    await asyncio.sleep(1.0)
    figures["streams"] = {
        "asked": args.streams,
        "served": answers.get(200, 0),
        "refused_503": answers.get(503, 0),
        "rss_mb": round(server_rss_mb(pid), 1),
        "operator_status": await ask(port),
    }
    for writer in streams:
        writer.close()

    before = stderr.read_bytes()
    for _ in range(args.aborts):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(
            head(port, "POST", "/api/observed")
            + b'Content-Type: application/json\r\nContent-Length: 1000\r\n\r\n{"B": ['
        )
        await writer.drain()
        await asyncio.sleep(0.05)
        writer.close()
    await asyncio.sleep(1.0)
    added = stderr.read_bytes()[len(before) :]
    figures["aborts"] = {
        "posts": args.aborts,
        "stderr_lines": added.count(b"\n"),
        "stderr_bytes": len(added),
        "tracebacks": added.count(b"Traceback"),
    }

    closed_after = []
    for _ in range(args.half_sent):
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(b"GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n")
        start = time.monotonic()
        await asyncio.wait_for(reader.read(), 120)
        closed_after.append(time.monotonic() - start)
        writer.close()
    if closed_after:
        figures["half_sent_closed_after_s"] = round(statistics.median(closed_after), 2)
    text = stderr.read_text(errors="replace")
    figures["stderr"] = {
        "bytes": len(text.encode()),
        "lines": text.count("\n"),
        "tracebacks": text.count("Traceback"),
    }
    return figures


def table(f: dict) -> str:
    s, a = f["streams"], f["aborts"]
    rows = [
        ("server descriptor limit", f["files"]),
        ("operator GET /api/state alone: median (reference)", f"{f['reference_ms']} ms"),
    ]
    for name in ("held", "reconnecting"):
        g, o = f[name], f[name]["operator"]
        rows += [
            (f"{f['idle']} idle clients, {name}: opened / closed by the server",
             f"{g['opened']} / {g['closed_by_server']} (connect failed: {g['connect_failed']})"),
            ("  operator GET /api/state served", f"{o['served']} of {f['requests']}"),
            ("  median / most", f"{o['median_ms']} / {o['max_ms']} ms (x{o.get('ratio')})"),
            ("  operator POST (a problem report)", o["post_status"]),
            ("  server descriptors at most / RSS at most",
             f"{g['server_files_max']} / {g['server_rss_mb_max']} MB"),
        ]  # fmt: skip
    rows += [
        ("server RSS before the clients", f"{f['rss_mb_before']} MB"),
        ("event streams asked / served / refused 503",
         f"{s['asked']} / {s['served']} / {s['refused_503']}"),
        ("  server RSS with them open", f"{s['rss_mb']} MB"),
        ("  operator GET /api/state with them open", s["operator_status"]),
        ("POSTs stopped mid-body / stderr lines / bytes",
         f"{a['posts']} / {a['stderr_lines']} / {a['stderr_bytes']}"),
        ("a half-sent request closed after", f"{f.get('half_sent_closed_after_s', '-')} s"),
        ("stderr of the whole run: bytes / lines / tracebacks",
         f"{f['stderr']['bytes']} / {f['stderr']['lines']} / {f['stderr']['tracebacks']}"),
    ]  # fmt: skip
    width = max(len(name) for name, _ in rows)
    return "\n".join(f"{name:<{width}}  {value}" for name, value in rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--files", type=int, default=1024, help="the server's descriptor limit")
    parser.add_argument("--idle", type=int, default=1000, help="idle connections to hold")
    parser.add_argument("--requests", type=int, default=50, help="operator requests, each phase")
    parser.add_argument("--streams", type=int, default=40, help="event streams to ask for")
    parser.add_argument("--aborts", type=int, default=100, help="POSTs to stop mid-body")
    parser.add_argument("--half-sent", type=int, default=3, help="half-sent requests to time")
    parser.add_argument("--ramp", type=float, default=3.0, help="s for the flood to open")
    parser.add_argument("--json", type=Path, help="also write the figures here")
    args = parser.parse_args()
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    need = args.idle + args.streams + 64
    if soft < need:
        if hard != resource.RLIM_INFINITY and hard < need:
            raise SystemExit(f"this shell's descriptor limit is {hard}: {need} needed (ulimit -n)")
        resource.setrlimit(resource.RLIMIT_NOFILE, (need, hard))
    with tempfile.TemporaryDirectory() as folder:
        proc, port, stderr = start_server(Path(folder), args.files)
        try:
            figures = asyncio.run(measure(args, proc.pid, port, stderr))
        finally:
            proc.terminate()
            proc.wait(30)
    print(table(figures))
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
