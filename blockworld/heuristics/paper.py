"""The paper's heuristics: eq. 7 (`paper`), its printed values (`paper-printed`), and `blind`."""

from __future__ import annotations

from collections.abc import Callable

from ..task.world import Goal, State, World
from .base import HeuristicFn, HeuristicSpec


def _mismatches(world: World, goal: Goal) -> Callable[[State], int]:
    """Number of fixed goal entries the state gets wrong (the sum inside eq. 7)."""
    fixed = goal.fixed
    wanted = [goal.entries[i] for i in fixed]
    pairs = list(zip(fixed, wanted, strict=False))
    if world.typecode == "B":
        return lambda state: sum(state[i] != v for i, v in pairs)
    return lambda state: sum(
        entries[i] != v for entries in (world.decode(state),) for i, v in pairs
    )


def make_paper(world: World, goal: Goal) -> HeuristicFn:
    """Eq. 7 as written: 1/2 * (mismatched entries of B + mismatched entries of P).

    Admissible and consistent: one move changes exactly two entries (the old support's and
    the new one's), so it lowers the mismatch count by at most 2 and h by at most 1.
    Entries a partial goal leaves open are not counted.
    """
    count = _mismatches(world, goal)
    return lambda state: count(state) / 2


def make_paper_printed(world: World, goal: Goal) -> HeuristicFn:
    """Eq. 7 without its factor 1/2: the values the paper prints after Table I (2, 4, 2, ...).

    NOT admissible: it is twice an admissible bound, so it can overestimate by up to a
    factor of 2 and A* with it need not return an optimal plan.
    """
    return _mismatches(world, goal)


def make_blind(world: World, goal: Goal) -> HeuristicFn:
    """0 everywhere: admissible; A* with it is uniform-cost search."""
    return lambda state: 0


PAPER = HeuristicSpec(
    "paper", True, "eq. 7 of the paper: half the mismatched S(x) entries", make_paper
)
PAPER_PRINTED = HeuristicSpec(
    "paper-printed",
    False,
    "eq. 7 without the 1/2, as the paper prints it (overestimates)",
    make_paper_printed,
)
BLIND = HeuristicSpec("blind", True, "always 0", make_blind)
