"""Commands that write problem files: fmt, import-ipc, generate."""

from __future__ import annotations

import click

from .group import EXIT_CODES, MAX_BLOCKS, STRICT_HELP, echo_warnings, main


@main.command(short_help="Print a PDDL file in canonical form.", epilog=EXIT_CODES)
@click.argument("file", type=click.Path(dir_okay=False))
@click.option(
    "--in-place", is_flag=True, help="Rewrite FILE (through a temporary file) instead of printing."
)
@click.option(
    "--domain",
    "domain_path",
    type=click.Path(dir_okay=False),
    help="Domain of a problem FILE (found as `bwplan run` finds it by default).",
)
@click.option("--strict", is_flag=True, help=STRICT_HELP)
def fmt(file: str, in_place: bool, domain_path: str | None, strict: bool) -> None:
    """Print FILE, a domain or a problem, as canonical PDDL (checked first).

    \b
    Sections in a fixed order, two-space indentation, lower case, one declaration or fact a
    line; comments are kept, each before the section or action it was in or before.

    \b
    Examples:
      bwplan fmt problems/paper-example.pddl
      cp problems/paper-example.pddl mine.pddl && bwplan fmt mine.pddl --in-place
    """
    from ..pddl.write import write_pddl
    from ..storage.files import write_atomic
    from ..task.load import read_checked

    model, warnings = read_checked(file, domain_path, strict)
    echo_warnings(warnings)
    text = write_pddl(model)
    if in_place:
        write_atomic(file, text)
    else:
        click.echo(text, nl=False)


@main.command(
    "import-ipc", short_help="Convert an IPC blocks problem into this domain.", epilog=EXIT_CODES
)
@click.argument("file", type=click.Path(dir_okay=False))
@click.option(
    "--places",
    type=click.IntRange(min=1, max=MAX_BLOCKS),
    help="Number of places (default: one per block).",
)
@click.option(
    "-o", "--output", type=click.Path(dir_okay=False), help="Write here instead of stdout."
)
def import_ipc(file: str, places: int | None, output: str | None) -> None:
    """Convert an IPC 4-operator blocks problem FILE into the blockworld domain.

    Goal (on x y) becomes (above y x), (clear x) becomes (free x); (ontable x) is left
    open, with a warning. With one place per block the optimal number of moves is half the
    4-operator optimum.

    \b
    Examples:
      bwplan import-ipc problems/ipc2000-blocks/probBLOCKS-4-0.pddl -o blocks-4-0.pddl
      bwplan import-ipc problems/ipc2000-blocks/probBLOCKS-9-0.pddl --places 5
    """
    from ..bench.ipc import convert_file
    from ..storage.files import write_atomic

    conversion = convert_file(file, places)
    for warning in conversion.warnings:
        click.echo(f"bwplan: warning: {warning}", err=True)
    if output:
        write_atomic(output, conversion.text)
    else:
        click.echo(conversion.text, nl=False)


GENERATE_DISTRIBUTION = """\b
Distribution: each block goes to a uniformly random place, independently, and each
tower's order is a uniformly random permutation of its blocks (random sequential drops).
So a state with tower heights k1..kM has probability M^-N / (k1! ... kM!): short, even
towers are likelier than one tall tower (a uniform draw over states would weigh them
alike). The goal is a second, independent draw of the same kind; with --partial each goal
(above ...) fact is kept with probability 1/2 (at least one is kept). Each block gets a
uniformly random colour of nine. The same arguments always write the same text."""


@main.command(
    short_help="Write a random blockworld problem.",
    epilog=GENERATE_DISTRIBUTION + "\n\n" + EXIT_CODES,
)
@click.option(
    "--blocks",
    "-n",
    type=click.IntRange(min=1, max=MAX_BLOCKS),
    required=True,
    help="Number of blocks N.",
)
@click.option(
    "--places",
    "-m",
    type=click.IntRange(min=1, max=MAX_BLOCKS),
    required=True,
    help="Number of places M.",
)
@click.option("--seed", type=int, default=0, show_default=True, help="Random seed.")
@click.option("--partial", is_flag=True, help="Keep each goal fact with probability 1/2.")
@click.option(
    "-o", "--output", type=click.Path(dir_okay=False), help="Write here instead of stdout."
)
def generate(blocks: int, places: int, seed: int, partial: bool, output: str | None) -> None:
    """Write a random blockworld problem (see the distribution below).

    \b
    Examples:
      bwplan generate --blocks 6 --places 4 --seed 1 -o random.pddl
      bwplan generate --blocks 9 --places 5 --seed 7 --partial | bwplan run /dev/stdin
    """
    from ..bench.generate import generate as random_problem
    from ..storage.files import write_atomic

    text = random_problem(blocks, places, seed, partial)
    if output:
        write_atomic(output, text)
    else:
        click.echo(text, nl=False)
