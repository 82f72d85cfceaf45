"""Exhaustive checks on small random problems, against exact distances to the goal
(docs/performance.md#heuristics-and-search-in-process): evidence the docs quote as figures."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from .core import Figure, Result, random_task, say


def admissible(
    heuristics: str = "in-position,deadlocks,paper",
    blocks: int = 6,
    places: int = 3,
    seeds: int = 4,
) -> Result:
    """h(s) <= h*(s) on every reachable state of random problems of 2..`blocks` blocks on
    1..`places` places, seeds 0..`seeds`-1, complete and partial goals; each heuristic's mean
    h/h* at the largest size."""
    from blockworld.registry.entries import HEURISTICS
    from blockworld.search.exact import distances_to_goal

    names = heuristics.split(",")
    states = problems = 0
    violations = dict.fromkeys(names, 0)
    largest: dict[str, list[float]] = {name: [] for name in names}
    for b in range(2, blocks + 1):
        for p in range(1, places + 1):
            for seed in range(seeds):
                for partial in (False, True):
                    task = random_task(b, p, seed, partial)
                    dist = distances_to_goal(task.world, task.initial, task.goal)
                    problems += 1
                    states += len(dist)
                    for name in names:
                        h = HEURISTICS.get(name).make(task.world, task.goal)
                        for s, d in dist.items():
                            v = h(s)
                            violations[name] += v > d
                            if (b, p) == (blocks, places):
                                largest[name].append(v / d if d else 1.0)
        say(f"admissible: up to {b} blocks, {states:,} states")
    figures = {"states": Figure(states, problems, "", "total")}
    for name in names:
        figures[f"{name} h > h*"] = Figure(violations[name], states, "", "total")
        ratios = largest[name]
        if ratios:  # none when no problem of that size can reach its goal
            figures[f"{name} h/h* at {blocks}/{places}"] = Figure(
                sum(ratios) / len(ratios), len(ratios), "", "mean"
            )
    return Result(figures)


def constructive(blocks: int = 6, places: str = "2,3,4", seeds: int = 6) -> Result:
    """Is every constructive move (a clear block onto its goal support, that support clear
    and a place or a block in position) on an optimal plan with named places? h*(s) = 1 +
    h*(after the move), checked on every reachable state that can reach the goal. Evidence,
    not proof: bwplan orders these moves first and prunes nothing on their account."""
    from blockworld.heuristics.positions import PositionAnalysis
    from blockworld.search.exact import distances_to_goal

    tested = failed = problems = 0
    counterexamples: list[dict[str, Any]] = []
    for b in range(2, blocks + 1):
        for p in map(int, places.split(",")):
            for seed in range(seeds):
                for partial in (False, True):
                    task = random_task(b, p, seed, partial)
                    analysis = PositionAnalysis(task.world, task.goal)
                    dist = distances_to_goal(task.world, task.initial, task.goal)
                    problems += 1
                    for state, optimum in dist.items():
                        for move in _constructive(task.world, analysis, state):
                            tested += 1
                            if dist.get(task.world.apply(state, move)) != optimum - 1:
                                failed += 1
                                counterexamples.append(
                                    {
                                        "problem": [b, p, seed, partial],
                                        "towers": repr(task.world.towers(state)),
                                        "move": list(move),
                                    }
                                )
        say(f"constructive: up to {b} blocks, {tested:,} moves, {failed} not optimal")
    return Result(
        {
            "constructive moves": Figure(tested, problems, "", "total"),
            "not on an optimal plan": Figure(failed, tested, "", "total"),
        },
        counterexamples[:20],
    )


def _constructive(world: Any, analysis: Any, state: Any) -> Iterator[tuple[int, int, int]]:
    entries, n = world.decode(state), world.n
    moving = analysis.must_move(analysis.towers(state))
    support = world.supports(state)
    for x in range(n):
        goal_support = analysis.target[x + 1]
        if entries[x] or goal_support is None or entries[goal_support]:
            continue
        if goal_support < n and moving >> goal_support & 1:
            continue
        yield x, support[x + 1], goal_support
