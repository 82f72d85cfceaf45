"""Plans chosen for the cell's time (`--objective makespan`) on held-out problems
(docs/assignment.md#figures).

Three parts, a row per problem and team:

- `named`: the experiment with min_operator_share = 0.5, with and without
  one_agent_per_tower, and larger.pddl, with the default cell;
- `small`: random problems of 4 to 8 blocks on 5 places (`bwplan generate`, seeds from 5000
  on: none of them is a test's), for the default cell's operator and robot (1+1) and for two
  of each (2+2, the default durations);
- `large`: random problems of 12, 16 and 20 blocks on 5 places, 1+1.

Each row: whether the search proved its plan optimal and how long it took, the makespan and
the proven bound, the plan's moves, and the fewest-moves plan (A* with deadlocks) scheduled
by the `makespan` policy beside it. Every chosen schedule is replayed by the timeline checker
inside `choose`; the plan is validated here once more.

The limits are CPU seconds of the measurement's process: bwplan's deadlines read
`time.monotonic`, which this measurement points at `time.process_time` while it runs, so a
busy machine slows the run down without cutting the searches short (`seconds` is CPU time,
`wall_seconds` the wall time beside it).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from .core import PROBLEMS, Figure, Result, Results, count, markdown, median, random_task, say

SEED = 5000  # held out: the tests use seeds below 1100
PLACES = 5
SHARE, SHARED_TOWERS = "1+1, share 0.5", "1+1, share 0.5, one_agent_per_tower off"
NAMED_TEAMS = {"experiment": (SHARE, SHARED_TOWERS), "larger": ("1+1",)}


def makespan_objective(
    small: str = "4,5,6,7,8",
    large: str = "12,16,20",
    problems: int = 20,
    large_problems: int = 5,
    small_limit: float = 10.0,
    large_limit: float = 60.0,
) -> Result:
    """The rows of the module docstring, and their figures (`figures`)."""
    with _cpu_clock():
        rows = _rows(
            [int(b) for b in small.split(",") if b],
            [int(b) for b in large.split(",") if b],
            problems,
            large_problems,
            small_limit,
            large_limit,
        )
    return figures(rows)


@contextmanager
def _cpu_clock() -> Iterator[None]:
    wall = time.monotonic
    time.monotonic = time.process_time  # the limits in CPU seconds (module docstring)
    try:
        yield
    finally:
        time.monotonic = wall


def _cells() -> dict[str, Any]:
    from blockworld.hrc.cellfile import CellFile, default_cell_file

    default = default_cell_file()
    agents = {}
    for name, like in (("human", "human"), ("robot", "robot"), ("human2", "human")):
        agents[name] = dataclasses.replace(default.agents[like], name=name)
    agents["robot2"] = dataclasses.replace(default.agents["robot"], name="robot2")
    share = dataclasses.replace(default, min_operator_share=0.5)
    return {
        "1+1": default,
        "2+2": CellFile("<two operators, two robots>", agents),
        SHARE: share,
        SHARED_TOWERS: dataclasses.replace(share, one_agent_per_tower=False),
    }


def measure(task: Any, cell: Any, limit: float) -> dict[str, Any]:
    """One problem with one cell: the choice within `limit` CPU seconds and its reference."""
    import blockworld as bw
    from blockworld.hrc.objective import choose
    from blockworld.task.plan import validate_task

    began, cpu = time.perf_counter(), time.process_time()
    fewest = bw.solve(task, timeout=limit).plan
    choice = choose(task, cell, fewest, max(0.5, limit - (time.process_time() - cpu)))
    row: dict[str, Any] = {
        "proven": choice.proven,
        "seconds": round(time.process_time() - cpu, 3),
        "wall_seconds": round(time.perf_counter() - began, 3),
        "bound": choice.lower_bound / 1000,
        "expanded": choice.expanded,
    }
    if choice.run is not None:
        if not validate_task(task, choice.run.assembly.plan).valid:
            raise AssertionError("the chosen plan does not pass the validator")
        row.update(moves=choice.run.assembly.n, makespan=choice.run.timeline.makespan / 1000)
    if choice.fewest is not None:
        row.update(
            fewest_moves=choice.fewest.assembly.n,
            fewest_makespan=choice.fewest.timeline.makespan / 1000,
            fewest_status=choice.fewest.assignment.status,
        )
    return row


def _rows(
    small: list[int],
    large: list[int],
    problems: int,
    large_problems: int,
    small_limit: float,
    large_limit: float,
) -> list[dict[str, Any]]:
    import blockworld as bw

    cells = _cells()
    rows: list[dict[str, Any]] = []

    def add(part: str, name: str, team: str, task: Any, limit: float) -> None:
        row = {"part": part, "problem": name, "team": team, "blocks": task.world.n}
        row.update(measure(task, cells[team], limit))
        rows.append(row)
        say(", ".join(f"{k} {v}" for k, v in row.items()))

    for name, teams in NAMED_TEAMS.items():
        task = bw.load(PROBLEMS / f"{name}.pddl")
        for team in teams:
            add("named", f"{name}.pddl", team, task, small_limit)
    for blocks in small:
        for k in range(problems):
            task = random_task(blocks, PLACES, SEED + k)
            for team in ("1+1", "2+2"):
                add("small", f"{blocks}/{PLACES} #{k}", team, task, small_limit)
    for blocks in large:
        for k in range(large_problems):
            task = random_task(blocks, PLACES, SEED + k)
            add("large", f"{blocks}/{PLACES} #{k}", "1+1", task, large_limit)
    return rows


def _key(row: dict[str, Any]) -> str:
    what = row["problem"] if row["part"] == "named" else f"{row['blocks']}/{PLACES}"
    return f"{row['part']} {what} {row['team']}"


def figures(rows: list[dict[str, Any]]) -> Result:
    """Per part, problem (or size) and team: proofs, CPU time, the gap (makespan - bound) /
    bound, and how often and by how much the plan chosen for time beats the fewest-moves plan
    scheduled by `makespan` (saving in s and %, extra moves)."""
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in rows:
        groups.setdefault(_key(row), []).append(row)
    found: dict[str, Figure] = {}
    for key, group in groups.items():
        found[f"{key} proven"] = count(sum(r["proven"] for r in group), len(group))
        found[f"{key} cpu"] = median(r["seconds"] for r in group)
        found[f"{key} wall"] = median(r["wall_seconds"] for r in group)
        planned = [r for r in group if "makespan" in r]
        found[f"{key} with plan"] = count(len(planned), len(group))
        if planned:
            found[f"{key} gap"] = median(
                (100 * (r["makespan"] - r["bound"]) / r["bound"] for r in planned), "%"
            )
        both = [r for r in planned if "fewest_makespan" in r]
        wins = [r for r in both if r["makespan"] < r["fewest_makespan"]]
        found[f"{key} sooner"] = count(len(wins), len(both))
        if wins:
            found[f"{key} saving"] = median(r["fewest_makespan"] - r["makespan"] for r in wins)
            found[f"{key} saving %"] = median(
                (100 * (r["fewest_makespan"] - r["makespan"]) / r["fewest_makespan"] for r in wins),
                "%",
            )
            found[f"{key} extra moves"] = median((r["moves"] - r["fewest_moves"] for r in wins), "")
            found[f"{key} wins with more moves"] = count(
                sum(r["moves"] > r["fewest_moves"] for r in wins), len(wins)
            )
    return Result(found, rows)


def _groups(results: Results) -> dict[str, list[dict[str, Any]]]:
    groups: dict[str, list[dict[str, Any]]] = {}
    for row in results.rows("makespan-objective"):
        groups.setdefault(_key(row), []).append(row)
    return groups


def proofs_table(results: Results) -> str:
    """Proven optimal within the limit: the named problems and the small random ones."""
    lines = []
    for key, group in _groups(results).items():
        if group[0]["part"] == "large":
            continue
        f = results.of("makespan-objective", key + " ")
        first = group[0]
        problem = first["problem"] if first["part"] == "named" else f"{first['blocks']}/{PLACES}"
        lines.append(
            [
                problem,
                first["team"],
                f"{f('proven')['value']:g}/{len(group)}",
                f"{f('cpu')['value']:.2f} s",
                f"{f('cpu')['high']:.2f} s",
                f"{f('gap')['high']:.1f} %",
            ]
        )
    header = ["problem", "cell", "proven", "median CPU", "largest CPU", "largest gap"]
    return markdown(header, lines)


def large_table(results: Results) -> str:
    """Up to 20 blocks: a plan and a bound within the limit, and the gap."""
    lines = []
    for key, group in _groups(results).items():
        if group[0]["part"] != "large":
            continue
        f = results.of("makespan-objective", key + " ")
        gap = f("gap")
        lines.append(
            [
                f"{group[0]['blocks']}/{PLACES}",
                f"{f('with plan')['value']:g}/{len(group)}",
                f"{f('proven')['value']:g}/{len(group)}",
                f"{gap['value']:.1f} %",
                f"{gap['high']:.1f} %",
                f"{f('cpu')['high']:.0f} s",
            ]
        )
    header = [
        "blocks/places",
        "plan and bound",
        "proven",
        "median gap",
        "largest gap",
        "largest CPU",
    ]
    return markdown(header, lines)


def savings_table(results: Results) -> str:
    """How often and by how much the plan chosen for time beats the fewest-moves plan."""
    lines = []
    for key, group in _groups(results).items():
        if group[0]["part"] != "small":
            continue
        f = results.of("makespan-objective", key + " ")
        sooner = f("sooner")
        if sooner["value"]:
            saving, percent = f("saving"), f("saving %")
            more = f("wins with more moves")
            cells = [
                f"{saving['value']:.1f} s",
                f"{saving['high']:.1f} s",
                f"{percent['value']:.1f} %",
                f"{percent['high']:.1f} %",
                f"{more['value']:g}",
                f"{f('extra moves')['high']:g}",
            ]
        else:
            cells = ["-"] * 6
        lines.append(
            [
                f"{group[0]['blocks']}/{PLACES}",
                group[0]["team"],
                f"{sooner['value']:g}/{sooner['runs']}",
                *cells,
            ]
        )
    header = [
        "blocks/places",
        "cell",
        "sooner",
        "median saving",
        "largest",
        "median saving %",
        "largest %",
        "wins with more moves",
        "most extra moves",
    ]
    return markdown(header, lines)
