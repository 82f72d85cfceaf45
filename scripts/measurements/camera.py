"""The camera: time to read one frame on one core, and accuracy on frames of known truth
(docs/camera.md#figures)."""

from __future__ import annotations

import os
import time

from .core import ROOT, Result, Results, count, markdown, median, quantile

# numpy's BLAS and OpenCV read their thread variables when they load: one thread, set before
# either is imported (the runner runs each measurement in a fresh process)
for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")


def camera(
    frames: int = 100,
    size: str = "1280x720",
    seed: int = 20_000,
    problem: str = "problems/experiment.pddl",
    cell: str = "cells/camera.toml",
) -> Result:
    """Frames from the frame generator (blockworld.observe.frames: a random state, camera
    pose, light, noise, blur and JPEG each, seeds seed..seed+frames-1) read by the camera
    observer: markers and homography (CPU time), the whole reading (wall and CPU time), and
    how many were read exactly, were unsure (no state given) or were read wrong."""
    import numpy as np

    import blockworld as bw
    from blockworld.hrc.cellfile import read_cell_file
    from blockworld.observe.camera import judge
    from blockworld.observe.frames import Painter, random_state, random_view
    from blockworld.observe.opencv import load
    from blockworld.observe.reader import Reader

    cv2 = load()
    cv2.setNumThreads(1)
    width, height = map(int, size.split("x"))
    task, cells = bw.load(ROOT / problem), read_cell_file(ROOT / cell)
    world = task.world
    painter, reader = Painter(world, cells, (width, height)), Reader(world, cells)
    detect, total, cpu, exact, unsure, wrong = [], [], [], 0, [], 0
    for k in range(frames):
        rng = np.random.default_rng(seed + k)
        truth = random_state(world, rng)
        image = painter.render(truth, random_view(rng), rng)
        start = time.process_time()
        reader.homography(image)
        detect.append(time.process_time() - start)
        start, start_cpu = time.perf_counter(), time.process_time()
        _, reading = judge(reader, image, truth)
        total.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
        if reading.state == truth:
            exact += 1
        elif reading.state is None:
            unsure.append(reading.reason)
        else:
            wrong += 1
    reasons = sorted(((r, unsure.count(r)) for r in set(unsure)), key=lambda x: -x[1])
    return Result(
        {
            "markers and homography, CPU": median(_ms(detect), "ms"),
            "markers and homography, CPU p90": quantile(_ms(detect), 0.9, "ms"),
            "reading, wall": median(_ms(total), "ms"),
            "reading, wall p90": quantile(_ms(total), 0.9, "ms"),
            "reading, CPU": median(_ms(cpu), "ms"),
            "reading, CPU p90": quantile(_ms(cpu), 0.9, "ms"),
            "read exactly": count(exact, frames),
            "unsure": count(len(unsure), frames),
            "read wrong": count(wrong, frames),
        },
        notes={"opencv": cv2.__version__, "unsure reasons": dict(reasons[:5])},
    )


def _ms(seconds: list[float]) -> list[float]:
    return [v * 1000 for v in seconds]


def camera_table(results: Results) -> str:
    f, p = results.of("camera"), results.params("camera")
    exact, width = f("read exactly"), p["size"].replace("x", " x ")
    wrong = f("read wrong")["value"]
    rows = [
        [
            f"read exactly, {p['frames']} frames {width}, seeds {p['seed']}-"
            f"{p['seed'] + p['frames'] - 1} (measurement `camera`)",
            f"{exact['value']:g} ({100 * exact['value'] / exact['runs']:.0f} %)",
        ],
        ["read as a wrong state", f"{wrong:g}" if wrong else "none"],
        [
            f"time per {width} frame, one thread, median (90th percentile)",
            f"{f.show('reading, wall')} wall ({f.show('reading, wall p90')}), "
            f"{f.show('reading, CPU')} CPU ({f.show('reading, CPU p90')}), of which markers "
            f"and homography {f.show('markers and homography, CPU')}",
        ],
    ]
    return markdown(["what", "figure"], rows)
