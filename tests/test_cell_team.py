"""The cell run for a team of any size: every agent dispatched, a step refused or taken while
the plan runs (the executive, the HTTP doors, the log and --resume), older logs unchanged."""

import asyncio
import json
import os
import signal
import threading
from pathlib import Path

import pytest
from test_cell_log_writes import FullDisk

from aids.cell import ROOT, Cell, events, run_bwplan
from aids.doors import TOKEN, StillRobot, asgi, stable
from blockworld.cell.doors.http import make_app
from blockworld.cell.robots.base import RobotOptions
from blockworld.cell.run.errors import LogUnavailable, NotActive
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import EventLog, read_events
from blockworld.cell.run.planning import schedule_for
from blockworld.hrc.report import load_cell
from blockworld.registry.entries import ROBOTS
from blockworld.task.load import load_task

LARGER = ROOT / "problems" / "larger.pddl"
TEAM = ROOT / "cells" / "team.toml"
LEGACY_LOG = Path(__file__).parent / "logs" / "legacy-experiment.jsonl"
AUTH = {"authorization": f"Bearer {TOKEN}", "content-type": "application/json"}
# Only anna may move b1 (ben and the robots cannot handle it); left cannot reach p4.
SOLO = """
[agents.anna]
kind = "human"
place = 10.5
stack = 16.3

[agents.ben]
kind = "human"
place = 12.0
stack = 18.0
cannot_handle = ["b1"]

[agents.left]
kind = "robot"
driver = "sim"
place = 3.2
stack = 3.0
cannot_handle = ["b1"]
cannot_reach = ["p4"]

[agents.right]
kind = "robot"
driver = "sim"
base = [0.0, 0.40, 0.0, 3.1416]
place = 4.0
stack = 3.8
cannot_handle = ["b1"]
"""


def run(coroutine, timeout=60):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


def make_team(
    tmp_path, policy, cell=TEAM, operator="screen", speed=200.0, robot=None, log_class=EventLog
):
    """An executive for larger.pddl with a team cell: a sim driver per robot (or `robot()`)."""
    task, team = load_task(LARGER), load_cell(str(cell))
    settings = Settings(
        str(LARGER),
        sha256_of(LARGER),
        policy=policy,
        cell=str(cell),
        operator=operator,
        speed=speed,
    )
    robots = {
        name: robot() if robot else ROBOTS.get("sim").create(RobotOptions(speed=speed))
        for name in team.robots
    }
    executive = Executive(task, team, settings, robots, log_class(tmp_path / "run.jsonl"))
    executive.begin(schedule_for(task, "astar", "paper", policy, team, 1))
    return executive


def check_run(log: Path) -> list[dict]:
    """From the log alone: no agent ever holds two active steps, no two active steps touch
    a common S(x) entry, every step of the last plan is done and the final state is the
    goal. The events."""
    logged = read_events(log)[0]
    started = logged[0]
    task = load_task(LARGER)
    world, _, goal = task.vectors()
    state = world.encode(started["B"] + started["P"])
    schedule = {s["index"]: s for s in started["schedule"]["steps"]}
    active: dict[int, str] = {}  # step index -> its agent
    for e in logged:
        kind = e["event"]
        if kind == "dispatched":
            assert e["agent"] not in active.values(), (e, active)
            touched = {schedule[e["index"]][k] for k in ("block", "from", "to")}
            for other in active:
                assert not touched & {schedule[other][k] for k in ("block", "from", "to")}, e
            active[e["index"]] = e["agent"]
        elif kind == "done":
            del active[e["index"]]
            step = schedule[e["index"]]
            state = world.apply(state, tuple(world.index(step[k]) for k in ("block", "from", "to")))
        elif kind in ("refused", "interrupted") and e["index"] in active:
            del active[e["index"]]
    assert logged[-1]["event"] == "completed"
    assert goal.satisfied_by(world, state)
    return logged


@pytest.mark.slow
@pytest.mark.parametrize("policy", ["makespan", "alternate"])
def test_a_team_of_four_runs_larger_to_the_goal_one_step_per_agent(tmp_path, policy):
    log = tmp_path / "run.jsonl"
    out = run_bwplan(
        "execute",
        LARGER,
        "--cell",
        TEAM,
        "--policy",
        policy,
        "--operator",
        "sim",
        "--speed",
        "100",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        "--log",
        log,
    )
    assert out.returncode == 0, out.stderr
    logged = check_run(log)
    lines = out.stdout.splitlines()
    screen = next(line for line in lines if line.startswith("operator screen: "))
    base, token = screen.split(": ", 1)[1].split("/?token=")
    assert f"operator anna: {base}/?agent=anna&token={token}" in lines
    assert f"operator ben: {base}/?agent=ben&token={token}" in lines
    dispatched = {e["agent"] for e in logged if e["event"] == "dispatched"}
    # makespan: the robots are quicker than the operators; alternate: every agent in turn
    assert dispatched == (
        {"left", "right"} if policy == "makespan" else set(load_cell(str(TEAM)).agents)
    )
    assert logged[0]["team"] == {"anna": "human", "ben": "human", "left": "robot", "right": "robot"}


def test_the_snapshot_names_the_team_and_each_steps_role_and_able_agents(tmp_path):
    (tmp_path / "solo.toml").write_text(SOLO)

    async def main():
        executive = make_team(tmp_path, "makespan", tmp_path / "solo.toml", robot=StillRobot)
        runner = asyncio.create_task(executive.run())
        while not any(s.status == "active" for s in executive.schedule.steps):
            await asyncio.sleep(0.01)
        view = executive.snapshot()
        runner.cancel()
        await executive.close()
        return view

    view = run(main())
    assert view["allocation_version"] == 1
    assert [(a["name"], a["role"], a["label"], a["driver"], a["base"]) for a in view["agents"]] == [
        ("anna", "human", "Anna", None, None),
        ("ben", "human", "Ben", None, None),
        ("left", "robot", "Left", "sim", None),
        ("right", "robot", "Right", "sim", [0.0, 0.4, 0.0, 3.1416]),
    ]
    steps = {s["index"]: s for s in view["steps"]}
    for agent in view["agents"]:
        mine = [s["index"] for s in view["steps"] if s["agent"] == agent["name"]]
        busy = [i for i in mine if steps[i]["status"] == "active"]
        assert agent["now"] == (busy[0] if busy else None)
        assert agent["next"] == [i for i in mine if steps[i]["status"] == "waiting"][:3]
    for step in view["steps"]:
        assert step["role"] == ("human" if step["agent"] in ("anna", "ben") else "robot")
        # b5..b8 go from the tower on p2 to p4, out of left's reach; b1 only anna handles
        assert step["able"] == {
            "b1": ["anna"],
            "b2": ["anna", "ben", "left", "right"],
            "b3": ["anna", "ben", "left", "right"],
            "b4": ["anna", "ben", "left", "right"],
        }.get(step["block"], ["anna", "ben", "right"])


@pytest.mark.parametrize("policy", ["makespan", "alternate"])
def test_a_refusal_storm_the_run_completes_without_the_refuser(tmp_path, policy):
    """Ben, the quickest agent, refuses every step as soon as one is his (waiting or under
    way); the others do the run: every refusal is logged, Ben ends with no step, and the log
    replays to the same state, the refusals remembered."""
    cell = tmp_path / "quick-ben.toml"
    cell.write_text(
        TEAM.read_text().replace("place = 12.0\nstack = 18.0", "place = 1.0\nstack = 1.0")
    )
    assert "place = 1.0" in cell.read_text()

    async def main():
        executive = make_team(tmp_path, policy, cell)
        refusals = []

        async def people():
            while executive.status not in ("completed", "failed"):
                for step in executive.schedule.steps:
                    if step.agent == "ben" and step.status in ("waiting", "active"):
                        await executive.refuse(
                            step.index,
                            executive.schedule.version,
                            executive.allocation_version,
                            "ben",
                        )
                        refusals.append(step.index)
                    elif step.role == "human" and step.status == "active":
                        with pytest.raises(NotActive, match=f"is {step.agent}'s, not ben's"):
                            await executive.done(
                                step.index, executive.schedule.version, agent="ben"
                            )
                        await executive.done(
                            step.index, executive.schedule.version, agent=step.agent
                        )
                await asyncio.sleep(0.005)

        helper = asyncio.create_task(people())
        status = await executive.run()
        helper.cancel()
        view = executive.snapshot()
        await executive.close()
        return status, view, refusals

    status, view, refusals = run(main())
    assert status == "completed"
    logged = check_run(tmp_path / "run.jsonl")
    refused = [e for e in logged if e["event"] == "refused"]
    assert [e["index"] for e in refused] == refusals and refusals
    assert all(e["agent"] == "ben" and e["to"] != "ben" for e in refused)
    assert [e["allocation_version"] for e in refused] == list(range(2, len(refused) + 2))
    assert view["allocation_version"] == len(refused) + 1
    assert not [s for s in view["steps"] if s["agent"] == "ben"]
    doers, by = set(), {}  # who did each step: its agent when last dispatched
    for e in logged:
        if e["event"] == "dispatched":
            by[e["index"]] = e["agent"]
        elif e["event"] == "done":
            doers.add(by[e["index"]])
    assert "ben" not in doers and doers
    for e in refused:  # each allocation names every step
        assert len(e["allocation"]) == len(view["steps"])
    last = refused[-1]["allocation"]
    assert [[s["agent"], s["planned_start"], s["planned_end"]] for s in view["steps"]] == last

    async def replayed():
        task, team = load_task(LARGER), load_cell(str(cell))
        settings = Settings(str(LARGER), sha256_of(LARGER), policy=policy, cell=str(cell))
        robots = {name: StillRobot() for name in team.robots}
        log, logged_again, _ = EventLog.resume(tmp_path / "run.jsonl")
        executive = Executive(task, team, settings, robots, log)
        executive.replay(logged_again)
        state = executive.snapshot(), sorted(executive._refused)
        await executive.close()
        return state

    again, remembered = run(replayed())
    keys = ("index", "agent", "role", "status", "planned_start", "planned_end", "text")
    assert [{k: s[k] for k in keys} for s in again["steps"]] == [
        {k: s[k] for k in keys} for s in view["steps"]
    ]
    assert again["allocation_version"] == view["allocation_version"]
    assert remembered == sorted((e["index"], "ben") for e in refused)


def test_a_refused_step_never_goes_back_to_the_refuser_unless_taken(tmp_path):
    async def main():
        executive = make_team(tmp_path, "makespan", robot=StillRobot)
        runner = asyncio.create_task(executive.run())
        while not any(s.status == "active" for s in executive.schedule.steps):
            await asyncio.sleep(0.01)
        step = next(s for s in executive.schedule.steps if s.status == "waiting")
        first = step.agent
        await executive.refuse(step.index, 1, 1)
        assert step.agent != first
        other = next(s for s in executive.schedule.steps if s.status == "waiting" and s is not step)
        await executive.refuse(other.index, 1, 2)  # a second re-allocation keeps it from them
        assert step.agent != first and (step.index, first) in executive._refused
        await executive.take(step.index, first, 1, 3)  # taking it back is their choice
        assert step.agent == first and (step.index, first) not in executive._refused
        await executive.refuse(other.index, 1, 4)
        assert step.agent == first  # a take is kept at later re-allocations
        runner.cancel()
        await executive.close()

    run(main())


def test_a_refusal_the_log_does_not_take_is_not_applied(tmp_path):
    """Log first: the re-allocation is undone (agents, times, allocation_version, the
    remembered refusal) when its write fails; the same refusal succeeds once it can."""

    async def main():
        executive = make_team(tmp_path, "alternate", robot=StillRobot, log_class=FullDisk)
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        before = stable(executive.snapshot())
        executive.log.failing = True
        with pytest.raises(LogUnavailable):
            await executive.refuse(1, 1, 1, "anna")  # anna's step under way
        after = stable(executive.snapshot())
        assert {k: v for k, v in after.items() if k not in ("status", "reason")} == {
            k: v for k, v in before.items() if k not in ("status", "reason")
        }
        assert not executive._refused and executive.schedule.assignment.status != "reallocated"
        executive.log.failing = False
        view = await executive.refuse(1, 1, 1, "anna")
        runner.cancel()
        await executive.close()
        return view

    view = run(main())
    assert view["allocation_version"] == 2 and view["steps"][0]["agent"] != "anna"
    assert view["steps"][0]["status"] in ("waiting", "active")


@pytest.fixture
def door(tmp_path):
    """The HTTP app of a run of larger.pddl with the SOLO cell (policy makespan), robots that
    never finish a move: the run moves only by the requests."""
    (tmp_path / "solo.toml").write_text(SOLO)
    loop = asyncio.new_event_loop()
    executive = make_team(tmp_path, "makespan", tmp_path / "solo.toml", robot=StillRobot)
    runner = loop.create_task(executive.run())
    loop.run_until_complete(asyncio.sleep(0.05))
    app = make_app(executive, TOKEN)

    def post(path, body, headers=AUTH):
        status, _, answer = loop.run_until_complete(
            asyncio.wait_for(
                asgi(app, "POST", path, headers, json.dumps(body).encode()),
                30,
            )
        )
        return status, json.loads(answer)

    yield executive, post, tmp_path / "run.jsonl"
    runner.cancel()
    loop.run_until_complete(executive.close())
    loop.close()


def test_http_refuse_and_take_answer_the_new_allocation(door):
    executive, post, log = door
    waiting = next(
        s for s in executive.schedule.steps if s.status == "waiting" and s.agent == "left"
    )
    status, view = post(
        f"/api/steps/{waiting.index}/refuse",
        {"plan_version": 1, "allocation_version": 1, "agent": "left"},
    )
    assert status == 200, view
    assert (view["plan_version"], view["allocation_version"]) == (1, 2)
    given = view["steps"][waiting.index - 1]
    assert given["agent"] != "left" and given["agent"] in given["able"]
    status, stale = post(
        f"/api/steps/{waiting.index}/refuse",
        {"plan_version": 1, "allocation_version": 1},
    )
    assert status == 409 and stale["error"].startswith("stale: made for allocation 1")
    status, view = post(
        f"/api/steps/{waiting.index}/take",
        {"agent": "left", "plan_version": 1, "allocation_version": 2},
    )
    assert status == 200, view
    assert (view["plan_version"], view["allocation_version"]) == (1, 3)
    assert view["steps"][waiting.index - 1]["agent"] == "left"
    kinds = [(e["event"], e["index"]) for e in read_events(log)[0] if "allocation" in e]
    assert kinds == [("refused", waiting.index), ("taken", waiting.index)]


def test_http_refuse_and_take_refused_with_the_reason_changing_nothing(door):
    executive, post, log = door
    steps = executive.schedule.steps
    only_anna = next(s for s in steps if s.action.block == "b1")
    active_robot = next(s for s in steps if s.status == "active" and s.role == "robot")
    on_p4 = next(
        s for s in steps if s.status == "waiting" and s.agent == "right" and "left" not in s.able
    )
    lefts = next(s for s in steps if s.status == "waiting" and s.agent == "left")
    versions = {"plan_version": 1, "allocation_version": 1}
    before = log.read_bytes(), executive.snapshot()["steps"]
    cases = [
        (
            f"/api/steps/{only_anna.index}/refuse",
            versions,
            409,
            "no other agent may move b1: Ben cannot handle b1; Left cannot handle b1; "
            "Right cannot handle b1",
        ),
        (
            f"/api/steps/{only_anna.index}/take",
            {"agent": "ben", **versions},
            409,
            f"ben cannot take step {only_anna.index}: Ben cannot handle b1",
        ),
        (
            f"/api/steps/{on_p4.index}/take",
            {"agent": "left", **versions},
            409,
            f"left cannot take step {on_p4.index}: Left cannot reach p4",
        ),
        (
            f"/api/steps/{active_robot.index}/take",
            {"agent": "anna", **versions},
            409,
            f"step {active_robot.index} already started ({active_robot.agent})",
        ),
        (
            f"/api/steps/{active_robot.index}/refuse",
            versions,
            409,
            f"step {active_robot.index} already started ({active_robot.agent})",
        ),
        (
            f"/api/steps/{lefts.index}/take",
            {"agent": "left", **versions},
            409,
            f"step {lefts.index} is already left's",
        ),
        (
            f"/api/steps/{lefts.index}/refuse",
            {"agent": "anna", **versions},
            409,
            f"step {lefts.index} is left's, not anna's",
        ),
        (f"/api/steps/{lefts.index}/refuse", {}, 428, "plan_version: a refusal names no"),
        (
            f"/api/steps/{lefts.index}/refuse",
            {"plan_version": 1},
            428,
            "allocation_version: a refusal names no",
        ),
        (f"/api/steps/{lefts.index}/take", {"agent": "anna"}, 428, "plan_version: a take"),
        (
            f"/api/steps/{lefts.index}/take",
            {"agent": "zed", **versions},
            400,
            "agent must name an agent of the cell (anna, ben, left, right), got 'zed'",
        ),
        (f"/api/steps/{lefts.index}/take", {"agent": "1x", **versions}, 400, "agent must be"),
        (f"/api/steps/{lefts.index}/take", {"agent": 3, **versions}, 400, "agent must be"),
        (f"/api/steps/{lefts.index}/take", versions, 400, 'agent: give the "agent"'),
        (
            f"/api/steps/{lefts.index}/refuse",
            {"plan_version": 1, "allocation_version": 2},
            400,
            "allocation_version 2: no such allocation yet",
        ),
        (
            f"/api/steps/{lefts.index}/refuse",
            {"plan_version": 1, "allocation_version": "1"},
            400,
            "allocation_version must be a whole number",
        ),
        ("/api/steps/99/refuse", versions, 404, "plan version 1 has no step 99"),
        (
            f"/api/steps/{lefts.index}/done",
            {"plan_version": 1, "agent": "nobody"},
            400,
            "agent must name an agent of the cell",
        ),
    ]
    for path, body, status, error in cases:
        got, answer = post(path, body)
        assert (got, answer["error"][: len(error)]) == (status, error), (path, body, answer)
    for path in (f"/api/steps/{lefts.index}/refuse", f"/api/steps/{lefts.index}/take"):
        got, answer = post(
            path, {"agent": "left", **versions}, {"content-type": "application/json"}
        )
        assert got == 401, answer
    assert (log.read_bytes(), executive.snapshot()["steps"]) == before


def test_http_done_names_the_steps_agent(tmp_path):
    async def main():
        executive = make_team(tmp_path, "alternate", robot=StillRobot)
        runner = asyncio.create_task(executive.run())
        while executive.schedule.steps[0].status != "active":
            await asyncio.sleep(0.01)
        app = make_app(executive, TOKEN)

        async def done(agent):
            body = json.dumps({"plan_version": 1, "agent": agent}).encode()
            status, _, answer = await asgi(app, "POST", "/api/steps/1/done", AUTH, body)
            return status, json.loads(answer)

        wrong, right = await done("ben"), await done("anna")
        runner.cancel()
        await executive.close()
        return wrong, right

    (wrong, error), (right, view) = run(main())
    assert (wrong, error) == (409, {"error": "step 1 is anna's, not ben's"})
    assert right == 200 and view["steps"][0]["status"] == "done"


@pytest.mark.slow
def test_resume_after_kill_9_during_refusals_replays_them_and_completes(tmp_path):
    """A real run: refusals sent one after another while both robots move; the process is
    killed (SIGKILL) with refusals in flight; --resume replays the log (no solver) and the
    run completes with simulated operators."""
    log = tmp_path / "run.jsonl"
    cell = Cell(
        LARGER,
        "--cell",
        TEAM,
        "--policy",
        "makespan",
        "--operator",
        "screen",
        "--speed",
        "0.5",
        "--log",
        log,
    )
    answers: list[tuple[int, dict]] = []
    first = threading.Event()

    def refuse_all():
        try:
            for _ in range(6):
                state = cell.state()
                waiting = [s for s in state["steps"] if s["status"] == "waiting"]
                if not waiting:
                    return
                body = {
                    "plan_version": state["plan_version"],
                    "allocation_version": state["allocation_version"],
                    "agent": waiting[0]["agent"],
                }
                path = f"/api/steps/{waiting[0]['index']}/refuse"
                answers.append(cell.request("POST", path, body))
                first.set()
        except (OSError, AssertionError):  # the process is gone
            return

    try:
        cell.wait_state(lambda s: sum(a["now"] is not None for a in s["agents"]) == 2)
        sender = threading.Thread(target=refuse_all, daemon=True)
        sender.start()
        assert first.wait(30)
        os.kill(cell.proc.pid, signal.SIGKILL)
        sender.join(30)
        assert cell.proc.wait(10) == -signal.SIGKILL
    finally:
        cell.stop()
    ok = [a for a in answers if a[0] == 200]
    assert ok
    logged = events(log)  # the audit believes it: chain, schema, the re-allocations
    refused = [e for e in logged if e["event"] == "refused"]
    assert len(ok) <= len(refused) <= len(ok) + 1  # at most the one in flight got to disk
    assert logged[-1]["event"] != "stopped"  # a kill, not a stop
    last = refused[-1]
    out = run_bwplan(
        "execute",
        LARGER,
        "--log",
        log,
        "--resume",
        "--operator",
        "sim",
        "--speed",
        "100",
        "--override",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
    )
    assert out.returncode == 0, out.stderr
    done = {e["index"] for e in logged if e["event"] == "done"}
    moving = {e["index"] for e in logged if e["event"] == "dispatched"} - done
    assert f"plan version 1, {len(done)} of 8 steps done" in out.stdout
    after = check_run(log)
    resumed = after.index(next(e for e in after if e["event"] == "resumed"))
    assert after[:resumed] == logged
    interrupted = [e for e in after[resumed:] if e["event"] == "interrupted"]
    assert {e["index"] for e in interrupted} == moving and moving  # each robot's, done again
    assert all(e["then"] == "redo" for e in interrupted)
    # the steps dispatched after the resume go to the agents of the last logged allocation
    # (no re-allocation after it: replayed, not solved again)
    for e in after[resumed:]:
        if e["event"] == "dispatched":
            assert e["agent"] == last["allocation"][e["index"] - 1][0]
    assert not [e for e in after[resumed:] if e["event"] in ("refused", "taken")]


@pytest.mark.slow
def test_an_old_one_operator_log_reports_and_resumes_to_completion(tmp_path):
    """A log written by the cell before teams (no team, no role, no allocation_version):
    stopped while the robot moved step 3. It reports, then resumes to the goal."""
    log = tmp_path / "old.jsonl"
    log.write_bytes(LEGACY_LOG.read_bytes())
    logged = events(log)
    assert "team" not in logged[0] and "role" not in logged[0]["schedule"]["steps"][0]
    report = run_bwplan("report", log)
    assert report.returncode == 0, report.stderr
    assert report.stdout.splitlines()[0] == "run of experiment, policy trial1: stopped"
    out = run_bwplan(
        "execute",
        ROOT / "problems" / "experiment.pddl",
        "--log",
        log,
        "--resume",
        "--operator",
        "sim",
        "--speed",
        "100",
        "--override",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        cwd=ROOT,
    )
    assert out.returncode == 0, out.stderr
    assert "operator screen: http://" in out.stdout and "operator human:" not in out.stdout
    after = events(log)
    assert after[: len(logged)] == logged
    kinds = [e["event"] for e in after[len(logged) :]]
    assert kinds[:2] == ["resumed", "interrupted"] and kinds[-1] == "completed"
    assert {e["agent"] for e in after if e["event"] == "dispatched"} == {"human", "robot"}
    assert run_bwplan("report", log).stdout.splitlines()[0] == (
        "run of experiment, policy trial1: completed"
    )


@pytest.mark.parametrize("robots_may", [True, False])
def test_a_problem_in_a_team_goes_to_the_quickest_robot_or_pauses(tmp_path, robots_may):
    """The operators do everything (policy human). An operator's problem with their step hands
    it to the robot that does it soonest (left: 3.2 s a place, 3.0 s a stack, against right's
    4.0 and 3.8), logged as `problem` with `to`; when no robot may move the block, the run
    pauses with the reasons and the step stays the operator's."""
    cell = tmp_path / "team.toml"
    text = TEAM.read_text()
    if not robots_may:
        blocks = ", ".join(f'"b{k}"' for k in range(1, 9))
        text = text.replace('driver = "sim"\n', f'driver = "sim"\ncannot_handle = [{blocks}]\n')
    cell.write_text(text)

    async def main():
        executive = make_team(tmp_path, "human", cell=cell, robot=StillRobot)
        runner = asyncio.create_task(executive.run())
        while not any(s.status == "active" for s in executive.schedule.steps):
            await asyncio.sleep(0.01)
        step = next(s for s in executive.schedule.steps if s.status == "active")
        operator = step.agent
        view = await executive.problem(step.index, "my hands are full", 1)
        runner.cancel()
        await executive.close()
        return step, operator, view

    step, operator, view = run(main())
    logged = [e for e in read_events(tmp_path / "run.jsonl")[0] if e["event"] == "problem"]
    assert len(logged) == 1 and logged[0]["index"] == step.index
    if robots_may:
        assert logged[0]["to"] == "left" and step.agent == "left" and step.role == "robot"
        assert view["status"] == "running" and step.status == "active"  # left took it up
        assert view["allocation_version"] == 2  # a take made before the hand-off is stale
    else:
        assert logged[0]["to"] is None and step.agent == operator
        assert view["status"] == "paused" and "cannot handle" in view["reason"]
        assert view["allocation_version"] == 1
