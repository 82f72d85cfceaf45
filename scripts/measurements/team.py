"""The least makespan by team (docs/assignment.md#the-team): the fewest-moves plan of the
experiment, larger.pddl and a random 20-block / 6-place problem, scheduled by the `makespan`
policy for the shipped teams, 1 + 1 (`cells/default.toml`), 2 + 1 (`cells/two-operators.toml`),
1 + 2 (`cells/two-robots.toml`) and 2 + 2 (`cells/team.toml`), each as shipped and with
`min_operator_share = 0.5`.

A row per problem, team and share: the makespan, whether CP-SAT proved it (`optimal`) or its
time limit stopped it (`feasible (time limit)`), and the policy's seconds (wall), the median of
`runs` runs (the random problem: one run, as its solves meet the limit).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Any

from .core import PROBLEMS, ROOT, Figure, Result, Results, markdown, median, random_task, say

TEAMS = {  # team -> its shipped cell file
    "1 + 1": "cells/default.toml",
    "2 + 1": "cells/two-operators.toml",
    "1 + 2": "cells/two-robots.toml",
    "2 + 2": "cells/team.toml",
}
SHARE = 0.5  # the second column: the operators do at least half of the moves


def team_makespan(runs: int = 3, blocks: int = 20, places: int = 6, seed: int = 1) -> Result:
    """The rows of the module docstring, and a figure per row (`makespan`, `seconds`)."""
    import blockworld as bw
    from blockworld.hrc.report import load_cell

    problems = [
        ("experiment", bw.load(PROBLEMS / "experiment.pddl"), runs),
        ("larger", bw.load(PROBLEMS / "larger.pddl"), runs),
        (f"random {blocks} / {places}", random_task(blocks, places, seed), 1),
    ]
    rows: list[dict[str, Any]] = []
    found: dict[str, Figure] = {}
    for problem, task, repeat in problems:
        plan = bw.solve(task).plan
        for team, path in TEAMS.items():
            shipped = load_cell(str(ROOT / path))
            for share in (None, SHARE):
                cell = (
                    shipped
                    if share is None
                    else dataclasses.replace(shipped, min_operator_share=share)
                )
                seconds, assignment = [], None
                for _ in range(repeat):
                    start = time.perf_counter()
                    assignment = bw.assign(task, plan, "makespan", cell)
                    seconds.append(time.perf_counter() - start)
                assert assignment is not None
                key = f"{problem} {team} share {share or 0}"
                row = {
                    "problem": problem,
                    "moves": len(plan.steps),
                    "team": team,
                    "cell": path,
                    "share": share,
                    "makespan": assignment.makespan_seconds,
                    "schedule": assignment.schedule,
                    "seconds": [round(s, 4) for s in seconds],
                }
                rows.append(row)
                say(", ".join(f"{k} {v}" for k, v in row.items()))
                found[f"{key} makespan"] = median([assignment.makespan_seconds])
                found[f"{key} seconds"] = median(seconds)
    return Result(
        found,
        rows,
        {"random problem": f"bwplan generate --blocks {blocks} --places {places} --seed {seed}"},
    )


def team_table(results: Results) -> str:
    """Problem (moves), team, cell file, the makespan as shipped and with the share, and the
    policy's seconds for both; * marks a schedule the time limit stopped before its proof."""
    rows: dict[tuple[str, str], dict[Any, dict[str, Any]]] = {}
    for row in results.rows("team-makespan"):
        rows.setdefault((row["problem"], row["team"]), {})[row["share"]] = row
    lines = []
    for (problem, team), by_share in rows.items():
        plain, shared = by_share[None], by_share[SHARE]
        f = results.of("team-makespan", f"{problem} {team} share ")

        def makespan(row: dict[str, Any]) -> str:
            return f"{row['makespan']:.1f} s" + ("" if row["schedule"] == "optimal" else "\\*")

        lines.append(
            [
                f"{problem} ({plain['moves']})",
                team,
                f"`{plain['cell']}`",
                makespan(plain),
                makespan(shared),
                f"{f('0 seconds')['value']:.2f} / {f(f'{SHARE} seconds')['value']:.2f} s",
            ]
        )
    header = [
        "problem (moves)",
        "team",
        "cell file",
        "makespan",
        f"with share {SHARE}",
        "solved in",
    ]
    return markdown(header, lines)
