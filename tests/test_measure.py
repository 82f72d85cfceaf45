"""scripts/measure.py, the measurements' runner: its registry lists, its docs pointers are
true, `compare` gives the ratios of two results files, `table` and `run` refuse bad input
with one line (exit 2); and, slow, two measurements end to end."""

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

import measure
import measurements
from measurements.core import Figure, Result, count, median

ROOT = Path(__file__).resolve().parent.parent
SCRIPT = ROOT / "scripts" / "measure.py"
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def _slug(heading: str) -> str:
    """A heading's anchor as GitHub makes it."""
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def _anchors(page: Path) -> set[str]:
    return {
        _slug(line.lstrip("#")) for line in page.read_text().splitlines() if line.startswith("#")
    }


def test_every_measurement_is_listed_with_its_doc_and_time(capsys):
    assert measure.main(["run", "--list"]) == 0
    listing = capsys.readouterr().out
    for m in measurements.MEASUREMENTS:
        line = next(line for line in listing.splitlines() if line.split()[:1] == [m.name])
        assert m.doc in line, line
        assert callable(m.function()) and isinstance(m.defaults(), dict)
        assert all(need in measurements.NEEDS for need in m.needs), m.needs
        page, _, anchor = m.doc.partition("#")
        assert anchor in _anchors(ROOT / page), m.doc
    assert len({m.name for m in measurements.MEASUREMENTS}) == len(measurements.MEASUREMENTS)
    assert any(m.quick for m in measurements.MEASUREMENTS)


def test_every_table_reads_registered_measurements(capsys):
    assert measure.main(["table", "--list"]) == 0
    listing = capsys.readouterr().out
    for t in measurements.TABLES:
        assert t.name in listing and callable(t.render())
        assert set(t.measurements) <= set(measurements.BY_NAME), t
        page, _, anchor = t.doc.partition("#")
        assert anchor in _anchors(ROOT / page), t.doc


def test_the_docs_name_the_runner_and_what_exists():
    """Each table's page prints it with `measure.py table NAME`, each measurement's page names
    it, every `measure.py run/table` names what is registered, every scripts/ path exists."""
    text = {page: " ".join(page.read_text().split()) for page in DOCS}  # a line may break a name
    for t in measurements.TABLES:
        assert f"measure.py table {t.name} " in text[ROOT / t.doc.partition("#")[0]], t.name
    for m in measurements.MEASUREMENTS:
        assert f"`{m.name}`" in text[ROOT / m.doc.partition("#")[0]] or re.search(
            rf"measure\.py run [^`\n]*\b{re.escape(m.name)}\b", text[ROOT / m.doc.partition("#")[0]]
        ), m.name
    for page, body in text.items():
        for names in re.findall(r"measure\.py run ((?:[a-z][\w-]* ?)+)", body):
            unknown = set(names.split()) - set(measurements.BY_NAME) - {"--all", "--out"}
            assert not unknown, (page.name, unknown)
        for name in re.findall(r"measure\.py table ([a-z][\w-]*)", body):
            assert name in measurements.TABLES_BY_NAME, (page.name, name)
        for path in re.findall(r"scripts/[\w/.-]+\.(?:py|sh|md)", body):
            assert (ROOT / path).exists(), (page.name, path)


def test_scripts_readme_indexes_every_file_and_measurement():
    readme = (ROOT / "scripts" / "README.md").read_text()
    rows = {line.split("|")[1].strip() for line in readme.splitlines() if line.startswith("| `")}
    files = {
        f"`{path.name}/`" if path.is_dir() else f"`{path.name}`"
        for path in (ROOT / "scripts").iterdir()
        if path.name != "README.md" and not path.name.startswith((".", "__"))
    }
    assert files <= rows, files - rows
    assert {f"`{m.name}`" for m in measurements.MEASUREMENTS} <= rows


def test_result_ratios_are_against_the_reference_in_the_same_run():
    result = Result(
        {"bare": median([0.02, 0.03, 0.025]), "ours": median([0.3, 0.2], reference="bare")}
    ).as_json()
    ours = result["figures"]["ours"]
    assert ours["value"] == 0.25 and ours["runs"] == 2 and (ours["low"], ours["high"]) == (0.2, 0.3)
    assert ours["ratio"] == pytest.approx(0.25 / 0.025)
    zero = Result({"a": Figure(0, 1), "b": Figure(1, 1, reference="a")}).as_json()
    assert zero["figures"]["b"]["ratio"] is None


def _results(tmp_path, name, figures, params=None):
    document = {
        "format": measure.FORMAT,
        "started": "2025-01-01T00:00:00+00:00",
        "machine": {"cpus": 2, "load_average": [1.0, 1.0, 1.0], "commit": "0" * 40},
        "measurements": {
            "startup": {"params": params or {"runs": 5}, **Result(figures).as_json()},
        },
    }
    path = tmp_path / name
    path.write_text(json.dumps(document))
    return path


def _compare_rows(out: str) -> dict[str, list[str]]:
    rows = {}
    for line in out.splitlines():
        cells = re.split(r"\s{2,}", line.strip())
        if len(cells) >= 4:
            rows[cells[0]] = cells[1:]
    return rows


def test_compare_gives_each_ratio_and_flags_large_changes(tmp_path, capsys):
    old = _results(
        tmp_path,
        "old.json",
        {
            "bare": median([0.02] * 3),
            "ours": median([0.2] * 3, reference="bare"),
            "solved": count(10, 10),
        },
    )
    new = _results(
        tmp_path,
        "new.json",
        {
            "bare": median([0.021] * 3),
            "ours": median([0.3] * 3, reference="bare"),
            "solved": count(9, 10),
        },
    )
    assert measure.main(["compare", str(old), str(new)]) == 0
    out = capsys.readouterr().out
    rows = _compare_rows(out)
    assert rows["bare"] == ["0.020 s", "0.021 s", "1.05"]  # within 20 %: not marked
    assert rows["ours"] == ["0.200 s", "0.300 s", "1.50", "!"]
    ratio_old, ratio_new = 0.2 / 0.02, 0.3 / 0.021
    assert rows["ours / bare"][:3] == [
        f"{ratio_old:.2f}×",
        f"{ratio_new:.2f}×",
        f"{ratio_new / ratio_old:.2f}",
    ]
    assert rows["ours / bare"][3] == "!"
    assert rows["solved"] == ["10/10", "9/10", "0.90"]
    assert "2 figure(s) changed by more than 20%" in out
    assert measure.main(["compare", str(old), str(new), "--threshold", "0.6"]) == 0
    assert "0 figure(s) changed by more than 60%" in capsys.readouterr().out


def test_compare_says_when_parameters_or_figures_differ(tmp_path, capsys):
    old = _results(tmp_path, "old.json", {"a": median([1.0])}, {"runs": 5})
    new = _results(tmp_path, "new.json", {"b": median([1.0])}, {"runs": 2})
    assert measure.main(["compare", str(old), str(new)]) == 0
    out = capsys.readouterr().out
    assert "startup (parameters differ)" in out
    assert _compare_rows(out)["a"][-1] == "gone" and _compare_rows(out)["b"][-1] == "new"


@pytest.mark.parametrize(
    "args, message",
    [
        (["run", "nosuch"], "no measurement 'nosuch'"),
        (["run", "startup", "-p", "runs=x"], "-p runs=x: expected int"),
        (["run", "startup", "-p", "nosuch=1"], "-p nosuch=1: no such parameter"),
        (["run", "startup", "-p", "runs"], "expected KEY=VALUE"),
        (["run", "startup", "-p", "camera.frames=3"], "'camera' is not among"),
        (["run", "startup", "--out", "/nonexistent/folder/r.json"], "no folder"),
        (["table", "nosuch", "r.json"], "no table 'nosuch'"),
        (["table", "camera"], "give the results file"),
    ],
)
def test_bad_usage_is_one_line_and_exit_2(args, message, capsys):
    assert measure.main(args) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and err.startswith("measure.py: ")


def test_bad_results_files_are_refused_where_they_are_wrong(tmp_path, capsys):
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "bwplan-measure/1",\n "measurements": {,}}')
    other = tmp_path / "other.json"
    other.write_text('{"runs": []}')
    good = _results(tmp_path, "good.json", {"a": median([1.0])})
    cases = [
        (["compare", str(broken), str(good)], f"{broken}:2:19: "),
        (["compare", str(good), str(other)], f"{other}: not a results file"),
        (["compare", str(good), str(tmp_path / "none.json")], "none.json: No such file"),
        (["table", "camera", str(good)], "no results of 'camera'"),
    ]
    for args, message in cases:
        assert measure.main(args) == 2, args
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, (args, err)


def test_a_named_measurement_this_machine_cannot_run_is_refused(monkeypatch, capsys):
    monkeypatch.setitem(measurements.NEEDS, "git", (lambda: False, "a git checkout"))
    assert measure.main(["run", "import-time"]) == 2
    assert "import-time needs git (a git checkout)" in capsys.readouterr().err


def test_a_failing_measurement_is_reported_not_raised(monkeypatch):
    """execute() runs in the measurement's own process: its error goes into the results."""
    for name, target in (("raises", "core:median"), ("no-result", "core:load_average")):
        entry = measurements.Measurement(name, target, "docs/performance.md", 1, "a test")
        monkeypatch.setitem(measurements.BY_NAME, name, entry)
    raised = measure.execute("raises", {"values": []})
    assert raised["error"] == "ValueError: no samples" and "Traceback" in raised["traceback"]
    wrong = measure.execute("no-result", {})
    assert wrong["error"].startswith("TypeError: core:load_average returned float")


@pytest.mark.slow
def test_two_measurements_end_to_end(tmp_path):
    out = tmp_path / "results.json"
    done = subprocess.run(
        [sys.executable, str(SCRIPT), "run", "startup", "memory", "-p", "runs=2",
         "-p", "memory.problems=6x3:0:3000", "--out", str(out)],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-2000:]
    data = json.loads(out.read_text())
    machine = data["machine"]
    assert machine["cpus"] >= 1 and len(machine["load_average"]) == 3
    assert machine["python"] and machine["packages"]["bwplan"]
    assert machine["commit"] is None or re.fullmatch(r"[0-9a-f]{40}", machine["commit"])
    startup = data["measurements"]["startup"]
    assert startup["params"] == {"runs": 2, "command": "bwplan run problems/paper-example.pddl"}
    ours = startup["figures"]["bwplan run problems/paper-example.pddl"]
    bare = startup["figures"]["python -c pass"]
    assert ours["runs"] == bare["runs"] == 2 and ours["reference"] == "python -c pass"
    assert ours["ratio"] == pytest.approx(ours["value"] / bare["value"])
    assert ours["low"] <= ours["value"] <= ours["high"]
    memory = data["measurements"]["memory"]["figures"]
    assert memory["6x3 stored states"]["value"] > 1000
    table = subprocess.run(
        [sys.executable, str(SCRIPT), "table", "memory", str(out)], capture_output=True, text=True
    )
    assert table.returncode == 0, table.stderr
    lines = table.stdout.splitlines()
    assert lines[0] == "| what | measurement | result |" and "`memory`" in lines[2]
    same = subprocess.run(
        [sys.executable, str(SCRIPT), "compare", str(out), str(out)], capture_output=True, text=True
    )
    assert same.returncode == 0 and "0 figure(s) changed" in same.stdout
    assert "1.00" in _compare_rows(same.stdout)["bwplan run problems/paper-example.pddl"]


@pytest.mark.slow
def test_team_makespan_rows_and_its_table_agree_with_the_assignment():
    """A small random problem: every team and share gets a row, the table prints them, and
    the experiment's 2 + 2 makespan is the one `assign` gives (9.2 s, docs/assignment.md)."""
    from measurements.core import Results
    from measurements.team import TEAMS, team_makespan, team_table

    result = team_makespan(runs=1, blocks=6, places=3, seed=2).as_json()
    rows = result["rows"]
    assert len(rows) == 3 * len(TEAMS) * 2
    both = {(r["problem"], r["team"], r["share"]): r for r in rows}
    assert both["experiment", "2 + 2", None]["makespan"] == 9.2
    assert (
        both["experiment", "1 + 1", 0.5]["makespan"]
        >= both["experiment", "1 + 1", None]["makespan"]
    )
    table = team_table(Results({"measurements": {"team-makespan": {**result, "params": {}}}}))
    lines = table.splitlines()
    assert len(lines) == 2 + 3 * len(TEAMS)
    assert lines[2].startswith(
        "| experiment (4) | 1 + 1 | `cells/default.toml` | 12.4 s | 24.0 s |"
    )
    assert any(line.startswith("| random 6 / 3 (") for line in lines)


@pytest.mark.slow
def test_reallocation_measures_each_refusal_to_every_screen():
    """Two refusals and takes per row, two event streams, a small random problem: every row
    and figure is there, the latencies are real times, and the table prints a line per row."""
    from measurements.core import Results
    from measurements.reallocation import CASES, reallocation, reallocation_table

    result = reallocation(refusals=2, screens=2, blocks=6, places=6).as_json()
    assert [r["case"] for r in result["rows"]] == list(CASES)
    for row in result["rows"]:
        assert row["refusals"] == 2 and row["screens"] == 2 and row["steps"] >= 2
        for kind in ("refuse", "take"):
            median, p90 = (
                result["figures"][f"{row['case']} {kind} {s}"] for s in ("median", "p90")
            )
            assert median["runs"] == p90["runs"] == 2 and 0 < median["value"] <= p90["value"]
        assert result["figures"][f"{row['case']} refuse answered median"]["value"] > 0
    table = reallocation_table(Results({"measurements": {"reallocation": result}}))
    assert len(table.splitlines()) == 2 + len(CASES)
    assert "| random 6 / 6 (" in table and "`cells/team.toml`" in table


def test_reallocation_solve_times_each_case_and_prints_its_table():
    """Two solves per case on a small random problem: a row and two figures per case, real
    times, and the table prints a line per row."""
    from measurements.core import Results
    from measurements.reallocation_solve import CASES, reallocation_solve, solve_table

    result = reallocation_solve(runs=2, blocks=6, places=4).as_json()
    assert len(result["rows"]) == len(CASES)
    for row in result["rows"]:
        median, p90 = (result["figures"][f"{row['case']} {s}"] for s in ("median", "p90"))
        assert median["runs"] == p90["runs"] == 2 and 0 < median["value"] <= p90["value"]
    table = solve_table(Results({"measurements": {"reallocation-solve": result}}))
    assert len(table.splitlines()) == 2 + len(CASES)
