"""A whole cell run, as `bwplan execute` does it: plan (or resume from the log), serve the
operator screen, drive the executive until the goal holds, close the log. No click here: the
CLI passes options in and gets an exit code back."""
from __future__ import annotations

import asyncio
import secrets
import signal
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ..errors import ExitCode, InputError, UsageError
from ..hrc.report import load_cell
from ..registry.entries import ROBOTS
from ..task.load import load_task
from .executive import Executive, Settings, sha256_of
from .http import LOOPBACK, address, bind, make_server
from .log import EventLog, read_events
from .planning import schedule_for
from .report import timeline_lines
from .robots.base import RobotOptions

EXIT = {"completed": ExitCode.SOLVED, "failed": ExitCode.UNSOLVABLE, "stopped": ExitCode.INTERRUPTED}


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


def default_log(problem: str) -> str:
    """PROBLEM-DATE-TIME.jsonl here, with -2, -3, ... when a run started in the same second."""
    stem = f"{Path(problem).stem}-{time.strftime('%Y%m%d-%H%M%S')}"
    name, number = f"{stem}.jsonl", 1
    while Path(name).exists():
        number += 1
        name = f"{stem}-{number}.jsonl"
    return name


def _settings(options: Options) -> Settings:
    return Settings(options.problem, sha256_of(options.problem), options.domain, options.planner,
                    options.heuristic, options.policy, options.cell, options.robot,
                    options.operator, options.speed, options.seed)


def _resumed_settings(options: Options, started: dict, log: str) -> Settings:
    if started["problem_sha256"] != sha256_of(options.problem):
        raise InputError(f"the log is of another problem ({started['problem']}, a different "
                         f"text from {options.problem})", log)
    keys = ("domain", "planner", "heuristic", "policy", "robot", "speed", "seed")
    values = {k: started[k] for k in keys}
    cell = None if started["cell"] == "<default cell>" else started["cell"]
    # the operator may change on resume (a person takes over from the simulation)
    return Settings(options.problem, started["problem_sha256"], cell=cell,
                    operator=options.operator, **values)


def prepare(options: Options, say: Callable[[str], None], warn: Callable[[str], None]) -> Executive:
    """Everything that can fail on bad input, before any server starts."""
    if options.host not in LOOPBACK and options.token is None:
        raise UsageError(f"--http {options.host}: binding a non-loopback address needs --token")
    if options.resume and options.log is None:
        raise UsageError("--resume needs --log FILE (the log of the run to continue)")
    if options.speed <= 0:
        raise UsageError("--speed must be above 0")
    task = load_task(options.problem, options.domain)
    for warning in task.warnings:
        warn(str(warning))
    if task.world is None:
        raise UsageError(f"execute needs the blockworld domain: {task.shape_error}")
    if options.resume:
        events, warnings, good = read_events(options.log)
        for warning in warnings:
            warn(warning)
        settings = _resumed_settings(options, events[0], options.log)
    else:
        settings = _settings(options)
    cell = load_cell(settings.cell)
    cell.check_names(task.world)
    robot = ROBOTS.get(settings.robot).create(RobotOptions(
        speed=settings.speed, seed=settings.seed, host=options.robot_host,
        drop_probability=cell.agents["robot"].drop_probability, layout=cell.layout))
    if options.resume:
        executive = Executive(task, cell, settings, robot, EventLog(options.log, resume_at=good))
        executive.replay(events)
        say(f"resumed {options.log}: plan version {executive.schedule.version}, "
            f"{sum(s.status == 'done' for s in executive.schedule.steps)} of "
            f"{len(executive.schedule.steps)} steps done, status {executive.status}")
        return executive
    first = schedule_for(task, settings.planner, settings.heuristic, settings.policy, cell, 1)
    log_path = options.log or default_log(options.problem)
    executive = Executive(task, cell, settings, robot, EventLog(log_path))
    executive.begin(first)
    return executive


def plan_lines(executive: Executive) -> list[str]:
    schedule = executive.schedule
    lines = [f"plan version {schedule.version} ({len(schedule.steps)} moves, planner "
             f"{executive.settings.planner}), policy {schedule.assignment.policy}:"]
    for step in schedule.steps:
        after = f" after {','.join(map(str, step.waits_for))}" if step.waits_for else ""
        lines.append(f"  {step.index:>3}. {step.agent:<5} {step.planned_start:7.1f} {step.planned_end:7.1f}"
                     f"  {step.text}{after}")
    lines.append(f"planned {'makespan' if schedule.assignment.starts else 'total'} "
                 f"{schedule.makespan:.1f} s")
    return lines


async def serve_and_run(executive: Executive, options: Options, say: Callable[[str], None],
                        doors: tuple = ()) -> int:
    """Serve HTTP (and each extra door: an async callable taking the executive, run as a task
    and cancelled at the end, such as an OPC UA server) while the executive runs."""
    token = options.token or secrets.token_urlsafe(16)
    try:
        sock = bind(options.host, options.port)
    except OSError as err:
        await executive.close("could not listen")
        raise UsageError(f"--http {options.host}:{options.port}: {err.strerror or err}") from None
    server = make_server(executive, token, sock)
    serving = asyncio.create_task(server.serve(sockets=[sock]))
    interrupted = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, interrupted.set)
    try:
        while not server.started and not serving.done():
            await asyncio.sleep(0.01)
        if serving.done():
            raise UsageError(f"--http {options.host}:{options.port}: the server did not start")
        say(f"operator screen: http://{address(sock)}/?token={token}")
        say(f"log: {executive.log.path}")
        others = [asyncio.create_task(door(executive)) for door in doors]
        running = asyncio.create_task(executive.run())
        waiting = asyncio.create_task(interrupted.wait())
        await asyncio.wait({running, waiting, *others}, return_when=asyncio.FIRST_COMPLETED)
        if running.done() and running.exception() is not None:
            raise running.exception()  # e.g. a robot that cannot connect: its one-line reason
        for task in others:            # a door that could not start (a busy port): its reason
            if task.done() and task.exception() is not None:
                raise task.exception()
        if running.done() and not options.exit_when_done:
            say(f"run {executive.status}; the screen stays up until Ctrl-C")
            await waiting
        running.cancel()
        waiting.cancel()
        for task in others:
            task.cancel()
        await asyncio.gather(*others, return_exceptions=True)
    finally:
        for sig in (signal.SIGINT, signal.SIGTERM):
            loop.remove_signal_handler(sig)
        status_before = executive.status
        await executive.close("interrupted" if interrupted.is_set() else "stopped")
        server.should_exit = True
        await asyncio.wait({serving}, timeout=5)
        sock.close()
    for line in timeline_lines(executive.log.path):
        say(line)
    if status_before == "failed" and executive.reason:
        say(f"run failed: {executive.reason}")
    return EXIT[executive.status]


def execute(options: Options, say: Callable[[str], None], warn: Callable[[str], None],
            doors: tuple = ()) -> int:
    """Run the cell; the exit code (0 goal holds, 10 unreachable, 130 interrupted)."""
    async def main() -> int:
        executive = prepare(options, say, warn)
        for line in plan_lines(executive):
            say(line)
        if executive.status in ("completed", "failed"):  # a resumed run that had ended
            await executive.close()
            for line in timeline_lines(executive.log.path):
                say(line)
            return EXIT[executive.status]
        return await serve_and_run(executive, options, say, doors)

    return asyncio.run(main())
