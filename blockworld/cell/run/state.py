"""Observed states: B and P vectors from outside, checked, and a Task that starts from them.

An observed state comes from a door (the operator, a camera, the digital twin); it is checked
here, in one place, before the executive believes it. A Task from it has the observed facts
as its init, so planning, the timeline and the independent validator all start from it.
"""

from __future__ import annotations

from dataclasses import replace

from ...errors import StateError
from ...pddl.model import Atom
from ...task.ground import Task, ground
from ...task.world import State, World
from .errors import BadRequest, NotPhysical


def entries_from(world: World, B: object, P: object) -> list[int]:
    """S(x) entries from the JSON vectors; BadRequest (400) or NotPhysical (422)."""
    entries: list[int] = []
    for name, vector, size in (("B", B, world.n), ("P", P, world.m)):
        if not isinstance(vector, list):
            raise BadRequest(f"{name} must be a list of {size} integers")
        if len(vector) != size:
            raise BadRequest(
                f"{name} must have {size} entries (one per "
                f"{'block' if name == 'B' else 'place'}), got {len(vector)}"
            )
        for k, value in enumerate(vector):
            if isinstance(value, bool) or not isinstance(value, int):
                raise BadRequest(f"{name}[{k}] must be an integer, got {value!r}")
            if not 0 <= value <= world.n:
                raise BadRequest(f"{name}[{k}] must be a block number 0..{world.n}, got {value}")
            entries.append(value)
    physical_error = why_not_physical(world, entries)
    if physical_error:
        raise NotPhysical(physical_error)
    return entries


def why_not_physical(world: World, entries: list[int]) -> str | None:
    """The reason no table looks like this, in the words of the initial-state check."""
    names = world.locations
    supports: dict[int, list[int]] = {}
    for location, block in enumerate(entries):
        if block:
            supports.setdefault(block, []).append(location)
    for block in range(1, world.n + 1):
        name = world.blocks[block - 1]
        under = supports.get(block, [])
        if not under:
            return f"block '{name}' stands on nothing"
        if len(under) > 1:
            return f"block '{name}' is on two supports: {names[under[0]]} and {names[under[1]]}"
        if under[0] == block - 1:
            return f"block '{name}' cannot be on itself"
    for block in range(1, world.n + 1):
        seen, location = [block], supports[block][0]
        while world.is_block(location):
            if location + 1 in seen:
                cycle = sorted(world.blocks[b - 1] for b in seen)
                return f"blocks {', '.join(cycle)} stand on each other in a cycle"
            seen.append(location + 1)
            location = supports[location + 1][0]
    return None


def task_from(task: Task, state: State) -> Task:
    """The task with `state` as its initial state (init facts replaced, colours kept)."""
    world = task.vectors()[0]
    kept = tuple(a for a in task.problem.init if a.predicate not in ("above", "free"))
    facts = tuple(Atom(fact[0], tuple(fact[1:])) for fact in sorted(world.facts(state)))
    problem = replace(task.problem, init=kept + facts)
    try:
        return ground(task.domain, problem)
    except StateError as err:
        raise NotPhysical(err.message) from None


def vectors(world: World, state: State) -> tuple[list[int], list[int]]:
    entries = list(world.decode(state))
    return entries[: world.n], entries[world.n :]


def differences(world: World, seen: State, expected: State) -> list[str]:
    """Each block that stands elsewhere than expected: "block b6 is on p5, not on p4"."""
    names, now, then = world.locations, world.supports(seen), world.supports(expected)
    return [
        f"block {world.blocks[b - 1]} is on {names[now[b]]}, not on {names[then[b]]}"
        for b in range(1, world.n + 1)
        if now[b] != then[b]
    ]
