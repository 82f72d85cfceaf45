"""The cell executive: the one owner of the run's state, driven by events, never by the clock.

Every change is a few events. The request is validated here, in one place (a `cell.errors`
exception changes nothing), what it names is checked (`naming`: the plan and the state it
was made for), then its events are committed: applied by `_apply` (the one reducer, which
also rebuilds the state from the log on --resume), each deciding the next on the state the
one before left. Then `_flush` writes them to the log in one fsync, and only then are they
announced to every subscriber (the HTTP door, the OPC UA door) and acted on (agents started
and stopped): nobody outside the executive hears of an event before it is on disk.

Log first: `_changing` takes a mark of everything `_apply` may change before a change
begins. When the write fails (a full disk, an I/O error, a log at the size its reader
accepts), the state goes back to that mark, so the change is not applied; nothing was
announced, no agent started or stopped. The request gets LogUnavailable (503) and the run
is held: the doors show it paused with the reason, no step is dispatched, and a task tries
again every RETRY_SECONDS. The first write that succeeds (the retry's, or any request's)
logs a `recovered` event before its own and the run goes on by itself. What the executive
must not lose is kept by whoever knows it: the robot's worker holds a finished move (a
physical fact) and writes it as soon as the log takes it, the simulated operator its press.
A request refused with 503 is not retried: its sender was told it did not happen.

All public methods run on the executive's asyncio loop; each holds the lock from validation
to announcement, so two doors never interleave. A door in another thread must go through
`asyncio.run_coroutine_threadsafe`.
"""

from __future__ import annotations

import asyncio
import contextlib
import copy
import hashlib
import time
from collections.abc import AsyncIterator, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any, TypedDict

from ...errors import InputError
from ...hrc.assign import Allocation
from ...hrc.cellfile import CellFile
from ...hrc.instructions import instruction
from ...hrc.reallocate import NoAgent, reallocate
from ...hrc.timeline import Timeline, execute
from ...registry.entries import DEFAULT_HEURISTIC, DEFAULT_PLANNER
from ...task.ground import Task
from ...task.world import State
from ..robots.base import Done, RobotDriver
from .camera import CameraStatus
from .errors import (
    BadRequest,
    CannotReallocate,
    LogUnavailable,
    NotActive,
    NotSeen,
    UnknownStep,
)
from .log import Event, EventLog
from .naming import check_allocation, check_plan, older, stale_state
from .planning import Unreachable, replan
from .schedule import Schedule, Step, rebuild_schedule, robot_move
from .state import differences, entries_from, task_from, vectors
from .view import AgentView, Snapshot

FINAL = ("completed", "failed", "stopped")
SUBSCRIBER_BACKLOG = 10_000  # changes a subscriber may fall behind before its stream is ended
RETRY_SECONDS = 1.0  # between tries of a log that took no write


class Announcement(TypedDict):
    """What a subscriber hears: the event and the state after it; the event is None for the
    state a subscription starts from and for a change that is no event (the log held, the
    camera's status)."""

    event: Event | None
    state: Snapshot


@dataclass(frozen=True)
class Settings:
    """What a run was started with; the `started` event records it."""

    problem: str
    problem_sha256: str
    domain: str | None = None
    planner: str = DEFAULT_PLANNER
    heuristic: str = DEFAULT_HEURISTIC
    policy: str = "trial1"
    cell: str | None = None
    robot: str = "sim"
    operator: str = "screen"  # "screen": a person presses Done; "sim": pressed by itself;
    # "twin": a person moves the blocks in the digital twin
    speed: float = 1.0
    seed: int | None = None
    observe: str | None = None  # "camera:SOURCE": an observer watches the cell
    confirm: str | None = None  # "camera": a Done press counts when the camera sees it
    objective: str = "moves"  # "makespan": the plan and its schedule chosen for the cell's time


@dataclass(frozen=True)
class _Mark:
    """Everything `_apply` may change, as it was: a failed write goes back to it."""

    schedule: Schedule | None
    steps: tuple[tuple[Step, Step], ...]  # each step and a copy of it as it was
    status: str
    reason: str | None
    ended: float | None
    state: State
    note: str | None
    seen: State | None
    mistakes: int
    interrupted: frozenset[int]
    version_started: float
    seq: int
    changed_at: int
    allocation_version: int
    refused: frozenset[tuple[int, str]]
    taken: tuple[tuple[int, str], ...]
    allocation: tuple[Allocation, Timeline] | None  # the schedule's, re-allocated or not


def sha256_of(path: str) -> str:
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def by_robot(
    cell: CellFile, robots: RobotDriver | Mapping[str, RobotDriver]
) -> dict[str, RobotDriver]:
    """One driver per robot agent of the cell, by name; a lone driver serves a cell with one
    robot (the legacy form: `robot`)."""
    if isinstance(robots, Mapping):
        drivers = dict(robots)
    elif len(cell.robots) <= 1:
        drivers = {name: robots for name in cell.robots}
    else:
        raise ValueError(f"the cell has {len(cell.robots)} robots: give one driver for each")
    if set(drivers) != set(cell.robots):
        raise ValueError(f"drivers for {sorted(drivers)}, the cell's robots are {cell.robots}")
    return drivers


class Executive:
    def __init__(
        self,
        task: Task,
        cell: CellFile,
        settings: Settings,
        robots: RobotDriver | Mapping[str, RobotDriver],
        log: EventLog,
        drivers: Mapping[str, str] | None = None,
    ) -> None:
        """`robots`: each robot agent's driver by name (one driver for a one-robot cell);
        `drivers`: the names of those drivers as the doors show them (default: each robot's
        `driver` in the cell file, else --robot)."""
        self.task, self.cell = task, cell
        # a DomainShapeError (usage) unless the problem is in the blockworld shape
        self.world, self.state, self.goal = task.vectors()
        self.settings, self.log = settings, log
        self.robots = by_robot(cell, robots)
        self.drivers = dict(drivers or {})
        for name in self.robots:
            self.drivers.setdefault(name, cell.agents[name].driver or settings.robot)
        self.allocation_version = 1  # +1 at each re-allocation of the plan version
        # refusals of the plan version, (step index, agent): never given back to them
        self._refused: set[tuple[int, str]] = set()
        self._taken: dict[int, str] = {}  # step index -> who took it: kept at re-allocations
        self._schedule: Schedule | None = None  # from begin() or replay() on
        self.status: str = "running"
        self.reason: str | None = None
        self.version_started = 0.0  # cell seconds when the current plan began
        # the clock runs from run() on (not while the plan is printed and the server starts)
        self._offset = 0.0
        self._t0: float | None = None
        self._ended: float | None = None
        self._lock = asyncio.Lock()
        # None in a queue ends its stream
        self._subscribers: set[asyncio.Queue[Announcement | None]] = set()
        self._workers: dict[int, asyncio.Task[None]] = {}  # step index -> its robot or sim task
        self.finished = asyncio.Event()
        self.seq = 0  # events applied: orders the snapshots a door sends
        self._pending: list[Event] = []  # committed, not yet on disk nor announced
        self._starting: list[Step] = []  # dispatched, to start once the log has it
        self.seen: State | None = None  # the camera's last reading (observed events by camera)
        self.note: str | None = None  # how the cell differed from the plan, for the screens
        self._interrupted: set[int] = set()  # robot steps cut off by a crash, awaiting a person
        self.mistakes: list[Event] = []  # the twin's placements the instruction did not ask for
        self.changed_at = 0  # seq of the last event that changed the believed state
        self.equal_observations = 0  # observations equal to the state (not logged)
        self.camera: CameraStatus | None = None  # with an observer: its status
        self.held: str | None = None  # why the log takes no write (the run waits), else None
        self._held_since = 0.0  # cell seconds
        self._writable = asyncio.Event()  # set while the log takes writes
        self._writable.set()
        self._recovering: asyncio.Task[None] | None = None
        self._stopping: list[int] = []  # workers to stop once the log has the change
        self._mark = self._checkpoint()

    @property
    def schedule(self) -> Schedule:
        """The plan being run: there is one once `begin` or `replay` has run."""
        if self._schedule is None:
            raise RuntimeError("the executive has no schedule before begin() or replay()")
        return self._schedule

    # ------------------------------------------------------------ time and events
    def elapsed(self) -> float:
        """Cell seconds since the run started: wall seconds x speed, across resumes; the
        time of the end once the run ended."""
        if self._ended is not None:
            return self._ended
        if self._t0 is None:
            return self._offset
        return self._offset + (time.monotonic() - self._t0) * self.settings.speed

    def _commit(self, kind: str, **fields: Any) -> Event:
        """Apply an event; it reaches the log, the doors and the agents at `_flush`."""
        # wall: the machine's clock, so a resume can tell how long the cell was down
        event = {
            "event": kind,
            "t": round(self.elapsed(), 4),
            "wall": round(time.time(), 3),
            **fields,
        }
        self.seq += 1
        self._apply(event)
        self._pending.append(event)
        return event

    def _checkpoint(self) -> _Mark:
        schedule = self._schedule
        steps = tuple((s, copy.copy(s)) for s in (schedule.steps if schedule is not None else ()))
        return _Mark(
            schedule,
            steps,
            self.status,
            self.reason,
            self._ended,
            self.state,
            self.note,
            self.seen,
            len(self.mistakes),
            frozenset(self._interrupted),
            self.version_started,
            self.seq,
            self.changed_at,
            self.allocation_version,
            frozenset(self._refused),
            tuple(self._taken.items()),
            None if schedule is None else (schedule.assignment, schedule.timeline),
        )

    def _restore(self, mark: _Mark) -> None:
        """Back to `mark`: the events since are not applied (nobody heard of them)."""
        self._schedule = mark.schedule
        for step, was in mark.steps:
            vars(step).update(vars(was))
        self.status, self.reason, self._ended = mark.status, mark.reason, mark.ended
        self.state, self.note, self.seen = mark.state, mark.note, mark.seen
        del self.mistakes[mark.mistakes :]
        self._interrupted = set(mark.interrupted)
        self.version_started, self.seq, self.changed_at = (
            mark.version_started,
            mark.seq,
            mark.changed_at,
        )
        if mark.schedule is not None and mark.allocation is not None:
            mark.schedule.assignment, mark.schedule.timeline = mark.allocation
        self.allocation_version = mark.allocation_version
        self._refused, self._taken = set(mark.refused), dict(mark.taken)
        self._pending, self._starting, self._stopping = [], [], []

    def _flush(self) -> None:
        """Group commit: the events of one change in one fsync, then tell the doors, stop and
        start the agents. Nobody hears of an event before it is on disk; when the write fails
        the change is undone (`_restore`), the run held, and LogUnavailable raised."""
        events = self._pending
        if events:
            try:
                self.log.append(*events)
            except LogUnavailable as err:
                self._restore(self._mark)
                self._hold(str(err))
                raise
            if self.held is not None:
                self.held = None
                self._writable.set()
        stopping, starting = self._stopping, self._starting
        self._pending, self._stopping, self._starting = [], [], []
        self._mark = self._checkpoint()
        for index in stopping:
            worker = self._workers.pop(index, None)
            if worker is not None and worker is not asyncio.current_task():
                worker.cancel()
        if events:
            self._tell(events)
        for step in starting:
            self._launch(step)
        if self.status in FINAL:
            self.finished.set()

    def _tell(self, events: Sequence[Event | None]) -> None:
        """Each event, with the state now, to every subscriber."""
        if not self._subscribers:
            return
        view = self.snapshot()
        for queue in list(self._subscribers):
            for event in events:
                if queue.full():  # a reader that stopped reading: end its stream
                    self._subscribers.discard(queue)
                    queue.get_nowait()
                    queue.put_nowait(None)
                    break
                queue.put_nowait({"event": event, "state": view})

    def announce(self) -> None:
        """Tell every subscriber the state now, for a change that is no event."""
        self._tell([None])

    def _hold(self, reason: str) -> None:
        """The log took no write: the run waits (the doors show why) and tries again."""
        if self.held is None:
            self._held_since = self.elapsed()
        self.held = reason
        self._writable.clear()
        self.announce()
        if self._t0 is not None and (self._recovering is None or self._recovering.done()):
            self._recovering = asyncio.get_running_loop().create_task(self._recover())

    async def _recover(self) -> None:
        """While the run is held: a change every RETRY_SECONDS that takes up what waits (a
        replan, the steps to dispatch), its `recovered` event first; the first one written
        ends the hold."""
        while self.held is not None:
            await asyncio.sleep(RETRY_SECONDS)
            with contextlib.suppress(LogUnavailable):
                async with self._changing():
                    if self.status == "replanning":
                        await self._replan()
                    else:
                        self._advance()

    @contextlib.asynccontextmanager
    async def _changing(self) -> AsyncIterator[None]:
        """The lock around one change: validate, commit, then flush on the way out; when
        the body raises, nothing it committed is applied. While the run is held the change
        begins with a `recovered` event, so the first write that succeeds records the gap."""
        async with self._lock:
            self._mark = self._checkpoint()
            if self.held is not None:
                self._commit("recovered", reason=self.held, since=round(self._held_since, 4))
            try:
                yield
                self._flush()
            except BaseException:
                if self._pending or self._starting or self._stopping:
                    self._restore(self._mark)
                raise

    def _planned_step(self, index: int) -> Step:
        """Step `index` of the current plan, which an event or a worker names (the doors'
        indices are checked by `_step` first, a log's by its audit)."""
        step = self.schedule.step(index)
        if step is None:
            raise LookupError(f"plan version {self.schedule.version} has no step {index}")
        return step

    def _apply(self, e: Event) -> None:
        kind = e["event"]
        if kind == "started":
            self._schedule = rebuild_schedule(self.task, e["schedule"], self.cell, 1)
            self.changed_at = self.seq
            self._new_allocation()
        elif kind == "resumed":
            if self.status == "stopped":
                self.status, self.reason, self._ended = "running", None, None
        elif kind == "dispatched":
            step = self._planned_step(e["index"])
            step.status, step.started = "active", e["t"]
            self._interrupted.discard(step.index)
            if self.status == "paused" and not any(
                s.status == "failed" for s in self.schedule.steps
            ):
                self.status, self.reason = "running", None  # an interrupted step taken up again
        elif kind == "interrupted":
            step = self._planned_step(e["index"])
            if e["then"] == "ask":
                step.status, self.status, self.reason = "failed", "paused", e["reason"]
                self._interrupted.add(step.index)
            else:
                step.status, step.started = "waiting", None
        elif kind == "done":
            step = self._planned_step(e["index"])
            step.status, step.ended = "done", e["t"]
            self._interrupted.discard(step.index)
            self.state = self.world.apply(self.state, step.action.move)
            self.note, self.changed_at = None, self.seq
            if self.status == "paused" and not any(
                s.status == "failed" for s in self.schedule.steps
            ):
                self.status, self.reason = "running", None
        elif kind == "failed" and not e["retry"]:
            self._planned_step(e["index"]).status, self.status, self.reason = (
                "failed",
                "paused",
                e["reason"],
            )
        elif kind == "problem":
            if e["to"] is not None:  # the robot's name (`robot` in the legacy form)
                step = self._planned_step(e["index"])
                self._give(step, e["to"])
                step.status, step.started, step.placed = "waiting", None, False
                # who does what changed: a refusal or take made before it is stale
                self.allocation_version += 1
            else:
                self.status, self.reason = "paused", e["reason"]
        elif kind == "observed":
            if e.get("by") == "camera":
                self.seen = self.world.encode(e["B"] + e["P"])
        elif kind == "placed":
            self._planned_step(e["index"]).placed = e["placed"]
            self.changed_at = self.seq  # what the twin shows
        elif kind == "mistake":
            self.mistakes.append(e)
        elif kind == "deviation":
            self.state = self.world.encode(e["B"] + e["P"])
            self.status, self.reason = "replanning", None
            self.note, self.changed_at = e.get("note"), self.seq
        elif kind == "replanned":
            self._schedule = rebuild_schedule(
                task_from(self.task, self.state), e["schedule"], self.cell, e["plan_version"]
            )
            self.status, self.version_started = "running", e["t"]
            self._interrupted.clear()
            self._new_allocation()
        elif kind in ("refused", "taken"):
            self._reallocated(e)
        elif kind == "completed":
            self.status = "completed"
        elif kind == "stopped":
            self.status, self.reason = e["status"], e["reason"]
        if self.status in FINAL:
            self._ended = e["t"]  # `finished` is set once the log has it (`_flush`)

    def _new_allocation(self) -> None:
        """A plan version starts with its first allocation and no refusals."""
        self.allocation_version = 1
        self._refused, self._taken = set(), {}

    def _give(self, step: Step, agent: str) -> None:
        step.agent, step.role = agent, self.cell.agents[agent].kind
        step.text = instruction(self.world, step.action, agent)

    def _reallocated(self, e: Event) -> None:
        """A `refused` or `taken` event, applied exactly as logged (no solver on --resume):
        every step's agent and planned times; the step given up goes back to waiting."""
        step = self._planned_step(e["index"])
        if e["event"] == "refused":
            self._refused.add((step.index, e["agent"]))
            if self._taken.get(step.index) == e["agent"]:
                del self._taken[step.index]
        else:
            self._refused.discard((step.index, e["agent"]))
            self._taken[step.index] = e["agent"]
        if step.status == "active":  # an operator's step: nothing physical happened
            step.status, step.started, step.placed = "waiting", None, False
        for s, (agent, start, end) in zip(self.schedule.steps, e["allocation"], strict=True):
            if s.agent != agent:
                self._give(s, agent)
            s.planned_start, s.planned_end = start, end
        self.allocation_version = e["allocation_version"]
        allocation = self._allocation(self.schedule.steps)
        self.schedule.assignment, self.schedule.timeline = allocation, self._timeline(allocation)

    def _allocation(self, steps: Sequence[Step]) -> Allocation:
        """The allocation these steps' agents and planned times make, as the policy's own
        were made (checked by whoever proposes it)."""
        schedule = self.schedule
        by_plan = sorted(steps, key=lambda s: s.action.step)
        starts = (
            None
            if schedule.assignment.starts is None
            else tuple(round(s.planned_start * 1000) for s in by_plan)
        )
        return Allocation.of(
            schedule.assignment.policy,
            schedule.assembly,
            tuple(s.agent for s in by_plan),
            starts,
            "reallocated",
        )

    def _timeline(self, allocation: Allocation) -> Timeline:
        """The allocation's timeline on the plan; min_operator_share plans the run, and an
        operator's refusal wins over it."""
        work = self.schedule.assembly
        if work.cell.min_operator_share:
            work = replace(work, cell=replace(work.cell, min_operator_share=0.0))
        return execute(work, allocation)

    def replay(self, events: list[Event], overrides: dict[str, Any] | None = None) -> None:
        """Rebuild the state from a log's events (--resume) and go on.

        The cell clock runs on across the gap: the `resumed` event records the wall seconds
        since the log's last event (`downtime`), and cell time resumes that much (x speed)
        later. A robot step that was under way when the log ended (a crash, or a stop while
        it moved) is marked `interrupted`: with a driver whose moves are `atomic` (the
        simulation: a move happened exactly when its `done` is logged) it is done again;
        with a real robot nobody knows where the block is, so the run pauses until a person
        answers: Done (the block reached its target) or the observed state (still where it
        was: the robot does the step again; anywhere else: a deviation, a new plan)."""
        for event in events:
            self.seq += 1
            self._apply(event)
        self._mark = self._checkpoint()
        last = events[-1]
        self._offset = last["t"]
        if self.status in ("completed", "failed"):
            self.finished.set()
            return
        downtime = max(0.0, time.time() - last["wall"])
        self._offset = last["t"] + downtime * self.settings.speed
        self._commit("resumed", downtime=round(downtime, 3), overrides=overrides or {})
        for step in self.schedule.steps:
            if step.role == "robot" and step.status == "active":
                atomic = bool(getattr(self.robots[step.agent], "atomic", False))
                what = f"{step.action.block} from {step.action.source} to {step.action.target}"
                reason = (
                    f"robot step {step.index} ({what}) was under way when the run stopped: "
                    "the simulation does it again"
                    if atomic
                    else f"robot step {step.index} ({what}) was under way when the run stopped: "
                    f"press Done if {step.action.block} is on {step.action.target}, else "
                    "send the state the cell is in"
                )
                self._commit(
                    "interrupted",
                    plan_version=self.schedule.version,
                    index=step.index,
                    reason=reason,
                    then="redo" if atomic else "ask",
                )
        self._first_flush()

    def _first_flush(self) -> None:
        """The flush of `begin` or `replay`: a log that takes no write then is bad input."""
        try:
            self._flush()
        except LogUnavailable as err:
            raise InputError(str(err), str(self.log.path)) from None

    def begin(self, first: Schedule) -> None:
        """Log the `started` event of a new run."""
        s = self.settings
        b, p = vectors(self.world, self.state)
        self._commit(
            "started",
            problem=s.problem,
            problem_sha256=s.problem_sha256,
            name=self.task.problem.name,
            domain=s.domain,
            planner=s.planner,
            heuristic=s.heuristic,
            policy=s.policy,
            cell=s.cell or "<default cell>",
            robot=s.robot,
            operator=s.operator,
            speed=s.speed,
            seed=s.seed,
            observe=s.observe,
            confirm=s.confirm,
            objective=s.objective,
            blocks=list(self.world.blocks),
            places=list(self.world.places),
            B=b,
            P=p,
            schedule=first.record(),
            planned=first.makespan,
            team={name: agent.kind for name, agent in self.cell.agents.items()},
        )
        self._first_flush()

    # ------------------------------------------------------------ the doors' API
    def snapshot(self) -> Snapshot:
        """The state the cell is in (what has been acknowledged): GET /api/state, every
        announcement, the OPC UA values. Built from the executive's fields; changes nothing."""
        world, schedule = self.world, self.schedule
        b, p = vectors(world, self.state)
        gb, gp = self.goal.vectors(world)
        steps = [s.as_json() for s in schedule.steps]
        robot = [s for s in schedule.steps if s.role == "robot" and s.status != "done"]
        status, reason = self.status, self.reason
        if self.held is not None and status not in FINAL:
            status, reason = "paused", f"{self.held} (the run goes on once a write succeeds)"
        view: Snapshot = {
            "status": status,
            "seq": self.seq,
            "reason": reason,
            "note": self.note,
            "plan_version": schedule.version,
            "allocation_version": self.allocation_version,
            "agents": self._agents(),
            "steps": steps,
            "active": [s["index"] for s in steps if s["status"] in ("active", "failed")],
            "B": b,
            "P": p,
            "goal": {"B": gb, "P": gp},
            "elapsed": round(self.elapsed(), 3),
            "planned": round(self.version_started + schedule.makespan, 3),
            "speed": self.settings.speed,
            "operator": self.settings.operator,
            "robot": {
                "driver": self.settings.robot,
                "now": next((s.text for s in robot if s.status in ("active", "failed")), None),
                "next": next((s.text for s in robot if s.status == "waiting"), None),
            },
            "problem": self.task.problem.name,
            "blocks": [
                {"name": name, "number": k + 1, "colour": colour}
                for k, (name, colour) in enumerate(zip(world.blocks, world.colours, strict=True))
            ],
            "places": list(world.places),
            "mistakes": len(self.mistakes),
            "mistake": self.mistakes[-1] if self.mistakes else None,
            "equal_observations": self.equal_observations,
        }
        if self.camera is not None:
            view["camera"] = self.camera.view(world, time.monotonic())
        return view

    def _agents(self) -> list[AgentView]:
        """Each agent of the cell file, in its order, and its steps now and next."""
        views: list[AgentView] = []
        for name, agent in self.cell.agents.items():
            mine = [s for s in self.schedule.steps if s.agent == name]
            robot = agent.kind == "robot"
            views.append(
                {
                    "name": name,
                    "role": agent.kind,
                    "label": agent.label,
                    "driver": self.drivers[name] if robot else None,
                    "base": list(agent.base) if robot and agent.base is not None else None,
                    "now": next((s.index for s in mine if s.status in ("active", "failed")), None),
                    "next": [s.index for s in mine if s.status == "waiting"][:3],
                }
            )
        return views

    # ------------------------------------------------------------ the camera's status
    def attach_camera(self) -> CameraStatus:
        """The camera's status (made when an observer starts: `snapshot` shows it from then)."""
        if self.camera is None:
            now = time.monotonic()
            self.camera = CameraStatus(now, now)
        return self.camera

    def camera_frame(self, state: State | None, reason: str | None) -> None:
        """An observer's frame: its reading, or None and why not (a status: not logged)."""
        self.attach_camera().frame(state, reason, time.monotonic())
        self.camera_tick()

    def camera_ended(self, reason: str) -> None:
        """The observer gives no more frames."""
        self.attach_camera().end(reason, time.monotonic())
        self.camera_tick()

    def camera_tick(self) -> None:
        """Tell the doors when the camera's status is news (it went stale or came back)."""
        if self.camera is not None and self.camera.news(time.monotonic()):
            self.announce()

    async def subscribe(self, keepalive: float | None = None) -> AsyncIterator[Announcement | None]:
        """The state now, as {"event": None, "state": snapshot}, then every change as
        {"event": event, "state": snapshot}, none missed; with `keepalive`, None after that
        many seconds without a change. Ends at close(), or when the reader falls SUBSCRIBER_BACKLOG
        changes behind (it may subscribe again: the state comes first)."""
        queue: asyncio.Queue[Announcement | None] = asyncio.Queue(SUBSCRIBER_BACKLOG)
        self._subscribers.add(queue)
        try:
            yield {"event": None, "state": self.snapshot()}
            while True:
                try:
                    item = await asyncio.wait_for(queue.get(), keepalive)
                except TimeoutError:
                    yield None
                    continue
                if item is None:
                    return
                yield item
        finally:
            self._subscribers.discard(queue)

    def _known_step(self, index: object) -> Step:
        """Step `index` of the current plan while the run takes requests: BadRequest,
        UnknownStep, NotActive (the run ended or is replanning)."""
        if isinstance(index, bool) or not isinstance(index, int):
            raise BadRequest(f"step index must be an integer, got {index!r}")
        step = self.schedule.step(index)
        if step is None:
            raise UnknownStep(
                f"plan version {self.schedule.version} has no step {index} "
                f"(steps 1..{len(self.schedule.steps)})"
            )
        if self.status in FINAL or self.status == "replanning":
            raise NotActive(f"the run is {self.status}")
        return step

    def _step(self, index: object) -> Step:
        step = self._known_step(index)
        if step.status != "active" and not (step.status == "failed"):
            raise NotActive(f"step {index} is {step.status}, not active")
        return step

    def _agent(self, name: object) -> str:
        """An agent of the cell, by name: BadRequest for anything else."""
        if not isinstance(name, str) or name not in self.cell.agents:
            shown = str(name)[:40] if isinstance(name, str) else repr(name)[:40]
            raise BadRequest(
                f"agent must name an agent of the cell ({', '.join(self.cell.agents)}), "
                f"got {shown!r}"
            )
        return name

    async def done(
        self, index: object, plan_version: object, by: str = "operator", agent: object = None
    ) -> Snapshot:
        """The operator finished step `index` of plan `plan_version` (a robot step only when
        it stopped and needs a person); with `agent`, the step must be that agent's.
        Unnamed, Stale, UnknownStep, NotActive, BadRequest otherwise."""
        async with self._changing():
            check_plan(plan_version, self.schedule.version, "a Done")
            name = None if agent is None else self._agent(agent)
            step = self._step(index)
            if name is not None and name != step.agent:
                raise NotActive(f"step {index} is {step.agent}'s, not {name}'s")
            if step.role == "robot" and step.status != "failed":
                who = self.cell.agents[step.agent].subject
                raise NotActive(f"step {index} is {who}'s; {who} reports it done")
            if self.settings.confirm == "camera" and by == "operator":
                self._confirm(step)
            self._stop_worker(step.index)
            self._commit("done", plan_version=self.schedule.version, index=step.index, by=by)
            self._advance()
            return self.snapshot()

    async def refuse(
        self,
        index: object,
        plan_version: object,
        allocation_version: object,
        agent: object = None,
    ) -> Snapshot:
        """Step `index`'s agent gives it up (`agent`, when given, must be that agent): a
        waiting step, or an operator's step under way (back to waiting: nothing physical
        happened). The other free steps may be re-allocated; the step never goes back to
        anyone who refused it in this plan version. CannotReallocate (409) with the reason
        when it is done, a robot's under way, or no other agent may do it; Unnamed, Stale,
        BadRequest, UnknownStep, NotActive as for a Done."""
        async with self._changing():
            check_plan(plan_version, self.schedule.version, "a refusal")
            check_allocation(allocation_version, self.allocation_version, "a refusal")
            name = None if agent is None else self._agent(agent)
            step = self._known_step(index)
            if name is not None and name != step.agent:
                raise CannotReallocate(f"step {step.index} is {step.agent}'s, not {name}'s")
            self._free(step)
            forbid = {*self._refused, (step.index, step.agent)}
            pin = {i: a for i, a in self._taken.items() if i != step.index}
            rows = await self._reallocate(frozenset(forbid), pin, step.index)
            if step.status == "active":
                self._stop_worker(step.index)
            self._commit(
                "refused",
                plan_version=self.schedule.version,
                allocation_version=self.allocation_version + 1,
                index=step.index,
                agent=step.agent,
                to=rows[step.index - 1][0],
                allocation=rows,
            )
            self._advance()
            return self.snapshot()

    async def take(
        self, index: object, agent: object, plan_version: object, allocation_version: object
    ) -> Snapshot:
        """Agent `agent` takes step `index`, not yet started, from its agent; the other free
        steps may be re-allocated around it. CannotReallocate (409) with the reason when the
        step is done or under way, `agent` may not do it or already has it; BadRequest for an
        unknown agent; Unnamed, Stale, UnknownStep, NotActive as for a Done."""
        async with self._changing():
            check_plan(plan_version, self.schedule.version, "a take")
            check_allocation(allocation_version, self.allocation_version, "a take")
            name = self._agent(agent)
            step = self._known_step(index)
            if step.status in ("active", "failed"):
                raise CannotReallocate(f"step {step.index} already started ({step.agent})")
            self._free(step)
            if step.agent == name:
                raise CannotReallocate(f"step {step.index} is already {name}'s")
            reason = self.schedule.assembly.refusal(step.action.step - 1, name)
            if reason is not None:
                raise CannotReallocate(f"{name} cannot take step {step.index}: {reason}")
            forbid = {(i, a) for i, a in self._refused if (i, a) != (step.index, name)}
            rows = await self._reallocate(frozenset(forbid), {**self._taken, step.index: name})
            self._commit(
                "taken",
                plan_version=self.schedule.version,
                allocation_version=self.allocation_version + 1,
                index=step.index,
                agent=name,
                **{"from": step.agent},
                allocation=rows,
            )
            self._advance()
            return self.snapshot()

    def _free(self, step: Step) -> None:
        """CannotReallocate unless the step may change agent: not done, not a robot's under
        way (an operator's under way may: it goes back to waiting)."""
        if step.status == "done":
            raise CannotReallocate(f"step {step.index} is done")
        if step.status != "waiting" and step.role == "robot":
            raise CannotReallocate(f"step {step.index} already started ({step.agent})")

    async def _reallocate(
        self, forbid: frozenset[tuple[int, str]], pin: dict[int, str], released: int | None = None
    ) -> list[list[Any]]:
        """The new allocation, [agent, planned_start, planned_end] by step index, from
        `hrc.reallocate`: steps done or under way keep agent and times (but `released`, an
        operator's step being given up); its timeline checked. CannotReallocate when some
        step has no agent left."""
        schedule = self.schedule
        steps = schedule.steps
        plan = {s.index: s.action.step - 1 for s in steps}
        by_plan = sorted(steps, key=lambda s: s.action.step)
        allocation = self._allocation(steps)
        planned = [(round(s.planned_start * 1000), round(s.planned_end * 1000)) for s in by_plan]
        fixed = frozenset(
            plan[s.index] for s in steps if s.status != "waiting" and s.index != released
        )
        now = max(0, round((self.elapsed() - self.version_started) * 1000))
        try:
            found = await asyncio.to_thread(
                reallocate,
                schedule.assembly,
                allocation,
                planned,
                fixed,
                frozenset((plan[i], a) for i, a in forbid),
                {plan[i]: a for i, a in pin.items()},
                now,
                order=[plan[s.index] for s in steps],
            )
        except NoAgent as err:
            raise CannotReallocate(str(err)) from None
        rows: list[tuple[str, float, float]] = [
            (
                found.allocation.agent(plan[s.index]),
                found.planned[plan[s.index]][0] / 1000,
                found.planned[plan[s.index]][1] / 1000,
            )
            for s in steps
        ]
        for s, (agent, start, end) in zip(steps, rows, strict=True):
            if plan[s.index] in fixed and (agent, start, end) != (
                s.agent,
                s.planned_start,
                s.planned_end,
            ):
                raise RuntimeError(f"the re-allocation moved step {s.index}, which is fixed")
            if (s.index, agent) in forbid or pin.get(s.index, agent) != agent:
                raise RuntimeError(f"the re-allocation gave step {s.index} to {agent}")
        proposed = [copy.copy(s) for s in steps]
        for s, (agent, start, end) in zip(proposed, rows, strict=True):
            s.agent, s.planned_start, s.planned_end = agent, start, end
        self._timeline(self._allocation(proposed)).check()
        return [list(row) for row in rows]

    async def problem(self, index: object, reason: object, plan_version: object) -> Snapshot:
        """The operator cannot do step `index` of plan `plan_version`: to the robot if the
        cell lets it, else pause."""
        if not isinstance(reason, str) or not reason.strip() or len(reason) > 500:
            raise BadRequest("reason must be a non-empty text of at most 500 characters")
        try:
            reason.encode("utf-8")
        except UnicodeEncodeError:
            raise BadRequest(
                "reason holds a lone surrogate (a \\ud800-\\udfff escape): not text"
            ) from None
        async with self._changing():
            check_plan(plan_version, self.schedule.version, "a problem report")
            step = self._step(index)
            if step.role != "human" or step.status != "active":
                raise NotActive(f"step {index} is not an active operator step")
            robot, refusal = self._quickest_robot(step)
            self._stop_worker(step.index)
            self._commit(
                "problem",
                plan_version=self.schedule.version,
                index=step.index,
                reason=reason.strip() if refusal is None else f"{reason.strip()} ({refusal})",
                to=robot,
            )
            self._advance()
            return self.snapshot()

    def _quickest_robot(self, step: Step) -> tuple[str | None, str | None]:
        """The robot that does `step` soonest among those the cell lets (and that did not
        refuse it), or None and why none may."""
        work, i = self.schedule.assembly, step.action.step - 1
        reasons = {r: work.refusal(i, r) for r in self.cell.robots}
        for r in reasons:
            if reasons[r] is None and (step.index, r) in self._refused:
                reasons[r] = f"{r} gave it up"
        able = [r for r, why in reasons.items() if why is None]
        if able:
            return min(able, key=lambda r: work.durations[i][r]), None
        if len(reasons) == 1:
            return None, f"the robot cannot take it: {next(iter(reasons.values()))}"
        return None, "no robot can take it: " + (
            "; ".join(str(why) for why in reasons.values()) or "the cell has no robot"
        )

    def _confirm(self, step: Step) -> None:
        """NotSeen unless the camera's last reading is the state this step leads to."""
        expected = self.world.apply(self.state, step.action.move)
        if self.seen == expected:
            return
        if self.seen is None:
            raise NotSeen(
                f"the camera has not read the cell yet: step {step.index} is not confirmed"
            )
        seen = "; ".join(differences(self.world, self.seen, expected)) or "the cell as before"
        raise NotSeen(f"the camera does not see step {step.index} done: {seen}")

    def _after(self, state: State, step: Step) -> State | None:
        """The state `step`'s move leaves `state` in; None when the move cannot be made there."""
        x, y, z = step.action.move
        entries = self.world.decode(state)
        if entries[y] != x + 1 or entries[x] or entries[z]:
            return None
        return self.world.apply(state, step.action.move)

    def _expected(self) -> list[State]:
        """The states the active steps may leave the cell in (each alone, then all)."""
        result, state = [], self.state
        for step in self.schedule.steps:
            if step.status == "active":
                result.append(self.world.apply(self.state, step.action.move))
                state = self.world.apply(state, step.action.move)
        return result + [state]

    async def observe(
        self,
        B: object,
        P: object,
        seq: object,
        by: str = "door",
        seen_at: float | None = None,
    ) -> Snapshot:
        """What the cell really looks like, seen from the state at `seq`. Equal to the state:
        nothing changes (counted, not logged). Different: a deviation, then a new plan from
        it (plan_version + 1), or the run fails when the goal cannot be reached from there;
        Stale when the state changed since `seq` and the observation contradicts it.
        Unnamed, BadRequest, NotPhysical, NotActive otherwise.

        `by="camera"`: an observer's reading (first seen at cell time `seen_at`); a state an
        active step leads to is that step under way (it waits for its Done), not a deviation."""
        async with self._changing():
            before = older(seq, self.seq, self.changed_at, "an observation")
            observed = self._observed(B, P)
            if observed == self.state and not self._interrupted:
                self.equal_observations += 1
                if by == "camera":
                    self.seen = observed
                return self.snapshot()
            under_way = by == "camera" and observed != self.state and observed in self._expected()
            if before and observed != self.state and not under_way:
                raise stale_state(seq, self.changed_at, "this observation contradicts it")
            extra: dict[str, str | float | bool] = {"by": by} if by != "door" else {}
            if seen_at is not None:
                extra["seen_at"] = round(seen_at, 4)
            if under_way:
                extra["under_way"] = True
            b, p = vectors(self.world, observed)
            self._commit("observed", B=b, P=p, matches=observed == self.state, **extra)
            if observed == self.state:
                # an interrupted robot step whose block is still where it was: do it again
                for index in sorted(self._interrupted):
                    self._commit(
                        "dispatched",
                        plan_version=self.schedule.version,
                        index=index,
                        agent=self._planned_step(index).agent,
                    )
                    self._start_worker(self._planned_step(index))
            elif not under_way:
                await self._deviate(observed)
            return self.snapshot()

    async def placed(self, B: object, P: object, plan_version: object, seq: object) -> Snapshot:
        """The digital twin's operator put a block down and the twin shows B, P, computed from
        the state at `seq` of plan `plan_version`: checked as an observation. The state the
        active operator step leads to: the step is placed (Done finishes it). The state before
        it: the block is back, not placed. Either with the move the robot is making, which
        the twin may draw done before the robot reports it: the same. Anything else is a
        mistake: logged with what moved, then a deviation and a new plan. Made from a state
        since changed (a move done, a placement) and not the one the twin shows now: Stale."""
        async with self._changing():
            check_plan(plan_version, self.schedule.version, "a placement")
            before = older(seq, self.seq, self.changed_at, "a placement")
            observed = self._observed(B, P)
            active = [s for s in self.schedule.steps if s.status == "active"]
            steps = [s for s in active if s.role == "human"]
            robot = [s for s in active if s.role == "robot"]

            def with_robot(state: State | None) -> list[State]:
                """`state`, and with the robot's move made (what the twin may draw)."""
                if state is None:
                    return []
                return [state] + [m for s in robot if (m := self._after(state, s)) is not None]

            shown = self.state
            for step in steps:
                if step.placed:
                    shown = self._after(shown, step) or shown
            if before and observed not in with_robot(shown):
                raise stale_state(seq, self.changed_at, "this placement is not what the twin shows")
            bases = with_robot(self.state)
            for step in steps:
                # the operator's move made, before or after the robot's (when both can be)
                made = with_robot(self._after(self.state, step)) + [
                    m for base in bases[1:] if (m := self._after(base, step)) is not None
                ]
                if observed in made:
                    if not step.placed:
                        self._commit(
                            "placed",
                            plan_version=self.schedule.version,
                            index=step.index,
                            placed=True,
                        )
                    return self.snapshot()
            if observed in bases:
                for step in steps:
                    if step.placed:
                        self._commit(
                            "placed",
                            plan_version=self.schedule.version,
                            index=step.index,
                            placed=False,
                        )
                return self.snapshot()
            self._commit(
                "mistake",
                plan_version=self.schedule.version,
                index=steps[0].index if steps else None,
                expected=[[s.action.block, s.action.target] for s in steps],
                moved=self._moved(observed),
            )
            await self._deviate(observed)
            return self.snapshot()

    def _observed(self, B: object, P: object) -> State:
        """An observed state, checked (BadRequest, NotPhysical, NotActive): nothing logged.
        Its vectors are B and P as given (the encoding keeps every entry)."""
        if self.status in FINAL or self.status == "replanning":
            raise NotActive(f"the run is {self.status}")
        observed = self.world.encode(entries_from(self.world, B, P))
        task_from(self.task, observed)  # the grounding check too: NotPhysical, nothing logged
        return observed

    def _moved(self, observed: State) -> list[list[str]]:
        """[block, from, to] for each block whose support differs between state and observed."""
        names, was, now = (
            self.world.locations,
            self.world.supports(self.state),
            self.world.supports(observed),
        )
        return [
            [self.world.blocks[b - 1], names[was[b]], names[now[b]]]
            for b in range(1, self.world.n + 1)
            if was[b] != now[b]
        ]

    async def _deviate(self, observed: State) -> None:
        """The cell is not as believed: stop the agents, log the deviation (with how the cell
        differs from where the plan was going), plan again."""
        expected_b, expected_p = vectors(self.world, self.state)
        note = "; ".join(differences(self.world, observed, self._expected()[-1]))
        for index in list(self._workers):
            self._stop_worker(index)
        b, p = vectors(self.world, observed)
        self._commit(
            "deviation",
            B=b,
            P=p,
            expected={"B": expected_b, "P": expected_p},
            note=f"the cell differs from the plan: {note}",
        )
        self._flush()  # the doors show "replanning" while the planner works
        await self._replan()

    async def _replan(self) -> None:
        """From the deviation's state: a new plan with the same planner and policy, or the end."""
        s, version = self.settings, self.schedule.version
        task = task_from(self.task, self.state)
        try:
            fresh = await asyncio.to_thread(
                replan, task, s.planner, s.heuristic, s.policy, self.cell, version + 1, s.objective
            )
        except Unreachable as err:
            self._commit("stopped", status="failed", reason=str(err))
            return
        self._commit(
            "replanned", plan_version=version + 1, schedule=fresh.record(), planned=fresh.makespan
        )
        self._advance()

    # ------------------------------------------------------------ dispatch
    def _advance(self) -> None:
        """Start every step whose agent is free and whose waits are done; end at the goal."""
        if self.status != "running":
            return
        steps = self.schedule.steps
        if all(s.status == "done" for s in steps):
            if self.goal.satisfied_by(self.world, self.state):
                self._commit(
                    "completed",
                    measured=round(self.elapsed(), 4),
                    planned=round(self.version_started + self.schedule.makespan, 4),
                )
            else:
                self._commit(
                    "stopped", status="failed", reason="the plan ended but the goal does not hold"
                )
            return
        for agent in self.cell.agents:
            mine = [s for s in steps if s.agent == agent and s.status != "done"]
            if not mine or any(s.status != "waiting" for s in mine):
                continue  # the agent is busy (or has nothing left): one step at a time
            step = mine[0]  # its steps in index order, whatever a re-allocation gave it
            if all(steps[w - 1].status == "done" for w in step.waits_for):
                self._commit(
                    "dispatched", plan_version=self.schedule.version, index=step.index, agent=agent
                )
                self._start_worker(step)

    def _start_worker(self, step: Step) -> None:
        self._starting.append(step)

    def _launch(self, step: Step) -> None:
        if step.role == "robot":
            self._workers[step.index] = asyncio.create_task(self._robot_work(step.index))
        elif self.settings.operator == "sim":
            self._workers[step.index] = asyncio.create_task(self._sim_operator(step.index))

    def _stop_worker(self, index: int) -> None:
        """Stop the step's worker once the change is written (not at all when it is not)."""
        self._stopping.append(index)

    def _worker_done(self, index: int) -> None:
        if self._workers.get(index) is asyncio.current_task():
            del self._workers[index]

    def nominal(self, step: Step) -> float:
        """The cell file's seconds for this step by its current agent."""
        return self.schedule.assembly.durations[step.action.step - 1][step.agent] / 1000

    async def _robot_work(self, index: int) -> None:
        version = self.schedule.version
        while True:
            step = self._planned_step(index)
            outcome = await self.robots[step.agent].perform(
                robot_move(self.world, self.state, step, self.nominal(step))
            )
            while True:  # what the robot did is a fact: kept until the log takes it
                try:
                    async with self._changing():
                        if self.schedule.version != version or step.status != "active":
                            return
                        if isinstance(outcome, Done):
                            self._commit("done", plan_version=version, index=index, by="robot")
                            self._advance()
                        else:
                            self._commit(
                                "failed",
                                plan_version=version,
                                index=index,
                                reason=outcome.reason,
                                retry=outcome.retry,
                            )
                    break
                except LogUnavailable:
                    await self._writable.wait()
            if isinstance(outcome, Done) or not outcome.retry:
                self._worker_done(index)
                return

    async def _sim_operator(self, index: int) -> None:
        version, step = self.schedule.version, self._planned_step(index)
        agent = step.agent
        await asyncio.sleep(self.nominal(step) / self.settings.speed)
        while True:  # the simulated press is kept until the log takes it
            try:
                async with self._changing():
                    # a deviation or a problem press may have replaced the step while it slept
                    if (
                        self.schedule.version != version
                        or step.status != "active"
                        or step.agent != agent
                        or self.status in FINAL
                        or self.status == "replanning"
                    ):
                        return
                    self._commit("done", plan_version=version, index=index, by="sim")
                    self._advance()
                break
            except LogUnavailable:
                await self._writable.wait()
        self._worker_done(index)

    async def run(self) -> str:
        """Drive the run until it ends (completed, failed or stopped); the final status."""
        for driver in self.robots.values():
            await driver.start()
        self._t0 = time.monotonic()
        while True:  # kept until the log takes it
            try:
                async with self._changing():
                    if self.status == "replanning":  # the previous run stopped while it replanned
                        await self._replan()
                    if self.status not in FINAL:
                        for step in self.schedule.steps:  # steps active when a previous run stopped
                            if step.status == "active" and step.index not in self._workers:
                                self._start_worker(step)
                        self._advance()
                break
            except LogUnavailable:
                await self._writable.wait()
        await self.finished.wait()
        return self.status

    async def close(self, reason: str = "stopped") -> None:
        """Stop the workers and the robot, log `stopped` unless the run ended, close the log.
        A log that takes no write then ends the run as a crash would (--resume knows how to
        go on from it)."""
        if self._recovering is not None:
            self._recovering.cancel()
        try:
            async with self._changing():
                if self.status not in FINAL:
                    self._commit("stopped", status="stopped", reason=reason)
        except LogUnavailable:
            self.status, self.reason = "stopped", reason  # not logged: the log took no write
            self._ended = self.elapsed()
            self.finished.set()
        for worker in self._workers.values():
            if worker is not asyncio.current_task():
                worker.cancel()
        self._workers.clear()
        for driver in self.robots.values():
            await driver.stop()
        self.log.close()
        for queue in self._subscribers:
            if queue.full():
                queue.get_nowait()
            queue.put_nowait(None)
