"""Latency of back-to-back keep-alive `GET /api/state` on loopback: p50 and p99, for the HTTP
door as `bwplan execute` binds it (TCP_NODELAY on every connection) and, as the reference in
the same run, for the same app on a socket made without IPPROTO_TCP (asyncio then leaves
Nagle's algorithm on, and each answer after the first waits for the client's delayed ACK).

    python scripts/http_latency.py                 # 2,000 requests each
    python scripts/http_latency.py --requests 5000

The server runs on its own thread and loop, the client (http.client, one connection) here.
"""

from __future__ import annotations

import argparse
import asyncio
import http.client
import socket
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path

from aids.doors import TOKEN, StillRobot, make_executive
from blockworld.cell.http import bind, make_server, serving


def nagle_socket() -> socket.socket:
    """A listening socket as the door made it before: no IPPROTO_TCP, so no TCP_NODELAY."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind(("127.0.0.1", 0))
    sock.listen(128)
    sock.setblocking(False)
    return sock


def measure(sock: socket.socket, requests: int, folder: Path) -> list[float]:
    ready, done = threading.Event(), threading.Event()
    stop: dict = {}

    async def serve() -> None:
        executive = make_executive(folder / f"run-{sock.fileno()}.jsonl", robot=StillRobot())
        server = make_server(executive, TOKEN, sock)
        async with asyncio.TaskGroup() as tasks:
            async with serving(server, sock, tasks):
                stop["event"] = asyncio.Event()
                stop["loop"] = asyncio.get_running_loop()
                ready.set()
                await stop["event"].wait()
                await executive.close()
        done.set()

    thread = threading.Thread(target=asyncio.run, args=(serve(),), daemon=True)
    thread.start()
    if not ready.wait(30):
        raise SystemExit("the server did not start within 30 s")
    host, port = sock.getsockname()[:2]
    connection = http.client.HTTPConnection(host, port, timeout=10)
    headers = {"Authorization": f"Bearer {TOKEN}"}
    times = []
    for _ in range(requests):
        start = time.perf_counter()
        connection.request("GET", "/api/state", headers=headers)
        answer = connection.getresponse()
        answer.read()
        times.append(time.perf_counter() - start)
        assert answer.status == 200
    connection.close()
    stop["loop"].call_soon_threadsafe(stop["event"].set)
    thread.join(30)
    sock.close()
    return times


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--requests", type=int, default=2000)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        for name, sock in (
            ("bwplan (TCP_NODELAY)", bind("127.0.0.1", 0)),
            ("reference (Nagle on)", nagle_socket()),
        ):
            times = sorted(
                measure(sock, args.requests, Path(folder))[1:]
            )  # the first opens the connection
            p50, p99 = statistics.median(times), times[int(0.99 * len(times))]
            print(
                f"{name}: {args.requests} keep-alive GET /api/state, p50 {p50 * 1000:.2f} ms, "
                f"p99 {p99 * 1000:.2f} ms"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
