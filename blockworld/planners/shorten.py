"""Shorter plans by merging a block's consecutive moves: the `anytime` planner's first step.

A plan made bottom up (`towers`) parks blocks and later moves them on; often the second move
could have been made at once, or the first one later. For each block and each two of its
moves in a row (from a to b at step i, then from b to c at step j), two plans one move
shorter are tried: x goes from a to c at step i (and step j is dropped), or x stays on a
until step j (and step i is dropped); when c = a both moves go. A candidate is kept only if
every move is applicable in turn and the goal holds at the end, so the result is a valid
plan whenever the input is one. Each kept candidate is one move shorter, so it ends.
"""

from __future__ import annotations

from ..task.world import Goal, Move, State, World


def replay(world: World, initial: State, goal: Goal, moves: list[Move]) -> bool:
    """Is `moves` a plan: each move applicable in turn (the block clear and on the move's
    source, the target clear and another location), the goal true at the end?"""
    entries = world.decode(initial)
    for x, y, z in moves:
        if entries[y] != x + 1 or entries[x] or entries[z] or z == x:
            return False
        entries[y] = 0
        entries[z] = x + 1
    return goal.satisfied_by(world, entries.tobytes())


def shorten(world: World, initial: State, goal: Goal, plan: tuple[Move, ...]) -> tuple[Move, ...]:
    """`plan` with consecutive moves of a block merged while that keeps it a plan."""
    moves = list(plan)
    improved = True
    while improved:
        improved = False
        last: dict[int, int] = {}  # block -> index of its latest move so far
        for j, (x, _, c) in enumerate(moves):
            i = last.get(x)
            last[x] = j
            if i is None:
                continue
            a = moves[i][1]
            for candidate in _merges(moves, i, j, x, a, c):
                if replay(world, initial, goal, candidate):
                    moves, improved = candidate, True
                    break
            if improved:
                break  # indices moved: start the scan again
    return tuple(moves)


def _merges(moves: list[Move], i: int, j: int, x: int, a: int, c: int) -> list[list[Move]]:
    if c == a:
        return [moves[:i] + moves[i + 1 : j] + moves[j + 1 :]]
    early = moves[:i] + [(x, a, c)] + moves[i + 1 : j] + moves[j + 1 :]
    late = moves[:i] + moves[i + 1 : j] + [(x, a, c)] + moves[j + 1 :]
    return [early, late]
