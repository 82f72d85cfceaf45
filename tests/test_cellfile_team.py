"""The team in the cell file: `[agents.NAME]` tables of any number of operators and robots,
the older `[human]`/`[robot]` form meaning the same two agents as ever, the checks (one-line
FILE:KEY errors, exit 3), the policies for N agents, makespan's proof for teams, and the
comparison and the Gantt chart with a column and a lane per agent."""

import dataclasses
import json

import pytest
from conftest import PROBLEMS, ROOT

from blockworld.api import solve
from blockworld.errors import InputError, UsageError
from blockworld.hrc.actions import assembly
from blockworld.hrc.assign import Allocation
from blockworld.hrc.cellfile import default_cell_file, parse_cell_file, read_cell_file
from blockworld.hrc.report import (
    apply,
    assign_plan,
    compare_lines,
    compare_policies,
    run_policy,
)
from blockworld.task.load import load_task

CELLS = ROOT / "cells"
OPERATOR = "kind = 'human'\nplace = 10.5\nstack = 16.3\n"
ARM = "kind = 'robot'\ndriver = 'sim'\nplace = 3.2\nstack = 3.0\n"


@pytest.fixture(scope="module")
def experiment():
    task = load_task(PROBLEMS / "experiment.pddl")
    return task, solve(task, heuristic="paper").plan


@pytest.fixture(scope="module")
def larger():
    task = load_task(PROBLEMS / "larger.pddl")
    return task, solve(task).plan


def test_agents_tables_in_file_order_with_kind_driver_host_and_base():
    cell = read_cell_file(CELLS / "two-robots.toml")
    assert list(cell.agents) == ["anna", "left", "right"]
    assert cell.humans == ("anna",) and cell.robots == ("left", "right")
    anna, left, right = cell.agents.values()
    assert (anna.kind, anna.driver, anna.base) == ("human", None, None)
    assert (left.kind, left.driver, left.base) == ("robot", "sim", (0.0, -0.2, 0.0, 0.0))
    assert right.durations == {"place": 4.0, "stack": 3.8} and right.base == (0.0, 0.2, 0.0, 0.0)
    text = f"[agents.ur]\n{ARM.replace('sim', 'ur')}host = '10.0.0.5'\n[agents.op]\n{OPERATOR}"
    text += "blocks = { b9 = 20.0 }\nplaces = { p5 = 12.0 }\ncannot_reach = ['p3']\n"
    text += "drop_probability = 0.1\ndrop_penalty = 4.0\n"
    ur, op = parse_cell_file(text, "t.toml").agents.values()
    assert (ur.driver, ur.host, ur.base) == ("ur", "10.0.0.5", None)
    assert op.duration("stack", "b9", "b1") == 20.0 and op.duration("place", "b1", "p5") == 12.0
    assert op.cannot_reach == {"p3"} and op.expected(10.0) == pytest.approx(10.4 / 0.9)


def test_the_older_tables_are_the_agents_human_and_robot():
    for path in sorted(CELLS.glob("*.toml")):  # every shipped cell still reads
        read_cell_file(path)
    cell = default_cell_file()
    assert [(a.name, a.kind) for a in cell.agents.values()] == [
        ("human", "human"),
        ("robot", "robot"),
    ]
    assert not cell.is_team and cell.robots == ("robot",)
    # the older tables and [agents.NAME] in one file: the older two first
    mixed = parse_cell_file(f"[human]\nplace = 1\nstack = 1\n[agents.arm]\n{ARM}", "m.toml")
    assert list(mixed.agents) == ["human", "arm"] and mixed.is_team


@pytest.mark.parametrize(
    "text, message",
    [
        (f"[agents.op]\n{OPERATOR.replace('human', 'cyborg')}", "agents.op.kind: must be"),
        (f"[agents.op]\nplace = 1\nstack = 1\n[agents.arm]\n{ARM}", "agents.op.kind: missing"),
        (
            f"[agents.op]\n{OPERATOR}[agents.arm]\n{ARM.replace('driver', '#')}",
            "agents.arm.driver: missing",
        ),
        (
            f"[agents.arm]\n{ARM.replace('sim', 'hal')}",
            "agents.arm.driver: unknown robot driver 'hal'",
        ),
        (f"[agents.op]\n{OPERATOR}driver = 'sim'\n", "agents.op.driver: an operator has no driver"),
        (
            f"[agents.arm]\n{ARM}[agents.arm2]\n{ARM}",
            "agents.arm2.base: [0.0, 0.0, 0.0] is where agents.arm stands",
        ),
        (
            f"[agents.a]\n{ARM}base = [0.3, 0.1, 0, 0]\n"
            f"[agents.b]\n{ARM}base = [0.3, 0.1, 0, 1.5]\n",
            "agents.b.base: [0.3, 0.1, 0.0] is where agents.a stands",
        ),
        (f"[agents.arm]\n{ARM}base = [0, 0, 0]\n", "agents.arm.base: must be [x, y, z, yaw]"),
        (f"[agents.arm]\n{ARM}[agents.ARM]\n{ARM}", "agents.ARM: the name 'ARM' is used twice"),
        (
            f"[human]\nplace = 1\nstack = 1\n[agents.human]\n{OPERATOR}blocks = 'x'\n",
            "agents.human: the name 'human' is used twice (also human)",
        ),
        (f"[agents.robot]\n{OPERATOR}", "agents.robot.kind: an agent named 'robot' is of kind"),
        (
            f"[agents.arm]\n{ARM}[constraints]\nmin_operator_share = 0.5\n",
            "constraints.min_operator_share: asks",
        ),
        (
            f"[agents.op]\n{OPERATOR.replace('16.3', '0')}",
            "agents.op.stack: must be a number of seconds > 0",
        ),
    ],
)
def test_bad_team_tables_name_the_key(text, message):
    with pytest.raises(InputError) as caught:
        parse_cell_file(text, "bad.toml")
    assert str(caught.value).startswith(f"bad.toml: {message}")


@pytest.mark.parametrize(
    "extra, message",
    [
        ("cannot_handle = ['b8']", "agents.arm.cannot_handle: no agent can handle b8"),
        ("cannot_reach = ['p5']", "agents.arm.cannot_reach: no agent can reach p5"),
    ],
)
def test_a_block_or_place_no_agent_can_take_is_exit_3(bwplan, write, extra, message):
    cell = write("team.toml", f"[agents.op]\n{OPERATOR}{extra}\n[agents.arm]\n{ARM}{extra}\n")
    before = cell.read_text()
    out = bwplan("assign", PROBLEMS / "experiment.pddl", "--policy", "fastest", "--cell", cell)
    assert out.returncode == 3 and out.stdout == ""
    assert out.stderr.strip().splitlines() == [
        f"bwplan: error: {cell}: {message} (every agent's {extra.split()[0]} names it)"
    ]
    assert cell.read_text() == before


def test_a_bad_team_file_is_one_line_and_exit_3(bwplan, write):
    cell = write(
        "team.toml", f"[agents.op]\n{OPERATOR}[agents.arm]\n{ARM.replace('robot', 'droid')}"
    )
    out = bwplan("assign", PROBLEMS / "experiment.pddl", "--cell", cell)
    assert out.returncode == 3 and out.stdout == ""
    assert out.stderr.strip() == (
        f'bwplan: error: {cell}: agents.arm.kind: must be "human" or "robot", got \'droid\''
    )


def test_human_and_robot_take_only_operators_or_only_robots(experiment):
    task, plan = experiment
    cell = read_cell_file(CELLS / "two-robots.toml")
    assert {e.agent for e in run_policy(task, plan, "human", cell).timeline.entries} == {"anna"}
    robots = run_policy(task, plan, "robot", cell)
    assert {e.agent for e in robots.timeline.entries} == {"left"}  # the quicker robot, always
    assert robots.assignment.human == (False,) * 4
    # a robot that cannot handle b6: its step goes to the other robot, not to the operator
    text = (
        (CELLS / "two-robots.toml")
        .read_text()
        .replace("base = [0.0, -0.20", "cannot_handle = ['b6']\nbase = [0.0, -0.20")
    )
    limited = parse_cell_file(text, "limited.toml")
    entries = run_policy(task, plan, "robot", limited).timeline.entries
    assert {e.action.block: e.agent for e in entries}["b6"] == "right"
    only_robots = parse_cell_file(f"[agents.arm]\n{ARM}", "arms.toml")
    with pytest.raises(UsageError, match="policy 'human' cannot honour the cell: the cell has no"):
        run_policy(task, plan, "human", only_robots)


def test_alternate_takes_turns_in_file_order(larger):
    task, plan = larger
    cell = read_cell_file(CELLS / "team.toml")
    agents = [run_policy(task, plan, "alternate", cell).assignment.agent(i) for i in range(8)]
    assert agents == ["anna", "ben", "left", "right"] * 2


def test_fastest_and_makespan_take_every_agent(larger):
    task, plan = larger
    cell = read_cell_file(CELLS / "two-robots.toml")
    fastest = run_policy(task, plan, "fastest", cell)
    assert {e.agent for e in fastest.timeline.entries} == {"left"}  # quickest at every move
    makespan = run_policy(task, plan, "makespan", cell)
    assert {e.agent for e in makespan.timeline.entries} == {"left", "right"}
    assert makespan.timeline.makespan < fastest.timeline.makespan


def test_the_trials_need_one_operator_and_one_robot(bwplan, experiment):
    task, plan = experiment
    for name in ("two-robots", "two-operators", "team"):
        cell = read_cell_file(CELLS / f"{name}.toml")
        with pytest.raises(UsageError) as caught:
            run_policy(task, plan, "trial1", cell)
        assert "it is defined for one operator and one robot" in str(caught.value)
    out = bwplan(
        "assign", PROBLEMS / "experiment.pddl", "--policy", "trial2", "--cell", CELLS / "team.toml"
    )
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.strip() == (
        "bwplan: error: policy 'trial2' cannot honour the cell: it is defined for one operator "
        "and one robot, and the cell has 2 operators and 2 robots (policies for this team: "
        "human, robot, alternate, fastest, makespan)"
    )
    # one operator and one robot under other names: the trials keep their meaning
    pair = parse_cell_file(f"[agents.op]\n{OPERATOR}[agents.arm]\n{ARM}", "pair.toml")
    entries = run_policy(task, plan, "trial1", pair).timeline.entries
    assert [e.agent for e in entries] == ["op", "arm", "op", "arm"]
    assert entries[-1].end == 27000  # Table II's trial 1


@pytest.mark.parametrize(
    "problem, cell, share, makespan",
    [
        ("experiment", "team", 0.0, 9.2),
        ("experiment", "team", 0.5, 16.5),  # the operators do half: they work side by side
        ("larger", "two-robots", 0.0, 15.2),
        ("larger", "team", 0.0, 15.2),
        ("larger", "team", 0.5, 34.5),
    ],
)
def test_makespan_is_proven_optimal_for_teams(experiment, larger, problem, cell, share, makespan):
    task, plan = experiment if problem == "experiment" else larger
    team = dataclasses.replace(read_cell_file(CELLS / f"{cell}.toml"), min_operator_share=share)
    outcome = run_policy(task, plan, "makespan", team)
    assert outcome.assignment.status == "optimal"
    assert outcome.timeline.makespan == round(makespan * 1000)
    busy = {e.agent for e in outcome.timeline.entries}
    assert busy >= ({"anna", "ben"} if share else {"left", "right"})  # every one of them works
    assert (share == 0) == busy.isdisjoint({"anna", "ben"})


@pytest.mark.slow  # the objective's row searches: about 3 s
def test_compare_has_a_column_per_agent(bwplan, larger):
    task, plan = larger
    cell = read_cell_file(CELLS / "team.toml")
    rows = {row["policy"]: row for row in compare_policies(task, plan, cell)}
    assert "defined for one operator and one robot" in rows["trial1"]["error"]
    for name in ("human", "alternate", "fastest", "makespan"):
        row = rows[name]
        assert list(row["agents"]) == ["anna", "ben", "left", "right"]
        assert sum(row["agents"].values()) == pytest.approx(row["total_seconds"])
    lines = compare_lines(list(rows.values()), cell)
    assert lines[1].split()[6:] == ["anna", "ben", "left", "right", "schedule"]
    alternate = next(line.split() for line in lines if line.split()[0] == "alternate")
    assert alternate[6:10] == ["21.0", "36.0", "6.0", "7.6"]
    out = bwplan("assign", PROBLEMS / "larger.pddl", "--cell", CELLS / "team.toml", "--json")
    assert out.returncode == 0, out.stderr
    policies = {r["policy"]: r for r in json.loads(out.stdout)["policies"]}
    both = policies["objective makespan"]["agents"]
    assert both["left"] > 0 and both["right"] > 0 and both["anna"] == both["ben"] == 0


@pytest.mark.slow  # matplotlib: about 3 s
def test_gantt_has_a_lane_per_agent(larger, tmp_path):
    task, plan = larger
    chart = tmp_path / "team.svg"
    outcome = assign_plan(task, plan, "alternate", read_cell_file(CELLS / "team.toml"), str(chart))
    svg = chart.read_text()
    assert {e.agent for e in outcome.timeline.entries} == {"anna", "ben", "left", "right"}
    for lane in ("Anna", "Ben", "Left", "Right"):
        assert f"<!-- {lane} -->" in svg
    assert "<!-- Operator -->" not in svg


def test_text_names_each_agent(bwplan):
    out = bwplan(
        "assign",
        PROBLEMS / "larger.pddl",
        "--policy",
        "makespan",
        "--cell",
        CELLS / "two-robots.toml",
    )
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[0].endswith("1 operator and 2 robots in parallel, optimal")
    assert lines[1] == "  step  agent   start     end  instruction"
    steps = [line.split() for line in lines[2:-2]]
    assert {s[1] for s in steps} == {"left", "right"}
    assert all(s[4].rstrip(",") == s[1].capitalize() for s in steps)  # "Left, move ..."
    assert lines[-1] == "makespan 15.2 s"


def test_the_run_refuses_a_pair_policy_for_a_team_before_it_starts(bwplan, tmp_path):
    log = tmp_path / "run.jsonl"
    out = bwplan(
        "execute",
        PROBLEMS / "experiment.pddl",
        "--cell",
        CELLS / "two-robots.toml",
        "--operator",
        "sim",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        "--log",
        log,
        timeout=60,
    )
    assert out.returncode == 2 and not log.exists()
    assert out.stderr.strip().splitlines() == [
        "bwplan: error: policy 'trial1' cannot honour the cell: it is defined for one operator "
        "and one robot, and the cell has 1 operator and 2 robots (policies for this team: "
        "human, robot, alternate, fastest, makespan)"
    ]


@dataclasses.dataclass(frozen=True)
class OperatorFirst:
    """An assigner as older plugins write one: H_i only, no agent names, no `supports`."""

    name: str = "first"
    description: str = "the operator does the first move, the robot the rest"

    def assign(self, work):
        human = tuple(i == 0 for i in range(work.n))
        return Allocation(self.name, human, None)


def test_an_older_plugin_works_for_the_pair_and_is_refused_for_a_team(experiment):
    task, plan = experiment
    pair = apply(assembly(task, plan, default_cell_file()), OperatorFirst(), "first")
    assert [e.agent for e in pair.timeline.entries] == ["human", "robot", "robot", "robot"]
    team = assembly(task, plan, read_cell_file(CELLS / "team.toml"))
    with pytest.raises(UsageError) as caught:
        apply(team, OperatorFirst(), "first")
    assert str(caught.value) == (
        "policy 'first' gave steps to 'human', 'robot', not agents of the cell "
        "(anna, ben, left, right)"
    )
