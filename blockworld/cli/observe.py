"""The command that reads the cell's state from camera images: observe."""

from __future__ import annotations

import json
from pathlib import Path

import click

from .group import echo_warnings, main, vector_text

OBSERVE_EXITS = """\b
Exit codes:
  0   every image was read
  2   usage error (OpenCV not installed: pip install 'bwplan[camera]')
  3   input error (problem, cell file or image)
  10  an image could not be read (markers not found, a block hidden, colours ambiguous)"""


def _annotated(out: str, index: int, count: int) -> str:
    if count == 1:
        return out
    path = Path(out)
    return str(path.with_name(f"{path.stem}-{index + 1}{path.suffix or '.png'}"))


@main.command(epilog=OBSERVE_EXITS)
@click.argument("images", nargs=-1, required=True, type=click.Path(dir_okay=False))
@click.option(
    "--problem",
    "problem_path",
    required=True,
    type=click.Path(dir_okay=False),
    help="The problem whose blocks and places the images show.",
)
@click.option(
    "--cell",
    "cell_path",
    required=True,
    type=click.Path(dir_okay=False),
    help="Cell file with a [camera] table (markers, dictionary, colours).",
)
@click.option("--domain", "domain_path", type=click.Path(dir_okay=False), help="Domain file.")
@click.option(
    "--annotate",
    "annotate_path",
    type=click.Path(dir_okay=False),
    help="Draw what was found (markers, columns, blocks) to this PNG; with several "
    "images, OUT-1.png, OUT-2.png, ...",
)
@click.option("--json", "as_json", is_flag=True, help="Print JSON instead of text.")
def observe(
    images: tuple[str, ...],
    problem_path: str,
    cell_path: str,
    domain_path: str | None,
    annotate_path: str | None,
    as_json: bool,
) -> None:
    """Read the cell's state (B and P) from camera images.

    Each image is read in order: the markers give the plane of the places, colours the
    blocks; blocks that share a colour are told apart by continuity (the fewest moves from
    the previous image's state, the problem's initial state for the first).

    \b
    Examples:
      bwplan observe docs/frames/initial.jpg --problem problems/experiment.pddl --cell cells/camera.toml
      bwplan observe docs/frames/initial.jpg docs/frames/step-1.jpg --problem problems/experiment.pddl --cell cells/camera.toml --json
    """  # noqa: E501
    from ..api import load
    from ..errors import UsageError
    from ..hrc.cellfile import read_cell_file
    from ..observe.annotate import annotate
    from ..observe.camera import read_images
    from ..observe.opencv import load as opencv
    from ..observe.reader import Reader
    from ..storage.files import check_writable, write_atomic

    outputs = (
        [_annotated(annotate_path, k, len(images)) for k in range(len(images))]
        if annotate_path
        else []
    )
    for output in outputs:
        if not opencv().haveImageWriter(output):
            raise UsageError(
                f"cannot write '{output}': OpenCV writes no image of that name's "
                "extension (give .png)"
            )
        check_writable(output)  # before the images are read
    task = load(problem_path, domain_path)
    echo_warnings(task.warnings)
    if task.world is None or task.initial is None:
        raise UsageError(f"observe needs the blockworld domain: {task.shape_error}")
    cell = read_cell_file(cell_path)
    reader = Reader(task.world, cell)
    results = read_images(reader, list(images), task.initial)
    world, unread = task.world, 0
    rows: list[dict[str, object]] = []
    for k, (path, image, sight, reading) in enumerate(results):
        if outputs:
            encoded = opencv().imencode(
                Path(outputs[k]).suffix, annotate(reader, image, sight, reading)
            )[1]
            write_atomic(outputs[k], encoded.tobytes())
        if reading.state is None:
            unread += 1
            rows.append(
                {
                    "image": path,
                    "error": reading.reason,
                    "ambiguous": reading.ambiguous,
                    "markers": list(sight.markers),
                }
            )
            if not as_json:
                click.echo(f"{path}: cannot read: {reading.reason}")
            continue
        entries = list(world.decode(reading.state))
        b, p = entries[: world.n], entries[world.n :]
        towers = dict(zip(world.places, world.towers(reading.state), strict=False))
        rows.append(
            {
                "image": path,
                "B": b,
                "P": p,
                "towers": towers,
                "markers": list(sight.markers),
                "moves": reading.moves,
            }
        )
        if not as_json:
            click.echo(f"{path}: B = {vector_text(b)}  P = {vector_text(p)}")
            click.echo(
                "  " + "   ".join(f"{place}: {' '.join(t) or '-'}" for place, t in towers.items())
            )
    if as_json:
        click.echo(
            json.dumps({"problem": problem_path, "cell": cell_path, "images": rows}, indent=2)
        )
    raise SystemExit(10 if unread else 0)
