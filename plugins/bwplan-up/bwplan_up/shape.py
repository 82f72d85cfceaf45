"""Which blocks world a unified-planning problem's domain is, found by structure, not names.

Two shapes are recognised, whatever the types, fluents, actions and parameters are called
and in whatever order parameters are declared:

- `MoveShape`, this project's world: one action MOVE(x, y, z) with preconditions
  free(x), free(z), above(y, x), x != z and effects above(z, x), free(y), not above(y, x),
  not free(z); x ranges over blocks, y and z over locations, and the locations that are
  not blocks are places (a second kind of location).
- `HandShape`, the IPC-2000 four-operator world: pick-up, put-down, stack and unstack over
  on, ontable, clear, holding and handempty, with exactly the IPC preconditions and effects.

Each action is read into sets of (fluent, parameter positions) atoms and compared with the
shape's schema under every assignment of roles to fluents, actions and parameters (at most
192 for the hand world), so a match is exact. Inequalities between two parameters that the
shape's other preconditions already imply in every physical state (a block is never on
itself, and nothing is on a free location) may be present or not. Fluents that no action
mentions are static facts (such as colours): allowed, and a goal on them is read from the
initial state. Anything else is `NotBlocksWorld` with the reason.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from unified_planning.model import Fluent, InstantaneousAction, Problem, Type

# An atom of a schema: a fluent (or "!=") and the positions of the parameters it takes.
Atom = tuple[Any, tuple[int, ...]]
Effect = tuple[Any, tuple[int, ...], bool]
NOT_EQUAL = "!="


class NotBlocksWorld(Exception):
    """The problem is neither blocks world bwplan recognises; the message says why."""


@dataclass(frozen=True)
class Schema:
    """An action as sets: preconditions, inequalities that may be present, effects."""

    preconditions: frozenset[Atom]
    optional: frozenset[Atom]
    effects: frozenset[Effect]


@dataclass(frozen=True)
class MoveShape:
    """This project's world. `move` takes (block, from, to) at positions `order`."""

    free: Fluent
    above: Fluent  # above(lower, block) when `above_order` is (0, 1)
    above_order: tuple[int, int]
    move: InstantaneousAction
    order: tuple[int, int, int]
    block_type: Type
    location_type: Type


@dataclass(frozen=True)
class HandShape:
    """The four-operator world; `on` is on(top, below) when `on_order` is (0, 1); stack and
    unstack take (top, below) at positions `stack_order` and `unstack_order`."""

    on: Fluent
    on_order: tuple[int, int]
    ontable: Fluent
    clear: Fluent
    holding: Fluent
    handempty: Fluent
    pick_up: InstantaneousAction
    put_down: InstantaneousAction
    stack: InstantaneousAction
    stack_order: tuple[int, int]
    unstack: InstantaneousAction
    unstack_order: tuple[int, int]
    block_type: Type


Shape = MoveShape | HandShape


def _atom(expression: Any, positions: dict[Any, int]) -> Atom:
    """A precondition as an atom, or NotBlocksWorld for anything but a fluent over
    parameters or an inequality of two parameters."""
    if expression.is_fluent_exp() and all(a.is_parameter_exp() for a in expression.args):
        return expression.fluent(), tuple(positions[a.parameter()] for a in expression.args)
    if expression.is_not() and expression.arg(0).is_equals():
        left, right = expression.arg(0).args
        if left.is_parameter_exp() and right.is_parameter_exp():
            return NOT_EQUAL, tuple(
                sorted((positions[left.parameter()], positions[right.parameter()]))
            )
    raise NotBlocksWorld(
        f"precondition {expression} is neither a fluent over parameters nor "
        "an inequality of two parameters"
    )


def _conjuncts(expression: Any) -> list[Any]:
    if expression.is_and():
        return [part for arg in expression.args for part in _conjuncts(arg)]
    return [] if expression.is_true() else [expression]


def read_action(action: Any) -> Schema:
    """The action's preconditions and effects as sets (no optional part)."""
    from unified_planning.model import InstantaneousAction

    if not isinstance(action, InstantaneousAction):
        raise NotBlocksWorld(f"action {action.name} is not instantaneous")
    positions = {parameter: i for i, parameter in enumerate(action.parameters)}
    preconditions = frozenset(
        _atom(part, positions)
        for condition in action.preconditions
        for part in _conjuncts(condition)
    )
    effects = set()
    for effect in action.effects:
        if (
            effect.is_conditional()
            or effect.is_forall()
            or not effect.is_assignment()
            or not effect.value.is_bool_constant()
            or not all(a.is_parameter_exp() for a in effect.fluent.args)
        ):
            raise NotBlocksWorld(f"effect {effect} of {action.name} is not a plain add or delete")
        effects.add(
            (
                effect.fluent.fluent(),
                tuple(positions[a.parameter()] for a in effect.fluent.args),
                effect.value.bool_constant_value(),
            )
        )
    return Schema(preconditions, frozenset(), frozenset(effects))


def _fits(actual: Schema, expected: Schema) -> bool:
    extra = actual.preconditions - expected.preconditions
    return (
        expected.preconditions <= actual.preconditions
        and extra <= expected.optional
        and actual.effects == expected.effects
    )


def _ordered(atom: tuple[int, int], order: tuple[int, int]) -> tuple[int, int]:
    """A binary fluent's arguments (in role order) in the fluent's own order."""
    return (atom[order[0]], atom[order[1]])


def _move_schema(
    free: Any, above: Any, above_order: tuple[int, int], order: tuple[int, int, int]
) -> Schema:
    x, y, z = order
    return Schema(
        frozenset(
            {
                (free, (x,)),
                (free, (z,)),
                (above, _ordered((y, x), above_order)),
                (NOT_EQUAL, tuple(sorted((x, z)))),
            }
        ),
        frozenset({(NOT_EQUAL, tuple(sorted((x, y)))), (NOT_EQUAL, tuple(sorted((y, z))))}),
        frozenset(
            {
                (above, _ordered((z, x), above_order), True),
                (free, (y,), True),
                (above, _ordered((y, x), above_order), False),
                (free, (z,), False),
            }
        ),
    )


def _hand_schemas(
    on: Any,
    on_order: tuple[int, int],
    ontable: Any,
    clear: Any,
    holding: Any,
    empty: Any,
    stack_order: tuple[int, int],
    unstack_order: tuple[int, int],
) -> tuple[Schema, Schema, Schema, Schema]:
    """pick-up, put-down, stack, unstack as the IPC-2000 domain writes them."""
    none: frozenset[Atom] = frozenset()
    pick_up = Schema(
        frozenset({(clear, (0,)), (ontable, (0,)), (empty, ())}),
        none,
        frozenset(
            {
                (ontable, (0,), False),
                (clear, (0,), False),
                (empty, (), False),
                (holding, (0,), True),
            }
        ),
    )
    put_down = Schema(
        frozenset({(holding, (0,))}),
        none,
        frozenset(
            {(holding, (0,), False), (clear, (0,), True), (empty, (), True), (ontable, (0,), True)}
        ),
    )
    x, y = stack_order
    stack = Schema(
        frozenset({(holding, (x,)), (clear, (y,))}),
        frozenset({(NOT_EQUAL, (0, 1))}),
        frozenset(
            {
                (holding, (x,), False),
                (clear, (y,), False),
                (clear, (x,), True),
                (empty, (), True),
                (on, _ordered((x, y), on_order), True),
            }
        ),
    )
    x, y = unstack_order
    unstack = Schema(
        frozenset({(on, _ordered((x, y), on_order)), (clear, (x,)), (empty, ())}),
        frozenset({(NOT_EQUAL, (0, 1))}),
        frozenset(
            {
                (holding, (x,), True),
                (clear, (y,), True),
                (clear, (x,), False),
                (empty, (), False),
                (on, _ordered((x, y), on_order), False),
            }
        ),
    )
    return pick_up, put_down, stack, unstack


def _used_fluents(schemas: list[Schema]) -> set[Any]:
    used = {atom[0] for s in schemas for atom in s.preconditions} | {
        e[0] for s in schemas for e in s.effects
    }
    used.discard(NOT_EQUAL)
    return used


def _by_arity(fluents: set[Any]) -> dict[int, list[Any]]:
    arity: dict[int, list[Any]] = {}
    for fluent in sorted(fluents, key=lambda f: f.name):
        arity.setdefault(fluent.arity, []).append(fluent)
    return arity


def _one_type(types: list[Any], what: str) -> Any:
    if len(set(types)) != 1:
        raise NotBlocksWorld(f"{what} take parameters of different types")
    return types[0]


def _move_shape(action: Any, schema: Schema) -> MoveShape:
    arity = _by_arity(_used_fluents([schema]))
    if (
        sorted((k, len(v)) for k, v in arity.items()) != [(1, 1), (2, 1)]
        or len(action.parameters) != 3
    ):
        raise NotBlocksWorld("its one action does not have the MOVE(x, y, z) shape")
    free, above = arity[1][0], arity[2][0]
    for x, y, z in itertools.permutations(range(3)):
        order = (x, y, z)
        for above_order in ((0, 1), (1, 0)):
            if _fits(schema, _move_schema(free, above, above_order, order)):
                types = [action.parameters[i].type for i in order]
                if types[1] != types[2]:
                    raise NotBlocksWorld("MOVE's two locations have different types")
                block, location = types[0], types[1]
                if block == location or not block.is_subtype(location):
                    raise NotBlocksWorld(
                        "MOVE's block type is not a kind of location beside places"
                    )
                return MoveShape(free, above, above_order, action, order, block, location)
    raise NotBlocksWorld(f"action {action.name} is not MOVE(x, y, z) of free/above")


def _hand_shape(actions: list[Any], schemas: list[Schema]) -> HandShape:
    arity = _by_arity(_used_fluents(schemas))
    if sorted((k, len(v)) for k, v in arity.items()) != [(0, 1), (1, 3), (2, 1)]:
        raise NotBlocksWorld(
            "its fluents are not on, ontable, clear, holding and handempty "
            "(one binary, three unary, one without arguments)"
        )
    by_params: dict[int, list[int]] = {}
    for i, action in enumerate(actions):
        by_params.setdefault(len(action.parameters), []).append(i)
    if sorted((k, len(v)) for k, v in by_params.items()) != [(1, 2), (2, 2)]:
        raise NotBlocksWorld("its four actions do not take one, one, two and two parameters")
    on, empty = arity[2][0], arity[0][0]
    pairs = [(0, 1), (1, 0)]
    for ontable, clear, holding in itertools.permutations(arity[1]):
        for on_order, stack_order, unstack_order in itertools.product(pairs, pairs, pairs):
            expected = _hand_schemas(
                on, on_order, ontable, clear, holding, empty, stack_order, unstack_order
            )
            for singles, doubles in itertools.product(
                itertools.permutations(by_params[1]), itertools.permutations(by_params[2])
            ):
                chosen = [*singles, *doubles]
                if all(_fits(schemas[i], e) for i, e in zip(chosen, expected, strict=False)):
                    pick_up, put_down, stack, unstack = (actions[i] for i in chosen)
                    block = _one_type(
                        [p.type for a in actions for p in a.parameters], "the four actions"
                    )
                    return HandShape(
                        on=on,
                        on_order=on_order,
                        ontable=ontable,
                        clear=clear,
                        holding=holding,
                        handempty=empty,
                        pick_up=pick_up,
                        put_down=put_down,
                        stack=stack,
                        stack_order=stack_order,
                        unstack=unstack,
                        unstack_order=unstack_order,
                        block_type=block,
                    )
    raise NotBlocksWorld("its four actions are not pick-up, put-down, stack and unstack")


def recognise(problem: Problem) -> Shape:
    """The problem's blocks world, or NotBlocksWorld saying why it is neither (the caller
    has checked that the problem's kind has no features beyond plain STRIPS)."""
    actions = list(problem.actions)
    schemas = [read_action(action) for action in actions]
    if len(actions) == 1:
        return _move_shape(actions[0], schemas[0])
    if len(actions) == 4:
        return _hand_shape(actions, schemas)
    raise NotBlocksWorld(
        f"it has {len(actions)} actions (this project's world has one, the IPC-2000 world four)"
    )
