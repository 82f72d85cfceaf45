"""Commands that run the plan in the cell: execute, report."""

from __future__ import annotations

import os
from collections.abc import Callable

import click

from ..registry.entries import DEFAULT_HEURISTIC
from .group import EXIT_CODES, FiniteRange, main
from .planning import objective_option

EXECUTE_EXITS = """\b
Exit codes:
  0   the goal holds (the run completed)
  1   internal error (a bug: please report it)
  2   usage error (bad option, unknown planner, policy or robot; a log another run holds)
  3   input error (problem, cell or log file)
  10  the goal became unreachable after a deviation (or is unreachable)
  130 interrupted (the log is closed first; --resume continues)"""


def _http(value: str) -> tuple[str, int]:
    host, sep, port = value.rpartition(":")
    if not sep or not port.isdigit() or int(port) > 65535:
        raise click.BadParameter(f"give HOST:PORT (port 0 picks a free one), got {value!r}")
    return host.strip("[]") or "127.0.0.1", int(port)


@main.command(epilog=EXECUTE_EXITS)
@click.argument("problem", type=click.Path(dir_okay=False))
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option(
    "--policy",
    default="trial1",
    show_default=True,
    help="Assignment policy (trial1, trial2, human, robot, alternate, fastest, makespan).",
)
@objective_option(
    "moves: run the fewest-moves plan (--planner), assigned by --policy. makespan: run the "
    "plan and schedule the cell's agents finish soonest (the fewest-moves plan is the one to "
    "beat; at most 10 s to choose, also for a new plan after a deviation); --policy is not used."
)
@click.option(
    "--cell",
    "cell_path",
    type=click.Path(dir_okay=False),
    help="Cell file (TOML): durations, drop probabilities, constraints "
    "(default: Table II's means).",
)
@click.option("--planner", default="astar", show_default=True, help="Planner, also for replanning.")
@click.option(
    "--heuristic",
    default=DEFAULT_HEURISTIC,
    show_default=True,
    help="Heuristic, also for replanning.",
)
@click.option(
    "--robot",
    default="sim",
    show_default=True,
    help="Robot driver (entry-point group bwplan.robots).",
)
@click.option(
    "--robot-host", help="Address of a real robot's controller (for drivers that need one)."
)
@click.option(
    "--operator",
    type=click.Choice(["screen", "sim", "twin"]),
    default="screen",
    show_default=True,
    help="screen: a person presses Done on the operator screen; sim: Done is pressed "
    "after the cell's human time / --speed; twin: a person moves the blocks in the "
    "digital twin (/twin, in a browser or a VR headset) and presses its button.",
)
@click.option(
    "--speed",
    type=FiniteRange(min=0, min_open=True),
    default=1.0,
    show_default=True,
    help="Simulated durations (sim robot, sim operator) are divided by this.",
)
@click.option("--seed", type=int, help="Seed of the simulated robot's drops.")
@click.option(
    "--http",
    "http",
    default="127.0.0.1:8080",
    show_default=True,
    help="Where the operator screen and the API listen; port 0 picks a free port.",
)
@click.option(
    "--token",
    envvar="BWPLAN_TOKEN",
    show_envvar=True,
    help="API token (default: a random one, printed with the screen's address); required "
    "to bind a non-loopback address, then at least 128 bits. Prefer BWPLAN_TOKEN or "
    "--token-file: a command line is visible to every local user.",
)
@click.option(
    "--token-file",
    type=click.Path(dir_okay=False),
    help="Read the API token from the first line of this file.",
)
@click.option(
    "--allow-host",
    "allow_hosts",
    multiple=True,
    metavar="NAME",
    help="Also answer requests whose Host header is NAME (*.example.com: any name under "
    "it); repeatable. Default: localhost and the bound address only.",
)
@click.option(
    "--tls-cert", type=click.Path(dir_okay=False), help="Serve https with this certificate (PEM)."
)
@click.option(
    "--tls-key", type=click.Path(dir_okay=False), help="The private key of --tls-cert (PEM)."
)
@click.option(
    "--log",
    "log_path",
    type=click.Path(dir_okay=False),
    help="Event log (JSON Lines; default PROBLEM-DATE-TIME.jsonl here). Never overwritten; "
    "held by this run alone (another run on it exits 2).",
)
@click.option(
    "--resume",
    is_flag=True,
    help="Continue the run of --log: its steps done stay done; "
    "its settings are kept (an option that differs is an error, unless --override).",
)
@click.option(
    "--override",
    is_flag=True,
    help="With --resume: use the planner, heuristic, policy, robot, speed or seed given "
    "instead of the log's (the change is logged).",
)
@click.option(
    "--exit-when-done", is_flag=True, help="Exit when the run ends (else the screen stays up)."
)
@click.option(
    "--opcua",
    help="Also serve the cell over OPC UA at opc.tcp://HOST:PORT/bwplan/ (the digital "
    "twin's link; port 0 picks a free one). Anonymous on loopback only.",
)
@click.option("--opcua-user", help="OPC UA user name (required, with the password, off loopback).")
@click.option(
    "--opcua-password",
    envvar="BWPLAN_OPCUA_PASSWORD",
    help="OPC UA password, at least 12 characters (or the environment variable "
    "BWPLAN_OPCUA_PASSWORD).",
)
@click.option(
    "--opcua-trust",
    type=click.Path(file_okay=False),
    help="Folder of the client certificates the secure OPC UA door accepts (DER or PEM; "
    "default: ~/.config/bwplan/opcua/trusted); any other is refused.",
)
@click.option(
    "--opcua-trust-on-first-use",
    is_flag=True,
    help="With an empty trust folder: trust the first client certificate, store it there "
    "and say so.",
)
@click.option(
    "--observe",
    "observe",
    metavar="OBSERVER:SOURCE",
    help="Watch the cell (entry-point group bwplan.observers): camera:0 (a device), "
    "camera:URL (a video stream), camera:FOLDER (frames in name order, at the cell "
    "file's [camera] fps). Needs a cell file with a [camera] table; a state read in "
    "steady_frames frames in a row that differs from the plan is replanned.",
)
@click.option(
    "--confirm",
    type=click.Choice(["camera"]),
    help="A Done press counts only when the camera sees the step's expected state.",
)
@click.option(
    "--start-from",
    "start_from",
    type=click.Choice(["camera"]),
    help="Take the initial state from the camera (checked against the problem's blocks), "
    "not from the problem file.",
)
@click.pass_context
def execute(
    ctx: click.Context,
    problem: str,
    domain_path: str | None,
    policy: str,
    objective: str,
    cell_path: str | None,
    planner: str,
    heuristic: str,
    robot: str,
    robot_host: str | None,
    operator: str,
    speed: float,
    seed: int | None,
    http: str,
    token: str | None,
    token_file: str | None,
    allow_hosts: tuple[str, ...],
    tls_cert: str | None,
    tls_key: str | None,
    log_path: str | None,
    resume: bool,
    override: bool,
    exit_when_done: bool,
    opcua: str | None,
    opcua_user: str | None,
    opcua_password: str | None,
    opcua_trust: str | None,
    opcua_trust_on_first_use: bool,
    observe: str | None,
    confirm: str | None,
    start_from: str | None,
) -> None:
    """Run the plan in the cell: screen, robot, event log.

    Prints the plan, the assignment and the operator screen's address
    (`operator screen: http://HOST:PORT/?token=TOKEN`) and the digital twin's
    (`digital twin: http://HOST:PORT/twin?token=TOKEN`), then dispatches each step when its
    agent is free and the steps it waits for are done, until the goal holds. POST
    /api/observed with the real state makes it replan when the cell differs.

    \b
    Examples:
      bwplan execute problems/experiment.pddl --operator sim --speed 100 --exit-when-done --log run.jsonl
      bwplan execute problems/experiment.pddl --policy makespan --http 127.0.0.1:0  # serves until Ctrl-C
      bwplan execute problems/larger.pddl --objective makespan --operator sim --speed 100 --exit-when-done --log fast.jsonl --http 127.0.0.1:0
      bwplan execute problems/experiment.pddl --operator twin --http 127.0.0.1:0  # serves until Ctrl-C
      bwplan execute problems/larger.pddl --cell cells/team.toml --policy makespan --operator sim --speed 100 --exit-when-done --log team.jsonl --http 127.0.0.1:0
      bwplan execute problems/experiment.pddl --log run.jsonl --resume
      bwplan execute problems/experiment.pddl --opcua 127.0.0.1:0 --http 127.0.0.1:0  # serves until Ctrl-C
    """  # noqa: E501
    from ..cell.doors.door import Door
    from ..cell.doors.http import Tls
    from ..cell.session import Options
    from ..cell.session import execute as run_cell
    from ..errors import UsageError

    host, port = _http(http)

    def warn(w: str) -> None:
        click.echo(f"bwplan: warning: {w}", err=True)

    if token_file is not None:
        if token is not None:
            raise UsageError("give the token once: --token (or BWPLAN_TOKEN) or --token-file")
        token = _read_token(token_file, warn)
    elif (
        token is not None
        and ctx.get_parameter_source("token") == click.core.ParameterSource.COMMANDLINE
    ):
        warn(
            "--token on the command line is visible to every local user (ps); "
            "prefer BWPLAN_TOKEN or --token-file"
        )
    if (tls_cert is None) != (tls_key is None):
        raise UsageError("--tls-cert and --tls-key go together")
    names = ("domain", "cell", "planner", "heuristic", "policy", "objective", "robot", "speed")
    given = frozenset(
        name
        for name in (*names, "seed")
        if ctx.get_parameter_source({"domain": "domain_path", "cell": "cell_path"}.get(name, name))
        == click.core.ParameterSource.COMMANDLINE
    )
    if objective == "makespan" and "policy" in given:
        raise UsageError(
            "--objective makespan chooses the plan and its assignment itself; "
            "it cannot be combined with --policy"
        )
    options = Options(
        problem,
        domain_path,
        planner,
        heuristic,
        policy,
        cell_path,
        robot,
        robot_host,
        operator,
        speed,
        seed,
        host,
        port,
        token,
        log_path,
        resume,
        exit_when_done,
        observe=observe,
        confirm=confirm,
        start_from=start_from,
        allow_hosts=tuple(allow_hosts),
        tls=Tls(tls_cert, tls_key) if tls_cert and tls_key else None,
        override=override,
        given=given,
        objective=objective,
    )
    doors: tuple[Door, ...] = ()
    if opcua:
        from ..cell.doors.opcua import check_address, door

        twin_host, twin_port = _http(opcua)
        # refused here, before anything starts: a non-loopback address without security
        security = check_address(
            twin_host,
            twin_port,
            opcua_user,
            opcua_password,
            opcua_trust,
            opcua_trust_on_first_use,
        )
        doors = (door(twin_host, twin_port, security, click.echo),)
    code = run_cell(options, lambda line: click.echo(line), warn, doors)
    raise SystemExit(code)


MAX_TOKEN_BYTES = (
    64 * 2**10
)  # the largest token file read (a token is a line of tens of characters)


def _read_token(path: str, warn: Callable[[str], None]) -> str:
    """The token: the first line of the file, stripped (UTF-8, a byte-order mark dropped)."""
    import os
    import stat

    from ..errors import InputError
    from ..storage.files import decode_utf8, read_bounded

    try:
        data = read_bounded(path, MAX_TOKEN_BYTES, "token file")
        mode = os.stat(path).st_mode
    except OSError as err:
        raise InputError(f"cannot read the token: {err.strerror or err}", path) from None
    # the first line as a text-mode readline() gives it: \n, \r\n or \r ends it
    token = (
        decode_utf8(data, path).replace("\r\n", "\n").replace("\r", "\n").split("\n", 1)[0].strip()
    )
    if mode & (stat.S_IRGRP | stat.S_IROTH):
        warn(f"{path}: the token file is readable by other users (chmod 600 {path})")
    return token


@main.command(epilog=EXIT_CODES)
@click.argument("log", type=click.Path(dir_okay=False))
@click.option(
    "--fit-cell",
    "fit",
    type=click.Path(dir_okay=False),
    help="Write a cell file with the measured mean times per agent and action kind.",
)
@click.option("--force", is_flag=True, help="Let --fit-cell overwrite an existing file.")
def report(log: str, fit: str | None, force: bool) -> None:
    """Planned against measured times of a cell run's log.

    Per step and in total (as Table II), with the deviations and replans of the run in LOG.

    \b
    Examples:
      bwplan report run.jsonl
      bwplan report run.jsonl --fit-cell measured.toml --force
    """
    from ..cell.run.log import read_events
    from ..cell.run.report import analyse, fit_cell, report_lines
    from ..errors import UsageError
    from ..hrc.report import load_cell
    from ..storage.files import write_atomic

    if fit and os.path.exists(fit) and not force:
        raise UsageError(f"--fit-cell {fit}: the file exists: give --force to overwrite it")
    events, warnings, _ = read_events(log)
    for warning in warnings:
        click.echo(f"bwplan: warning: {warning}", err=True)
    result = analyse(events, warnings)
    click.echo("\n".join(report_lines(result)))
    if fit:
        cell = events[0]["cell"]
        write_atomic(fit, fit_cell(result, load_cell(None if cell == "<default cell>" else cell)))
        click.echo(f"cell file written: {fit}")
