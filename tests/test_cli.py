"""`bwplan run` and `bwplan validate` as a user calls them: output, files, exit codes."""

import json

import pytest
from conftest import PROBLEMS

# Each test takes the `bwplan` fixture: it runs in this process, and with --slow also in a
# fresh process; the last two need a process of their own.


def test_run_prints_vectors_plan_and_statistics(bwplan):
    out = bwplan("run", PROBLEMS / "paper-example.pddl")
    assert out.returncode == 0, out.stderr
    assert "initial  B = (0,3,0)  P = (1,0,2,0)" in out.stdout
    assert "goal     B = (0,0,1)  P = (0,3,2,0)" in out.stdout
    assert "1. MOVE(b3,b2,p2)" in out.stdout and "2. MOVE(b1,p1,b3)" in out.stdout
    assert (
        "planner astar, heuristic deadlocks" in out.stdout
    )  # the default: the fastest optimal search
    assert "expanded 2, generated 2" in out.stdout  # the lazy A*: the goal is its first child


def test_the_papers_heuristic_is_one_flag_away(bwplan):
    out = bwplan("run", PROBLEMS / "paper-example.pddl", "--heuristic", "paper")
    assert out.returncode == 0, out.stderr
    assert "1. MOVE(b3,b2,p2)" in out.stdout and "2. MOVE(b1,p1,b3)" in out.stdout
    assert "heuristic paper" in out.stdout and "expanded 3, generated 18" in out.stdout


def test_every_command_summary_reads_whole(bwplan):
    out = bwplan("--help")
    commands = out.stdout.split("Commands:", 1)[1].split("Exit codes", 1)[0]
    lines = [line for line in commands.splitlines() if line.strip()]
    assert len(lines) >= 10 and not [line for line in lines if line.rstrip().endswith("...")]


def test_json_output(bwplan):
    out = bwplan("run", PROBLEMS / "partial-goal.pddl", "--json")
    data = json.loads(out.stdout)
    assert data["status"] == "solved" and data["length"] == 3
    assert data["planner"] == "astar" and data["heuristic"] == "deadlocks"
    assert data["initial"] == {"B": [2, 3, 0], "P": [1, 0, 0]}
    assert data["goal"] == {"B": [None, None, 1], "P": [None, 2, None]}
    assert all(len(step) == 3 for step in data["plan"])
    assert {"expanded", "generated", "seconds"} <= data.keys()


def test_plan_file_round_trips_through_validate(bwplan, tmp_path):
    plan = tmp_path / "sas_plan"
    out = bwplan("run", PROBLEMS / "paper-example.pddl", "--plan-file", plan)
    assert out.returncode == 0
    assert plan.read_text() == "(move b3 b2 p2)\n(move b1 p1 b3)\n; cost = 2 (unit cost)\n"
    check = bwplan("validate", PROBLEMS / "paper-example.pddl", plan)
    assert (check.returncode, check.stdout.strip()) == (0, "plan valid: 2 steps reach the goal")


def test_invalid_plan_exit_code(bwplan, tmp_path):
    plan = tmp_path / "bad_plan"
    plan.write_text("(move b1 p1 b3)\n(move b1 b3 p2)\n")
    check = bwplan("validate", PROBLEMS / "paper-example.pddl", plan)
    assert check.returncode == 10
    assert "after 2 steps the goal" in check.stdout


def test_unsolvable_and_limit_exit_codes(bwplan):
    unsolvable = bwplan("run", PROBLEMS / "unsolvable.pddl", "--json")
    assert unsolvable.returncode == 10
    data = json.loads(unsolvable.stdout)
    assert (data["status"], data["plan"], data["length"]) == ("unsolvable", [], None)
    limited = bwplan(
        "run", PROBLEMS / "larger.pddl", "--heuristic", "blind", "--max-expansions", "5", "--json"
    )
    assert limited.returncode == 11
    assert json.loads(limited.stdout)["status"] == "limit"


def test_input_error_is_one_positioned_line_without_traceback(bwplan, write):
    path = write(
        "bad.pddl", "(define (problem p)\n  (:domain blockworld)\n  (:objects b1 - block\n"
    )
    out = bwplan("run", path)
    assert out.returncode == 3
    first = out.stderr.splitlines()[0]
    assert first.startswith(f"bwplan: error: {path}:3:23: unexpected end of file")
    assert "Traceback" not in out.stderr


def test_usage_errors_exit_2(bwplan):
    out = bwplan("run", PROBLEMS / "paper-example.pddl", "--planner", "nope")
    assert out.returncode == 2
    assert "unknown planner 'nope'" in out.stderr and "astar" in out.stderr
    assert bwplan("run", PROBLEMS / "paper-example.pddl", "--max-expansions", "0").returncode == 2


def _usage_error(out, message):
    assert out.returncode == 2, out.stderr
    assert out.stderr.strip().splitlines()[-1].endswith(message), out.stderr


def test_float_options_refuse_nan_and_inf(bwplan):
    # click.FloatRange lets nan through: --timeout nan ran with no time limit
    for option, value in [
        ("--timeout", "nan"),
        ("--timeout", "inf"),
        ("--timeout", "-inf"),
        ("--max-memory", "nan"),
        ("--max-memory", "inf"),
    ]:
        out = bwplan("run", PROBLEMS / "experiment.pddl", option, value, timeout=60)
        _usage_error(out, f"Invalid value for '{option}': '{value}' is not a finite number.")
    out = bwplan("run", PROBLEMS / "experiment.pddl", "--timeout", "0")
    _usage_error(out, "0.0 is not in the range x>0.")


def test_weight_is_a_finite_number_of_at_least_1_for_wastar_only(bwplan, tmp_path):
    # --weight -1 searched forever; --weight with another planner was ignored
    problem = PROBLEMS / "experiment.pddl"
    for value in ("-1", "0.5", "nan", "inf"):
        out = bwplan("run", problem, "--planner", "wastar", "--weight", value, timeout=60)
        assert out.returncode == 2 and "Invalid value for '--weight'" in out.stderr, out.stderr
    for command, planner in [
        (["run", problem], "astar"),
        (["run", problem, "--anytime"], "anytime"),
        (["tree", problem, tmp_path / "tree.json"], "astar"),
    ]:
        out = bwplan(*command, "--weight", "2", timeout=60)
        _usage_error(out, f"--weight is for --planner wastar, not {planner}")
        assert len(out.stderr.splitlines()) == 1 and out.stdout == ""
    assert list(tmp_path.iterdir()) == []
    out = bwplan("run", problem, "--planner", "wastar", "--weight", "1", "--json", timeout=60)
    assert out.returncode == 0 and json.loads(out.stdout)["length"] == 4  # W = 1 is A*


def test_help_documents_exit_codes_and_examples(bwplan):
    out = bwplan("run", "--help")
    assert "Exit codes:" in out.stdout and "11  stopped by a limit" in out.stdout
    assert "bwplan run problems/paper-example.pddl" in out.stdout


def test_validate_uses_the_free_facts_bwplan_derives(bwplan, write, tmp_path):
    text = (PROBLEMS / "paper-example.pddl").read_text()
    problem = write("p.pddl", text.replace("(free b1) (free b3) (free p2) (free p4)", ""))
    plan = write("sas_plan", "(move b3 b2 p2)\n(move b1 p1 b3)\n")
    check = bwplan("validate", problem, plan)
    assert (check.returncode, check.stdout.strip()) == (0, "plan valid: 2 steps reach the goal")


@pytest.mark.slow
def test_a_reader_that_stops_early_ends_the_output_quietly(tmp_path):
    import subprocess
    import sys

    from blockworld.bench.generate import generate

    path = tmp_path / "long.pddl"
    path.write_text(generate(300, 3, seed=7, colours=False))  # a plan of thousands of lines
    proc = subprocess.Popen(
        [sys.executable, "-m", "blockworld", "run", path, "--planner", "towers"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert proc.stdout.read(100).startswith(b"initial")
    proc.stdout.close()  # as `| head -c 100` does
    err = proc.stderr.read()
    assert proc.wait(timeout=300) == 141 and err == b""


@pytest.mark.slow
def test_a_plain_run_imports_no_exporter_and_no_numeric_library(tmp_path):
    # start-up: `bwplan run` without --tree or --table needs neither the search-tree
    # modules (networkx) nor numpy (csv is not checked: on a cold entry-point cache the
    # scan imports importlib.metadata, which imports it)
    import os
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from blockworld.cli import main\n"
        "try:\n"
        f"    main(['run', {str(PROBLEMS / 'paper-example.pddl')!r}, '--quiet'])\n"
        "except SystemExit as stop:\n"
        "    assert stop.code == 0, stop.code\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('networkx', 'numpy')\n"
        "             or m.startswith(('blockworld.tree.record', 'blockworld.tree.formats'))))\n"
    )
    for cache in ("warm", tmp_path):  # the user's entry-point cache, then a cold one
        env = dict(os.environ) if cache == "warm" else {**os.environ, "XDG_CACHE_HOME": str(cache)}
        done = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=120, env=env
        )
        assert done.returncode == 0, done.stderr
        assert "MOVE(b3,b2,p2)" in done.stdout
        assert done.stdout.strip().splitlines()[-1] == "[]", cache
