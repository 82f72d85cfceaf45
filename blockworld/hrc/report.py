"""Assigning a solved plan and reporting it: instruction lines, the policy comparison, the
Gantt chart. `bw.assign` turns a `PolicyRun` into the public `Assignment`."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..errors import MissingExtra, UsageError
from ..registry.entries import ASSIGNERS
from ..task.ground import Task
from ..task.plan import Plan
from .actions import Assembly, assembly
from .assign import Allocation
from .cellfile import CellFile, default_cell_file, read_cell_file
from .instructions import instruction
from .timeline import Timeline, execute


def seconds(ms: float) -> str:
    """27000 -> '27.0', 3250 -> '3.25'."""
    text = f"{ms / 1000:.3f}".rstrip("0")
    return text + "0" if text.endswith(".") else text


def load_cell(path: str | None) -> CellFile:
    return default_cell_file() if path is None else read_cell_file(path)


@dataclass(frozen=True)
class PolicyRun:
    """One policy applied to a plan: the assembly, who does what, and the checked timeline."""

    assembly: Assembly
    assignment: Allocation
    timeline: Timeline


def run_policy(task: Task, plan: Plan, policy: str, cell: CellFile) -> PolicyRun:
    """Assign the plan with a registered policy and execute it (invariants checked)."""
    return apply(assembly(task, plan, cell), ASSIGNERS.get(policy), policy)


def apply(work: Assembly, assigner: Any, policy: str) -> PolicyRun:
    """`assigner` (the policy named `policy`) on `work`, its timeline checked. A policy that
    does not take the cell's team, or gives steps to agents the cell has not, is a
    UsageError; the first names the policies that do take the team."""
    why = unfit(assigner, work)
    if why:
        fit = [n for n in policy_names() if n != policy and _fits(n, work)]
        raise UsageError(
            f"policy '{policy}' cannot honour the cell: {why} "
            f"(policies for this team: {', '.join(fit) or 'none installed'})"
        )
    assignment = assigner.assign(work)
    strangers = sorted({assignment.agent(i) for i in range(work.n)} - set(work.cell.agents))
    if strangers:  # a plugin that gives H_i only ("human"/"robot") to a team without them
        raise UsageError(
            f"policy '{policy}' gave steps to {', '.join(map(repr, strangers))}, "
            f"not agents of the cell ({', '.join(work.cell.agents)})"
        )
    return PolicyRun(work, assignment, execute(work, assignment).check())


def unfit(assigner: Any, work: Assembly) -> str | None:
    """Why the policy does not take the cell's team, or None; a plugin without `supports`
    is asked to assign whatever the team."""
    supports = getattr(assigner, "supports", None)
    return None if supports is None else supports(work)


def _fits(name: str, work: Assembly) -> bool:
    try:
        return unfit(ASSIGNERS.get(name), work) is None
    except (ImportError, UsageError):  # a plugin that does not load fits no team
        return False


def _how(outcome: PolicyRun) -> str:
    if outcome.assignment.starts is None:
        return "one action after another"
    status = outcome.assignment.status
    agents = list(outcome.assembly.cell.agents)
    team = "operator and robot" if agents == ["human", "robot"] else outcome.assembly.cell.team
    return f"{team} in parallel" + (f", {status}" if status else "")


def text_lines(outcome: PolicyRun) -> list[str]:
    work, timeline = outcome.assembly, outcome.timeline
    w = max([5] + [len(name) for name in work.cell.agents])  # "human" and "robot" are 5
    lines = [
        f"assignment {outcome.assignment.policy} (cell {work.cell.source}): {_how(outcome)}",
        f"  step  {'agent':<{w}}   start     end  instruction",
    ]
    for number, entry in enumerate(timeline.entries, 1):
        lines.append(
            f"  {number:>4}. {entry.agent:<{w}} {seconds(entry.start):>7} {seconds(entry.end):>7}"
            f"  {instruction(work.world, entry.action, entry.agent)}"
        )
    lines.append(f"total {seconds(timeline.total)} s")
    if outcome.assignment.starts is not None:
        lines.append(f"makespan {seconds(timeline.makespan)} s")
    if work.cell.has_failures:
        lines.append(
            f"expected with drops and mistakes: total {seconds(timeline.expected_total)} s, "
            f"makespan {seconds(timeline.expected_makespan)} s"
        )
    return lines


PAPER_ORDER = ("trial1", "trial2", "human", "robot", "alternate", "fastest", "makespan")


def policy_names() -> list[str]:
    """The installed policies: the built-ins in the paper's order, then plugins by name."""
    return sorted(
        ASSIGNERS.names(), key=lambda n: (PAPER_ORDER.index(n) if n in PAPER_ORDER else 99, n)
    )


def compare_policies(
    task: Task, plan: Plan, cell: CellFile, policies: list[str] | None = None
) -> list[dict[str, Any]]:
    """One row per policy (the built-ins first, then plugins): its numbers, or why it cannot."""
    rows: list[dict[str, Any]] = []
    names = policies or policy_names()
    for name in names:
        try:
            outcome = run_policy(task, plan, name, cell)
        except UsageError as err:
            rows.append(
                {
                    "policy": name,
                    "error": str(err).removeprefix(f"policy '{name}' cannot honour the cell: "),
                }
            )
            continue
        except ImportError as err:  # a policy whose extra is missing: the others still compare
            missing = MissingExtra.of(err, f"policy '{name}'")
            if missing is None:
                raise
            rows.append({"policy": name, "error": str(missing).removeprefix(f"policy '{name}' ")})
            continue
        rows.append(policy_row(name, outcome))
    return rows


def policy_row(name: str, outcome: PolicyRun) -> dict[str, Any]:
    """The comparison's row of an assigned plan."""
    timeline = outcome.timeline
    share = sum(outcome.assignment.human) / max(outcome.assembly.n, 1)
    return {
        "policy": name,
        "total_seconds": timeline.total / 1000,
        "makespan_seconds": timeline.makespan / 1000,
        "operator_share": round(share, 3),
        "expected_total_seconds": round(timeline.expected_total) / 1000,
        "expected_makespan_seconds": round(timeline.expected_makespan) / 1000,
        "schedule": outcome.assignment.status or "by rule",
        "agents": busy(outcome),
    }


def busy(outcome: PolicyRun) -> dict[str, float]:
    """Seconds of work per agent of the cell, in the order of the file (0 for an idle one)."""
    work = {name: 0 for name in outcome.assembly.cell.agents}
    for entry in outcome.timeline.entries:
        work[entry.agent] += entry.end - entry.start
    return {name: ms / 1000 for name, ms in work.items()}


def compare_lines(rows: list[dict[str, Any]], cell: CellFile) -> list[str]:
    """The comparison as a table: a row per policy, a column of work seconds per agent."""
    w = max([10] + [len(row["policy"]) for row in rows])
    team = list(cell.agents)
    cols = [max(7, len(name)) for name in team]
    names = "".join(f" {name:>{c}}" for name, c in zip(team, cols, strict=True))
    lines = [
        f"cell {cell.source}; seconds; expected = with drops and mistakes; "
        "per agent: seconds of work",
        f"  {'policy':<{w}} {'total':>7} {'makespan':>9} {'operator':>9} {'expected':>9}"
        f" {'expected':>9}{names}  schedule",
        f"  {'':<{w}} {'':>7} {'':>9} {'share':>9} {'total':>9} {'makespan':>9}",
    ]
    for row in rows:
        if "error" in row:
            lines.append(f"  {row['policy']:<{w}} cannot: {row['error']}")
            continue
        work = "".join(
            f" {seconds(row['agents'].get(name, 0) * 1000):>{c}}"
            for name, c in zip(team, cols, strict=True)
        )
        lines.append(
            f"  {row['policy']:<{w}} {seconds(row['total_seconds'] * 1000):>7}"
            f" {seconds(row['makespan_seconds'] * 1000):>9} {row['operator_share']:>9.0%}"
            f" {row['expected_total_seconds']:>9.1f} {row['expected_makespan_seconds']:>9.1f}"
            f"{work}  {row['schedule']}"
        )
    return lines


def gantt_title(task: Task, outcome: PolicyRun) -> str:
    timeline = outcome.timeline
    return (
        f"{task.problem.name}: policy {outcome.assignment.policy}, {_how(outcome)}\n"
        f"total {seconds(timeline.total)} s, makespan {seconds(timeline.makespan)} s"
    )


def assign_plan(
    task: Task, plan: Plan, policy: str, cell: CellFile, gantt: str | None = None
) -> PolicyRun:
    """run_policy, then the Gantt chart when a file is asked for."""
    outcome = run_policy(task, plan, policy, cell)
    if gantt:
        draw_gantt(task, outcome, gantt)
    return outcome


def draw_gantt(task: Task, outcome: PolicyRun, path: str) -> None:
    """The outcome's timeline as a chart, a lane per agent of its cell."""
    from .gantt import draw

    draw(
        outcome.timeline,
        task.vectors()[0],
        path,
        gantt_title(task, outcome),
        list(outcome.assembly.cell.agents),
    )
