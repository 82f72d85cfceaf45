"""The plan and schedule that end soonest for the cell (`--objective makespan`).

Three steps, all within one time limit:

1. the fewest-moves plan (given by the caller) scheduled by the `makespan` policy: the
   reference the answer is compared with, and the first plan to beat;
2. the search over timed states (`timed`): a beam search for a good plan to prune with, then
   A* from the least lower bound up, which either finds plans that end sooner or proves that
   none does; at the time limit it keeps the best plan so far and its proven bound;
3. the chosen plan's moves given to CP-SAT once more (`makespan`, when time is left): at the
   same makespan, the least total work (the search ends soonest, but may keep an agent busy
   for nothing) -- a schedule never longer than the search's, so never a worse answer.

The winner is replayed by the timeline (`timeline.execute(...).check()`): no agent does two
things at once, no two overlapping moves touch one S(x) entry, the executed order passes the
validator, the cell's constraints hold.

`choose` is what a front end calls: the command line, the public `bw.plan_for_makespan`, and
(given a task, its cell and a time limit) the cell's executive.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace
from typing import Any

from ..errors import MissingExtra, UsageError
from ..task.ground import Task
from ..task.plan import Plan
from .actions import Assembly, assembly
from .assign import Allocation
from .cellfile import CellFile
from .crew import crew
from .makespan import TIME_LIMIT, optimise
from .report import PolicyRun, policy_row, seconds, text_lines
from .timed import search
from .timeline import execute

OBJECTIVE = "objective makespan"  # the policy name the chosen allocation carries
BEAM_WIDTH = 64  # nodes kept per layer of the first dive


@dataclass(frozen=True)
class Choice:
    """The chosen plan and schedule, the proof, and the fewest-moves plan beside them."""

    run: PolicyRun | None  # the chosen plan, its allocation (policy OBJECTIVE), its checked
    # timeline; None when no plan was found in time
    fewest: PolicyRun | None  # the fewest-moves plan scheduled by `makespan`, when it can be
    lower_bound: int  # ms: no plan and schedule of this cell ends sooner
    proven: bool  # the chosen makespan is the lower bound
    expanded: int  # timed states the A* expanded
    seconds: float  # the whole choice, the reference's schedule included
    stopped: str  # why not proven ("time limit", "node limit"); "" when proven
    unscheduled: str  # why there is no `fewest` ("" when there is, or none was given)


def schedule_plan(task: Task, plan: Plan, cell: CellFile, limit: float) -> PolicyRun:
    """`plan` scheduled by the `makespan` policy within `limit` seconds, checked."""
    work = assembly(task, plan, cell)
    solution = optimise(work, max(0.1, limit))
    allocation = Allocation.of("makespan", work, solution.agents, solution.starts, solution.status)
    return PolicyRun(work, allocation, execute(work, allocation).check())


def _relabel(outcome: PolicyRun, status: str) -> PolicyRun:
    allocation = replace(outcome.assignment, policy=OBJECTIVE, status=status)
    return PolicyRun(outcome.assembly, allocation, execute(outcome.assembly, allocation).check())


def choose(
    task: Task, cell: CellFile, fewest: Plan | None, time_limit: float | None = TIME_LIMIT
) -> Choice:
    """The plan and schedule of least makespan for `cell` (module docstring); `fewest` is
    the fewest-moves plan to compare with (None: none); `time_limit` in seconds (None: until
    proven). Raises UsageError when no plan honours the cell; `run` is None when none was
    found in time."""
    world, initial, goal = task.vectors()
    cell.check_names(world)
    began = time.monotonic()
    deadline = None if time_limit is None else began + time_limit

    def left(share: float = 1.0) -> float:
        if deadline is None:
            return TIME_LIMIT
        return min(TIME_LIMIT, max(0.0, deadline - time.monotonic()) * share)

    reference, unscheduled = None, ""
    if fewest is not None:
        try:
            reference = schedule_plan(task, fewest, cell, left(0.25))
        except UsageError as err:
            unscheduled = str(err)
    team = crew(world, cell)
    incumbent = None if reference is None else reference.timeline.makespan
    outcome = search(
        world, initial, goal, team, incumbent=incumbent, deadline=deadline, beam=BEAM_WIDTH
    )
    status = "optimal" if outcome.proven else "feasible (time limit)"
    if outcome.found is not None:
        found = outcome.found
        plan = Plan.from_moves(world, found.moves)
        work = assembly(task, plan, cell)
        agents = tuple(team.names[a] for a in found.agents)
        allocation = Allocation.of(OBJECTIVE, work, agents, found.starts, status)
        chosen = PolicyRun(work, allocation, execute(work, allocation).check())
        if chosen.timeline.makespan != found.makespan:
            raise AssertionError("the timeline does not replay the searched schedule")
        chosen = _polish(chosen, left(), status)
    elif reference is not None:
        chosen = _relabel(reference, status)
    elif outcome.proven:
        raise UsageError(
            "no plan honours the cell"
            + (f" (the fewest moves: {unscheduled})" if unscheduled else "")
        )
    else:
        chosen = None
    return Choice(
        chosen,
        reference,
        outcome.lower_bound,
        outcome.proven,
        outcome.expanded,
        time.monotonic() - began,
        "" if outcome.proven else outcome.stopped or "time limit",
        unscheduled,
    )


def _polish(chosen: PolicyRun, limit: float, status: str) -> PolicyRun:
    """The chosen plan rescheduled by CP-SAT when time is left: the least total work at a
    makespan no longer than the search's (its schedule is one CP-SAT may return)."""
    if limit < 0.5:
        return chosen
    work: Assembly = chosen.assembly
    solution = optimise(work, limit)
    allocation = Allocation.of(OBJECTIVE, work, solution.agents, solution.starts, status)
    again = PolicyRun(work, allocation, execute(work, allocation).check())
    if status == "optimal" and again.timeline.makespan < chosen.timeline.makespan:
        raise AssertionError("CP-SAT scheduled the proven-optimal plan sooner than the search")
    return again if again.timeline.makespan <= chosen.timeline.makespan else chosen


def objective_row(
    task: Task, plan: Plan, cell: CellFile, time_limit: float | None
) -> dict[str, Any]:
    """The comparison's row for `--objective makespan`: its own plan (`moves` long),
    chosen for the cell's time with `plan` as the one to beat."""
    try:
        choice = choose(task, cell, plan, time_limit)
    except UsageError as err:
        return {"policy": OBJECTIVE, "error": str(err)}
    except ImportError as err:
        missing = MissingExtra.of(err, OBJECTIVE)
        if missing is None:
            raise
        return {"policy": OBJECTIVE, "error": str(missing).removeprefix(f"{OBJECTIVE} ")}
    if choice.run is None:
        return {"policy": OBJECTIVE, "error": f"no plan found in time ({choice.stopped})"}
    row = policy_row(OBJECTIVE, choice.run)
    row["moves"] = choice.run.assembly.n
    row["lower_bound_seconds"] = choice.lower_bound / 1000
    row["proven_optimal"] = choice.proven
    row["schedule"] = f"{row['schedule']}, {choice.run.assembly.n} moves"
    return row


def choice_lines(choice: Choice) -> list[str]:
    """The report of `--objective makespan`: the plan, its schedule, the proof, and the
    fewest-moves plan scheduled by `makespan` beside it."""
    if choice.run is None:
        return [
            f"no plan found in time ({choice.stopped}); "
            f"no plan ends before {seconds(choice.lower_bound)} s"
        ]
    work = choice.run.assembly
    lines = [f"plan chosen for the cell's time ({work.n} moves):"]
    lines += [f"  {k:>3}. {step}" for k, step in enumerate(work.plan.paper_notation(), 1)]
    lines += text_lines(choice.run)
    makespan = choice.run.timeline.makespan
    effort = f"{choice.expanded} states, {choice.seconds:.1f} s"
    if choice.proven:
        lines.append(f"proven optimal: no plan and schedule of this cell ends sooner ({effort})")
    else:
        bound = choice.lower_bound
        gap = (makespan - bound) / bound if bound else float("inf")
        lines.append(
            f"not proven ({choice.stopped}): no plan ends before {seconds(bound)} s, "
            f"gap at most {gap:.1%} ({effort})"
        )
    width = len(OBJECTIVE)
    lines.append(f"  {'':<{width}} {'moves':>5} {'makespan':>9}")
    if choice.fewest is not None:
        fewest = choice.fewest
        status = fewest.assignment.status
        lines.append(
            f"  {'fewest moves':<{width}} {fewest.assembly.n:>5}"
            f" {seconds(fewest.timeline.makespan):>7} s  (scheduled by makespan, {status})"
        )
        saved = fewest.timeline.makespan - makespan
        more = work.n - fewest.assembly.n
        note = (
            f"{seconds(saved)} s sooner, {more:+d} moves"
            if saved > 0
            else "the fewest-moves schedule is as soon"
        )
    else:
        why = choice.unscheduled or "none given"
        lines.append(f"  {'fewest moves':<{width}}     -         -    ({why})")
        note = ""
    lines.append(
        f"  {OBJECTIVE:<{width}} {work.n:>5} {seconds(makespan):>7} s"
        + (f"  ({note})" if note else "")
    )
    return lines
