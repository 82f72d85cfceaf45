"""IPC blocks-world problems (4 operators: on, ontable, clear, handempty) in this domain.

The table becomes places: one per block by default, so the table is never short of room and
every 4-operator plan maps to a MOVE plan of half its length (pick-up/unstack + put-down/
stack is one MOVE) and back. With fewer places (`places=M`) the initial towers must still
fit, one a place. Goal `(on x y)` becomes `(above y x)` and `(clear x)` becomes `(free x)`.
A goal `(ontable x)` says "x on some place", which a conjunction of `above`/`free` facts
cannot say, so it is left open (a warning says so); the IPC-2000 instances have none.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from ..errors import InputError, SemanticError, StateError, UsageError
from ..pddl.model import Atom, Problem, conjuncts
from ..pddl.syntax import parse_pddl, read_text
from .generate import problem_text

ARITY = {"on": 2, "ontable": 1, "clear": 1, "handempty": 0}


@dataclass(frozen=True)
class Conversion:
    text: str  # the problem in the blockworld domain
    blocks: int
    places: int
    warnings: tuple[str, ...]


def _error(kind: type, problem: Problem, atom: Atom | None, message: str) -> InputError:
    pos = atom.pos if atom is not None else problem.pos
    error: InputError = kind(message, problem.source, pos.line, pos.column)
    return error


def _check_atom(problem: Problem, atom: Atom, blocks: set[str], where: str) -> None:
    if atom.predicate == "holding":
        raise _error(
            StateError,
            problem,
            atom,
            f"{where}: {atom}: this domain has no hand; convert a state with (handempty)",
        )
    if atom.predicate not in ARITY:
        raise _error(
            SemanticError,
            problem,
            atom,
            f"{where}: {atom} is not a 4-operator blocks predicate (on, ontable, clear, handempty)",
        )
    if len(atom.args) != ARITY[atom.predicate]:
        raise _error(
            SemanticError,
            problem,
            atom,
            f"{where}: '{atom.predicate}' takes {ARITY[atom.predicate]} arguments: {atom}",
        )
    for arg in atom.args:
        if arg not in blocks:
            raise _error(SemanticError, problem, atom, f"{where}: unknown block '{arg}' in {atom}")


def _towers(problem: Problem, blocks: list[str]) -> list[list[str]]:
    """The initial towers, bottom to top, in the order of their `ontable` facts."""
    below: dict[str, Atom] = {}  # block -> the fact that says what it stands on
    on_top: dict[str, Atom] = {}  # block -> the fact that puts something on it
    bases = []
    for atom in problem.init:
        if atom.predicate not in ("on", "ontable"):
            continue
        block = atom.args[0]
        if block in below:
            raise _error(
                StateError,
                problem,
                atom,
                f"initial state: block '{block}' stands on "
                f"two things: {below[block]} at {below[block].pos} and {atom}",
            )
        below[block] = atom
        if atom.predicate == "ontable":
            bases.append(block)
        elif atom.args[1] in on_top:
            first = on_top[atom.args[1]]
            raise _error(
                StateError,
                problem,
                atom,
                f"initial state: two blocks on '{atom.args[1]}': {first} at {first.pos} and {atom}",
            )
        else:
            on_top[atom.args[1]] = atom
    for block in blocks:
        if block not in below:
            raise _error(
                StateError,
                problem,
                None,
                f"initial state: block '{block}' is neither on the table nor on a block",
            )
    towers = []
    for base in bases:
        tower = [base]
        while tower[-1] in on_top:
            tower.append(on_top[tower[-1]].args[0])
        towers.append(tower)
    if sum(map(len, towers)) != len(blocks):  # the blocks left over stand on each other
        placed = {b for tower in towers for b in tower}
        cycle = [b for b in blocks if b not in placed]
        raise _error(
            StateError,
            problem,
            below[cycle[0]],
            f"initial state: blocks {', '.join(cycle)} stand on each other in a cycle",
        )
    _check_clear(problem, blocks, on_top)
    return towers


def _check_clear(problem: Problem, blocks: list[str], on_top: dict[str, Atom]) -> None:
    """`clear` facts, when given, must be exactly the blocks with nothing on them."""
    clear = {a.args[0]: a for a in problem.init if a.predicate == "clear"}
    if not clear:
        return
    for block in blocks:
        if block in clear and block in on_top:
            raise _error(
                StateError,
                problem,
                clear[block],
                f"initial state: {clear[block]} contradicts {on_top[block]}",
            )
        if block not in clear and block not in on_top:
            raise _error(
                StateError,
                problem,
                None,
                f"initial state: nothing is on '{block}', "
                f"but (clear {block}) is missing (give every clear fact, or none)",
            )


def _goal_facts(problem: Problem, blocks: set[str]) -> tuple[list[str], list[str]]:
    facts, warnings = [], []
    below: dict[str, Atom] = {}  # goal (on x y) by x, and by y
    on_top: dict[str, Atom] = {}
    clears: list[Atom] = []
    for part in conjuncts(problem.goal):
        if not isinstance(part, Atom):
            raise _error(
                SemanticError,
                problem,
                None,
                "goal: only a conjunction of on, ontable and clear facts can be converted",
            )
        _check_atom(problem, part, blocks, "goal")
        if part.predicate == "on":
            _check_goal_on(problem, part, below, on_top)
            facts.append(f"(above {part.args[1]} {part.args[0]})")
        elif part.predicate == "clear":
            clears.append(part)
            facts.append(f"(free {part.args[0]})")
        elif part.predicate == "ontable":
            warnings.append(
                f"{problem.source}:{part.pos}: goal {part} left open: 'on some "
                "place' cannot be stated as above/free facts"
            )
    for part in clears:
        if part.args[0] in on_top:
            first = on_top[part.args[0]]
            raise _error(
                StateError, problem, part, f"goal: {part} contradicts {first} at {first.pos}"
            )
    for start in below:  # the goal's on facts must not stand on each other in a cycle
        seen, block = [start], below[start].args[1]
        while block in below and block not in seen:
            seen.append(block)
            block = below[block].args[1]
        if block == start:
            raise _error(
                StateError,
                problem,
                below[start],
                f"goal: blocks {', '.join(seen)} stand on each other in a cycle",
            )
    return facts, warnings


def _check_goal_on(
    problem: Problem, atom: Atom, below: dict[str, Atom], on_top: dict[str, Atom]
) -> None:
    """A goal the world can hold: no block on itself, on two blocks, or under two blocks."""
    block, support = atom.args
    if block == support:
        raise _error(StateError, problem, atom, f"goal: {atom}: a block cannot be on itself")
    for seen, key, what in (
        (below, block, f"block '{block}' on two blocks"),
        (on_top, support, f"two blocks on '{support}'"),
    ):
        if key in seen and seen[key] != atom:
            raise _error(
                StateError,
                problem,
                atom,
                f"goal: {what}: {seen[key]} at {seen[key].pos} and {atom}",
            )
        seen[key] = atom


def _place_names(count: int, blocks: set[str]) -> list[str]:
    prefix = "p"
    while any(re.fullmatch(rf"{prefix}\d+", b) for b in blocks):
        prefix = "place-" if prefix == "p" else prefix + "x"
    return [f"{prefix}{i}" for i in range(1, count + 1)]


def convert(problem: Problem, places: int | None = None) -> Conversion:
    """The blockworld problem for an IPC blocks problem; `places` defaults to one per block."""
    blocks = [o.name for o in problem.objects]
    names = set(blocks)
    if len(names) != len(blocks):
        twice = next(o for i, o in enumerate(problem.objects) if o.name in blocks[:i])
        raise SemanticError(
            f"object '{twice.name}' is declared twice",
            problem.source,
            twice.pos.line,
            twice.pos.column,
        )
    for atom in problem.init:
        _check_atom(problem, atom, names, "initial state")
    towers = _towers(problem, blocks)
    count = len(blocks) if places is None else places
    if len(towers) > count:
        raise UsageError(
            f"{problem.source}: the initial state has {len(towers)} towers, "
            f"more than the {count} places asked for (--places)"
        )
    goal, warnings = _goal_facts(problem, names)
    place_names = _place_names(count, names)
    towers += [[] for _ in range(count - len(towers))]
    comment = (
        f"Converted from {problem.source} (IPC 4-operator blocks world) by bwplan "
        f"import-ipc: {len(blocks)} blocks, {count} places."
    )
    comment += "".join(f"\nWarning: {w}" for w in warnings)
    text = problem_text(problem.name, towers, goal, blocks, place_names, comment=comment)
    return Conversion(text, len(blocks), count, tuple(warnings))


def convert_file(path: Any, places: int | None = None) -> Conversion:
    problem = parse_pddl(read_text(path), str(path))
    if not isinstance(problem, Problem):
        raise InputError(
            "expected an IPC blocks problem file, found a domain",
            str(path),
            problem.pos.line,
            problem.pos.column,
        )
    return convert(problem, places)


def read_optimal(path: Any) -> dict[str, int]:
    """Optimal 4-operator lengths from an OPTIMAL.md table (`| 4-0 | 6 |` cells), by instance."""
    cells = re.findall(r"\|\s*(\d+-\d+)\s*\|\s*(\d+)\s*(?=\|)", read_text(path))
    return {name: int(length) for name, length in cells}


def instance_name(path: Any) -> str | None:
    """`4-0` for `probBLOCKS-4-0.pddl`, the key OPTIMAL.md uses; None for other names."""
    found = re.search(r"(\d+-\d+)\.pddl$", str(path))
    return found.group(1) if found else None
