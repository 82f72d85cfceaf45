"""Frames of known truth for the camera tests: problems/experiment.pddl in cells/camera.toml,
drawn small (CI time) by the frame generator."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import blockworld as bw
from blockworld.hrc.cellfile import read_cell_file
from blockworld.observe.frames import Painter, random_view
from blockworld.observe.opencv import load

ROOT = Path(__file__).resolve().parent.parent
PROBLEM = ROOT / "problems" / "experiment.pddl"
CELL = ROOT / "cells" / "camera.toml"
SIZE = (640, 360)


def experiment():
    """(task, cell, painter) of the experiment in the camera cell."""
    task = bw.load(PROBLEM)
    cell = read_cell_file(CELL)
    return task, cell, Painter(task.world, cell, SIZE)


def moved(world, state, block: str, onto: str):
    """`state` with `block` (a free block) moved onto `onto`."""
    return world.apply(
        state,
        (world.index(block), world.supports(state)[world.index(block) + 1], world.index(onto)),
    )


def write_frames(
    folder: Path, painter: Painter, runs: list[tuple[object, int]], seed: int = 7, distinct: int = 5
) -> int:
    """Frames 00000.jpg, 00001.jpg, ... of each (state, count) in turn, one camera throughout
    (`distinct` renderings of each state, each with its own noise, repeated in turn: CI time);
    the number written."""
    cv2 = load()
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    view = random_view(rng)
    index = 0
    for state, count in runs:
        made = [
            cv2.imencode(".jpg", painter.render(state, view, rng))[1].tobytes()
            for _ in range(min(count, distinct))
        ]
        for k in range(count):
            (folder / f"{index:05d}.jpg").write_bytes(made[k % len(made)])
            index += 1
    return index


def read_held_out(seeds, size=SIZE, harsh=None):
    """(exact, unsure [(seed, reason)], wrong [(seed, towers seen)]) over frames of `seeds`,
    each a random state from its own random view (half of them through a barrel lens, read
    with its calibration in the cell file); `harsh`: a seed -> the harshest setting or not
    (default: never). Continuity is from the true state: what a run knows before a frame."""
    import dataclasses

    from blockworld.observe.camera import judge
    from blockworld.observe.frames import random_state
    from blockworld.observe.reader import Reader

    task, cell = bw.load(PROBLEM), read_cell_file(CELL)
    world = task.world
    painter, plain = Painter(world, cell, size), Reader(world, cell)
    exact, unsure, wrong = 0, [], []
    for seed in seeds:
        rng = np.random.default_rng(seed)
        truth = random_state(world, rng)
        view = random_view(rng, harsh=bool(harsh and harsh(seed)), lens=True)
        image = painter.render(truth, view, rng)
        lens, reader = painter.lens(view), plain
        if lens is not None:
            camera = {**cell.camera, "distortion": lens.spec()}
            reader = Reader(world, dataclasses.replace(cell, camera=camera))
        sight, reading = judge(reader, image, truth)
        if reading.state == truth:
            exact += 1
        elif reading.state is None:
            unsure.append((seed, reading.reason))
        else:
            wrong.append((seed, sight.towers))
    return exact, unsure, wrong
