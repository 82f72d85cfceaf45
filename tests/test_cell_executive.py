"""The cell executive in process: dispatch, the log, deviations, refusals, problems, drops."""

import asyncio
import json

import pytest

from aids.cell import EXPERIMENT
from blockworld.cell.robots.base import RobotOptions
from blockworld.cell.run.errors import BadRequest, NotActive, NotPhysical, UnknownStep
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import EventLog, read_events
from blockworld.cell.run.planning import schedule_for
from blockworld.cell.run.state import task_from
from blockworld.hrc.cellfile import default_cell_file, parse_cell_file
from blockworld.pddl.model import PlanStep
from blockworld.registry.entries import ROBOTS
from blockworld.task.load import load_task
from blockworld.task.plan import Plan, validate_task


def make(
    tmp_path, policy="trial1", operator="sim", speed=200.0, cell=None, seed=None, name="run.jsonl"
):
    task = load_task(EXPERIMENT)
    cell = cell or default_cell_file()
    settings = Settings(
        str(EXPERIMENT),
        sha256_of(EXPERIMENT),
        policy=policy,
        operator=operator,
        speed=speed,
        seed=seed,
    )
    robot = ROBOTS.get("sim").create(
        RobotOptions(speed=speed, seed=seed, drop_probability=cell.agents["robot"].drop_probability)
    )
    executive = Executive(task, cell, settings, robot, EventLog(tmp_path / name))
    executive.begin(schedule_for(task, "astar", "paper", policy, cell, 1))
    return executive


def run(coroutine, timeout=30):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


def dones(log):
    return [(e["plan_version"], e["index"]) for e in read_events(log)[0] if e["event"] == "done"]


def test_sim_run_reaches_the_goal_each_step_once_in_order(tmp_path):
    async def main():
        executive = make(tmp_path)
        status = await executive.run()
        await executive.close()
        return executive, status

    executive, status = run(main())
    assert status == "completed"
    assert executive.task.goal.satisfied_by(executive.world, executive.state)
    events = read_events(tmp_path / "run.jsonl")[0]
    kinds = [e["event"] for e in events]
    assert kinds == ["started"] + ["dispatched", "done"] * 4 + ["completed"]
    assert dones(tmp_path / "run.jsonl") == [(1, 1), (1, 2), (1, 3), (1, 4)]
    agents = [e["agent"] for e in events if e["event"] == "dispatched"]
    assert agents == ["human", "robot", "human", "robot"]  # trial1: operator places, robot stacks
    times = [e["t"] for e in events]
    assert times == sorted(times)


def test_refusals_change_nothing_and_log_nothing(tmp_path):
    async def main():
        executive = make(tmp_path, operator="screen")
        runner = asyncio.create_task(executive.run())
        while not executive.schedule.steps[0].status == "active":
            await asyncio.sleep(0.01)
        before = (
            (tmp_path / "run.jsonl").read_bytes(),
            executive.state,
            executive.snapshot()["steps"],
        )
        with pytest.raises(NotActive):
            await executive.done(2, executive.schedule.version)  # waiting, not active
        with pytest.raises(NotActive):
            await executive.done(2, executive.schedule.version)
        with pytest.raises(UnknownStep):
            await executive.done(5, executive.schedule.version)
        with pytest.raises(BadRequest):
            await executive.done("1", executive.schedule.version)
        with pytest.raises(BadRequest):
            await executive.observe([0] * 8, [0] * 5, executive.seq)  # wrong length
        with pytest.raises(BadRequest):
            await executive.observe([4, 5, 6, 7, 8, 0, 9, 0, True], [1, 2, 3, 0, 0], executive.seq)
        with pytest.raises(NotPhysical, match="stands on nothing"):
            await executive.observe([4, 5, 6, 7, 0, 0, 9, 0, 0], [1, 2, 3, 0, 0], executive.seq)
        with pytest.raises(NotPhysical, match="two supports"):
            await executive.observe([4, 5, 6, 7, 8, 0, 9, 0, 0], [1, 2, 3, 6, 0], executive.seq)
        with pytest.raises(NotPhysical, match="cycle"):
            await executive.observe([2, 1, 6, 7, 8, 0, 9, 0, 0], [4, 5, 3, 0, 0], executive.seq)
        with pytest.raises(BadRequest):
            await executive.problem(1, "", executive.schedule.version)
        with pytest.raises(NotActive):
            await executive.problem(2, "stuck", executive.schedule.version)  # not active
        after = (
            (tmp_path / "run.jsonl").read_bytes(),
            executive.state,
            executive.snapshot()["steps"],
        )
        assert after == before
        await executive.done(1, executive.schedule.version)
        with pytest.raises(NotActive):
            await executive.done(1, executive.schedule.version)  # the second press
        assert dones(tmp_path / "run.jsonl") == [(1, 1)]
        runner.cancel()
        await executive.close()

    run(main())


def test_observed_equal_state_changes_nothing_and_is_counted_not_logged(tmp_path):
    async def main():
        executive = make(tmp_path, operator="screen")
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        b, p = executive.snapshot()["B"], executive.snapshot()["P"]
        log = (tmp_path / "run.jsonl").read_bytes()
        for _ in range(50):  # a flood of them: none reaches the log
            state = await executive.observe(b, p, executive.seq)
        assert state["plan_version"] == 1 and state["active"] == [1]
        assert state["equal_observations"] == 50 and (tmp_path / "run.jsonl").read_bytes() == log
        runner.cancel()
        await executive.close()

    run(main())
    kinds = [e["event"] for e in read_events(tmp_path / "run.jsonl")[0]]
    assert kinds == ["started", "dispatched", "stopped"]


def test_deviation_block_6_on_place_5_replans_and_completes(tmp_path):
    """The operator puts block 6 on place 5 instead of place 4; the observed state says so."""

    async def main():
        executive = make(tmp_path, operator="screen", speed=500)
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        wrong_b = [4, 5, 0, 7, 8, 0, 9, 0, 0]  # b3 is free: b6 left it
        wrong_p = [1, 2, 3, 0, 6]  # b6 on place 5
        state = await executive.observe(wrong_b, wrong_p, executive.seq)
        assert state["plan_version"] == 2 and state["B"] == wrong_b and state["P"] == wrong_p
        schedule = executive.schedule
        plan = Plan(
            tuple(
                PlanStep("move", (s.action.block, s.action.source, s.action.target))
                for s in schedule.steps
            )
        )
        observed_task = task_from(executive.task, executive.world.encode(wrong_b + wrong_p))
        assert validate_task(observed_task, plan).valid
        while executive.status != "completed":
            active = [
                s for s in executive.schedule.steps if s.status == "active" and s.agent == "human"
            ]
            if active:
                await executive.done(active[0].index, executive.schedule.version)
            await asyncio.sleep(0.01)
        await runner
        await executive.close()
        return executive

    executive = run(main())
    assert executive.task.goal.satisfied_by(executive.world, executive.state)
    events = read_events(tmp_path / "run.jsonl")[0]
    kinds = [e["event"] for e in events]
    assert (
        kinds.count("deviation") == 1 and kinds.count("replanned") == 1 and kinds[-1] == "completed"
    )
    deviation = events[kinds.index("deviation")]
    assert deviation["expected"]["P"] == [1, 2, 3, 0, 0]
    assert all(v == 2 for v, _ in dones(tmp_path / "run.jsonl"))


def test_unreachable_after_deviation_fails_the_run(tmp_path, write):
    problem = write(
        "two.pddl",
        """(define (problem two) (:domain blockworld)
      (:objects b1 b2 - block p1 p2 - place)
      (:init (above p1 b1) (above p2 b2))
      (:goal (and (above p1 b1) (above b1 b2))))""",
    )

    async def main():
        task = load_task(problem)
        settings = Settings(str(problem), sha256_of(problem), policy="human", operator="screen")
        executive = Executive(
            task,
            default_cell_file(),
            settings,
            ROBOTS.get("sim").create(RobotOptions()),
            EventLog(tmp_path / "two.jsonl"),
        )
        executive.begin(schedule_for(task, "astar", "paper", "human", default_cell_file(), 1))
        runner = asyncio.create_task(executive.run())
        await asyncio.sleep(0.05)
        # b1 on p2, b2 on p1: with two places the goal's component is never reached again
        state = await executive.observe([0, 0], [2, 1], executive.seq)
        assert state["status"] == "failed" and "unreachable" in state["reason"]
        assert await runner == "failed"
        with pytest.raises(NotActive):
            await executive.done(1, executive.schedule.version)
        await executive.close()

    run(main())


def test_problem_hands_the_step_to_the_robot(tmp_path):
    async def main():
        executive = make(tmp_path, operator="screen", speed=500)
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        state = await executive.problem(1, "cannot reach place 4", executive.schedule.version)
        assert state["steps"][0]["agent"] == "robot"
        assert state["steps"][0]["text"].startswith("Robot, move the green block 6")
        while executive.status != "completed":
            active = [
                s for s in executive.schedule.steps if s.status == "active" and s.agent == "human"
            ]
            if active:
                await executive.done(active[0].index, executive.schedule.version)
            await asyncio.sleep(0.01)
        await runner
        await executive.close()

    run(main())
    events = read_events(tmp_path / "run.jsonl")[0]
    first = [e for e in events if e.get("index") == 1]
    assert [e["event"] for e in first] == ["dispatched", "problem", "dispatched", "done"]
    assert first[-1]["by"] == "robot"


def test_problem_pauses_when_the_robot_cannot_take_it(tmp_path):
    cell = parse_cell_file(
        "[human]\nplace = 10.5\nstack = 16.3\n[robot]\nplace = 3.2\nstack = 3.0\n"
        "cannot_handle = ['b6']\n",
        "test.toml",
    )

    async def main():
        executive = make(tmp_path, operator="screen", speed=500, cell=cell)
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        state = await executive.problem(1, "the block is stuck", executive.schedule.version)
        assert state["status"] == "paused" and "cannot handle b6" in state["reason"]
        assert state["active"] == [1]
        state = await executive.done(
            1, executive.schedule.version
        )  # someone did it after all: the run goes on
        assert state["status"] == "running"
        runner.cancel()
        await executive.close()

    run(main())


def test_drops_are_logged_and_retried(tmp_path):
    cell = parse_cell_file(
        "[human]\nplace = 10.5\nstack = 16.3\n[robot]\nplace = 3.2\nstack = 3.0\n"
        "drop_probability = 0.5\ndrop_penalty = 2.0\n",
        "drops.toml",
    )

    async def main():
        executive = make(tmp_path, speed=1000, cell=cell, seed=3)
        status = await executive.run()
        await executive.close()
        return status

    assert run(main()) == "completed"
    events = read_events(tmp_path / "run.jsonl")[0]
    failed = [e for e in events if e["event"] == "failed"]
    assert failed and all(e["retry"] for e in failed)
    assert sorted(dones(tmp_path / "run.jsonl")) == [(1, 1), (1, 2), (1, 3), (1, 4)]


def test_subscribers_see_every_change(tmp_path):
    async def main():
        executive = make(tmp_path)
        seen = []

        async def listen():
            async for item in executive.subscribe():
                seen.append(item["event"]["event"] if item["event"] else "now")

        listener = asyncio.create_task(listen())
        await asyncio.sleep(0)
        await executive.run()
        await executive.close()
        await asyncio.wait_for(listener, 5)
        return seen

    seen = run(main())
    assert seen == ["now"] + ["dispatched", "done"] * 4 + ["completed"]


def test_torn_last_line_is_ignored_with_a_warning_and_resume_goes_on(tmp_path):
    async def first():
        executive = make(tmp_path, operator="screen")
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        await executive.done(1, executive.schedule.version)
        runner.cancel()
        executive.log.close()  # as if killed: no `stopped` event

    run(first())
    log = tmp_path / "run.jsonl"
    with open(log, "ab") as f:
        f.write(b'{"event":"done","t":3.0,"plan_ver')
    events, warnings, good = read_events(log)
    assert len(warnings) == 1 and "torn last line" in warnings[0]
    assert [e["event"] for e in events][-1] == "dispatched"

    async def resume():
        task = load_task(EXPERIMENT)
        settings = Settings(str(EXPERIMENT), sha256_of(EXPERIMENT), operator="sim", speed=500)
        executive = Executive(
            task,
            default_cell_file(),
            settings,
            ROBOTS.get("sim").create(RobotOptions(speed=500)),
            EventLog(log, resume_at=good),
        )
        executive.replay(events)
        assert executive.schedule.steps[0].status == "done"
        status = await executive.run()
        await executive.close()
        return status

    assert run(resume()) == "completed"
    assert dones(log) == [(1, 1), (1, 2), (1, 3), (1, 4)]
    for line in log.read_text().splitlines():
        json.loads(line)  # the torn line is gone: one event a line


def test_a_log_is_never_overwritten(tmp_path):
    (tmp_path / "run.jsonl").write_text("precious\n")
    from blockworld.errors import InputError

    with pytest.raises(InputError, match="exists"):
        EventLog(tmp_path / "run.jsonl")
    assert (tmp_path / "run.jsonl").read_text() == "precious\n"


def test_robot_moves_carry_the_geometry(tmp_path):
    from blockworld.cell.run.schedule import robot_move

    executive = make(tmp_path)
    world, state = executive.world, executive.state
    step = executive.schedule.steps[1]  # MOVE(b9, b7, b6) after step 1
    state = world.apply(state, executive.schedule.steps[0].action.move)
    move = robot_move(world, state, step, 3.0)
    assert (move.block, move.pick_place, move.pick_level, move.drop_place, move.drop_level) == (
        "b9",
        "p1",
        3,
        "p4",
        1,
    )
    executive.log.close()


def test_report_tells_the_deviation_and_the_replan(tmp_path):
    from blockworld.cell.run.report import analyse, report_lines

    async def main():
        executive = make(tmp_path, speed=500)
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        await executive.observe([4, 5, 0, 7, 8, 0, 9, 0, 0], [1, 2, 3, 0, 6], executive.seq)
        await runner
        await executive.close()

    run(main())
    report = analyse(*read_events(tmp_path / "run.jsonl")[:2])
    lines = "\n".join(report_lines(report))
    assert report.status == "completed" and len(report.deviations) == 1 and len(report.replans) == 1
    assert (
        "deviation at" in lines
        and "expected B=[4, 5, 6, 7, 8, 0, 9, 0, 0] P=[1, 2, 3, 0, 0]" in lines
    )
    assert "replanned at" in lines and "plan version 2" in lines
    assert "  v1     1  human     10.5         -" in lines  # dispatched, then replaced
    assert "  v1     2" not in lines  # replaced before it started
    assert all(f"  v2     {i}" in lines for i in range(1, 5))


class StopsOnce:
    """A driver whose first move ends in a protective stop (not retried), then works."""

    def __init__(self):
        self.calls = 0

    async def start(self):
        return None

    async def perform(self, move):
        from blockworld.cell.robots.base import Done, Failed

        self.calls += 1
        await asyncio.sleep(0.001)
        return Failed("protective stop", retry=False) if self.calls == 1 else Done(0.001)

    async def stop(self):
        return None


def test_a_robot_stop_pauses_until_a_person_finishes_the_step(tmp_path):
    async def main():
        task = load_task(EXPERIMENT)
        settings = Settings(
            str(EXPERIMENT), sha256_of(EXPERIMENT), policy="robot", operator="screen", speed=500
        )
        executive = Executive(
            task, default_cell_file(), settings, StopsOnce(), EventLog(tmp_path / "r.jsonl")
        )
        executive.begin(schedule_for(task, "astar", "paper", "robot", default_cell_file(), 1))
        runner = asyncio.create_task(executive.run())
        while executive.status != "paused":
            await asyncio.sleep(0.01)
        state = executive.snapshot()
        assert state["reason"] == "protective stop" and state["steps"][0]["status"] == "failed"
        assert state["active"] == [1]
        await executive.done(1, executive.schedule.version)  # the operator put the block in place
        assert await runner == "completed"
        await executive.close()

    run(main())
    kinds = [(e["event"], e.get("index")) for e in read_events(tmp_path / "r.jsonl")[0]]
    assert ("failed", 1) in kinds and kinds.count(("done", 1)) == 1
