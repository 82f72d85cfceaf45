"""Checked model -> World, initial State and Goal, with the physical-state checks.

The initial state must be a physical configuration: every block on exactly one support, at
most one block directly on any location, no cycles, every tower standing on a place, and
`free` facts consistent with `above` facts. When the init has no `free` fact at all, the
free facts are derived (a location is free when nothing is on it); when it has any, they
must be exactly the derived ones, because a PDDL planner would believe them.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass
from typing import cast

from ..errors import DomainShapeError, StateError
from ..pddl.check import InputWarning, TypeTable, check_domain, check_problem
from ..pddl.model import Atom, Domain, Pos, Problem, conjuncts
from ..pddl.syntax import parse_pddl
from .world import MAX_BLOCKS, OPEN, Goal, State, World


@functools.lru_cache(maxsize=1)
def builtin_domain_text() -> str:
    # a plain file beside the package (importlib.resources costs ~7 ms of imports a run)
    with open(
        os.path.join(os.path.dirname(os.path.dirname(__file__)), "data", "blockworld.pddl"),
        encoding="utf-8",
    ) as handle:
        return handle.read()


@functools.lru_cache(maxsize=1)
def builtin_domain() -> Domain:
    return cast(Domain, parse_pddl(builtin_domain_text(), "<blockworld domain>"))


def _signatures(domain: Domain) -> list[tuple[str, tuple[str, ...]]]:
    """Predicates by name and parameter types: a declaration's parameter names bind nothing."""
    return [(p.name, tuple(t.type for t in p.parameters)) for p in domain.predicates]


def shape_mismatch(domain: Domain) -> str | None:
    """Why the vector planners cannot take this domain, or None when they can."""
    reference = builtin_domain()
    if _signatures(domain) != _signatures(reference) or domain.actions != reference.actions:
        return (
            f"domain '{domain.name}' is not the blockworld shape (predicates free, above, "
            "has-colour and the action move of domain/blockworld.pddl)"
        )
    types = {t.name: t.type for t in domain.types}
    if any(types.get(t.name) != t.type for t in reference.types):
        return f"domain '{domain.name}' does not declare the blockworld types"
    return None


@dataclass(frozen=True)
class Task:
    """A problem read, checked and grounded (`blockworld.load`); pass it to `solve`,
    `validate`, `compare` and `assign`, and plugin planners receive it.

    Public: `source` (the problem file), `warnings` (what was accepted that a stricter reader
    would refuse; `str()` gives `file:line:column: message`) and `world` (blocks, places and
    colours in number order; None when the domain is not the blockworld shape, and
    `shape_error` says why). The other attributes are the checked model and the S(x)
    vectors the planners work on, free to change.
    """

    domain: Domain
    problem: Problem
    world: World | None
    initial: State | None
    goal: Goal | None
    shape_error: str | None = None
    warnings: tuple[InputWarning, ...] = ()  # accepted, but a stricter reader would not

    @property
    def source(self) -> str:
        return self.problem.source

    def vectors(self) -> tuple[World, State, Goal]:
        """The world, initial state and goal the vector planners and the cell work on;
        a `DomainShapeError` (a usage error) when the domain is not the blockworld shape."""
        if self.world is None or self.initial is None or self.goal is None:
            raise DomainShapeError(self.shape_error or "the domain is not the blockworld shape")
        return self.world, self.initial, self.goal


def _error(problem: Problem, pos: Pos, message: str) -> StateError:
    return StateError(message, problem.source, pos.line, pos.column)


def _at(atom: Atom) -> str:
    return f"{atom} at {atom.pos}"


def _place_entries(problem: Problem, world: World, above: list[Atom], what: str) -> list[int]:
    """S(x) entries from `above` facts, rejecting two supports or two blocks on one spot."""
    entries = [OPEN] * (world.n + world.m)
    support_fact: dict[str, Atom] = {}
    on_fact: dict[str, Atom] = {}
    for atom in above:
        lower, block = atom.args
        if lower == block:
            raise _error(problem, atom.pos, f"{what}: block '{block}' cannot be on itself: {atom}")
        if block in support_fact:
            raise _error(
                problem,
                atom.pos,
                f"{what}: block '{block}' is on two supports: "
                f"{_at(support_fact[block])} and {atom}",
            )
        if lower in on_fact:
            raise _error(
                problem,
                atom.pos,
                f"{what}: two blocks directly on '{lower}': {_at(on_fact[lower])} and {atom}",
            )
        support_fact[block], on_fact[lower] = atom, atom
        entries[world.index(lower)] = world.index(block) + 1
    # Every chain of supports must end at a place (or, in a partial goal, at an open end).
    # Blocks already known to end well are not walked again: linear in the number of blocks.
    ends_well: set[str] = set()
    for block, atom in support_fact.items():
        seen, current = {block: None}, atom.args[0]  # a dict keeps the walk's order
        while current in support_fact and current not in ends_well:
            if current in seen:
                walk = list(seen)
                cycle = sorted(walk[walk.index(current) :], key=world.index)
                raise _error(
                    problem,
                    support_fact[current].pos,
                    f"{what}: blocks {', '.join(cycle)} stand on each other in a cycle",
                )
            seen[current] = None
            current = support_fact[current].args[0]
        ends_well.update(seen)
    return entries


def _initial_state(problem: Problem, world: World) -> State:
    above = [a for a in problem.init if a.predicate == "above"]
    free = [a for a in problem.init if a.predicate == "free"]
    entries = _place_entries(problem, world, above, "initial state")
    supported = {a.args[1] for a in above}
    for block in world.blocks:
        if block not in supported:
            raise _error(
                problem,
                problem.pos,
                f"initial state: block '{block}' stands on nothing (no (above ? {block}) fact)",
            )
    entries = [0 if v == OPEN else v for v in entries]
    if free:
        stated = {a.args[0]: a for a in free}
        for name, atom in stated.items():
            if entries[world.index(name)]:
                below = world.blocks[entries[world.index(name)] - 1]
                raise _error(
                    problem, atom.pos, f"initial state: {atom} contradicts (above {name} {below})"
                )
        for location, entry in enumerate(entries):
            name = world.locations[location]
            if entry == 0 and name not in stated:
                raise _error(
                    problem,
                    problem.pos,
                    f"initial state: nothing is on '{name}', "
                    f"but (free {name}) is missing (give every free fact, or none)",
                )
    return world.encode(entries)


def _goal(problem: Problem, world: World) -> Goal:
    parts = conjuncts(problem.goal)
    atoms: list[Atom] = []
    for part in parts:
        if not isinstance(part, Atom):
            raise _error(
                problem,
                part.pos,
                "vector planners take goals that are conjunctions of "
                "(above ...) and (free ...) facts; use a up: planner for this goal",
            )
        atoms.append(part)
    above = [a for a in atoms if a.predicate == "above"]
    entries = _place_entries(problem, world, above, "goal")
    for atom in atoms:
        if atom.predicate == "free":
            location = world.index(atom.args[0])
            if entries[location] not in (OPEN, 0):
                on = world.blocks[entries[location] - 1]
                raise _error(
                    problem, atom.pos, f"goal: {atom} contradicts (above {atom.args[0]} {on})"
                )
            entries[location] = 0
        elif atom.predicate == "has-colour" and atom not in problem.init:
            raise _error(
                problem, atom.pos, f"goal: colours do not change, and {atom} is not in the init"
            )
    # Every block placed: then every other location is free (each block is in one spot).
    if len(above) == world.n:
        entries = [0 if v == OPEN else v for v in entries]
    return Goal(tuple(entries))


def ground(
    domain: Domain,
    problem: Problem,
    types: TypeTable | None = None,
    strict: bool = False,
    warnings: list[InputWarning] | None = None,
) -> Task:
    """Check the model, and build the vectors when the domain has the blockworld shape.

    Undeclared requirements are errors with `strict`, else warnings kept on the Task."""
    warnings = [] if warnings is None else warnings
    types = types or check_domain(domain, strict, warnings)
    check_problem(problem, domain, types, strict, warnings)
    mismatch = shape_mismatch(domain)
    if mismatch:
        return Task(domain, problem, None, None, None, mismatch, tuple(warnings))
    objects = list(domain.constants) + list(problem.objects)
    blocks = tuple(o.name for o in objects if types.is_subtype(o.type, "block"))
    places = tuple(o.name for o in objects if types.is_subtype(o.type, "place"))
    if len(blocks) > MAX_BLOCKS:
        first_over = next(o for o in objects if o.name == blocks[MAX_BLOCKS])
        raise _error(
            problem,
            first_over.pos,
            f"{len(blocks):,} blocks: bwplan plans for at most "
            f"{MAX_BLOCKS:,} (a state stores each block's number in 16 bits)",
        )
    colour_of = {a.args[0]: a.args[1] for a in problem.init if a.predicate == "has-colour"}
    world = World(blocks, places, tuple(colour_of.get(b) for b in blocks))
    return Task(
        domain,
        problem,
        world,
        _initial_state(problem, world),
        _goal(problem, world),
        warnings=tuple(warnings),
    )
