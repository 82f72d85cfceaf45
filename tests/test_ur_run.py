"""Whole experiment runs with the `ur` driver against the stand-in controller."""

import asyncio
import json
import subprocess
import sys
import threading

import pytest
from conftest import PROBLEMS, ROOT
from test_ur import events
from ur_standin import StandIn

from blockworld.cell.robots.base import RobotOptions
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import EventLog
from blockworld.cell.run.planning import schedule_for
from blockworld.hrc.cellfile import read_cell_file
from blockworld.registry.entries import ROBOTS
from blockworld.task.load import load_task

EXPERIMENT = str(PROBLEMS / "experiment.pddl")
UR3E = ROOT / "cells" / "ur3e.toml"
GOAL = ([4, 5, 0, 0, 7, 9, 0, 0, 0], [1, 2, 3, 6, 8])
# trial1's robot steps: stack b9 (p1, on 3 blocks) onto b6 (p4, 1 block);
# b7 (p1, on 2) onto b5 (p2, 2)
STEP2 = [
    ("move", 0.30, -0.16, 0.30),
    ("move", 0.30, -0.16, 0.20),
    ("suction", 0, True),
    ("move", 0.30, -0.16, 0.30),
    ("move", 0.30, 0.08, 0.30),
    ("move", 0.30, 0.08, 0.10),
    ("suction", 0, False),
    ("move", 0.30, 0.08, 0.30),
]
STEP4 = [
    ("move", 0.30, -0.16, 0.25),
    ("move", 0.30, -0.16, 0.15),
    ("suction", 0, True),
    ("move", 0.30, -0.16, 0.25),
    ("move", 0.30, -0.08, 0.25),
    ("move", 0.30, -0.08, 0.15),
    ("suction", 0, False),
    ("move", 0.30, -0.08, 0.25),
]


def make(tmp_path, standin, operator="sim"):
    task, cell = load_task(EXPERIMENT), read_cell_file(UR3E)
    settings = Settings(
        EXPERIMENT,
        sha256_of(EXPERIMENT),
        cell=str(UR3E),
        robot="ur",
        operator=operator,
        speed=100.0,
    )
    robot = ROBOTS.get("ur").create(
        RobotOptions(speed=100.0, host=standin.host, layout=cell.layout)
    )
    executive = Executive(task, cell, settings, robot, EventLog(tmp_path / "run.jsonl"))
    executive.begin(schedule_for(task, "astar", "paper", "trial1", cell, 1))
    return executive


def run(coroutine, timeout=60):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


def test_whole_experiment_run_with_the_ur_driver(tmp_path):
    async def main():
        standin = await StandIn(play_seconds=0.1).start()
        executive = make(tmp_path, standin)
        try:
            status = await executive.run()
            return status, executive.snapshot(), standin.programs
        finally:
            await executive.close()
            await standin.stop()

    status, view, programs = run(main())
    assert status == "completed" and (view["B"], view["P"]) == GOAL
    assert [p.splitlines()[0] for p in programs] == ["def bwplan_step_2():", "def bwplan_step_4():"]
    assert events(programs[0]) == STEP2 and events(programs[1]) == STEP4


def test_protective_stop_pauses_the_run_with_the_reason_then_a_person_finishes_it(tmp_path):
    async def main():
        standin = await StandIn(play_seconds=0.3).start()
        standin.protective_stop_on = 1
        executive = make(tmp_path, standin)
        running = asyncio.create_task(executive.run())
        try:
            while executive.status != "paused":
                await asyncio.sleep(0.02)
            paused = executive.snapshot()
            standin.clear()
            await executive.done(
                2, executive.schedule.version, by="operator"
            )  # the person put b9 on b6 by hand
            status = await asyncio.wait_for(running, 30)
            return paused, status, executive.snapshot(), standin.programs
        finally:
            await executive.close()
            running.cancel()
            await standin.stop()

    paused, status, view, programs = run(main())
    assert "protective stop during step 2" in paused["reason"]
    assert [s["status"] for s in paused["steps"]] == ["done", "failed", "waiting", "waiting"]
    assert status == "completed" and (view["B"], view["P"]) == GOAL
    assert len(programs) == 2 and events(programs[1]) == STEP4
    log = [json.loads(line) for line in (tmp_path / "run.jsonl").read_text().splitlines()]
    failed = [e for e in log if e["event"] == "failed"]
    assert (
        len(failed) == 1
        and failed[0]["retry"] is False
        and "protective stop" in failed[0]["reason"]
    )


@pytest.mark.slow
def test_bwplan_execute_robot_ur_robot_host(tmp_path):
    """The command line: --robot ur --robot-host, the poses from --cell's [layout]."""
    loop = asyncio.new_event_loop()
    standin = StandIn(play_seconds=0.1)
    thread = threading.Thread(target=loop.run_forever, daemon=True)
    thread.start()
    asyncio.run_coroutine_threadsafe(standin.start(), loop).result(10)
    try:
        out = subprocess.run(
            [
                sys.executable,
                "-m",
                "blockworld",
                "execute",
                EXPERIMENT,
                "--robot",
                "ur",
                "--robot-host",
                standin.host,
                "--cell",
                str(UR3E),
                "--operator",
                "sim",
                "--speed",
                "100",
                "--exit-when-done",
                "--http",
                "127.0.0.1:0",
                "--log",
                str(tmp_path / "run.jsonl"),
            ],
            capture_output=True,
            text=True,
            timeout=120,
        )
    finally:
        asyncio.run_coroutine_threadsafe(standin.stop(), loop).result(10)
        loop.call_soon_threadsafe(loop.stop)
        thread.join(10)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "completed" in out.stdout
    assert [events(p) for p in standin.programs] == [STEP2, STEP4]
    # the measured cell keeps the robot's poses, so the next run can use it as it is
    fitted = tmp_path / "fitted.toml"
    report = subprocess.run(
        [
            sys.executable,
            "-m",
            "blockworld",
            "report",
            str(tmp_path / "run.jsonl"),
            "--fit-cell",
            str(fitted),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert report.returncode == 0, report.stderr
    assert read_cell_file(fitted).layout == read_cell_file(UR3E).layout


@pytest.mark.slow
def test_bwplan_execute_robot_ur_without_a_controller_is_a_usage_error(tmp_path):
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "blockworld",
            "execute",
            EXPERIMENT,
            "--robot",
            "ur",
            "--cell",
            str(UR3E),
            "--exit-when-done",
            "--http",
            "127.0.0.1:0",
            "--log",
            str(tmp_path / "run.jsonl"),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2 and "--robot-host" in out.stderr
    assert "Traceback" not in out.stderr


@pytest.mark.slow
def test_bwplan_execute_robot_ur_unreachable_controller_is_a_one_line_error(tmp_path):
    import socket

    with socket.socket() as probe:  # a free port nobody listens on
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "blockworld",
            "execute",
            EXPERIMENT,
            "--robot",
            "ur",
            "--robot-host",
            f"127.0.0.1:{port}:{port}",
            "--cell",
            str(UR3E),
            "--exit-when-done",
            "--http",
            "127.0.0.1:0",
            "--log",
            str(tmp_path / "run.jsonl"),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2, out.stdout + out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(
        f"bwplan: error: robot 'ur': cannot connect to 127.0.0.1:{port}: "
    )
