"""The cell's doors: HTTP request latency (docs/security.md#latency) and how quickly the OPC
UA door answers a twin (docs/opcua.md#latency)."""

from __future__ import annotations

import asyncio
import http.client
import logging
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

from .core import PROBLEMS, Figure, Result, median, quantile, say


def http_latency(requests: int = 2000) -> Result:
    """Back-to-back keep-alive `GET /api/state` on loopback (one http.client connection; the
    server on its own thread and loop): the door as `bwplan execute` binds it (TCP_NODELAY on
    every connection), and as the reference the same app on a socket made without
    IPPROTO_TCP (asyncio then leaves Nagle's algorithm on, and each answer after the first
    waits for the client's delayed ACK). The first request opens the connection and is left
    out."""
    from blockworld.cell.doors.http import bind

    figures: dict[str, Figure] = {}
    with tempfile.TemporaryDirectory() as folder:
        for name, sock in (("TCP_NODELAY", bind("127.0.0.1", 0)), ("Nagle", _nagle_socket())):
            times = _requests(sock, requests, Path(folder))[1:]
            figures[f"{name} p50"] = median(
                (t * 1000 for t in times), "ms", reference=None if name == "Nagle" else "Nagle p50"
            )
            figures[f"{name} p99"] = quantile((t * 1000 for t in times), 0.99, "ms")
            say(f"http-latency: {name} done")
    return Result(figures)


def _nagle_socket() -> socket.socket:
    """A listening socket as the door made it before: no IPPROTO_TCP, so no TCP_NODELAY."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    sock.bind(("127.0.0.1", 0))
    sock.listen(128)
    sock.setblocking(False)
    return sock


def _requests(sock: socket.socket, requests: int, folder: Path) -> list[float]:
    from aids.doors import TOKEN, StillRobot, make_executive
    from blockworld.cell.doors.http import make_server, serving

    ready = threading.Event()
    stop: dict[str, Any] = {}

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

    thread = threading.Thread(target=asyncio.run, args=(serve(),), daemon=True)
    thread.start()
    if not ready.wait(30):
        raise RuntimeError("the server did not start within 30 s")
    host, port = sock.getsockname()[:2]
    connection = http.client.HTTPConnection(host, port, timeout=10)
    headers = {"Authorization": f"Bearer {TOKEN}"}
    times = []
    try:
        for _ in range(requests):
            start = time.perf_counter()
            connection.request("GET", "/api/state", headers=headers)
            answer = connection.getresponse()
            answer.read()
            times.append(time.perf_counter() - start)
            if answer.status != 200:
                raise RuntimeError(f"GET /api/state answered {answer.status}")
    finally:
        connection.close()
        stop["loop"].call_soon_threadsafe(stop["event"].set)
        thread.join(30)
        sock.close()
    return times


# ------------------------------------------------------------------ OPC UA
STEP = ["Index", "Agent", "Block", "From", "To", "Text", "Go"]


def opcua_latency(
    runs: int = 5, publishing: float = 10.0, problem: str = "experiment.pddl"
) -> Result:
    """`bwplan execute problems/PROBLEM --policy human --opcua 127.0.0.1:0` (a real process,
    as a twin meets it) and an asyncua client subscribed to every Step/* variable
    (`publishing` ms interval): for each operator step, from the start of a Done(Step,
    PlanVersion) call to the first Step/* notification; the call itself (answered Good once
    the event is fsynced); a plain Read round trip of the same client in the same runs (the
    reference)."""
    logging.getLogger("asyncua").setLevel(logging.ERROR)  # revised session/subscription values
    latencies: list[float] = []
    reads: list[float] = []
    writes: list[float] = []
    variables = 0
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(runs):
            proc, endpoint = _start(str(PROBLEMS / problem), Path(tmp) / f"run{run}.jsonl")
            try:
                variables = asyncio.run(
                    asyncio.wait_for(_one_run(endpoint, publishing, latencies, reads, writes), 120)
                )
                proc.send_signal(signal.SIGINT)  # the run is over; the server stays up until Ctrl-C
                proc.wait(30)
            finally:
                if proc.poll() is None:
                    proc.terminate()
                    proc.wait(10)
                assert proc.stdout is not None
                proc.stdout.close()
            say(f"opcua-latency: run {run + 1}/{runs}")
    ms = [1000 * v for v in latencies]
    return Result(
        {
            "Read round trip": median((1000 * v for v in reads), "ms"),
            "Done call to next Step/* change": median(ms, "ms", reference="Read round trip"),
            "Done call to next Step/* change p25": quantile(ms, 0.25, "ms"),
            "Done call to next Step/* change p75": quantile(ms, 0.75, "ms"),
            "Done call": median((1000 * v for v in writes), "ms"),
            "variables served": Figure(variables, 1, "", "total"),
        }
    )


class _Handler:
    def __init__(self) -> None:
        self.seen: list[tuple[float, str, object]] = []
        self.arrived = asyncio.Event()
        self.names: dict[Any, str] = {}

    def datachange_notification(self, node: Any, value: object, data: object) -> None:
        self.seen.append((time.monotonic(), self.names[node.nodeid], value))
        self.arrived.set()


async def _one_run(
    endpoint: str,
    publishing: float,
    latencies: list[float],
    reads: list[float],
    writes: list[float],
) -> int:
    from asyncua import Client, ua

    async with Client(endpoint, timeout=10) as client:
        ns = await client.get_namespace_index("urn:bwplan:cell")

        def node(path: str) -> Any:
            return client.get_node(ua.NodeId(f"Cell/{path}", ns))

        handler = _Handler()
        nodes = [node(f"Step/{name}") for name in STEP]
        for name, n in zip(STEP, nodes, strict=True):
            handler.names[n.nodeid] = f"Step/{name}"
        subscription = await client.create_subscription(publishing, handler)
        await subscription.subscribe_data_change(nodes)
        variables = await _count_variables(client, ns)
        status, cell, done = node("Status"), client.get_node(ua.NodeId("Cell", ns)), "Cell/Done"
        finished = set()
        while True:
            handler.arrived.clear()  # before reading: a change from now on wakes us
            if await status.read_value() != "running":
                break
            index = await node("Step/Index").read_value()
            if not (await node("Step/Go").read_value() and index not in finished):
                await asyncio.wait_for(handler.arrived.wait(), 20)  # nothing to press yet
                continue
            began = time.monotonic()
            await status.read_value()
            reads.append(time.monotonic() - began)
            mark = len(handler.seen)
            version = await node("PlanVersion").read_value()  # the Done names its plan
            pressed = time.monotonic()
            await cell.call_method(
                ua.NodeId(done, ns),
                ua.Variant(index, ua.VariantType.Int32),
                ua.Variant(version, ua.VariantType.Int32),
            )
            writes.append(time.monotonic() - pressed)
            finished.add(index)
            while len(handler.seen) <= mark:  # the first notification after the call
                handler.arrived.clear()
                await asyncio.wait_for(handler.arrived.wait(), 20)
            latencies.append(handler.seen[mark][0] - pressed)
        await subscription.delete()
        return variables


async def _count_variables(client: Any, ns: int) -> int:
    from asyncua import ua

    async def walk(node: Any) -> int:
        total = 0
        for child in await node.get_children():
            kind = await child.read_node_class()
            if kind == ua.NodeClass.Variable:
                total += 1
            elif kind != ua.NodeClass.Method:  # a method's arguments are no cell variable
                total += await walk(child)
        return total

    return await walk(await client.nodes.objects.get_child([f"{ns}:Cell"]))


def _start(problem: str, log: Path) -> tuple[subprocess.Popen[str], str]:
    proc = subprocess.Popen(
        [sys.executable, "-m", "blockworld", "execute", problem, "--policy", "human",
         "--opcua", "127.0.0.1:0", "--http", "127.0.0.1:0", "--log", str(log)],
        stdout=subprocess.PIPE,
        text=True,
    )  # fmt: skip
    assert proc.stdout is not None
    for line in proc.stdout:
        if line.startswith("opc ua: "):
            return proc, line.split(": ", 1)[1].strip()
    raise RuntimeError(f"bwplan execute ended without an OPC UA address (exit {proc.wait(10)})")
