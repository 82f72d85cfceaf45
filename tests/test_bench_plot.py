"""`bwplan bench --plot`: the cactus plot and plan length against the optimum."""

import xml.etree.ElementTree as ET

import pytest
from conftest import PROBLEMS, run_cli

from blockworld.bench.plot import check_path, figure, optima, proven_optimal
from blockworld.bench.suite import Record
from blockworld.errors import UsageError


def rec(problem, planner, seconds, length=5, status="solved", valid=True, bound=3, optimum=None):
    return Record(
        problem,
        planner,
        status,
        length if status == "solved" else None,
        valid,
        1,
        1,
        seconds,
        seconds,
        10.0,
        bound,
        optimum,
    )


def test_which_labels_are_optimal():
    assert proven_optimal("astar") and proven_optimal("astar/in-position") and proven_optimal("bfs")
    assert not proven_optimal("towers") and not proven_optimal("wastar/deadlocks")
    assert not proven_optimal("astar/paper-printed")  # it overestimates


def test_the_optimum_is_optimal_md_or_what_every_optimal_run_found():
    records = [
        rec("ipc", "towers", 1, length=9, optimum=7),  # OPTIMAL.md, beside IPC files
        rec("agree", "astar", 1, length=6),
        rec("agree", "bfs", 1, length=6),
        rec("agree", "towers", 1, length=8),
        rec("disagree", "astar", 1, length=6),
        rec("disagree", "bfs", 1, length=7),
        rec("only-towers", "towers", 1, length=8),
        rec("invalid", "astar", 1, length=2, valid=False),
        rec("timeout", "astar", 1, status="timeout", valid=None),
    ]
    assert optima(records) == {"ipc": 7, "agree": 6}


def test_the_panels_hold_the_runs():
    records = [
        rec("a", "astar", 0.5, length=4),
        rec("a", "towers", 0.2, length=6),
        rec("b", "astar", 2.0, length=5),
        rec("b", "towers", 0.3, length=5),
        rec("c", "astar", 9.0, status="timeout", valid=None),
        rec("c", "towers", 0.4, length=9, valid=False),
    ]  # an invalid plan is not solved
    cactus, quality = figure(records, ["astar", "towers"]).axes
    assert cactus.get_xscale() == "log"
    steps = {
        line.get_label(): (list(line.get_xdata()), list(line.get_ydata()))
        for line in cactus.get_lines()
        if not line.get_label().startswith("_")
    }
    # solved problems over time, held to the longest run (9 s)
    assert steps == {
        "astar (2/3)": ([0.5, 2.0, 9.0], [1, 2, 2]),
        "towers (2/3)": ([0.2, 0.3, 9.0], [1, 2, 2]),
    }
    points = sorted(
        (round(x), y)
        for line in quality.get_lines()
        if line.get_linestyle() == "None"
        for x, y in zip(line.get_xdata(), line.get_ydata(), strict=False)
    )
    # astar is optimal: its lengths are the optima (4 and 5), towers' 6 is against 4
    assert points == [(4, 4), (4, 6), (5, 5), (5, 5)]


def test_problems_without_an_optimum_are_drawn_against_the_bound():
    records = [rec("a", "towers", 0.1, length=6, bound=3)]
    _, quality = figure(records, ["towers"]).axes
    (line,) = [line for line in quality.get_lines() if line.get_linestyle() == "None"]
    assert (list(line.get_xdata()), list(line.get_ydata()), line.get_markerfacecolor()) == (
        [3],
        [6],
        "none",
    )  # hollow: a bound, not an optimum
    assert "bound" in quality.get_xlabel()


def test_only_png_and_svg():
    assert (check_path("a.PNG"), check_path("b.svg")) == ("png", "svg")
    with pytest.raises(UsageError, match="must end in .png or .svg"):
        check_path("c.pdf")


@pytest.mark.slow
@pytest.mark.parametrize("suffix", [".svg", ".png"])
def test_cli_plots_a_tiny_suite(tmp_path, suffix):
    path = tmp_path / f"bench{suffix}"
    out = run_cli(
        "bench",
        PROBLEMS / "paper-example.pddl",
        PROBLEMS / "partial-goal.pddl",
        "--planners",
        "astar,towers",
        "--reference",
        "astar",
        "--timeout",
        30,
        "--plot",
        path,
    )
    assert out.returncode == 0, out.stderr
    if suffix == ".png":
        from PIL import Image

        with Image.open(path) as image:
            image.verify()
            assert image.size == (1000, 400)
        return
    texts = {"".join(t.itertext()) for t in ET.parse(path).iter("{http://www.w3.org/2000/svg}text")}
    comments = path.read_text()  # matplotlib writes each text as a path, named in a comment
    for label in (
        "astar (2/2)",
        "towers (2/2)",
        "problems solved",
        "plan length (moves)",
        "Problems solved within a time",
        "Plan length against the optimum",
    ):
        assert f"<!-- {label} -->" in comments or label in texts, label


@pytest.mark.slow
def test_a_bad_plot_name_is_a_usage_error_before_any_run(tmp_path):
    out = run_cli(
        "bench",
        "--blocks",
        9,
        "--places",
        5,
        "--count",
        50,
        "--planners",
        "astar",
        "--reference",
        "none",
        "--plot",
        tmp_path / "bench.pdf",
    )
    assert (out.returncode, out.stdout) == (2, "")  # no table: nothing ran
    assert (
        out.stderr
        == f"bwplan: error: --plot {tmp_path / 'bench.pdf'}: the file must end in .png or .svg\n"
    )
    assert list(tmp_path.iterdir()) == []
