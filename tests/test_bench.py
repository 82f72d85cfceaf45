"""`bwplan bench`: runs in separate processes, checked plans, summaries, CSV and JSON."""

import csv
import io
import json

import pytest
from conftest import IPC_DIR, PROBLEMS, run_cli

from blockworld.bench.measure import RunSpec, run
from blockworld.bench.report import summarize
from blockworld.bench.suite import (
    Progress,
    Record,
    ipc_suite,
    planner_labels,
    random_suite,
    run_suite,
)
from blockworld.errors import UsageError


def test_random_suite_is_seeded_and_distinct():
    first, again = random_suite(5, 3, 3, seed=4), random_suite(5, 3, 3, seed=4)
    assert first == again and len({p.text for p in first}) == 3
    assert [p.name for p in first] == ["random-5-3-4", "random-5-3-5", "random-5-3-6"]


@pytest.mark.slow
def test_cli_bench_table_summary_and_files(tmp_path):
    out = run_cli(
        "bench",
        "--blocks",
        5,
        "--places",
        3,
        "--count",
        2,
        "--planners",
        "astar,towers",
        "--reference",
        "astar",
        "--timeout",
        30,
        "--out",
        tmp_path,
    )
    assert out.returncode == 0, out.stderr
    assert out.stderr == ""  # no progress bar when stderr is not a terminal
    rows = list(csv.DictReader(io.StringIO((tmp_path / "runs.csv").read_text())))
    assert [(r["problem"], r["planner"]) for r in rows] == [
        ("random-5-3-1", "astar"),
        ("random-5-3-1", "towers"),
        ("random-5-3-2", "astar"),
        ("random-5-3-2", "towers"),
    ]
    assert all(r["status"] == "solved" and r["valid"] == "True" for r in rows)
    assert all(int(r["bound"]) <= int(r["length"]) for r in rows)
    for optimal, other in zip(rows[::2], rows[1::2], strict=False):
        assert int(optimal["length"]) <= int(other["length"])
    data = json.loads((tmp_path / "bench.json").read_text())
    towers = next(s for s in data["summary"] if s["planner"] == "towers")
    assert towers["solved"] == 2 and towers["reference"] == "astar" and towers["speedup"] > 0
    assert "towers: solved 2/2" in out.stdout and "vs astar on 2 both solved" in out.stdout


@pytest.mark.slow
def test_bench_bad_reference_planners_and_timeout_are_usage_errors(tmp_path):
    # as compare: an unknown reference or no planner stops before any run (they exited 0)
    problem = PROBLEMS / "paper-example.pddl"
    for args, message in [
        (["--reference", "nope"], "bwplan: error: --reference: unknown planner 'nope' (known: "),
        (
            ["--reference", "astar,towers"],
            "bwplan: error: --reference names one planner, or 'none': got 'astar,towers'",
        ),
        (["--planners", ""], "bwplan: error: --planners names no planner"),
        (
            ["--planners", " , ", "--reference", "astar"],
            "bwplan: error: --planners names no planner",
        ),
        (
            ["--timeout", "nan"],
            "Error: Invalid value for '--timeout': 'nan' is not a finite number.",
        ),
    ]:
        out = run_cli("bench", problem, *args, "--out", tmp_path / "out", timeout=120)
        assert out.returncode == 2, out.stderr
        assert out.stderr.strip().splitlines()[-1].startswith(message) and out.stdout == "", (
            out.stderr
        )
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_a_failing_run_is_an_error_row_with_its_message():
    got = run(RunSpec("paper", (PROBLEMS / "paper-example.pddl").read_text(), "astar/nosuch", 10))
    assert got.status == "error" and "unknown heuristic 'nosuch'" in got.reason
    assert got.seconds > 0 and got.memory_mb > 0


def record(problem, planner, length, seconds):
    return Record(
        problem,
        planner,
        "solved",
        length,
        True,
        1,
        1,
        seconds,
        seconds,
        10.0,
        bound=2,
        optimum=None,
    )


def test_summary_counts_length_disagreements_and_speedups():
    records = [
        record("a", "ref", 2, 4.0),
        record("a", "new", 2, 1.0),
        record("b", "ref", 3, 2.0),
        record("b", "new", 4, 1.0),
        record("c", "ref", 3, 9.0),
        record("c", "new", 3, 1.0),
    ]
    ref, new = summarize(records, ["ref", "new"], "ref")
    assert (new["both_solved"], new["same_length"], new["speedup"]) == (3, 2, 4.0)
    assert ref["speedup"] == 1.0 and new["median_seconds"] == 1.0
    assert (new["median_length_over_bound"], new["max_length_over_bound"]) == (1.5, 2.0)


@pytest.mark.slow
def test_dask_executor_runs_the_same_batch():
    pytest.importorskip("dask.distributed")
    suite = random_suite(4, 3, 2, seed=1)
    local = run_suite(suite, ["towers"], 10, jobs=1)
    on_dask = run_suite(suite, ["towers"], 10, jobs=1, executor="dask")
    assert [(r.problem, r.length, r.valid) for r in on_dask] == [
        (r.problem, r.length, r.valid) for r in local
    ]


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_progress_bar_only_on_a_terminal():
    quiet, shown = Progress(2, io.StringIO()), Progress(2, _Terminal())
    for progress in (quiet, shown):
        progress.step("astar random-9-5-1")
        progress.close()
    assert quiet.stream.getvalue() == ""
    assert "1/2 astar random-9-5-1" in shown.stream.getvalue()


def test_ipc_suite_knows_the_optimum_only_with_one_place_per_block():
    path = IPC_DIR / "probBLOCKS-4-1.pddl"
    assert [p.optimum for p in ipc_suite([path])] == [5]
    assert [p.optimum for p in ipc_suite([path], places=3)] == [None]


def test_planner_labels_give_the_heuristic_only_where_it_is_taken():
    assert planner_labels("astar, bfs,towers,idastar/st", "in-position") == [
        "astar/in-position",
        "bfs",
        "towers",
        "idastar/st",
    ]
    with pytest.raises(UsageError, match="unknown planner 'nosuch'"):
        planner_labels("astar,nosuch")
    with pytest.raises(UsageError, match="takes no heuristic"):
        planner_labels("bfs/st")
    with pytest.raises(UsageError, match="unknown heuristic 'nosuch'"):
        planner_labels("astar", "nosuch")
