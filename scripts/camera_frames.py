"""Writes the sample frames of docs/frames/ (and their truth, truth.json): problems/experiment.pddl
seen by the camera of cells/camera.toml, drawn by the frame generator (blockworld.observe.frames)
from fixed seeds. Run from the repository root: python scripts/camera_frames.py"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

import blockworld as bw
from blockworld.hrc.cellfile import read_cell_file
from blockworld.observe.frames import SKIN, Hand, Painter, random_view
from blockworld.observe.opencv import load

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "frames"


def main() -> None:
    cv2 = load()
    task = bw.load(ROOT / "problems" / "experiment.pddl")
    cell = read_cell_file(ROOT / "cells" / "camera.toml")
    world = task.world
    plan = bw.solve(task).plan
    painter = Painter(world, cell, (960, 540))
    rng = np.random.default_rng(2026)
    view = random_view(rng)
    states = [task.initial]
    for step in plan.steps:
        states.append(world.apply(states[-1], tuple(world.index(a) for a in step.args)))
    OUT.mkdir(parents=True, exist_ok=True)
    truth = {}
    names = ["initial.jpg"] + [f"step-{k}.jpg" for k in range(1, len(states))]
    for name, state in zip(names, states, strict=False):
        cv2.imwrite(
            str(OUT / name), painter.render(state, view, rng), [cv2.IMWRITE_JPEG_QUALITY, 85]
        )
        entries = list(world.decode(state))
        truth[name] = {"B": entries[: world.n], "P": entries[world.n :]}
    u, z = painter.place_uv[2]
    hand = Hand(u, z + 3 * painter.h, 0.1, painter.w * 1.1, SKIN[0])
    cv2.imwrite(
        str(OUT / "hand.jpg"),
        painter.render(states[1], view, rng, hand),
        [cv2.IMWRITE_JPEG_QUALITY, 85],
    )
    truth["hand.jpg"] = {"hidden": True}
    (OUT / "truth.json").write_text(json.dumps(truth, indent=1) + "\n")
    print(f"wrote {len(truth)} frames to {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
