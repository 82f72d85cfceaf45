"""The built-in observer `camera` (entry-point group `bwplan.observers`): frames from a
source, each read into the towers it shows, then into a state by continuity with the state
the caller last knew."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..errors import InputError
from ..hrc.cellfile import CellFile
from ..task.world import State, World
from .header import file_problem
from .identity import Reading, resolve
from .opencv import load
from .reader import Reader, Sight
from .sources import Frame, open_source


@dataclass(frozen=True)
class Observation:
    """One frame and its verdict: what it shows (`sight`) and the state it is (`reading`)."""

    frame: Frame
    sight: Sight
    reading: Reading


def judge(
    reader: Reader, image: Any, last: State, missing: str | None = None
) -> tuple[Sight, Reading]:
    """A frame's sight and reading, `last` the state known before it; `missing`: why there
    is no image, when there is none. A frame OpenCV cannot work with is no reading."""
    if image is None:
        sight = Sight(None, missing or "the frame could not be decoded")
    else:
        try:
            sight = reader.read(image)
        except load().error as err:
            first = str(err).strip().splitlines()
            sight = Sight(None, f"the frame could not be read ({first[-1] if first else err})")
    if sight.towers is None:
        return sight, Reading(None, sight.reason)
    return sight, resolve(reader.world, sight.towers, last)


def read_image(path: str) -> Any:
    """An image file as BGR; InputError when it cannot be read or its header declares a
    size out of bounds (then it is not decoded)."""
    problem = file_problem(path)
    if problem is not None:
        raise InputError(problem, path)
    image = load().imread(path, load().IMREAD_COLOR)
    if image is None:
        raise InputError("cannot read the image (not a file OpenCV decodes)", path)
    return image


class Camera:
    """A camera on one cell for one problem's world: `look` reads the next frame."""

    def __init__(self, world: World, cell: CellFile, source: str):
        self.reader = Reader(world, cell)
        self.steady_frames: int = cell.camera["steady_frames"]
        self.source = open_source(source, cell.camera["fps"])

    def look(self, last: State) -> Observation | None:
        """The next frame's observation (blocks until it comes); None when the source ends."""
        frame = self.source.next()
        if frame is None:
            return None
        sight, reading = judge(self.reader, frame.image, last, frame.reason)
        return Observation(frame, sight, reading)

    def close(self) -> None:
        self.source.close()


class CameraObserver:
    """The plugin: `open(source, world, cell)` -> a Camera."""

    name = "camera"

    def open(self, source: str, world: World, cell: CellFile) -> Camera:
        return Camera(world, cell, source)


CAMERA = CameraObserver()


def read_images(
    reader: Reader, paths: list[str], last: State
) -> list[tuple[str, Any, Sight, Reading]]:
    """(path, image, sight, reading) for each image in order; each reading's continuity is
    with the state read last (at first `last`: the problem's initial state)."""
    result = []
    for path in paths:
        image = read_image(path)
        sight, reading = judge(reader, image, last)
        if reading.state is not None:
            last = reading.state
        result.append((path, image, sight, reading))
    return result
