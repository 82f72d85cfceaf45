"""How quickly the OPC UA door answers a twin: a Done call -> the next Step/* change.

Starts `bwplan execute PROBLEM --policy human --opcua 127.0.0.1:0` (a real process, as a twin
would meet it), connects an asyncua client that subscribes to every Step/* variable and, for
each operator step, calls Done(Step, PlanVersion) and waits for the next Step/* notification.
Prints the
median and quartiles over all steps of all runs, the number of variables served, and the
ratio to a plain Read round trip of the same client in the same runs (the reference).

    python scripts/opcua_latency.py [PROBLEM] [--runs N] [--publishing MS]
"""

from __future__ import annotations

import argparse
import asyncio
import logging
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from asyncua import Client, ua

ROOT = Path(__file__).resolve().parent.parent
STEP = ["Index", "Agent", "Block", "From", "To", "Text", "Go"]


class Handler:
    def __init__(self):
        self.seen: list[tuple[float, str, object]] = []
        self.arrived = asyncio.Event()
        self.names: dict = {}

    def datachange_notification(self, node, value, data):
        self.seen.append((time.monotonic(), self.names[node.nodeid], value))
        self.arrived.set()


async def wait_for(handler: Handler, start: int, test, timeout: float = 20.0) -> int:
    """Index in handler.seen of the first notification from `start` on that passes `test`."""
    deadline = time.monotonic() + timeout
    while True:
        for k in range(start, len(handler.seen)):
            if test(*handler.seen[k][1:]):
                return k
        handler.arrived.clear()
        await asyncio.wait_for(handler.arrived.wait(), max(0.01, deadline - time.monotonic()))


async def count_variables(client: Client, ns: int) -> int:
    async def walk(node) -> int:
        total = 0
        for child in await node.get_children():
            kind = await child.read_node_class()
            if kind == ua.NodeClass.Variable:
                total += 1
            elif kind != ua.NodeClass.Method:  # a method's arguments are no cell variable
                total += await walk(child)
        return total

    return await walk(await client.nodes.objects.get_child([f"{ns}:Cell"]))


async def one_run(
    endpoint: str, publishing: float, latencies: list, reads: list, writes: list
) -> int:
    async with Client(endpoint, timeout=10) as client:
        ns = await client.get_namespace_index("urn:bwplan:cell")

        def node(path):
            return client.get_node(ua.NodeId(f"Cell/{path}", ns))

        handler = Handler()
        nodes = [node(f"Step/{name}") for name in STEP]
        for name, n in zip(STEP, nodes, strict=False):
            handler.names[n.nodeid] = f"Step/{name}"
        subscription = await client.create_subscription(publishing, handler)
        await subscription.subscribe_data_change(nodes)
        variables = await count_variables(client, ns)
        status, cell = node("Status"), client.get_node(ua.NodeId("Cell", ns))
        done = ua.NodeId("Cell/Done", ns)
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
            version = await node("PlanVersion").read_value()
            pressed = time.monotonic()
            await cell.call_method(
                done,
                ua.Variant(index, ua.VariantType.Int32),
                ua.Variant(version, ua.VariantType.Int32),
            )
            writes.append(time.monotonic() - pressed)
            finished.add(index)
            mark = await wait_for(handler, mark, lambda path, value: True)
            latencies.append(handler.seen[mark][0] - pressed)
        await subscription.delete()
        return variables


def start(problem: str, log: Path) -> tuple[subprocess.Popen, str]:
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "blockworld",
            "execute",
            problem,
            "--policy",
            "human",
            "--opcua",
            "127.0.0.1:0",
            "--http",
            "127.0.0.1:0",
            "--log",
            str(log),
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    for line in proc.stdout:
        if line.startswith("opc ua: "):
            return proc, line.split(": ", 1)[1].strip()
    raise SystemExit(f"bwplan execute ended without an OPC UA address (exit {proc.wait(10)})")


async def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("problem", nargs="?", default=str(ROOT / "problems" / "experiment.pddl"))
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument(
        "--publishing", type=float, default=10.0, help="subscription publishing interval, ms"
    )
    args = parser.parse_args()
    logging.getLogger("asyncua").setLevel(logging.ERROR)  # revised session/subscription values
    latencies, reads, writes, variables = [], [], [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(args.runs):
            proc, endpoint = start(args.problem, Path(tmp) / f"run{run}.jsonl")
            try:
                variables = await asyncio.wait_for(
                    one_run(endpoint, args.publishing, latencies, reads, writes), 120
                )
                proc.send_signal(signal.SIGINT)  # the run is over; the server stays up until Ctrl-C
                proc.wait(30)
            finally:
                if proc.poll() is None:
                    proc.terminate()
                    proc.wait(10)
                proc.stdout.close()
    ms = sorted(1000 * v for v in latencies)
    q1, median, q3 = statistics.quantiles(ms, n=4) if len(ms) > 1 else (ms[0],) * 3
    read = statistics.median(reads) * 1000
    print(
        f"problem {Path(args.problem).name}, policy human, {args.runs} runs, "
        f"{len(ms)} Done calls, "
        f"publishing interval {args.publishing:g} ms"
    )
    print(f"OPC UA variables served: {variables}")
    print(f"Done call -> next Step/* change: median {median:.1f} ms (quartiles {q1:.1f}, {q3:.1f})")
    print(
        f"the Done call itself (answered Good after the log is fsynced): median "
        f"{statistics.median(writes) * 1000:.1f} ms"
    )
    print(f"reference, one Read round trip: median {read:.2f} ms; ratio {median / read:.1f}")


if __name__ == "__main__":
    asyncio.run(main())
