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
    assert data["reallocations"] == 0 and data["replans"] == 0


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
