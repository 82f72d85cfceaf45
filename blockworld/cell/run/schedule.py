"""The executive's view of a schedule: steps in execution order and what each waits for.

A step may start when its agent is free, every earlier step of the same agent is done, and
every step it waits for is done. Sequential policies (the paper's trials) wait for the step
before; parallel ones (`makespan`) wait only for the earlier steps that read or write a
common S(x) entry: moves that share none commute, so any order that honours these waits is
a valid plan (see `hrc.makespan`). The clock never starts a step.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, TypedDict

from ...hrc.actions import Assembly, AssemblyAction, assembly, base
from ...hrc.assign import Allocation
from ...hrc.cellfile import CellFile
from ...hrc.instructions import instruction
from ...hrc.report import PolicyRun, run_policy
from ...hrc.timeline import Timeline, execute
from ...pddl.model import PlanStep
from ...task.ground import Task
from ...task.plan import Plan
from ...task.world import State, World
from ..robots.base import RobotMove

# A step as the doors show it (GET /api/state's `steps`; "from" is a keyword, hence this form)
StepView = TypedDict(
    "StepView",
    {
        "index": int,
        "agent": str,
        "role": str,
        "able": list[str],
        "block": str,
        "from": str,
        "to": str,
        "kind": str,
        "text": str,
        "status": str,
        "planned_start": float,
        "planned_end": float,
        "started": float | None,
        "ended": float | None,
        "placed": bool,
    },
)


@dataclass
class Step:
    index: int  # 1-based, execution order; never renumbered while its plan lasts
    agent: str  # an agent's name in the cell file ("human" and "robot" in the legacy form)
    role: str  # that agent's kind: "human" (an operator) or "robot"
    action: AssemblyAction
    text: str
    planned_start: float  # seconds from the plan version's start, as scheduled
    planned_end: float
    waits_for: tuple[int, ...]
    able: tuple[str, ...]  # the agents the cell lets do it, in the file's order
    status: str = "waiting"  # waiting | active | done | failed
    started: float | None = None  # cell seconds, when dispatched
    ended: float | None = None
    placed: bool = False  # the twin shows an operator step's block put as instructed

    @property
    def planned(self) -> float:
        return self.planned_end - self.planned_start

    def as_json(self) -> StepView:
        a = self.action
        return {
            "index": self.index,
            "agent": self.agent,
            "role": self.role,
            "able": list(self.able),
            "block": a.block,
            "from": a.source,
            "to": a.target,
            "kind": a.kind,
            "text": self.text,
            "status": self.status,
            "planned_start": self.planned_start,
            "planned_end": self.planned_end,
            "started": self.started,
            "ended": self.ended,
            "placed": self.placed,
        }


@dataclass
class Schedule:
    version: int
    assembly: Assembly
    assignment: Allocation
    timeline: Timeline
    steps: list[Step] = field(default_factory=list)

    @property
    def makespan(self) -> float:
        """Seconds from the plan version's start to its last step's planned end (the
        timeline's makespan until a re-allocation moves the steps)."""
        return max((s.planned_end for s in self.steps), default=self.timeline.makespan / 1000)

    def step(self, index: int) -> Step | None:
        return self.steps[index - 1] if 1 <= index <= len(self.steps) else None

    def record(self) -> dict[str, Any]:
        """What the log keeps to rebuild this schedule exactly (no planner, no solver), and the
        planned steps for `bwplan report`."""
        return {
            "plan": [list(s.args) for s in self.assembly.plan.steps],
            "human": list(self.assignment.human),
            "starts": None if self.assignment.starts is None else list(self.assignment.starts),
            "policy": self.assignment.policy,
            "agents": list(self.assignment.agents),
            "schedule": self.assignment.status,
            "makespan": self.makespan,
            "steps": [
                {
                    k: v
                    for k, v in s.as_json().items()
                    if k not in ("status", "started", "ended", "placed", "able")
                }
                for s in self.steps
            ],
        }


def _steps(outcome_assembly: Assembly, assignment: Allocation, timeline: Timeline) -> list[Step]:
    world, entries, agents = outcome_assembly.world, timeline.entries, outcome_assembly.cell.agents
    touches = [set(e.action.move) for e in entries]
    steps = []
    for k, entry in enumerate(entries):
        if assignment.starts is None:
            waits: tuple[int, ...] = (k,) if k else ()
        else:
            waits = tuple(j + 1 for j in range(k) if touches[j] & touches[k])
        steps.append(
            Step(
                k + 1,
                entry.agent,
                agents[entry.agent].kind,
                entry.action,
                instruction(world, entry.action, entry.agent),
                entry.start / 1000,
                entry.end / 1000,
                waits,
                tuple(a for a in agents if outcome_assembly.refusal(entry.index, a) is None),
            )
        )
    return steps


def plan_schedule(task: Task, plan: Plan, policy: str, cell: CellFile, version: int) -> Schedule:
    """Assign a fresh plan with the policy (its timeline checked) and make the steps."""
    return schedule_of(run_policy(task, plan, policy, cell), version)


def schedule_of(outcome: PolicyRun, version: int) -> Schedule:
    """The steps of an assigned plan whose timeline has been checked."""
    return Schedule(
        version,
        outcome.assembly,
        outcome.assignment,
        outcome.timeline,
        _steps(outcome.assembly, outcome.assignment, outcome.timeline),
    )


def rebuild_schedule(task: Task, record: dict[str, Any], cell: CellFile, version: int) -> Schedule:
    """The schedule a log recorded, rebuilt without planning or solving again."""
    plan = Plan(tuple(PlanStep("move", tuple(args)) for args in record["plan"]))
    work = assembly(task, plan, cell)
    starts = record["starts"]
    assignment = Allocation(
        record["policy"],
        tuple(record["human"]),
        None if starts is None else tuple(starts),
        record.get("schedule", ""),
        tuple(record.get("agents", ())),
    )
    timeline = execute(work, assignment).check()
    return Schedule(version, work, assignment, timeline, _steps(work, assignment, timeline))


def _level(world: World, state: State, location: int) -> int:
    """How many blocks a block put on `location` stands on (0 for a place)."""
    support, level = world.supports(state), 0
    while world.is_block(location):
        location, level = support[location + 1], level + 1
    return level


def robot_move(world: World, state: State, step: Step, seconds: float) -> RobotMove:
    """The geometry a driver needs for `step`, taken in `state` (before the move)."""
    x, y, z = step.action.move
    names = world.locations
    return RobotMove(
        step.index,
        step.action.block,
        step.action.source,
        step.action.target,
        names[base(world, state, y)],
        _level(world, state, y),
        names[base(world, state, z)],
        _level(world, state, z),
        seconds,
    )
