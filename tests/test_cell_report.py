"""`bwplan report` per agent: planned and measured (busy) time, utilisation, steps done,
refusals and takes, in text and JSON; `--fit-cell` per agent. Logs of one operator and one
robot report as before, with the per-agent rows added, and fit exactly as before."""

import asyncio
import json

import pytest

from aids.cell import ROOT, run_bwplan
from aids.doors import make_executive
from blockworld.cell.run.log import read_events
from blockworld.cell.run.report import MeasuredStep, RunReport, analyse, fit_cell, report_lines
from blockworld.hrc.report import load_cell


def run(coroutine, timeout=60):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


@pytest.fixture(scope="module")
def legacy(tmp_path_factory):
    """The log of a whole simulated run of the experiment, one operator and one robot."""
    log = tmp_path_factory.mktemp("legacy") / "run.jsonl"

    async def main():
        executive = make_executive(log, operator="sim", speed=500)
        await executive.run()
        await executive.close()

    run(main())
    return log


def test_a_legacy_log_reports_human_and_robot_with_their_steps_and_busy_time(legacy):
    events = read_events(legacy)[0]
    report = analyse(events)
    human, robot = report.agents
    assert (human.name, human.kind, robot.name, robot.kind) == ("human", "human", "robot", "robot")
    for agent in report.agents:
        mine = [m for m in report.steps if m.agent == agent.name]
        assert agent.done == len(mine) == 2
        assert agent.planned == pytest.approx(sum(m.planned for m in mine))
        # one step after another: busy from each dispatch to its done
        assert agent.busy == pytest.approx(sum(m.seconds for m in mine))
        assert agent.utilisation == pytest.approx(agent.busy / report.measured)
        assert (agent.refusals, agent.takes) == (0, 0)


def test_the_text_keeps_every_line_it_had_and_adds_the_agents(legacy):
    report = analyse(read_events(legacy)[0])
    lines = report_lines(report)
    assert lines[1] == "  plan step  agent  planned  measured  fails  instruction"
    assert lines[2].startswith("  v1     1  human     10.5 ")  # the columns as they were
    total = next(k for k, line in enumerate(lines) if line.startswith("total: planned 27.0 s"))
    assert lines[total + 1].split() == [
        "per",
        "agent:",
        "agent",
        "planned",
        "measured",
        "utilisation",
        "done",
        "refused",
        "taken",
    ]
    human = lines[total + 2].split()
    assert human[:2] == ["human", "21.0"] and human[-3:] == ["2", "0", "0"]
    assert lines[total + 3].split()[:2] == ["robot", "6.0"]
    # trial1: the operator places, the robot stacks
    assert lines[total + 4].strip() == "operators did 2 of the 4 steps done (50 %)"


def test_report_json_gives_the_steps_and_agents_and_fit_cell_goes_to_stderr(legacy, tmp_path):
    fitted = tmp_path / "fitted.toml"
    result = run_bwplan("report", legacy, "--json", "--fit-cell", fitted)
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)  # one object: the message about the file is on stderr
    assert f"cell file written: {fitted}" in result.stderr
    assert (data["status"], data["planned"], len(data["steps"])) == ("completed", 27.0, 4)
    assert [a["name"] for a in data["agents"]] == ["human", "robot"]
    human = data["agents"][0]
    assert set(human) == {
        "name",
        "kind",
        "planned",
        "measured",
        "utilisation",
        "steps_done",
        "refusals",
        "takes",
    }
    assert (human["planned"], human["steps_done"], human["refusals"], human["takes"]) == (
        21.0,
        2,
        0,
        0,
    )
    assert 0 < human["utilisation"] <= 1 and human["measured"] > 20
    assert data["reallocations"] == 0 and data["replans"] == 0 and data["operator_share"] == 0.5


def _legacy_report() -> RunReport:
    def step(index, agent, kind, planned, start, end, failures=0, block="b9", target="b6"):
        return MeasuredStep(
            1, index, agent, kind, "x", planned, start, end, failures, block=block, target=target
        )

    steps = [
        step(1, "human", "place", 12.0, 0.0, 12.5, target="p5"),
        step(2, "human", "stack", 20.0, 12.5, 30.0),
        step(3, "robot", "place", 3.2, 0.0, 3.5, failures=1, target="p4"),
        step(4, "robot", "stack", 3.0, 3.5, 6.75),
        step(5, "robot", "stack", 3.0, 6.75, 9.75),
    ]
    return RunReport("experiment", "makespan", 30.0, 30.0, "completed", steps, [], [], [])


# what `--fit-cell` wrote from this report with cells/constrained.toml before agents were
# reported (the overrides b9 and p5 are left out; the means count every move of the kind)
LEGACY_FIT = """\
# bwplan cell file fitted by `bwplan report --fit-cell` from a run of experiment
# (policy makespan): measured means per agent and action kind; the rest is from {source}.

[human]
place = 12.5   # mean of 1 measured
stack = 17.5   # mean of 1 measured
drop_probability = 0.02
drop_penalty = 6.0
mistake_probability = 0.05
mistake_penalty = 12.0
cannot_reach = ['p3']

[robot]
place = 3.2   # not measured: kept
stack = 3.125   # mean of 2 measured
drop_probability = 0.03
drop_penalty = 5.0
cannot_handle = ['b8']

[constraints]
one_agent_per_tower = true
min_operator_share = 0.5
"""


def test_fit_cell_of_a_human_and_robot_cell_is_what_it_always_wrote():
    source = str(ROOT / "cells" / "constrained.toml")
    assert fit_cell(_legacy_report(), load_cell(source)) == LEGACY_FIT.format(source=source)


TEAM_CELL = """\
[agents.anna]
kind = "human"
place = 10.5
stack = 16.3
drop_probability = 0.01
drop_penalty = 5.0

[agents.ben]
kind = "human"
place = 12.0
stack = 18.0
[agents.ben.places]
p5 = 14.0

[agents.left]
kind = "robot"
driver = "sim"
base = [0.0, -0.4, 0.0, 0.0]
place = 3.2
stack = 3.0
[agents.left.blocks]
b9 = { stack = 3.5 }

[agents.right]
kind = "robot"
driver = "sim"
host = "127.0.0.1"
base = [0.0, 0.4, 0.0, 3.1416]
place = 4.0
stack = 3.8
cannot_handle = ["b1"]

[constraints]
one_agent_per_tower = true
"""


@pytest.fixture(scope="module")
def team(tmp_path_factory):
    """A real `bwplan execute` of the experiment with two operators and two robots (policy
    alternate: anna, ben, left, right in turn): anna refuses her step 1 while it is under
    way, ben takes step 4 before it starts, every operator step is then pressed Done."""
    from aids.cell import EXPERIMENT, Cell

    folder = tmp_path_factory.mktemp("team")
    cell_file, log = folder / "team.toml", folder / "run.jsonl"
    cell_file.write_text(TEAM_CELL)
    cell = Cell(
        EXPERIMENT, "--cell", cell_file, "--policy", "alternate", "--operator", "screen",
        "--speed", "20", "--log", log, "--exit-when-done",
    )  # fmt: skip
    try:
        state = cell.wait_state(lambda s: s["steps"][0]["status"] == "active")
        assert state["steps"][0]["agent"] == "anna"
        versions = {"plan_version": 1, "allocation_version": 1}
        status, state = cell.request("POST", "/api/steps/1/refuse", {**versions, "agent": "anna"})
        assert status == 200 and state["steps"][0]["agent"] != "anna", state
        versions["allocation_version"] = state["allocation_version"]
        status, state = cell.request("POST", "/api/steps/4/take", {**versions, "agent": "ben"})
        assert status == 200 and state["steps"][3]["agent"] == "ben", state
        pressed: set[int] = set()
        while len(pressed) < 2:  # ben's steps 2 and 4, as they come
            state = cell.wait_state(
                lambda s: any(
                    x["status"] == "active" and x["role"] == "human" and x["index"] not in pressed
                    for x in s["steps"]
                )
            )
            step = next(
                x for x in state["steps"]
                if x["status"] == "active" and x["role"] == "human" and x["index"] not in pressed
            )  # fmt: skip
            status, _ = cell.request(
                "POST", f"/api/steps/{step['index']}/done", {"plan_version": 1}
            )
            assert status == 200
            pressed.add(step["index"])
        assert cell.wait(60) == 0
    finally:
        cell.stop()
    return log, cell_file


def test_a_team_log_reports_each_agent_with_its_refusals_and_takes(team):
    log, _ = team
    events = read_events(log)[0]
    report = analyse(events)
    by = {a.name: a for a in report.agents}
    assert list(by) == ["anna", "ben", "left", "right"]  # the cell file's order
    assert [by[n].kind for n in by] == ["human", "human", "robot", "robot"]
    assert (by["anna"].refusals, by["anna"].takes, by["anna"].done) == (1, 0, 0)
    assert (by["ben"].refusals, by["ben"].takes, by["ben"].done) == (0, 1, 2)
    assert sum(a.done for a in report.agents) == 4 and report.reallocations == 2
    assert by["anna"].planned == 0 and by["anna"].busy >= 0
    for name in ("ben", "left", "right"):
        mine = [m for m in report.steps if m.agent == name]
        assert by[name].busy == pytest.approx(sum(m.seconds for m in mine))  # one at a time
        assert by[name].planned == pytest.approx(sum(m.planned for m in mine))
    # step 1 was measured from its second dispatch (the first was anna's, given up)
    first = [e for e in events if e["event"] == "dispatched" and e["index"] == 1]
    assert [e["agent"] for e in first][0] == "anna" and len(first) == 2
    step = report.steps[0]
    assert step.start == first[1]["t"] and step.agent == first[1]["agent"]
    assert step.text.startswith(step.agent.capitalize())  # addressed to who did it
    refused = next(e for e in events if e["event"] == "refused")
    assert step.planned == pytest.approx(refused["allocation"][0][2] - refused["allocation"][0][1])


def test_report_json_of_a_team_log(team):
    log, _ = team
    result = run_bwplan("report", log, "--json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    agents = {a["name"]: a for a in data["agents"]}
    assert (agents["anna"]["refusals"], agents["ben"]["takes"]) == (1, 1)
    assert data["reallocations"] == 2 and [s["agent"] for s in data["steps"]][3] == "ben"
    assert data["operator_share"] == 0.5  # ben's two steps of four: anna gave hers up


def test_fit_cell_of_a_team_writes_agents_tables_keeping_the_other_keys(team, tmp_path):
    from blockworld.hrc.cellfile import parse_cell_file

    log, cell_file = team
    fitted = tmp_path / "fitted.toml"
    result = run_bwplan("report", log, "--fit-cell", fitted)
    assert result.returncode == 0, result.stderr
    text = fitted.read_text()
    base, cell = load_cell(str(cell_file)), parse_cell_file(text, str(fitted))
    assert list(cell.agents) == list(base.agents) and cell.is_team
    report = analyse(read_events(log)[0])
    for name, agent in cell.agents.items():
        old = base.agents[name]
        for key in ("kind", "driver", "host", "base", "block_durations", "place_durations"):
            assert getattr(agent, key) == getattr(old, key), (name, key)
        for key in ("cannot_handle", "cannot_reach", "drop_probability", "drop_penalty"):
            assert getattr(agent, key) == getattr(old, key), (name, key)
        for kind in ("place", "stack"):
            # the moves no per-block or per-place time covers, without failures
            plain = [
                m.seconds
                for m in report.steps
                if m.agent == name
                and m.kind == kind
                and m.seconds is not None
                and not m.failures
                and kind not in old.block_durations.get(m.block, {})
                and not (kind == "place" and m.target in old.place_durations)
            ]
            want = round(sum(plain) / len(plain), 3) if plain else old.durations[kind]
            assert agent.durations[kind] == want, (name, kind)
    # ben's place was onto p5, which has its own time: his place mean is not measured
    assert '[agents.ben]\nkind = "human"\nplace = 12.0   # not measured: kept' in text
    assert cell.min_operator_share == base.min_operator_share


def test_busy_time_stops_at_a_stop_and_goes_on_where_the_resumed_run_does(tmp_path):
    """The log written before teams (tests/logs), stopped while the robot moved step 3, then
    resumed to the goal: the robot's step 3 counts from its dispatch to the stop, and again
    from its dispatch after the resume, not the downtime between (the clock ran on across it);
    utilisation leaves the downtime out of the run's time too."""
    from pathlib import Path

    log = tmp_path / "old.jsonl"
    log.write_bytes((Path(__file__).parent / "logs" / "legacy-experiment.jsonl").read_bytes())
    before = read_events(log)[0]
    stop = next(e for e in before if e["event"] == "stopped")
    third = next(e for e in before if e["event"] == "dispatched" and e["index"] == 3)
    robot = analyse(before).agents[1]
    assert robot.busy == pytest.approx(stop["t"] - third["t"]) and robot.done == 0
    out = run_bwplan(
        "execute", ROOT / "problems" / "experiment.pddl", "--log", log, "--resume",
        "--operator", "sim", "--speed", "100", "--override", "--exit-when-done",
        "--http", "127.0.0.1:0",
    )  # fmt: skip
    assert out.returncode == 0, out.stderr
    after = read_events(log)[0]
    resumed = after.index(next(e for e in after if e["event"] == "resumed"))
    went_on = after[resumed + 1]["t"]  # where the clock goes on after the downtime
    assert went_on - stop["t"] > 1000  # down for minutes of wall time at --speed 100
    dispatched = {e["index"]: e["t"] for e in after[resumed:] if e["event"] == "dispatched"}
    done = {e["index"]: e["t"] for e in after[resumed:] if e["event"] == "done"}
    assert set(dispatched) == set(done) == {3, 4}
    report = analyse(after)
    human, robot = report.agents
    expected = stop["t"] - third["t"] + sum(done[i] - dispatched[i] for i in (3, 4))
    assert robot.done == 2 and robot.busy == pytest.approx(expected)
    running = report.measured - (went_on - stop["t"])
    assert human.utilisation == pytest.approx(human.busy / running)
    assert robot.utilisation == pytest.approx(robot.busy / running)


def test_a_step_handed_to_a_robot_after_a_problem_is_the_robots_from_its_dispatch(tmp_path):
    """A team run (written since teams): anna reports a problem with step 1 as it starts; the
    report words it for the robot that did it and measures it from the robot's dispatch."""
    from aids.cell import EXPERIMENT, Cell

    log = tmp_path / "run.jsonl"
    cell = Cell(
        EXPERIMENT, "--cell", ROOT / "cells" / "team.toml", "--policy", "alternate",
        "--operator", "sim", "--speed", "20", "--log", log, "--exit-when-done",
    )  # fmt: skip
    try:
        cell.wait_state(lambda s: s["steps"][0]["status"] == "active")
        status, _ = cell.request(
            "POST", "/api/steps/1/problem", {"plan_version": 1, "reason": "too heavy"}
        )
        assert status == 200
        assert cell.wait(60) == 0
    finally:
        cell.stop()
    events = read_events(log)[0]
    first = [e for e in events if e["event"] == "dispatched" and e["index"] == 1]
    problem = next(e for e in events if e["event"] == "problem")
    assert [e["agent"] for e in first] == ["anna", problem["to"]]
    step = analyse(events).steps[0]
    assert step.agent == problem["to"] and step.start == first[1]["t"]
    assert step.text.startswith(problem["to"].capitalize() + ", move")
    assert step.problems == ["too heavy"]
