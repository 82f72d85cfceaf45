"""A step refused, end to end (docs/assignment.md#the-team): from the refuse POST to every
operator screen's event stream showing the new allocation.

A real `bwplan execute --operator screen --robot sim --policy makespan` on a free loopback
port, its robots slowed down (`--speed`) so that no move ends while it is measured: the run
stands still and only the re-allocations change it. `screens` clients hold `GET /api/events`
open as the operator screens do (HTTP/1.1, chunked); one more client, on a keep-alive
connection as a page's fetch is, sends the requests. The step used is the last that waits for
an earlier step not done (they touch a common S(x) entry), so that it never starts whoever
has it: its agent refuses it (`POST /api/steps/N/refuse` with `agent`), then takes it back
(`POST .../take`: a take lifts the agent's own refusal), `refusals` times. Each refusal's
latency is from just before the POST is written to the moment the last screen has read an
event whose snapshot has the new `allocation_version`; the take's likewise (beside it).

Rows: the experiment with `cells/default.toml` (1 + 1) and `cells/team.toml` (2 + 2), and a
random problem of `blocks` blocks on `places` places (`bwplan generate`, seed 1) with the
team, planned by `towers` (few places make a long plan: 128 moves for 40 on 8).
"""

from __future__ import annotations

import asyncio
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

from .core import PROBLEMS, ROOT, Figure, Result, Results, markdown, median, quantile, say

TOKEN = "reallocation-measurement-0123456789"
TIMEOUT = 30.0  # s: the bound on any one wait
CASES = {  # row -> (problem, cell file)
    "experiment 1 + 1": ("experiment", "cells/default.toml"),
    "experiment 2 + 2": ("experiment", "cells/team.toml"),
    "random 2 + 2": ("random", "cells/team.toml"),
}


def reallocation(
    refusals: int = 40,
    screens: int = 3,
    blocks: int = 40,
    places: int = 8,
    speed: float = 0.0001,
) -> Result:
    """The rows of the module docstring: `refusals` refusals (and as many takes) each, with
    `screens` event streams open; robots at `speed` (a 3 s move lasts 3 / speed s)."""
    found: dict[str, Figure] = {}
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as folder:
        random_problem = Path(folder) / f"random-{blocks}-{places}.pddl"
        random_problem.write_text(
            subprocess.run(
                [sys.executable, "-m", "blockworld", "generate", "--blocks", str(blocks),
                 "--places", str(places), "--seed", "1"],
                capture_output=True, text=True, check=True, timeout=60,
            ).stdout
        )  # fmt: skip
        for case, (problem, cell) in CASES.items():
            path = random_problem if problem == "random" else PROBLEMS / f"{problem}.pddl"
            planner = "towers" if problem == "random" else "astar"
            log = Path(folder) / f"{len(rows)}.jsonl"
            proc, port = _start(path, cell, speed, log, planner)
            load = os.getloadavg()[0]
            try:
                row = asyncio.run(_measure(port, refusals, screens))
            finally:
                proc.terminate()
                proc.wait(30)
            row["load_average"] = [round(load, 2), round(os.getloadavg()[0], 2)]
            label = f"random {blocks} / {places}" if problem == "random" else problem
            row.update(case=case, problem=label, team=case.split(" ", 1)[1])
            row.update(cell=cell)
            rows.append(row)
            say(f"{case}: {', '.join(f'{k} {v}' for k, v in row.items() if k != 'samples')}")
            samples = row.pop("samples")
            for kind in ("refuse", "take"):
                found[f"{case} {kind} median"] = median(samples[kind], "ms")
                found[f"{case} {kind} p90"] = quantile(samples[kind], 0.9, "ms")
            found[f"{case} refuse answered median"] = median(samples["answered"], "ms")
    return Result(found, rows, {"random problem": f"bwplan generate --blocks {blocks} "
                                f"--places {places} --seed 1"})  # fmt: skip


def _start(problem: Path, cell: str, speed: float, log: Path, planner: str) -> tuple[Any, int]:
    """`bwplan execute` as the module docstring says: its process and port."""
    argv = [sys.executable, "-m", "blockworld", "execute", str(problem), "--policy", "makespan",
            "--planner", planner, "--operator", "screen", "--robot", "sim", "--speed", str(speed),
            "--http", "127.0.0.1:0", "--log", str(log), "--cell", str(ROOT / cell)]  # fmt: skip
    proc = subprocess.Popen(
        argv,
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
        env={**os.environ, "BWPLAN_TOKEN": TOKEN},
    )
    assert proc.stdout is not None
    for line in proc.stdout:  # bounded: the process prints the addresses or ends
        found = re.search(r"127\.0\.0\.1:(\d+)/", line)
        if "screen" in line and found:
            return proc, int(found.group(1))
    raise RuntimeError(f"bwplan execute ended ({proc.wait(10)}) without an address")


class _Connection:
    """One keep-alive HTTP/1.1 connection: requests one after another, bodies by length."""

    def __init__(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self.reader, self.writer = reader, writer

    @classmethod
    async def open(cls, port: int) -> _Connection:
        return cls(*await asyncio.open_connection("127.0.0.1", port))

    def send(self, port: int, method: str, path: str, body: dict[str, Any] | None = None) -> None:
        data = b"" if body is None else json.dumps(body).encode()
        head = (
            f"{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
            f"Authorization: Bearer {TOKEN}\r\nContent-Type: application/json\r\n"
            f"Content-Length: {len(data)}\r\n\r\n"
        )
        self.writer.write(head.encode() + data)

    async def answer(self) -> tuple[int, Any]:
        async with asyncio.timeout(TIMEOUT):
            status = int((await self.reader.readline()).split(b" ", 2)[1])
            length = 0
            while (line := await self.reader.readline()) not in (b"\r\n", b""):
                name, _, value = line.decode("latin-1").partition(":")
                if name.strip().lower() == "content-length":
                    length = int(value)
            return status, json.loads(await self.reader.readexactly(length))

    def close(self) -> None:
        self.writer.close()


class _Screen:
    """An operator screen's event stream: the allocation version it last read, and when."""

    def __init__(self) -> None:
        self.version = 0
        self.changed = asyncio.Condition()
        self.seen: dict[int, float] = {}  # allocation version -> perf_counter when first read

    async def follow(self, port: int) -> None:
        reader, writer = await asyncio.open_connection("127.0.0.1", port)
        writer.write(
            f"GET /api/events HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
            f"Authorization: Bearer {TOKEN}\r\nAccept: text/event-stream\r\n\r\n".encode()
        )
        status = (await reader.readline()).split(b" ", 2)[1]
        if status != b"200":
            raise RuntimeError(f"GET /api/events answered {status.decode()}")
        while await reader.readline() not in (b"\r\n", b""):
            pass  # the headers: the body is chunked (no length)
        text = ""
        try:
            while True:
                size = int((await reader.readline()).strip() or b"0", 16)
                if size == 0:
                    return
                text += (await reader.readexactly(size + 2))[:-2].decode()
                while "\n\n" in text:
                    message, text = text.split("\n\n", 1)
                    await self._read(message)
        finally:
            writer.close()

    async def _read(self, message: str) -> None:
        for line in message.split("\n"):
            if line.startswith("data: "):
                version = json.loads(line[6:])["allocation_version"]
                if version != self.version:
                    self.seen.setdefault(version, time.perf_counter())
                    async with self.changed:
                        self.version = version
                        self.changed.notify_all()

    async def reach(self, version: int) -> float:
        """When this screen first read `version` (waits for it, bounded)."""
        async with asyncio.timeout(TIMEOUT):
            async with self.changed:
                await self.changed.wait_for(lambda: version in self.seen)
        return self.seen[version]


def _step(view: dict[str, Any]) -> dict[str, Any]:
    """The last waiting step that waits for an earlier step not done (a common S(x) entry):
    it never starts, whoever has it, while no move ends."""
    steps = view["steps"]

    def touches(s: dict[str, Any]) -> set[str]:
        return {s["block"], s["from"], s["to"]}

    for step in reversed(steps):
        earlier = steps[: step["index"] - 1]
        if (
            step["status"] == "waiting"
            and len(step["able"]) > 1
            and any(e["status"] != "done" and touches(e) & touches(step) for e in earlier)
        ):
            return step
    raise RuntimeError("no step waits for another: nothing to refuse that stays put")


async def _measure(port: int, refusals: int, screens: int) -> dict[str, Any]:
    followers = [_Screen() for _ in range(screens)]
    tasks = [asyncio.create_task(s.follow(port)) for s in followers]
    post = await _Connection.open(port)
    try:
        post.send(port, "GET", "/api/state")
        status, view = await post.answer()
        assert status == 200, view
        for screen in followers:
            await screen.reach(view["allocation_version"])  # every stream open and read
        step, plan = _step(view), view["plan_version"]
        index, owner = step["index"], step["agent"]
        samples: dict[str, list[float]] = {"refuse": [], "take": [], "answered": []}
        version = view["allocation_version"]
        for _ in range(refusals):
            for kind, body in (
                ("refuse", {"agent": owner}),
                ("take", {"agent": owner}),
            ):
                start = time.perf_counter()
                post.send(
                    port,
                    "POST",
                    f"/api/steps/{index}/{kind}",
                    {"plan_version": plan, "allocation_version": version, **body},
                )
                status, view = await post.answer()
                answered = time.perf_counter()
                if status != 200:
                    raise RuntimeError(f"{kind} step {index}: {status} {view.get('error')}")
                version = view["allocation_version"]
                shown = [await screen.reach(version) for screen in followers]
                samples[kind].append(1000 * (max(shown) - start))
                if kind == "refuse":
                    samples["answered"].append(1000 * (answered - start))
        return {
            "step": index,
            "agent": owner,
            "steps": len(view["steps"]),
            "screens": screens,
            "refusals": refusals,
            "samples": samples,
        }
    finally:
        post.close()
        for task in tasks:
            task.cancel()
        await asyncio.gather(*tasks, return_exceptions=True)


def reallocation_table(results: Results) -> str:
    """Per row: the plan's steps, the team, the median and p90 refusal to every screen, the
    median answer to the POST, and the take's median and p90."""
    lines = []
    for row in results.rows("reallocation"):
        f = results.of("reallocation", f"{row['case']} ")
        lines.append(
            [
                f"{row['problem']} ({row['steps']} moves)",
                row["team"],
                f"`{row['cell']}`",
                f"{f.show('refuse median')} / {f.show('refuse p90')}",
                f.show("refuse answered median"),
                f"{f.show('take median')} / {f.show('take p90')}",
            ]
        )
    header = [
        "problem",
        "team",
        "cell file",
        "refuse to every screen, median / p90",
        "POST answered, median",
        "take to every screen, median / p90",
    ]
    return markdown(header, lines)
