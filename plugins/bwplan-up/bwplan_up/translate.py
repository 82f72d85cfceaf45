"""A recognised blocks-world problem as bwplan's move problems, and a move plan back as the
problem's own actions.

The move problems are written as blockworld PDDL (blocks b1..bn, places p1..pm) and grounded
by bwplan, so they pass the same checks as a problem file. The initial state must be a
physical one, taken literally as unified-planning states are (a fluent not given is false):
every block on exactly one support, at most one block on anything, no cycles, every tower on
a place (or the table), and free/clear true exactly where nothing stands; the four-operator
world must start with the hand empty. Goals are conjunctions of facts; facts of fluents no
action changes are read from the initial state.

This project's world maps one to one: its MOVE is bwplan's MOVE, its places are the places.

The four-operator world (IPC-2000) maps to moves as follows, and optimal move plans give
optimal four-operator plans.

Places. The table is unlimited; the move world gets m = n places for n blocks. A block x
with goal `ontable(x)` gets a reserved place q_x: the place of its tower when x starts on
the table, else an empty one. The other n - |R| places (R: the blocks with an ontable goal)
are unreserved and take the other towers, which have distinct bottoms outside R, so at most
n - |R| of them. Goal facts become move facts: on(x, y) is above(y, x), clear(x) is
free(x), ontable(x) is above(q_x, x); handempty is kept aside (below).

Pairs. From a hand-empty state only pick-up and unstack apply (both need handempty), and
while the hand holds x only put-down and stack of that same x apply (pick-up and unstack
need handempty, put-down and stack need holding(x)). So a plan from a hand-empty start
alternates lift, place; its pairs (lift x from s, place x on t) are exactly the moves
MOVE(x, s, t), and a plan that ends with the hand empty has even length 2k.

(a) A move plan of k steps expands, move by move, into a valid four-operator plan of 2k
    steps (lift: unstack from a block or pick-up from a place; place: stack on a block or
    put-down on a place), whose hand-empty end state satisfies the goal: above(y, x) gives
    on(x, y), free(x) gives clear(x), above(q_x, x) gives ontable(x).
(b) Conversely take a four-operator plan of 2k steps ending with the hand empty and reaching
    the goal. Read its pairs as moves, choosing each put-down's place: a block of R goes to
    q_x, which is free then because only x ever stands on it and x is in the hand; any
    other block goes to a free unreserved place, which exists because only blocks outside
    R stand on unreserved places and at most n - |R| - 1 of them are on the table while
    one is in the hand. A pair that puts a block back where it was lifted from is no move;
    dropping it leaves a shorter valid plan, so an optimal plan has none. The k moves reach
    a state whose facts give the goal, with every x of R on q_x.
So the optimal four-operator length among plans that end with the hand empty is exactly
twice the optimal move length M(G).

Ending with a block in the hand. When the goal holds `holding(h)`, or when it has clear
facts and no `handempty`, the best plan may end with a lift of some block h: 2M' + 1 steps,
where M' is the optimal move length to a hand-empty state from which lifting h reaches the
goal. Lifting h from s makes holding(h) and clear(s) true and on(h, s), ontable(h),
clear(h) false, and changes nothing else; nothing stands on a held block. So the state
before the lift must satisfy, besides the goal's facts that do not mention h: clear(h),
and, when the lift is to satisfy a goal clear(y) (y otherwise covered), on(h, y). The
candidate goals are therefore, for each such h and each goal clear(y):
G - {clear(y)} + {clear(h), on(h, y)}, and, when holding(h) is a goal, G + {clear(h)}.
Without a holding goal only blocks the goal does not mention can be h (a lift falsifies
every goal fact about h), and a lift that serves no clear goal is never better than
stopping before it. From any such state moving h to an unreserved place also satisfies
G, so M(G) <= M' + 1: a final lift saves at most one step, and the search over the
candidates stops at the first that reaches 2M(G) - 1. The optimum is the least of these
lengths. A goal with two holding facts, or holding and handempty, or holding(h) with
another fact about h, has no plan. An initial state holding a block is refused: its first
step would be half a move, which moves do not count.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from blockworld.plugin import Plan, Task, load_text

from .shape import HandShape, MoveShape, NotBlocksWorld, Shape

if TYPE_CHECKING:
    from unified_planning.model import Object, Problem
    from unified_planning.plans import ActionInstance


TABLE = object()  # what a block on the table stands on, before places are chosen


def _name(location: int, n: int) -> str:
    """bwplan's name for a location: blocks b1..bn, then places p1..pm."""
    return f"b{location + 1}" if location < n else f"p{location - n + 1}"


@dataclass(frozen=True)
class Candidate:
    """One move problem: its facts, and the block lifted after its moves (hand world)."""

    goal: tuple[str, ...]  # blockworld goal facts, `(above p1 b2)`
    lift: int | None = None  # index of the block held at the end, None for none


@dataclass(frozen=True)
class Translation:
    """The move problems for a blocks-world problem, and how plans come back."""

    shape: Shape
    blocks: tuple[Object, ...]  # b1..bn
    places: tuple[Object | None, ...]  # p1..pm; None: a table spot (hand world)
    support: tuple[int, ...]  # initial: block i stands on location support[i]
    candidates: tuple[Candidate, ...]  # the first one ends with the hand empty, if allowed
    unsolvable: str | None = None  # why no plan can exist, found without searching

    @property
    def lifts(self) -> bool:
        """Some candidate ends with a block in the hand."""
        return any(c.lift is not None for c in self.candidates)

    def name(self, location: int) -> str:
        return _name(location, len(self.blocks))

    def task(self, candidate: Candidate) -> Task:
        """The candidate as a grounded bwplan task (StateError: its goal contradicts itself)."""
        n = len(self.blocks)
        blocks = " ".join(self.name(i) for i in range(n))
        places = " ".join(self.name(n + i) for i in range(len(self.places)))
        init = " ".join(
            f"(above {self.name(s)} {self.name(b)})" for b, s in enumerate(self.support)
        )
        text = (
            f"(define (problem up-problem) (:domain blockworld)\n"
            f"  (:objects {blocks} - block {places} - place)\n"
            f"  (:init {init})\n  (:goal (and {' '.join(candidate.goal)})))\n"
        )
        return load_text(text, "<unified-planning problem>")

    def length(self, candidate: Candidate, moves: Plan) -> int:
        """The plan's length in the problem's own actions."""
        if isinstance(self.shape, MoveShape):
            return moves.cost
        return 2 * moves.cost + (candidate.lift is not None)

    def actions(self, candidate: Candidate, moves: Plan) -> list[ActionInstance]:
        """The move plan (and the final lift) in the problem's own actions and objects."""

        index = {self.name(i): i for i in range(len(self.blocks) + len(self.places))}
        support = list(self.support)
        steps: list[ActionInstance] = []
        for step in moves.steps:
            x, source, target = (index[name] for name in step.args)
            steps += self._move(x, source, target)
            support[x] = target
        if candidate.lift is not None:
            steps.append(self._lift(candidate.lift, support[candidate.lift]))
        return steps

    def _object(self, location: int) -> Object:
        n = len(self.blocks)
        found = self.blocks[location] if location < n else self.places[location - n]
        assert found is not None  # only hand-world places are unnamed, and _move names none
        return found

    def _move(self, x: int, source: int, target: int) -> list[ActionInstance]:
        from unified_planning.plans import ActionInstance

        shape = self.shape
        if isinstance(shape, MoveShape):
            arguments: list[Any] = [None] * 3
            for position, location in zip(shape.order, (x, source, target), strict=False):
                arguments[position] = self._object(location)
            return [ActionInstance(shape.move, arguments)]
        n = len(self.blocks)
        block = self.blocks[x]
        place = (
            ActionInstance(shape.put_down, [block])
            if target >= n
            else ActionInstance(shape.stack, _pair(block, self.blocks[target], shape.stack_order))
        )
        return [self._lift(x, source), place]

    def _lift(self, x: int, source: int) -> ActionInstance:
        from unified_planning.plans import ActionInstance

        shape = self.shape
        assert isinstance(shape, HandShape)
        block = self.blocks[x]
        if source >= len(self.blocks):
            return ActionInstance(shape.pick_up, [block])
        return ActionInstance(shape.unstack, _pair(block, self.blocks[source], shape.unstack_order))


def _pair(top: Object, below: Object, order: tuple[int, int]) -> list[Object]:
    arguments: list[Any] = [None, None]
    arguments[order[0]], arguments[order[1]] = top, below
    return arguments


# ---------------------------------------------------------------- reading the problem


def _true_facts(problem: Problem) -> dict[Any, set[tuple[Object, ...]]]:
    """Fluent -> the argument tuples it is true of, initially."""
    facts: dict[Any, set[tuple[Object, ...]]] = {}
    for expression, value in problem.initial_values.items():
        if value.is_true():
            facts.setdefault(expression.fluent(), set()).add(
                tuple(a.object() for a in expression.args)
            )
    return facts


def _goal_atoms(problem: Problem) -> list[tuple[Any, tuple[Object, ...]]]:
    atoms = []
    parts = list(problem.goals)
    while parts:
        part = parts.pop(0)
        if part.is_and():
            parts[:0] = part.args
        elif part.is_fluent_exp() and all(a.is_object_exp() for a in part.args):
            atoms.append((part.fluent(), tuple(a.object() for a in part.args)))
        elif not part.is_true():
            raise NotBlocksWorld(f"goal {part} is not a conjunction of facts")
    return atoms


def _supports(
    on: dict[Object, list[Object]], blocks: list[Object], bases: set[Object]
) -> dict[Object, Object]:
    """block -> what it stands on, checked to be a physical configuration."""
    support: dict[Object, Object] = {}
    above: dict[Object, Object] = {}
    for block in blocks:
        below = on.get(block, [])
        if len(below) != 1:
            raise NotBlocksWorld(
                f"initial state: block {block} stands on "
                f"{'nothing' if not below else ', '.join(map(str, below))}"
            )
        if below[0] == block:
            raise NotBlocksWorld(f"initial state: block {block} stands on itself")
        if below[0] in above and below[0] is not TABLE:
            raise NotBlocksWorld(
                f"initial state: {above[below[0]]} and {block} both stand on {below[0]}"
            )
        support[block], above[below[0]] = below[0], block
    for block in blocks:
        seen = [block]
        while seen[-1] not in bases:
            seen.append(support[seen[-1]])
            if seen[-1] in seen[:-1]:
                raise NotBlocksWorld(
                    f"initial state: blocks {', '.join(map(str, seen[:-1]))} "
                    "stand on each other in a cycle"
                )
    return support


def _check_clear(
    clear: set[Object], locations: list[Object], support: dict[Object, Object], what: str
) -> None:
    covered = set(support.values())
    for location in locations:
        if (location in clear) == (location in covered):
            state = "true" if location in clear else "false"
            raise NotBlocksWorld(
                f"initial state: {what}({location}) is {state}, but "
                f"{'something' if location in covered else 'nothing'} "
                "stands on it"
            )


def _static(atom: tuple[Any, tuple[Object, ...]], facts: dict[Any, Any]) -> str | None:
    """A goal fact that no action changes: None when it holds initially, else why not."""
    fluent, args = atom
    if args in facts.get(fluent, set()):
        return None
    return (
        f"goal {fluent.name}({', '.join(map(str, args))}) is false initially "
        "and no action makes it true"
    )


def _move_translation(problem: Problem, shape: MoveShape) -> Translation:
    blocks = list(problem.objects(shape.block_type))
    places = [
        o for o in problem.objects(shape.location_type) if not o.type.is_subtype(shape.block_type)
    ]
    locations = blocks + places
    facts = _true_facts(problem)
    known, block_set = set(locations), set(blocks)

    def lower_block(args: tuple[Object, ...]) -> tuple[Object, Object]:
        return args[shape.above_order[0]], args[shape.above_order[1]]

    on: dict[Object, list[Object]] = {}
    for args in facts.get(shape.above, set()):
        lower, block = lower_block(args)
        if lower in known and block in block_set:
            on.setdefault(block, []).append(lower)
    support = _supports(on, blocks, set(places))
    _check_clear({a[0] for a in facts.get(shape.free, set())}, locations, support, shape.free.name)
    index = {o: i for i, o in enumerate(locations)}
    goal, unsolvable = [], None
    for fluent, args in _goal_atoms(problem):
        if (
            fluent == shape.above
            and lower_block(args)[0] in known
            and lower_block(args)[1] in block_set
        ):
            lower, block = lower_block(args)
            goal.append(
                f"(above {_name(index[lower], len(blocks))} {_name(index[block], len(blocks))})"
            )
        elif fluent == shape.free and args[0] in known:
            goal.append(f"(free {_name(index[args[0]], len(blocks))})")
        else:
            unsolvable = unsolvable or _static((fluent, args), facts)
    return Translation(
        shape,
        tuple(blocks),
        tuple(places),
        tuple(index[support[b]] for b in blocks),
        (Candidate(tuple(goal)),),
        unsolvable,
    )


def _hand_translation(problem: Problem, shape: HandShape) -> Translation:
    blocks = list(problem.objects(shape.block_type))
    n, block_set = len(blocks), set(blocks)
    facts = _true_facts(problem)
    if not facts.get(shape.handempty) or facts.get(shape.holding):
        holding = ", ".join(str(a[0]) for a in facts.get(shape.holding, set())) or "nothing"
        raise NotBlocksWorld(
            f"initial state: the hand is not empty (holding {holding}); bwplan "
            "takes four-operator problems that start with the hand empty"
        )
    on: dict[Any, list[Any]] = {}
    for args in facts.get(shape.on, set()):
        top, below = args[shape.on_order[0]], args[shape.on_order[1]]
        if top in block_set and below in block_set:
            on.setdefault(top, []).append(below)
    for (block,) in facts.get(shape.ontable, set()):
        if block in block_set:
            on.setdefault(block, []).append(TABLE)
    support = _supports(on, blocks, {TABLE})
    _check_clear({a[0] for a in facts.get(shape.clear, set())}, blocks, support, shape.clear.name)

    atoms = _goal_atoms(problem)
    index = {b: i for i, b in enumerate(blocks)}
    ontable = [a[1][0] for a in atoms if a[0] == shape.ontable and a[1][0] in block_set]
    # Places: reserved q_x first (a tower's own place when x is its bottom), then the rest.
    bottoms = [b for b in blocks if support[b] is TABLE]
    reserved = list(dict.fromkeys(ontable))
    place_of: dict[Any, int] = {}  # bottom block or reserved block -> place number
    for x in reserved:
        place_of[x] = len(place_of)
    for b in bottoms:
        if b not in place_of:
            place_of[b] = len(place_of)
    assert len(place_of) <= n  # |R| reserved + (n - |R|) at most for the other towers

    def location(block: Any) -> int:
        below = support[block]
        return n + place_of[block] if below is TABLE else index[below]

    goal: list[str] = []
    clear_goals: list[int] = []
    held: list[Any] = []
    mentioned: set[Any] = set()
    empty_hand, unsolvable = False, None
    for fluent, args in atoms:
        if not all(a in block_set for a in args):
            unsolvable = unsolvable or _static((fluent, args), facts)
            continue
        if fluent == shape.on:
            top, below = args[shape.on_order[0]], args[shape.on_order[1]]
            goal.append(f"(above b{index[below] + 1} b{index[top] + 1})")
        elif fluent == shape.clear:
            goal.append(f"(free b{index[args[0]] + 1})")
            clear_goals.append(index[args[0]])
        elif fluent == shape.ontable:
            goal.append(f"(above p{place_of[args[0]] + 1} b{index[args[0]] + 1})")
        elif fluent == shape.handempty:
            empty_hand = True
        elif fluent == shape.holding:
            held.append(args[0])
            continue
        else:
            unsolvable = unsolvable or _static((fluent, args), facts)
            continue
        mentioned.update(args)
    held = list(dict.fromkeys(held))
    if len(held) > 1:
        unsolvable = "the goal holds two blocks, and there is one hand"
    elif held and empty_hand:
        unsolvable = "the goal holds a block and wants the hand empty"
    elif held and held[0] in mentioned:
        unsolvable = f"the goal holds {held[0]} and says where it stands or what is on it"
    candidates: list[Candidate] = []
    if not held:
        candidates.append(Candidate(tuple(goal)))
    lifted = (
        [index[held[0]]]
        if held
        else []
        if empty_hand or not clear_goals
        else [index[b] for b in blocks if b not in mentioned]
    )
    for h in lifted:
        if held:
            candidates.append(Candidate((*goal, f"(free b{h + 1})"), h))
        for y in clear_goals:
            if y != h:
                rest = tuple(f for f in goal if f != f"(free b{y + 1})")
                candidates.append(
                    Candidate((*rest, f"(free b{h + 1})", f"(above b{y + 1} b{h + 1})"), h)
                )
    places: tuple[None, ...] = (None,) * n
    return Translation(
        shape,
        tuple(blocks),
        places,
        tuple(location(b) for b in blocks),
        tuple(candidates),
        unsolvable,
    )


def translate(problem: Problem, shape: Shape) -> Translation:
    """The move problems for `problem` (NotBlocksWorld: its state is not a physical one)."""
    if isinstance(shape, MoveShape):
        return _move_translation(problem, shape)
    return _hand_translation(problem, shape)
