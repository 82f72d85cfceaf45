"""Human-robot assignment: Table II, the paper's instruction wording, cell files, the CLI."""

import json

import pytest
from conftest import PROBLEMS, ROOT

from blockworld.api import solve
from blockworld.errors import InputError, UsageError
from blockworld.hrc.actions import assembly
from blockworld.hrc.cellfile import default_cell_file, parse_cell_file, read_cell_file
from blockworld.hrc.instructions import instruction
from blockworld.hrc.report import assign_plan, compare_policies, run_policy
from blockworld.task.load import load_task

CELLS = ROOT / "cells"


@pytest.fixture(scope="module")
def experiment():
    task = load_task(PROBLEMS / "experiment.pddl")
    return task, solve(task, heuristic="paper").plan  # eq. 7 gives the paper's order (Table II)


def test_table_ii_totals_from_the_default_cell(experiment):
    task, plan = experiment
    trial1 = run_policy(task, plan, "trial1", default_cell_file())
    trial2 = run_policy(task, plan, "trial2", default_cell_file())
    assert (trial1.timeline.total, trial2.timeline.total) == (27000, 39000)
    assert [e.agent for e in trial1.timeline.entries] == ["human", "robot", "human", "robot"]
    assert trial1.assignment.vector(trial1.assembly) == [
        ("MOVE(b6,b3,p4)", True),
        ("MOVE(b9,b7,b6)", False),
        ("MOVE(b8,b5,p5)", True),
        ("MOVE(b7,b4,b5)", False),
    ]


def test_default_cell_file_is_the_built_in_one():
    assert (CELLS / "default.toml").read_text() == (
        ROOT / "blockworld/data/default-cell.toml"
    ).read_text()
    built_in, shipped = default_cell_file(), read_cell_file(CELLS / "default.toml")
    assert built_in.agents == shipped.agents
    assert built_in.agents["human"].durations == {"place": 10.5, "stack": 16.3}
    assert built_in.agents["robot"].durations == {"place": 3.2, "stack": 3.0}


def test_experiment_instructions_use_the_paper_wording(experiment):
    task, plan = experiment
    work = assembly(task, plan, default_cell_file())
    texts = [
        instruction(task.world, a, agent)
        for a, agent in zip(work.actions, ["human", "robot", "robot", "human"], strict=False)
    ]
    assert texts == [
        "Operator, move the green block 6 to place 4",
        "Robot stacks the pink block 9 on top of the green block 6",
        "Robot, move the cyan block 8 to place 5",
        "Operator stacks the grey block 7 on top of the orange block 5",
    ]


def test_paper_example_instructions_and_blocks_without_colour(write):
    task = load_task(PROBLEMS / "paper-example.pddl")
    work = assembly(task, solve(task, heuristic="paper").plan, default_cell_file())
    assert [instruction(task.world, a, "human") for a in work.actions] == [
        "Operator, move the red block 3 to place 2",
        "Operator stacks the green block 1 on top of the red block 3",
    ]
    text = (PROBLEMS / "paper-example.pddl").read_text()
    plain = write(
        "plain.pddl",
        text.replace("(has-colour b1 green) (has-colour b2 cyan) (has-colour b3 red)", ""),
    )
    task = load_task(plain)
    work = assembly(task, solve(task, heuristic="paper").plan, default_cell_file())
    assert [instruction(task.world, a, "robot") for a in work.actions] == [
        "Robot, move block 3 to place 2",
        "Robot stacks block 1 on top of block 3",
    ]


def test_durations_overrides_and_expected_time():
    cell = read_cell_file(CELLS / "constrained.toml")
    human = cell.agents["human"]
    assert human.duration("stack", "b9", "b6") == 20.0  # block override
    assert human.duration("place", "b8", "p5") == 12.0  # place override
    assert human.duration("place", "b6", "p4") == 10.5  # the kind's time
    # 7 % of attempts fail: (d + 0.02*6 + 0.05*12) / 0.93
    assert human.expected(10_000) == pytest.approx((10_000 + 0.12 + 0.6) / 0.93)
    assert cell.min_operator_share == 0.5 and cell.agents["robot"].cannot_handle == {"b8"}


def test_constraints_are_honoured_or_refused(experiment):
    task, plan = experiment
    cell = read_cell_file(CELLS / "constrained.toml")
    rows = {row["policy"]: row for row in compare_policies(task, plan, cell)}
    assert rows["trial1"]["error"] == "step 1 MOVE(b6,b3,p4): the operator cannot reach p3"
    assert rows["robot"]["error"] == "step 3 MOVE(b8,b5,p5): the robot cannot handle b8"
    for name in ("fastest", "makespan"):
        outcome = run_policy(task, plan, name, cell)
        agents = {e.action.block: e.agent for e in outcome.timeline.entries}
        assert agents["b8"] == "human" and agents["b6"] == "robot"
        assert sum(outcome.assignment.human) >= 2
    assert rows["makespan"]["makespan_seconds"] <= rows["fastest"]["makespan_seconds"]
    with pytest.raises(UsageError, match="no agent can do step 3 MOVE"):
        both = parse_cell_file(
            (CELLS / "constrained.toml")
            .read_text()
            .replace("cannot_handle = []", 'cannot_handle = ["b8"]'),
            "both.toml",
        )
        run_policy(task, plan, "fastest", both)


def test_an_impossible_operator_share_is_refused(experiment):
    task, plan = experiment
    text = (
        (CELLS / "constrained.toml")
        .read_text()
        .replace("min_operator_share = 0.5", "min_operator_share = 1.0")
    )
    cell = parse_cell_file(text, "all-human.toml")
    for name in ("fastest", "makespan"):
        with pytest.raises(UsageError, match="at least 4 of the 4 actions"):
            run_policy(task, plan, name, cell)


@pytest.mark.parametrize(
    "text, message",
    [
        ("[human]\nplace = 1\n", "bad.toml: human.stack: missing"),
        (
            "[human]\nplace = 1\nstack = -2\n[robot]\nplace = 1\nstack = 1\n",
            "bad.toml: human.stack: must be a number of seconds > 0, got -2",
        ),
        (
            "[human]\nplace = 1\nstack = 2\n[robot]\nplace = 1\nstack = 1\n"
            "drop_probability = 1.5\n",
            "bad.toml: robot.drop_probability: must be a probability in [0, 1), got 1.5",
        ),
        (
            "[human]\nplace = 1\nstack = 2\nspeed = 3\n[robot]\nplace = 1\nstack = 1\n",
            "bad.toml: human.speed: unknown key",
        ),
        (
            "[human]\nplace = 1\nstack = 2\n[human.blocks]\nb1 = { lift = 2 }\n"
            "[robot]\nplace = 1\nstack = 1\n",
            "bad.toml: human.blocks.b1.lift: unknown key",
        ),
        (
            "[human]\nplace = 1\nstack = 2\n[robot]\nplace = 1\nstack = 1\n"
            "[constraints]\nmin_operator_share = 2\n",
            "bad.toml: constraints.min_operator_share: must be a fraction in [0, 1], got 2",
        ),
        (
            '[human]\nplace = 1\nstack = 2\n[robot]\nplace = 1\nstack = 1\ncannot_reach = "p1"\n',
            "bad.toml: robot.cannot_reach: must be a list of names",
        ),
        ("[human]\nplace = 1\nstack = \n", "bad.toml:3:9: TOML syntax: Invalid value"),
        ("[robot]\nplace = 1\nstack = 1\n", "bad.toml: human: missing table"),
        # durations are at most a day: 1e308 s once overflowed the schedule's milliseconds
        (
            "[human]\nplace = 1e308\nstack = 2\n[robot]\nplace = 1\nstack = 1\n",
            "bad.toml: human.place: must be at most 86400 seconds (one day), got 1e+308",
        ),
        (
            "[human]\nplace = 1\nstack = 2\n[human.blocks]\nb1 = { stack = 86401 }\n"
            "[robot]\nplace = 1\nstack = 1\n",
            "bad.toml: human.blocks.b1.stack: must be at most 86400 seconds (one day), got 86401",
        ),
        (
            "[human]\nplace = 1\nstack = 2\n[human.places]\np1 = 1e306\n"
            "[robot]\nplace = 1\nstack = 1\n",
            "bad.toml: human.places.p1: must be at most 86400 seconds (one day), got 1e+306",
        ),
        (
            "[human]\nplace = 1\nstack = 2\n[robot]\nplace = 1\nstack = 1\n"
            "mistake_probability = 0.1\nmistake_penalty = 1e300\n",
            "bad.toml: robot.mistake_penalty: must be at most 86400 seconds",
        ),
    ],
)
def test_bad_cell_files_name_the_key(text, message):
    with pytest.raises(InputError) as caught:
        parse_cell_file(text, "bad.toml")
    assert str(caught.value).startswith(message)


def test_a_duration_of_a_day_is_the_most_and_a_layout_time_is_bounded_too(experiment):
    task, plan = experiment
    text = (CELLS / "default.toml").read_text().replace("place = 10.5", "place = 86400")
    assert (
        assembly(task, plan, parse_cell_file(text, "day.toml")).durations[0]["human"] == 86_400_000
    )
    ur3e = (CELLS / "ur3e.toml").read_text()
    assert "step_timeout = 60.0" in ur3e
    with pytest.raises(
        InputError, match="^ur.toml: layout.step_timeout: must be at most 86400 seconds"
    ):
        parse_cell_file(ur3e.replace("step_timeout = 60.0", "step_timeout = 1e308"), "ur.toml")


def test_a_cell_file_is_read_as_utf8_with_a_byte_order_mark_and_within_1_mb(tmp_path):
    text = (CELLS / "default.toml").read_bytes()
    (tmp_path / "bom.toml").write_bytes(b"\xef\xbb\xbf" + text)  # as some Windows editors save it
    assert read_cell_file(tmp_path / "bom.toml").agents == default_cell_file().agents
    (tmp_path / "latin1.toml").write_bytes(
        text.replace(b"\n[human]\n", b"\n[human] # Bediener\xe9\n")
    )
    line = text[: text.index(b"\n[human]\n")].count(b"\n") + 2
    with pytest.raises(InputError) as caught:
        read_cell_file(tmp_path / "latin1.toml")
    assert str(caught.value) == f"{tmp_path / 'latin1.toml'}:{line}:19: invalid UTF-8 byte 0xe9"
    # a comment padding the file past 1 MB: refused by size, before anything is parsed
    (tmp_path / "big.toml").write_bytes(text + b"#" * 2**20 + b"\n")
    with pytest.raises(InputError) as caught:
        read_cell_file(tmp_path / "big.toml")
    assert str(caught.value) == (
        f"{tmp_path / 'big.toml'}: cell file is larger than 1 MB, the most "
        "bwplan reads (is it the right file?)"
    )


def test_cli_assign_with_a_huge_duration_is_an_input_error_not_an_overflow(bwplan, write):
    bad = write(
        "huge.toml", (CELLS / "default.toml").read_text().replace("place = 10.5", "place = 1e308")
    )
    for args in (
        ["assign", PROBLEMS / "experiment.pddl"],
        ["run", PROBLEMS / "experiment.pddl", "--assign", "trial1"],
        ["export", "vc", PROBLEMS / "experiment.pddl"],
    ):
        out = bwplan(*args, "--cell", bad)
        assert out.returncode == 3 and "Traceback" not in out.stderr, out.stderr
        assert out.stderr.strip() == (
            f"bwplan: error: {bad}: human.place: must be at most 86400 seconds "
            "(one day), got 1e+308"
        )


def test_cell_names_must_exist_in_the_problem(experiment):
    task, plan = experiment
    text = (
        (CELLS / "default.toml")
        .read_text()
        .replace("stack = 16.3", 'stack = 16.3\ncannot_handle = ["b12"]')
    )
    with pytest.raises(
        InputError, match="x.toml: human.cannot_handle: the problem has no block 'b12'"
    ):
        assembly(task, plan, parse_cell_file(text, "x.toml"))


def test_cli_run_assign_prints_instructions_and_total(bwplan):
    out = bwplan("run", PROBLEMS / "experiment.pddl", "--assign", "trial1")
    assert out.returncode == 0, out.stderr
    assert (
        "     1. human     0.0    10.5  Operator, move the green block 6 to place 4" in out.stdout
    )
    assert (
        "     4. robot    24.0    27.0  Robot stacks the grey block 7 on top of the orange block 5"
        in out.stdout
    )
    assert out.stdout.rstrip().endswith("total 27.0 s")
    assert (
        bwplan("run", PROBLEMS / "experiment.pddl", "--assign", "trial2")
        .stdout.rstrip()
        .endswith("total 39.0 s")
    )


def test_cli_json_assignment(bwplan, tmp_path):
    out = bwplan(
        "run",
        PROBLEMS / "experiment.pddl",
        "--assign",
        "makespan",
        "--json",
        "--cell",
        CELLS / "constrained.toml",
    )
    data = json.loads(out.stdout)
    steps = data["assignment"]
    assert [s["step"] for s in steps] == [1, 2, 3, 4]
    assert {s["agent"] for s in steps} <= {"human", "robot"} and {s["kind"] for s in steps} == {
        "place",
        "stack",
    }
    assert all(s["end"] > s["start"] for s in steps)
    assert data["makespan_seconds"] == max(s["end"] for s in steps) < data["total_seconds"]
    assert data["expected_total_seconds"] > data["total_seconds"]
    trial = json.loads(
        bwplan("run", PROBLEMS / "experiment.pddl", "--assign", "trial2", "--json").stdout
    )
    assert trial["total_seconds"] == trial["makespan_seconds"] == 39.0


def test_cli_compare_and_errors(bwplan, write, tmp_path):
    out = bwplan("assign", PROBLEMS / "experiment.pddl", "--compare")
    assert out.returncode == 0, out.stderr
    lines = {line.split()[0]: line.split() for line in out.stdout.splitlines()[3:]}
    assert lines["trial1"][1:4] == ["27.0", "27.0", "50%"] and lines["trial2"][1] == "39.0"
    assert list(lines) == [
        "trial1",
        "trial2",
        "human",
        "robot",
        "alternate",
        "fastest",
        "makespan",
        "objective",  # the row of the plan chosen for time: "objective makespan"
    ]
    assert lines["objective"][1:5] == ["makespan", "12.4", "12.4", "0%"]
    assert lines["objective"][-3:] == ["optimal,", "4", "moves"]
    bad = write("bad.toml", "[human]\nplace = 1\nstack = 'slow'\n[robot]\nplace = 1\nstack = 1\n")
    out = bwplan("run", PROBLEMS / "experiment.pddl", "--assign", "trial1", "--cell", bad)
    assert out.returncode == 3 and "Traceback" not in out.stderr
    assert (
        out.stderr.strip()
        == f"bwplan: error: {bad}: human.stack: must be a number of seconds > 0, got 'slow'"
    )
    gantt = tmp_path / "chart.pdf"
    out = bwplan("run", PROBLEMS / "experiment.pddl", "--assign", "trial1", "--gantt", gantt)
    assert out.returncode == 2 and "must end in .png or .svg" in out.stderr and not gantt.exists()
    out = bwplan("run", PROBLEMS / "experiment.pddl", "--assign", "nobody")
    assert out.returncode == 2 and "unknown assigner 'nobody'" in out.stderr


def test_gantt_files(experiment, tmp_path):
    task, plan = experiment
    for name in ("t.png", "t.svg"):
        assign_plan(
            task, plan, "makespan", read_cell_file(CELLS / "constrained.toml"), str(tmp_path / name)
        )
    assert (tmp_path / "t.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    svg = (tmp_path / "t.svg").read_text()
    assert "<svg" in svg and "Operator" in svg and "Robot" in svg


def test_assign_compares_every_policy_by_default(bwplan):
    out = bwplan("assign", PROBLEMS / "experiment.pddl")
    assert out.returncode == 0, out.stderr
    rows = {line.split()[0]: line.split() for line in out.stdout.splitlines() if line.strip()}
    assert rows["trial1"][1] == "27.0" and rows["trial2"][1] == "39.0"
    both = bwplan("assign", PROBLEMS / "experiment.pddl", "--compare", "--policy", "trial1")
    assert both.returncode == 2 and "not both" in both.stderr


def test_assign_takes_a_given_plan(bwplan, tmp_path):
    plan = tmp_path / "sas_plan"
    # the experiment's plan in another valid order: b8 first, then b6 and its stack
    plan.write_text("(move b8 b5 p5)\n(move b6 b3 p4)\n(move b9 b7 b6)\n(move b7 b4 b5)\n")
    assert bwplan("validate", PROBLEMS / "experiment.pddl", plan).returncode == 0
    out = bwplan(
        "assign", PROBLEMS / "experiment.pddl", "--plan", plan, "--policy", "trial1", "--json"
    )
    assert out.returncode == 0, out.stderr
    data = json.loads(out.stdout)
    assert [entry["action"] for entry in data["assignment"]][0].startswith("MOVE(b8")


def test_assign_refuses_an_invalid_plan(bwplan, tmp_path):
    plan = tmp_path / "sas_plan"
    plan.write_text(
        "(move b6 b3 p4)\n(move b6 p4 p5)\n"
    )  # both moves legal; the goal is not reached
    out = bwplan("assign", PROBLEMS / "experiment.pddl", "--plan", plan)
    assert out.returncode == 10 and "step" in out.stderr and out.stdout == ""
