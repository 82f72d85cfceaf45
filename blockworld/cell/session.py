"""A whole cell run, as `bwplan execute` does it: plan (or resume from the log), serve the
operator screen, drive the executive until the goal holds, close the log. No click here: the
CLI passes options in and gets an exit code back."""

from __future__ import annotations

import asyncio
import contextlib
import secrets
import signal
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import BwplanError, ExitCode, InputError, UsageError
from ..hrc.cellfile import CellFile
from ..hrc.report import load_cell
from ..observe.feed import Feed
from ..registry.entries import ROBOTS
from ..task.ground import Task
from ..task.load import load_task
from ..task.world import State, World
from .doors.door import Door
from .doors.guard import MIN_TOKEN_BITS, HostPolicy, token_bits
from .doors.http import LOOPBACK, Tls, address, bind, make_server, reachable_host, serving
from .doors.watch import door as watch_door
from .doors.watch import first_state, open_observer
from .robots.base import RobotDriver, RobotOptions
from .robots.kinematics import in_base_frame
from .run.executive import Executive, Settings, sha256_of
from .run.log import Event, EventLog
from .run.planning import schedule_for
from .run.report import timeline_lines
from .run.state import task_from


def world_state(world: World, started: Event) -> State:
    """The state a run's `started` event began from."""
    return world.encode(started["B"] + started["P"])


EXIT = {
    "completed": ExitCode.SOLVED,
    "failed": ExitCode.UNSOLVABLE,
    "stopped": ExitCode.INTERRUPTED,
}
# what --resume takes from the log; the ones --override may change (the rest change the
# meaning of the log itself: another domain, other durations)
RESUMED = (
    "domain",
    "cell",
    "planner",
    "heuristic",
    "policy",
    "objective",
    "robot",
    "speed",
    "seed",
)
OVERRIDABLE = ("planner", "heuristic", "policy", "objective", "robot", "speed", "seed")


@dataclass(frozen=True)
class Options:
    """What `bwplan execute` was asked for, every field given (the defaults live in the click
    options and, for what the log records, in `executive.Settings`)."""

    problem: str
    domain: str | None
    planner: str
    heuristic: str
    policy: str
    cell: str | None
    robot: str
    robot_host: str | None
    operator: str
    speed: float
    seed: int | None
    host: str
    port: int
    token: str | None
    log: str | None
    resume: bool
    exit_when_done: bool
    observe: str | None = None  # "camera:SOURCE"
    confirm: str | None = None  # "camera"
    start_from: str | None = None  # "camera"
    allow_hosts: tuple[str, ...] = ()
    tls: Tls | None = None
    override: bool = False  # --resume with other settings than the log's, logged
    given: frozenset[str] = field(default_factory=frozenset)  # options set on the command line
    objective: str = "moves"  # "makespan": the plan and schedule that end soonest


def default_log(problem: str) -> str:
    """PROBLEM-DATE-TIME.jsonl here, with -2, -3, ... when a run started in the same second."""
    stem = f"{Path(problem).stem}-{time.strftime('%Y%m%d-%H%M%S')}"
    name, number = f"{stem}.jsonl", 1
    while Path(name).exists():
        number += 1
        name = f"{stem}-{number}.jsonl"
    return name


def _settings(options: Options) -> Settings:
    return Settings(
        options.problem,
        sha256_of(options.problem),
        options.domain,
        options.planner,
        options.heuristic,
        options.policy,
        options.cell,
        options.robot,
        options.operator,
        options.speed,
        options.seed,
        options.observe,
        options.confirm,
        options.objective,
    )


def _resumed_settings(
    options: Options, events: list[Event], log: str
) -> tuple[Settings, dict[str, Any]]:
    """The log's settings (with the overrides of earlier resumes), and what this resume
    overrides; UsageError naming each option given that differs from the log's."""
    started = events[0]
    if started["problem_sha256"] != sha256_of(options.problem):
        raise InputError(
            f"the log is of another problem ({started['problem']}, a different "
            f"text from {options.problem})",
            log,
        )
    values = {k: started.get(k, "moves") if k == "objective" else started[k] for k in RESUMED}
    values["cell"] = None if values["cell"] == "<default cell>" else values["cell"]
    for event in events:
        if event["event"] == "resumed":
            values.update({k: v for k, v in event.get("overrides", {}).items() if k in OVERRIDABLE})
    asked = {k: getattr(options, k) for k in RESUMED if k in options.given}
    differing = {k: v for k, v in asked.items() if v != values[k]}
    fixed = [k for k in differing if k not in OVERRIDABLE]
    if differing and (fixed or not options.override):
        shown = ", ".join(f"--{k} {v} (the log has {values[k]})" for k, v in differing.items())
        hint = (
            f"--{fixed[0]} cannot change within a run"
            if fixed
            else "leave them out to continue as logged, or add --override to use them (logged)"
        )
        raise UsageError(f"--resume {log}: {shown}: {hint}")
    values.update(differing)
    # the operator may change on resume (a person takes over from the simulation)
    return Settings(
        options.problem,
        started["problem_sha256"],
        operator=options.operator,
        observe=options.observe,
        confirm=started.get("confirm"),
        **values,
    ), differing


def _check_token(options: Options) -> None:
    if options.token is not None and not options.token.strip():
        raise UsageError("--token: empty: give a token (or leave it out for a random one)")
    if options.host in LOOPBACK:
        return
    if options.token is None:
        raise UsageError(
            f"--http {options.host}: binding a non-loopback address needs --token, "
            "--token-file or BWPLAN_TOKEN"
        )
    if token_bits(options.token) < MIN_TOKEN_BITS:
        raise UsageError(
            f"--http {options.host}: the token is too weak off loopback "
            f"(about {token_bits(options.token):.0f} bits, at least {MIN_TOKEN_BITS}): "
            "make one with `python3 -c 'import secrets; print(secrets.token_urlsafe(16))'`"
        )


def prepare(options: Options, say: Callable[[str], None], warn: Callable[[str], None]) -> Executive:
    """Everything that can fail on bad input, before any server starts."""
    return prepare_watched(options, say, warn)[0]


def prepare_watched(
    options: Options, say: Callable[[str], None], warn: Callable[[str], None]
) -> tuple[Executive, Feed | None]:
    """`prepare`, and the observer's open feed when --observe asks for one."""
    _check_token(options)
    if options.tls is not None:
        options.tls.check()
    resumed_log = options.log if options.resume else None
    if options.resume and resumed_log is None:
        raise UsageError("--resume needs --log FILE (the log of the run to continue)")
    if options.speed <= 0:
        raise UsageError("--speed must be above 0")
    for flag, value in (("--confirm", options.confirm), ("--start-from", options.start_from)):
        if value is not None and not (options.observe or "").startswith(value + ":"):
            raise UsageError(f"{flag} {value} needs --observe {value}:SOURCE")
    task = load_task(options.problem, options.domain)
    for warning in task.warnings:
        warn(str(warning))
    if task.world is None:
        raise UsageError(f"execute needs the blockworld domain: {task.shape_error}")
    if resumed_log is None:
        return _prepare(options, task, None, [], say, warn)
    # locked before it is read: a second run on this log stops here (exit 2)
    log, events, log_warnings = EventLog.resume(resumed_log)
    try:
        for log_warning in log_warnings:
            warn(log_warning)
        return _prepare(options, task, log, events, say, warn)
    except BaseException:
        log.close()
        raise


def _prepare(
    options: Options,
    task: Task,
    resumed: EventLog | None,
    events: list[Event],
    say: Callable[[str], None],
    warn: Callable[[str], None],
) -> tuple[Executive, Feed | None]:
    """`prepare_watched` once the problem is loaded and a resumed log is locked and read."""
    world, initial, _ = task.vectors()
    if resumed is not None:
        settings, overrides = _resumed_settings(options, events, str(resumed.path))
        if events[0]["blocks"] != list(world.blocks) or events[0]["places"] != list(world.places):
            raise InputError(
                "the log's blocks and places are not the problem's", str(resumed.path), 1
            )
    else:
        settings, overrides = _settings(options), {}
    cell = load_cell(settings.cell)
    cell.check_names(world)
    feed = open_observer(options.observe, world, cell) if options.observe else None
    if resumed is not None:
        started = world_state(world, events[0])
        if started != initial:  # the run started from what a camera saw
            task = task_from(task, started)
    elif options.start_from == "camera" and feed is not None:  # --observe camera:, checked above
        initial = first_state(feed, initial)
        task = task_from(task, initial)
        say(
            "start from the camera: "
            + "   ".join(
                f"{p}: {' '.join(t) or '-'}"
                for p, t in zip(world.places, world.towers(initial), strict=False)
            )
        )
    robots, drivers = create_drivers(options, settings, cell)
    if resumed is not None:
        executive = Executive(task, cell, settings, robots, resumed, drivers)
        executive.replay(events, overrides)
        say(
            f"resumed {resumed.path}: plan version {executive.schedule.version}, "
            f"{sum(s.status == 'done' for s in executive.schedule.steps)} of "
            f"{len(executive.schedule.steps)} steps done, status {executive.status}"
        )
        return executive, feed
    first = schedule_for(
        task,
        settings.planner,
        settings.heuristic,
        settings.policy,
        cell,
        1,
        objective=settings.objective,
    )
    log_path = options.log or default_log(options.problem)
    executive = Executive(task, cell, settings, robots, EventLog(log_path), drivers)
    executive.begin(first)
    return executive, feed


def create_drivers(
    options: Options, settings: Settings, cell: CellFile
) -> tuple[dict[str, RobotDriver], dict[str, str]]:
    """Each robot agent's own driver, and its name: the legacy [robot] runs --robot (at
    --robot-host), an [agents.NAME] robot its `driver` at its `host`; `--robot sim` given
    runs every robot in the simulation."""
    simulated = settings.robot == "sim" and "robot" in options.given
    robots: dict[str, RobotDriver] = {}
    drivers: dict[str, str] = {}
    for k, name in enumerate(cell.robots):
        agent = cell.agents[name]
        legacy = agent.driver is None
        driver = settings.robot if legacy or simulated else str(agent.driver)
        host = options.robot_host if legacy else None if simulated else agent.host
        seed = settings.seed if settings.seed is None or not k else settings.seed + k
        robots[name] = ROBOTS.get(driver).create(
            RobotOptions(
                speed=settings.speed,
                seed=seed,
                host=host,
                drop_probability=agent.drop_probability,
                layout=cell.layout
                if agent.base is None
                else in_base_frame(cell.layout, agent.base),
            )
        )
        drivers[name] = driver
    return robots, drivers


def screen_lines(executive: Executive, url: str, token: str) -> list[str]:
    """Where the operators' screens are: `/` (with one operator, that operator's screen;
    with more, the team's list), then each operator's own when there are more than one."""
    lines = [f"operator screen: {url}/?token={token}"]
    humans = executive.cell.humans
    if len(humans) > 1:
        lines += [f"operator {name}: {url}/?agent={name}&token={token}" for name in humans]
    return lines


def plan_lines(executive: Executive) -> list[str]:
    schedule = executive.schedule
    how = (
        "chosen for the cell's time (objective makespan)"
        if executive.settings.objective == "makespan"
        else f"policy {schedule.assignment.policy}"
    )
    lines = [
        f"plan version {schedule.version} ({len(schedule.steps)} moves, planner "
        f"{executive.settings.planner}), {how}:"
    ]
    for step in schedule.steps:
        after = f" after {','.join(map(str, step.waits_for))}" if step.waits_for else ""
        lines.append(
            f"  {step.index:>3}. {step.agent:<5} {step.planned_start:7.1f} {step.planned_end:7.1f}"
            f"  {step.text}{after}"
        )
    lines.append(
        f"planned {'makespan' if schedule.assignment.starts else 'total'} {schedule.makespan:.1f} s"
    )
    return lines


async def serve_and_run(
    executive: Executive, options: Options, say: Callable[[str], None], doors: tuple[Door, ...] = ()
) -> int:
    """Serve HTTP (and each extra door) while the executive runs, all under one TaskGroup.

    A door is a callable `door(executive, tasks)` giving an async context manager: entered,
    the door listens (its background work a task of `tasks`); left, it has stopped. The
    executive is closed first (its streams end, the log is closed), then the doors in the
    reverse order of opening. A task that fails (a robot that cannot connect, a door that
    cannot start) cancels the rest; its one-line reason is raised."""
    token = options.token or secrets.token_urlsafe(16)
    try:
        sock = bind(options.host, options.port)
    except OSError as err:
        await executive.close("could not listen")
        raise UsageError(f"--http {options.host}:{options.port}: {err.strerror or err}") from None
    interrupted = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, interrupted.set)
    status_before = executive.status

    async def close_executive() -> None:
        await executive.close("interrupted" if interrupted.is_set() else "stopped")

    try:
        async with asyncio.TaskGroup() as tasks, contextlib.AsyncExitStack() as stack:
            hosts = HostPolicy(options.host, options.allow_hosts)
            server = make_server(executive, token, sock, hosts, options.tls)
            await stack.enter_async_context(serving(server, sock, tasks))
            scheme = "https" if options.tls else "http"
            shown = reachable_host(options.host)
            for line in screen_lines(executive, f"{scheme}://{address(sock, shown)}", token):
                say(line)
            say(f"digital twin: {scheme}://{address(sock, shown)}/twin?token={token}")
            if shown != options.host:
                say(f"listening on every address of this machine ({address(sock)})")
            say(f"log: {executive.log.path}")
            for door in doors:
                await stack.enter_async_context(door(executive, tasks))
            stack.push_async_callback(close_executive)  # first out: before the doors stop
            running = tasks.create_task(executive.run())
            waiting = tasks.create_task(interrupted.wait())
            await asyncio.wait({running, waiting}, return_when=asyncio.FIRST_COMPLETED)
            if running.done() and not waiting.done() and not options.exit_when_done:
                say(f"run {executive.status}; the screen stays up until Ctrl-C")
                await waiting
            status_before = executive.status
            running.cancel()
            waiting.cancel()
    except BaseExceptionGroup as group:
        raise _reason(group) from None
    finally:
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.remove_signal_handler(sig)
        await close_executive()  # when a door failed before the callback
        sock.close()
    for line in timeline_lines(executive.log.path):
        say(line)
    if status_before == "failed" and executive.reason:
        say(f"run failed: {executive.reason}")
    return EXIT[executive.status]


def _reason(group: BaseExceptionGroup) -> BaseException:
    """The first bwplan error of a task group (a one-line reason), else the group itself."""
    for error in group.exceptions:
        if isinstance(error, BaseExceptionGroup):
            error = _reason(error)
        if isinstance(error, BwplanError):
            return error
    return group


def execute(
    options: Options,
    say: Callable[[str], None],
    warn: Callable[[str], None],
    doors: tuple[Door, ...] = (),
) -> int:
    """Run the cell; the exit code (0 goal holds, 10 unreachable, 130 interrupted)."""

    async def main() -> int:
        executive, feed = prepare_watched(options, say, warn)
        if feed is not None:
            say(
                f"observer: {options.observe} "
                f"(a state counts after {feed.steady_frames} equal frames)"
            )
            doors_ = (*doors, watch_door(feed, say))
        else:
            doors_ = doors
        for line in plan_lines(executive):
            say(line)
        if executive.status in ("completed", "failed"):  # a resumed run that had ended
            await executive.close()
            for line in timeline_lines(executive.log.path):
                say(line)
            return EXIT[executive.status]
        return await serve_and_run(executive, options, say, doors_)

    return asyncio.run(main())
