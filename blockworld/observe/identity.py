"""Towers of colours -> a state: which block is which, by colour, and by continuity where
colours repeat.

Of the states that fit the colours seen, the one fewest MOVEs from the last known state is
taken (a breadth-first walk of MOVE from it, at most DEPTH moves deep; beyond that, the one
with the fewest blocks standing elsewhere); when two are equally near, the reading is
ambiguous and no state is given.
"""

from __future__ import annotations

import itertools
from collections import Counter
from dataclasses import dataclass

from ..task.world import State, World

DEPTH = 3  # moves from the last known state that continuity looks through
MAX_CANDIDATES = 5040  # states that fit the colours (7! for seven blocks of one colour)
MAX_NODES = 200_000  # states the walk may visit


@dataclass(frozen=True)
class Reading:
    """A frame's verdict: `state` when sure, else None and `reason` (`ambiguous` when the
    colours fit but the identity of look-alike blocks is not settled)."""

    state: State | None
    reason: str | None = None
    ambiguous: bool = False
    moves: int | None = None  # continuity: moves from the last known state, when it decided


def counts_mismatch(world: World, towers: tuple[tuple[str, ...], ...]) -> str | None:
    seen = Counter(colour for tower in towers for colour in tower)
    wanted = Counter(c for c in world.colours if c)
    wrong = [
        f"{seen[c]} {c} (the problem has {wanted[c]})"
        for c in sorted(set(seen) | set(wanted))
        if seen[c] != wanted[c]
    ]
    return "the camera sees " + ", ".join(wrong) if wrong else None


def candidates(world: World, towers: tuple[tuple[str, ...], ...]) -> list[State] | None:
    """Every state whose towers show these colours; None when there are too many."""
    slots: dict[str, list[tuple[int, int]]] = {}
    for p, tower in enumerate(towers):
        for level, colour in enumerate(tower):
            slots.setdefault(colour, []).append((p, level))
    groups = [
        (c, [b + 1 for b, bc in enumerate(world.colours) if bc == c], where)
        for c, where in slots.items()
    ]
    total = 1
    for _, blocks, _ in groups:
        for k in range(2, len(blocks) + 1):
            total *= k
    if total > MAX_CANDIDATES:
        return None
    result = []
    for choice in itertools.product(*(itertools.permutations(blocks) for _, blocks, _ in groups)):
        grid = [[0] * len(t) for t in towers]
        for (_, _, where), chosen in zip(groups, choice, strict=False):
            for (p, level), block in zip(where, chosen, strict=False):
                grid[p][level] = block
        entries = [0] * (world.n + world.m)
        for p, column in enumerate(grid):
            below = world.n + p
            for block in column:
                entries[below] = block
                below = block - 1
        result.append(world.encode(entries))
    return result


def resolve(world: World, towers: tuple[tuple[str, ...], ...], last: State) -> Reading:
    """The state these towers show, given the last known state."""
    wrong = counts_mismatch(world, towers)
    if wrong:
        return Reading(None, wrong)
    states = candidates(world, towers)
    if states is None:
        return Reading(
            None,
            "colours ambiguous: too many blocks share a colour to tell them apart",
            ambiguous=True,
        )
    if len(states) == 1:
        return Reading(states[0])
    wanted = set(states)
    frontier, seen = [last], {last}
    for depth in range(DEPTH + 1):
        hits = [s for s in frontier if s in wanted]
        if len(hits) == 1:
            return Reading(hits[0], moves=depth)
        if len(hits) > 1:
            return Reading(
                None,
                f"colours ambiguous: blocks that share a colour could be {len(hits)} ways round, "
                f"each {depth} moves from the last known state",
                ambiguous=True,
            )
        if depth == DEPTH:
            break
        following = []
        for state in frontier:
            for _, child in world.successors(state):
                if child not in seen:
                    seen.add(child)
                    following.append(child)
            if len(seen) > MAX_NODES:
                return Reading(
                    None,
                    "colours ambiguous: too many states near the last known one to settle "
                    "which look-alike block is which",
                    ambiguous=True,
                )
        frontier = following
    # beyond DEPTH moves: the fewest blocks standing elsewhere (each move changes one block's
    # support, so this counts the moves at least needed)
    before = world.supports(last)
    changed = {
        s: sum(a != b for a, b in zip(world.supports(s), before, strict=False)) for s in states
    }
    fewest = min(changed.values())
    nearest = [s for s, count in changed.items() if count == fewest]
    if len(nearest) == 1:
        return Reading(nearest[0])
    return Reading(
        None,
        f"colours ambiguous: blocks that share a colour could be {len(nearest)} ways round, none "
        f"within {DEPTH} moves of the last known state",
        ambiguous=True,
    )
