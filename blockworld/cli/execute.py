"""Commands that run the plan in the cell: execute, report."""
from __future__ import annotations

import click

from ..registry.entries import DEFAULT_HEURISTIC
from .group import EXIT_CODES, main

EXECUTE_EXITS = """\b
Exit codes:
  0   the goal holds (the run completed)
  1   internal error (a bug: please report it)
  2   usage error (bad option, unknown planner, policy or robot)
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
@click.option("--policy", default="trial1", show_default=True,
              help="Assignment policy (trial1, trial2, human, robot, alternate, fastest, makespan).")
@click.option("--cell", "cell_path", type=click.Path(dir_okay=False),
              help="Cell file (TOML): durations, drop probabilities, constraints (default: Table II's means).")
@click.option("--planner", default="astar", show_default=True, help="Planner, also for replanning.")
@click.option("--heuristic", default=DEFAULT_HEURISTIC, show_default=True, help="Heuristic, also for replanning.")
@click.option("--robot", default="sim", show_default=True, help="Robot driver (entry-point group bwplan.robots).")
@click.option("--robot-host", help="Address of a real robot's controller (for drivers that need one).")
@click.option("--operator", type=click.Choice(["screen", "sim"]), default="screen", show_default=True,
              help="screen: a person presses Done on the operator screen; sim: Done is pressed "
                   "after the cell's human time / --speed.")
@click.option("--speed", type=click.FloatRange(min=0, min_open=True), default=1.0, show_default=True,
              help="Simulated durations (sim robot, sim operator) are divided by this.")
@click.option("--seed", type=int, help="Seed of the simulated robot's drops.")
@click.option("--http", "http", default="127.0.0.1:8080", show_default=True,
              help="Where the operator screen and the API listen; port 0 picks a free port.")
@click.option("--token", help="API token (default: a random one, printed with the screen's address); "
              "required to bind a non-loopback address.")
@click.option("--log", "log_path", type=click.Path(dir_okay=False),
              help="Event log (JSON Lines; default PROBLEM-DATE-TIME.jsonl here). Never overwritten.")
@click.option("--resume", is_flag=True, help="Continue the run of --log: its steps done stay done.")
@click.option("--exit-when-done", is_flag=True, help="Exit when the run ends (else the screen stays up).")
@click.option("--opcua", help="Also serve the cell over OPC UA at opc.tcp://HOST:PORT/bwplan/ (the digital "
              "twin's link; port 0 picks a free one). Anonymous on loopback only.")
@click.option("--opcua-user", help="OPC UA user name (required, with the password, off loopback).")
@click.option("--opcua-password", envvar="BWPLAN_OPCUA_PASSWORD",
              help="OPC UA password (or the environment variable BWPLAN_OPCUA_PASSWORD).")
def execute(problem, domain_path, policy, cell_path, planner, heuristic, robot, robot_host, operator,
            speed, seed, http, token, log_path, resume, exit_when_done, opcua, opcua_user, opcua_password):
    """Run the plan in the cell: screen, robot, event log.

    Prints the plan, the assignment and the operator screen's address
    (`operator screen: http://HOST:PORT/?token=TOKEN`), then dispatches each step when its
    agent is free and the steps it waits for are done, until the goal holds. POST
    /api/observed with the real state makes it replan when the cell differs.

    \b
    Examples:
      bwplan execute problems/experiment.pddl --operator sim --speed 100 --exit-when-done --log run.jsonl
      bwplan execute problems/experiment.pddl --policy makespan --http 127.0.0.1:0  # serves until Ctrl-C
      bwplan execute problems/experiment.pddl --log run.jsonl --resume
      bwplan execute problems/experiment.pddl --opcua 127.0.0.1:0 --http 127.0.0.1:0  # serves until Ctrl-C
    """
    from ..cell.run import Options, execute as run_cell

    host, port = _http(http)
    options = Options(problem, domain_path, planner, heuristic, policy, cell_path, robot, robot_host,
                      operator, speed, seed, host, port, token, log_path, resume, exit_when_done)
    doors = ()
    if opcua:
        from ..cell.opcua import check_address, door

        twin_host, twin_port = _http(opcua)
        # refused here, before anything starts: a non-loopback address without security
        security = check_address(twin_host, twin_port, opcua_user, opcua_password)
        doors = (door(twin_host, twin_port, security, click.echo),)
    code = run_cell(options, lambda line: click.echo(line), lambda w: click.echo(f"bwplan: warning: {w}", err=True),
                    doors)
    raise SystemExit(code)


@main.command(epilog=EXIT_CODES)
@click.argument("log", type=click.Path(dir_okay=False))
@click.option("--fit-cell", "fit", type=click.Path(dir_okay=False),
              help="Write a cell file with the measured mean times per agent and action kind.")
def report(log, fit):
    """Planned against measured times of a cell run's log.

    Per step and in total (as Table II), with the deviations and replans of the run in LOG.

    \b
    Examples:
      bwplan report run.jsonl
      bwplan report run.jsonl --fit-cell measured.toml
    """
    from ..cell.log import read_events
    from ..cell.report import analyse, fit_cell, report_lines
    from ..hrc.report import load_cell
    from ..storage.files import write_atomic

    events, warnings, _ = read_events(log)
    for warning in warnings:
        click.echo(f"bwplan: warning: {warning}", err=True)
    result = analyse(events, warnings)
    click.echo("\n".join(report_lines(result)))
    if fit:
        cell = events[0]["cell"]
        write_atomic(fit, fit_cell(result, load_cell(None if cell == "<default cell>" else cell)))
        click.echo(f"cell file written: {fit}")
