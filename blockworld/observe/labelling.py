"""The colours of the block cells seen, chosen together: the labelling with the problem's
count of each colour whose total colour distance is least (`assign`), kept only when every
cell fits its colour and no other labelling comes close.

A cell no colour fits means something stands in front of the towers; a labelling that comes
within MARGIN of the best, or a cell that fits only a colour whose count the others use up,
leaves the colours ambiguous. Either way there is no reading: never a guess.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

from ..task.world import World
from .assign import INF, assign, runner_up

FIT = 30.0  # Delta E: the most a cell may be off the colour it is given
MARGIN = 10.0  # Delta E: the least the next best labelling must cost more, in all


@dataclass(frozen=True)
class Cell:
    """A block seen: its place (index), level (0 at the bottom), distance to each colour."""

    place: int
    level: int
    costs: tuple[float, ...]


def label(
    world: World, colours: Sequence[str], cells: Sequence[Cell], heights: Sequence[int]
) -> tuple[tuple[tuple[str, ...], ...] | None, str | None]:
    """(towers of colour names bottom up, None) or (None, why not). `colours`: the names the
    costs are of; `heights`: the blocks seen on each place."""
    seen = sum(heights)
    if seen < world.n:
        return None, f"something hides the towers: {seen} of the {world.n} blocks seen"
    if seen > world.n:
        return None, f"something hides the towers: {seen} blocks seen, the problem has {world.n}"
    slots = [colours.index(c or "") for c in world.colours]  # a column per block
    cost = [[cell.costs[k] for k in slots] for cell in cells]
    chosen, total = assign(cost)
    given = [slots[j] for j in chosen]
    for cell, k in zip(cells, given, strict=True):
        if cell.costs[k] <= FIT:
            continue
        if min(cell.costs) > FIT:
            return None, f"something hides the towers near place {world.places[cell.place]}"
        return None, "colours ambiguous: " + _counts(world, colours, cells)
    if total < INF:
        other, cost_other = runner_up(cost, slots, chosen)
        if cost_other - total < MARGIN:
            moved = [
                f"place {world.places[c.place]}, level {c.level + 1}: "
                f"{colours[slots[a]]} or {colours[slots[b]]}"
                for c, a, b in zip(cells, chosen, other, strict=True)
                if slots[a] != slots[b]
            ]
            return None, "colours ambiguous: " + "; ".join(moved[:2])
    towers: list[list[str]] = [[] for _ in world.places]
    for cell, k in sorted(zip(cells, given, strict=True), key=lambda x: x[0].level):
        towers[cell.place].append(colours[k])
    return tuple(tuple(t) for t in towers), None


def _counts(world: World, colours: Sequence[str], cells: Sequence[Cell]) -> str:
    """What each cell's nearest colour counts, against the problem's counts."""
    seen = Counter(colours[min(range(len(c.costs)), key=c.costs.__getitem__)] for c in cells)
    wanted = Counter(c for c in world.colours if c)
    wrong = [
        f"{seen[c]} {c} (the problem has {wanted[c]})"
        for c in sorted(set(seen) | set(wanted))
        if seen[c] != wanted[c]
    ]
    return "the nearest colours count " + (", ".join(wrong) or "right, but not together")
