"""The click group `bwplan`, its exit codes, and what the command modules share."""

from __future__ import annotations

import math
import os
import sys
import traceback
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import click

from ..errors import BwplanError, ExitCode, InputError, MissingExtra

if TYPE_CHECKING:
    from ..hrc.cellfile import CellFile
    from ..pddl.check import InputWarning
    from ..task.ground import Task  # annotations only: the CLI starts without the task model

EXIT_CODES = """\b
Exit codes:
  0   solved (or the plan is valid)
  1   internal error (a bug: please report it)
  2   usage error (bad option, unknown planner or heuristic, an output
      file that cannot be written)
  3   input error (syntax, semantic or physical-state error in a file)
  10  proven unsolvable (or the plan is invalid)
  11  stopped by a limit (--timeout, --max-expansions, --max-memory)
  130 interrupted (Ctrl-C)
  141 standard output closed by its reader (as with | head)"""

# task.world.MAX_BLOCKS, not imported from there: the CLI starts without the task model
MAX_BLOCKS = 65_535

STATUS_EXIT = {
    "solved": ExitCode.SOLVED,
    "unsolvable": ExitCode.UNSOLVABLE,
    "timeout": ExitCode.LIMIT,
    "limit": ExitCode.LIMIT,
}


class _Group(click.Group):
    """Maps every library error to its exit code, in one place. A heavy package of an extra
    that is not installed (OR-Tools, matplotlib, the web server, asyncua, ...) is a usage
    error naming the `pip install` that brings it, whichever command needed it."""

    def invoke(self, ctx: click.Context) -> Any:
        debug = "--debug" in sys.argv
        try:
            try:
                answer = super().invoke(ctx)
                sys.stdout.flush()  # inside the guard: a reader gone shows here at the latest
                return answer
            except ImportError as err:
                missing = MissingExtra.of(err, f"bwplan {ctx.invoked_subcommand or ''}".strip())
                if missing is None:
                    raise
                raise missing from None
        except BwplanError as err:
            click.echo(f"bwplan: error: {err}", err=True)
            if isinstance(err, InputError) and err.context:
                click.echo(err.context, err=True)
            ctx.exit(err.exit_code)
        except BrokenPipeError:
            # The reader wanted no more (`bwplan run ... | head`): end as Unix tools do,
            # quietly, with stdout pointed at /dev/null so that the exit's flush cannot fail.
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            ctx.exit(ExitCode.PIPE_CLOSED)
        except KeyboardInterrupt:
            click.echo("bwplan: interrupted", err=True)
            ctx.exit(ExitCode.INTERRUPTED)
        except (click.exceptions.Exit, click.ClickException, click.exceptions.Abort):
            raise
        except Exception as err:  # a bug: say so briefly, the traceback only with --debug
            if debug:
                traceback.print_exc()
            click.echo(
                f"bwplan: internal error: {type(err).__name__}: {err}\n"
                "This is a bug in bwplan; please report it with the input and the "
                "command (run again with --debug for the traceback).",
                err=True,
            )
            ctx.exit(ExitCode.INTERNAL)


@click.group(
    cls=_Group, epilog=EXIT_CODES, context_settings={"help_option_names": ["-h", "--help"]}
)
@click.option("--debug", is_flag=True, help="Show the traceback of internal errors.")
@click.version_option(package_name="bwplan")
def main(debug: bool) -> None:
    """bwplan: optimal blocks-world plans for human-robot collaborative assembly.

    \b
    Examples:
      bwplan run problems/paper-example.pddl
      bwplan run problems/experiment.pddl --json
      bwplan run problems/experiment.pddl --plan-file sas_plan
      bwplan validate problems/experiment.pddl sas_plan
    """


class FiniteRange(click.FloatRange):
    """A float option's type: a finite number within the range. click.FloatRange alone lets
    nan through (every comparison with it is false) and inf past an open top; both are a
    usage error here (exit 2), as a number out of the range is."""

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> Any:
        number = click.FLOAT.convert(value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number.", param, ctx)
        return super().convert(number, param, ctx)


STRICT_HELP = (
    "Make what is read with a warning an error: a feature used without its "
    ":requirements declared, a type listed twice, a repeated predicate parameter name."
)


def echo_warnings(warnings: Iterable[InputWarning]) -> None:
    for warning in warnings:
        click.echo(f"bwplan: warning: {warning}", err=True)


def vector_text(values: Iterable[int | None]) -> str:
    return "(" + ",".join("*" if v is None else str(int(v)) for v in values) + ")"


def states_json(task: Task) -> dict[str, Any]:
    world, initial, goal = task.vectors()
    entries = list(world.decode(initial))  # not world.vectors: numpy is slow to import
    bg, pg = goal.vectors(world)
    return {
        "initial": {"B": entries[: world.n], "P": entries[world.n :]},
        "goal": {"B": bg, "P": pg},
    }


def load_cell_file(path: str | None) -> CellFile:
    from ..hrc.report import load_cell

    return load_cell(path)
