"""Log first, really: a change whose write fails (a full disk, an I/O error, a file size
limit, a log at its size limit) is not applied: 503 with the reason, the run paused and the
screens told; the run goes on by itself once a write succeeds (a `recovered` event records
the gap); a robot's finished move is kept until the log takes it."""

import asyncio
import resource
import threading

import pytest
from test_cell_log_writes import FullDisk
from test_cell_stale import INITIAL, STEP_1, listening, twin_executive

from aids.cell import EXPERIMENT, Cell, events
from aids.doors import StillRobot, stable
from blockworld.cell.robots.base import RobotOptions
from blockworld.cell.run import log as log_module
from blockworld.cell.run.errors import LogUnavailable
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import read_events
from blockworld.cell.run.planning import schedule_for
from blockworld.cell.run.report import analyse, report_lines
from blockworld.hrc.cellfile import default_cell_file
from blockworld.registry.entries import ROBOTS
from blockworld.task.load import load_task


def run(coroutine, timeout=60):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


def executive_on(log, operator="screen", policy="trial1", robot=None, speed=1000.0):
    task = load_task(str(EXPERIMENT))
    cell = default_cell_file()
    settings = Settings(
        str(EXPERIMENT), sha256_of(EXPERIMENT), operator=operator, policy=policy, speed=speed
    )
    robot = robot or ROBOTS.get("sim").create(RobotOptions(speed=speed))
    executive = Executive(task, cell, settings, robot, log)
    executive.begin(schedule_for(task, "astar", "paper", policy, cell, 1))
    return executive


async def until(check, timeout=20.0):
    loop = asyncio.get_running_loop()
    deadline = loop.time() + timeout
    while not check():
        assert loop.time() < deadline, "never happened"
        await asyncio.sleep(0.01)


def test_a_change_whose_write_fails_is_not_applied_and_the_run_goes_on_by_itself(tmp_path):
    path = tmp_path / "run.jsonl"
    log = FullDisk(path)

    async def main():
        executive = executive_on(log, robot=StillRobot())
        runner = asyncio.create_task(executive.run())
        await until(lambda: executive.schedule.steps[0].status == "active")
        heard, listener = await listening(executive)
        before, size = stable(executive.snapshot()), path.stat().st_size
        log.failing = True
        with pytest.raises(LogUnavailable, match="No space left on device") as refused:
            await executive.done(1, 1)
        assert refused.value.status == 503
        view = executive.snapshot()
        assert view["status"] == "paused" and "No space left" in view["reason"]
        assert {k: v for k, v in view.items() if k not in ("status", "reason", "elapsed")} == {
            k: v for k, v in before.items() if k not in ("status", "reason")
        }  # not applied: step 1 still active, the state as it was
        assert path.stat().st_size == size  # the torn half line was cut off again
        await until(lambda: heard and heard[-1]["state"]["status"] == "paused")  # screens told
        assert heard[-1]["event"] is None
        log.failing = False  # space again: the run goes on by itself
        await until(lambda: executive.snapshot()["status"] == "running")
        state = await executive.done(1, 1)
        assert state["steps"][0]["status"] == "done"
        listener.cancel()
        runner.cancel()
        await executive.close()

    run(main())
    logged, warnings, _ = read_events(path)  # one event a line, audited
    kinds = [e["event"] for e in logged]
    assert kinds[:3] == ["started", "dispatched", "recovered"] and "done" in kinds
    assert not warnings
    recovered = logged[2]
    assert "No space left" in recovered["reason"] and recovered["since"] <= recovered["t"]
    assert any(line.startswith("held from") for line in report_lines(analyse(logged)))


def test_a_robots_finished_move_is_kept_until_the_log_takes_it(tmp_path):
    path = tmp_path / "run.jsonl"
    log = FullDisk(path)
    release = threading.Event()

    class OneMove(StillRobot):
        atomic = True

        async def perform(self, move):
            await asyncio.to_thread(release.wait, 20)
            from blockworld.cell.robots.base import Done

            return Done(0.01)

    async def main():
        executive = executive_on(log, policy="robot", robot=OneMove())
        runner = asyncio.create_task(executive.run())
        await until(lambda: executive.schedule.steps[0].status == "active")
        log.failing = True
        release.set()  # the robot finishes its move while the disk is full
        await until(lambda: executive.held is not None)
        assert executive.schedule.steps[0].status == "active"  # not applied
        await asyncio.sleep(0.3)
        assert executive.schedule.steps[0].status == "active"
        log.failing = False
        status = await asyncio.wait_for(runner, 30)
        await executive.close()
        return status

    assert run(main()) == "completed"
    dones = [(e["index"], e["by"]) for e in read_events(path)[0] if e["event"] == "done"]
    assert dones == [(1, "robot"), (2, "robot"), (3, "robot"), (4, "robot")]  # each once


def test_the_writer_stops_before_the_reader_limit_and_keeps_room_to_close(tmp_path, monkeypatch):
    monkeypatch.setattr(log_module, "MAX_LOG_BYTES", 24_000)
    monkeypatch.setattr(log_module, "HEADROOM", 4_000)
    path = tmp_path / "run.jsonl"

    async def main():
        executive = twin_executive(path, "human")
        runner = asyncio.create_task(executive.run())
        await until(lambda: executive.schedule.steps[0].status == "active")
        toggles = 0
        with pytest.raises(LogUnavailable, match="the log is full"):
            for toggles in range(1000):  # placed, taken back, placed, ...: each one logged
                await executive.placed(*(STEP_1 if toggles % 2 == 0 else INITIAL), 1, executive.seq)
        view = executive.snapshot()
        assert view["status"] == "paused" and "the log is full" in view["reason"]
        assert path.stat().st_size <= 24_000 - 4_000
        runner.cancel()
        await executive.close()  # `stopped` still fits: the room kept for closing
        return toggles

    assert run(main()) > 10
    logged = read_events(path)[0]  # the reader takes it: the same limit
    assert logged[-1]["event"] == "stopped" and path.stat().st_size <= 24_000


@pytest.mark.slow
def test_a_file_size_limit_mid_run_is_503_then_the_run_goes_on(tmp_path):
    """The disk fills (here: the process's file size limit drops to the log's size) while the
    operator's step is active: Done is 503, nothing applied, the run paused; the limit lifts
    and the run goes on by itself, then Done counts."""
    log = tmp_path / "run.jsonl"
    cell = Cell(EXPERIMENT, "--log", log, cwd=tmp_path)
    try:
        state = cell.wait_state(lambda s: s["active"] == [1])
        size = log.stat().st_size
        limits = resource.prlimit(cell.proc.pid, resource.RLIMIT_FSIZE)
        resource.prlimit(cell.proc.pid, resource.RLIMIT_FSIZE, (size, limits[1]))
        status, body = cell.request("POST", "/api/steps/1/done", {"plan_version": 1})
        assert status == 503 and "File too large" in body["error"], body
        paused = cell.state()
        assert paused["status"] == "paused" and "the log cannot be written" in paused["reason"]
        assert paused["steps"] == state["steps"] and log.stat().st_size == size
        resource.prlimit(cell.proc.pid, resource.RLIMIT_FSIZE, limits)
        cell.wait_state(lambda s: s["status"] == "running")
        status, body = cell.request("POST", "/api/steps/1/done", {"plan_version": 1})
        assert status == 200 and body["steps"][0]["status"] == "done"
    finally:
        cell.stop()
    kinds = [e["event"] for e in events(log)]
    assert "recovered" in kinds and kinds.count("done") >= 1
