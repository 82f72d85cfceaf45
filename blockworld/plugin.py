"""The plugin contract: what a planner, heuristic, assigner, robot or observer plugin implements,
and the types it reads and returns.

```python
from blockworld.plugin import Limits, SearchResult, Task, VectorPlanner
```

A plugin is an object named by an entry point of an installed distribution, in one of the
groups `bwplan.planners`, `bwplan.heuristics`, `bwplan.assigners`, `bwplan.robots` and
`bwplan.observers`; bwplan's own planners, heuristics, assigners, robots and observer are
registered the same way and keep this same contract. `docs/plugins.md` walks through it with a
complete example distribution (`docs/examples/bwplan-example`).

The names in `__all__` are the promise: their signatures and documented attributes change
only with notice. A plugin imports from `blockworld` (the application layer: `bw.solve`,
`bw.load`, ...) and from here, nothing else: everything else below `blockworld` is free to
change. Importing this module is cheap (each name is imported on first use, and nothing here
imports unified-planning or networkx until a function that needs it runs). The Protocols are
structural: a plugin satisfies one by having its members (a frozen dataclass will do);
annotating the entry-point object with its kind (`PLANNER: Planner = ...`) has mypy check it.

Planners (`bwplan.planners`):

- `Planner`: what a planner entry point is: `name`, `description`, `optimal`, `complete`,
  `uses_heuristic`, `problems`, `supports(task)`, `solve(task, heuristic, limits, observer,
  **options)`.
- `PlannerFamily`: an entry point answering many planners, `FAMILY:MEMBER` (`up:ENGINE`):
  `members()` and `resolve(member)`.
- `VectorPlanner`: the base class of planners over the paper's S(x) vectors (every built-in
  planner's): subclass it and give `solve`.
- `SearchResult`: what `solve` returns; its `status` is a `Status`.
- `Status`: how a search ended, `solved`, `unsolvable`, `timeout` or `limit` (also `bw.Status`).
- `Limits`: where a search must stop (expansions, seconds, memory) and who hears of progress.
- `Guard`: checks `Limits` in a search loop: `check(expanded)` gives `(status, reason)` when the
  search must stop; `exhausted()`, `elapsed()`; `bounded(h)` makes a heuristic answer inf past
  the deadline.
- `SearchObserver`: hears of every node a search generates and expands (the tree recorder);
  a planner may ignore it.

Heuristics (`bwplan.heuristics`):

- `HeuristicSpec`: the entry point: `name`, `admissible`, `description`, and `make(world, goal)`
  giving the heuristic function.
- `HeuristicFn`: a heuristic function, `h(state) -> float`.

The task a planner or heuristic reads:

- `Task`: a problem read, checked and grounded: `source`, `warnings`, `world` (None outside the
  blockworld shape, with `shape_error` saying why), `vectors()` giving `(world, initial,
  goal)`.
- `World`: blocks, places and colours, the MOVE rule: `blocks`, `places`, `colours`, `n`, `m`,
  `index(name)`, `is_block(location)`, `supports(state)`, `towers(state)`, `facts(state)`,
  `successors(state)`, `apply(state, move)`, `move_names(move)`, `vectors(state)`.
- `State`: a state, compact and hashable (the S(x) entries as bytes); read it through `World`.
- `Move`: a move as location indices `(block, from, to)`, blocks first, then places.
- `Goal`: the goal's S(x) entries: `satisfied_by(world, state)`, `fixed` (the location indices
  the goal fixes), `entries`, `vectors(world)`.
- `Plan`: a sequential plan of `PlanStep`s: `steps`, `cost`, `paper_notation()`, `to_sas()`,
  `Plan.from_moves(world, moves)`.
- `PlanStep`: one ground action: `action` (its name) and `args` (its objects).
- `load_text(problem, source, domain)`: PDDL text read, checked and grounded into a `Task`, as
  `bw.load` reads a file.
- `up_problem(task)`: a task read from a file, as a unified-planning `Problem` (imports
  unified-planning when called).

Assigners (`bwplan.assigners`):

- `Assigner`: the entry point: `name`, `description`, `assign(assembly)` giving an
  `Allocation`; optionally `supports(assembly)`: None when the policy takes the cell's team,
  else why not (asked before `assign`; a policy without it is asked to assign any team).
- `Assembly`: what an assigner reads: `task`, `plan`, `cell`, `actions`, `n`, `durations` and
  `expected` (milliseconds per action and agent), `allowed(index)`, `refusal(index, agent)`,
  `min_operator_actions`.
- `AssemblyAction`: one action of the plan: `step`, `move`, `kind` (`place` or `stack`),
  `block`, `source`, `target`, `notation`.
- `Allocation`: what an assigner returns: `policy`, `human` (by plan step: True for the
  operator), `starts` (milliseconds by plan step, or None: one after another in plan order),
  `status`, `agents` (the agent by plan step; `Allocation.of` builds one from them).
- `check_constraints(assembly, policy, allocation)`: raise the `UsageError` that says which cell
  constraint a sequential assignment breaks.
- `CellFile`: the cell file an assembly or an observer reads: `source`, `agents` (by name, in
  the file's order: kind `human` or `robot`, durations and what each cannot handle or reach;
  `humans` and `robots` name them by kind), `one_agent_per_tower`,
  `min_operator_share`, `layout` and `camera` (the file's tables, checked).

Robots (`bwplan.robots`):

- `RobotPlugin`: the entry point: `name`, `description`, `factory(options)` giving a driver.
- `RobotDriver`: `start()`, `perform(move)` answering an `Outcome`, `stop()` (all async).
- `RobotMove`: one move with the pick and drop place and level, and its planned seconds.
- `RobotOptions`: what `bwplan execute` hands every factory (speed, seed, host, layout).
- `Outcome`: `Done` or `Failed`.
- `Done`: the move is done, in `seconds`.
- `Failed`: the move failed: `reason`, `retry` (True: the step may be tried again; False: the
  run pauses for a person).

Observers (`bwplan.observers`):

- `Observer`: the entry point: `open(source, world, cell)` giving a `Feed`.
- `Feed`: `steady_frames`, `look(last_state)` giving the next `Observation` (None when the
  source ends), `close()`.
- `Observation`: one frame and its verdict: `frame`, `sight`, `reading`.
- `Frame`: `index`, `image` (or None), `time` (`time.monotonic()` when captured), `name`.
- `Sight`: what a frame shows: `towers` (per place, the colours bottom to top; None when it
  cannot say) and `reason`.
- `Reading`: the state the frame is (`state`), or None and `reason`.

Errors (all `BwplanError`s; `bwplan` prints the message and exits with the class's
`exit_code`):

- `BwplanError`: the base; a plugin's own error subclasses it, with an `ExitCode`.
- `ExitCode`: bwplan's exit codes (`INTERNAL` 1, `USAGE` 2, `INPUT` 3, ...).
- `UsageError`: a request a plugin cannot honour as asked (exit 2).
- `InputError`: something wrong in an input, at `source`, `line`, `column` (exit 3).
- `ParseError`, `SemanticError`, `StateError`: the `InputError`s of PDDL text: its syntax, its
  names and types, an initial state or goal no table can hold.
- `PluginLoadError`: a registered plugin failed to import (bwplan reports it; exit 2).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

from . import _imported  # the package's own first-use import (its __init__ imports nothing)

if TYPE_CHECKING:
    from .cell.robots.base import (
        Done,
        Failed,
        Outcome,
        RobotDriver,
        RobotMove,
        RobotOptions,
        RobotPlugin,
    )
    from .errors import (
        BwplanError,
        ExitCode,
        InputError,
        ParseError,
        SemanticError,
        StateError,
        UsageError,
    )
    from .heuristics.base import HeuristicFn, HeuristicSpec
    from .hrc.actions import Assembly, AssemblyAction
    from .hrc.assign import Allocation, check_constraints
    from .hrc.cellfile import CellFile
    from .observe.camera import Observation
    from .observe.feed import Feed
    from .observe.identity import Reading
    from .observe.reader import Sight
    from .observe.sources import Frame
    from .pddl.model import PlanStep
    from .planners.builtin import VectorPlanner
    from .registry.entries import PluginLoadError
    from .search.core import Guard, Limits, SearchObserver, SearchResult
    from .search.status import Status
    from .task.ground import Task
    from .task.load import load_text
    from .task.plan import Plan
    from .task.unified import up_problem
    from .task.world import Goal, Move, State, World


@runtime_checkable
class Planner(Protocol):
    """A planner: what a `bwplan.planners` entry point (or a family's member) declares and does.

    bwplan lists the declarations (`bwplan planners`), calls `supports` before `solve` and
    refuses the task with its reason, passes a heuristic only when `uses_heuristic`, and turns
    the `SearchResult` into the public `Result`; a plan of a planner that declares `optimal`
    must be a shortest one (the cross-check holds it to that).
    """

    @property
    def name(self) -> str:
        """The name `--planner` takes."""

    @property
    def description(self) -> str:
        """One line for `bwplan planners`."""

    @property
    def optimal(self) -> bool:
        """Its plans are shortest (with an admissible heuristic, when it takes one)."""

    @property
    def complete(self) -> bool:
        """It finds a plan whenever one exists, and proves the problem unsolvable otherwise."""

    @property
    def uses_heuristic(self) -> bool:
        """It takes `--heuristic` (then `solve` gets a heuristic function, else None)."""

    @property
    def problems(self) -> str:
        """Which problems it takes, in words (`supports` decides)."""

    def supports(self, task: Task) -> str | None:
        """None when the planner can take the task, else the reason it cannot (one line)."""

    def solve(
        self,
        task: Task,
        heuristic: HeuristicFn | None,
        limits: Limits,
        observer: SearchObserver | None = None,
        **options: Any,
    ) -> SearchResult:
        """Plan for a task `supports` accepted, within `limits` (status `timeout` or `limit`
        when one stops it); `options` are planner settings (`--weight`), and a planner
        raises `UsageError` for one it does not take."""


@runtime_checkable
class PlannerFamily(Protocol):
    """A `bwplan.planners` entry point that answers many planners, named `FAMILY:MEMBER`
    (the bridge's `up:fast-downward`). An optional `install_hint` attribute is what
    `bwplan planners` shows when it has no member."""

    def members(self) -> list[str]:
        """The member names installed now."""

    def resolve(self, member: str) -> Planner:
        """The planner of one member (asked only for a name `members` gave)."""


@runtime_checkable
class Assigner(Protocol):
    """A `bwplan.assigners` entry point: a policy giving each action to one of the cell's
    agents. It honours the cell's constraints or raises a `UsageError` saying which one it
    cannot; bwplan then times the `Allocation` on the cell and checks the timeline. It may
    also have `supports(assembly) -> str | None` (not part of the protocol: older plugins
    have none), saying why it does not take the cell's team."""

    @property
    def name(self) -> str:
        """The name `--policy` and `--assign` take."""

    @property
    def description(self) -> str:
        """One line saying who does what."""

    def assign(self, assembly: Assembly) -> Allocation:
        """Who does each action of `assembly.plan` (and when, for a parallel policy)."""


@runtime_checkable
class Observer(Protocol):
    """A `bwplan.observers` entry point (`--observe NAME:SOURCE`): it reads the cell's state
    from outside; the executive holds every state, the observer none."""

    def open(self, source: str, world: World, cell: CellFile) -> Feed:
        """The feed of `source` for this world and cell; raise `UsageError` or `InputError`
        with a one-line reason before anything runs when it cannot open."""


# public name -> the module that defines it (imported on first use)
_HOMES = {
    **dict.fromkeys(("VectorPlanner",), "planners.builtin"),
    **dict.fromkeys(("SearchResult", "Limits", "Guard", "SearchObserver"), "search.core"),
    "Status": "search.status",
    **dict.fromkeys(("HeuristicSpec", "HeuristicFn"), "heuristics.base"),
    "Task": "task.ground",
    **dict.fromkeys(("World", "State", "Move", "Goal"), "task.world"),
    "Plan": "task.plan",
    "PlanStep": "pddl.model",
    "load_text": "task.load",
    "up_problem": "task.unified",
    **dict.fromkeys(("Assembly", "AssemblyAction"), "hrc.actions"),
    **dict.fromkeys(("Allocation", "check_constraints"), "hrc.assign"),
    "CellFile": "hrc.cellfile",
    **dict.fromkeys(
        (
            "RobotPlugin",
            "RobotDriver",
            "RobotMove",
            "RobotOptions",
            "Outcome",
            "Done",
            "Failed",
        ),
        "cell.robots.base",
    ),
    "Feed": "observe.feed",
    "Observation": "observe.camera",
    "Frame": "observe.sources",
    "Sight": "observe.reader",
    "Reading": "observe.identity",
    **dict.fromkeys(
        (
            "BwplanError",
            "ExitCode",
            "UsageError",
            "InputError",
            "ParseError",
            "SemanticError",
            "StateError",
        ),
        "errors",
    ),
    "PluginLoadError": "registry.entries",
}

__all__ = [
    # planners
    "Planner",
    "PlannerFamily",
    "VectorPlanner",
    "SearchResult",
    "Status",
    "Limits",
    "Guard",
    "SearchObserver",
    # heuristics
    "HeuristicSpec",
    "HeuristicFn",
    # the task
    "Task",
    "World",
    "State",
    "Move",
    "Goal",
    "Plan",
    "PlanStep",
    "load_text",
    "up_problem",
    # assigners
    "Assigner",
    "Assembly",
    "AssemblyAction",
    "Allocation",
    "check_constraints",
    "CellFile",
    # robots
    "RobotPlugin",
    "RobotDriver",
    "RobotMove",
    "RobotOptions",
    "Outcome",
    "Done",
    "Failed",
    # observers
    "Observer",
    "Feed",
    "Observation",
    "Frame",
    "Sight",
    "Reading",
    # errors
    "BwplanError",
    "ExitCode",
    "UsageError",
    "InputError",
    "ParseError",
    "SemanticError",
    "StateError",
    "PluginLoadError",
]


def __getattr__(name: str) -> object:
    return _imported(globals(), _HOMES, name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
