"""The camera: accuracy on frames of known truth and the time to read one frame on one core
(docs/camera.md#figures)."""

from __future__ import annotations

import dataclasses
import os
import time
from collections import Counter
from typing import Any

from .core import ROOT, Result, Results, count, markdown, median, quantile

# numpy's BLAS and OpenCV read their thread variables when they load: one thread, set before
# either is imported (the runner runs each measurement in a fresh process)
for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

# The first set's frames by what their view had: (name, test of the view).
CONDITIONS: tuple[tuple[str, Any], ...] = (
    ("the camera 0-10 degrees up", lambda v, up: up < 10),
    ("the camera 10-20 degrees up", lambda v, up: 10 <= up < 20),
    ("the camera 20-30 degrees up", lambda v, up: up >= 20),
    ("a gradient over +-30 %", lambda v, up: v.gradient > 0.3),
    ("the light's peak clips the paper", lambda v, up: v.peak > 1),
    ("a glare spot on one or two blocks", lambda v, up: v.glare > 0),
    ("a barrel lens, calibrated", lambda v, up: v.k1 != 0),
)


def camera(
    frames: int = 1000,
    harsh: int = 300,
    size: str = "1280x720",
    seed: int = 20_000,
    harsh_seed: int = 30_000,
    problem: str = "problems/experiment.pddl",
    cell: str = "cells/camera.toml",
) -> Result:
    """Two sets of frames from the frame generator (blockworld.observe.frames: each a random
    state from its own random camera pose, light, glare, lens, noise, blur and JPEG), on seeds
    no tuning used: the generator's whole range (seed..seed+frames-1; half through a barrel
    lens, read with its calibration) and its harshest setting (harsh_seed..: a +-40 %
    gradient, highlights that clip, the camera 30 degrees up). For each: read exactly, unsure
    (no state given) and read wrong, the first also by condition (rows). Time: the CPU time of
    a whole reading and of its markers' part, against decoding the same frame's JPEG."""

    import blockworld as bw
    from blockworld.hrc.cellfile import read_cell_file
    from blockworld.observe.opencv import load

    cv2 = load()
    cv2.setNumThreads(1)
    width, height = map(int, size.split("x"))
    task, cells = bw.load(ROOT / problem), read_cell_file(ROOT / cell)
    whole = _read(cv2, task.world, cells, (width, height), range(seed, seed + frames), False)
    hard = _read(
        cv2, task.world, cells, (width, height), range(harsh_seed, harsh_seed + harsh), True
    )
    times = {k: whole[1][k] + hard[1][k] for k in whole[1]}
    figures = {
        "reading, CPU": median(_ms(times["reading"]), "ms", reference="decoding its JPEG, CPU"),
        "reading, CPU p90": quantile(_ms(times["reading"]), 0.9, "ms"),
        "markers and homography, CPU": median(_ms(times["markers"]), "ms"),
        "decoding its JPEG, CPU": median(_ms(times["decode"]), "ms"),
    }
    for name, rows in (("whole range", whole[0]), ("harshest", hard[0])):
        verdicts = Counter(r["verdict"] for r in rows)
        for verdict in ("exact", "unsure", "wrong"):
            figures[f"{name}: {verdict}"] = count(verdicts[verdict], len(rows))
    detail = []
    for name, check in CONDITIONS:
        rows = [r for r in whole[0] if check(r["view"], r["up"])]
        verdicts = Counter(r["verdict"] for r in rows)
        detail.append({"condition": name, "frames": len(rows), **verdicts})
    reasons = Counter(
        (r["reason"] or "").split(" near ")[0] for r in whole[0] + hard[0] if r["reason"]
    )
    return Result(
        figures,
        rows=detail,
        notes={
            "opencv": cv2.__version__,
            "unsure reasons": dict(reasons.most_common(5)),
            "wrong seeds": [r["seed"] for r in whole[0] + hard[0] if r["verdict"] == "wrong"],
        },
    )


def _read(
    cv2: Any, world: Any, cells: Any, size: tuple[int, int], seeds: range, harsh: bool
) -> tuple[list[dict[str, Any]], dict[str, list[float]]]:
    """(one row per frame: its view and verdict, the CPU times of its reading)."""
    import numpy as np

    from blockworld.observe.camera import judge
    from blockworld.observe.frames import Painter, random_state, random_view
    from blockworld.observe.reader import Reader

    painter, plain = Painter(world, cells, size), Reader(world, cells)
    rows, times = [], {"reading": [], "markers": [], "decode": []}
    for seed in seeds:
        rng = np.random.default_rng(seed)
        truth = random_state(world, rng)
        view = random_view(rng, harsh=harsh, lens=True)
        image = painter.render(truth, view, rng)
        lens, reader = painter.lens(view), plain
        if lens is not None:  # the calibrated lens, as the cell file states it
            camera = {**cells.camera, "distortion": lens.spec()}
            reader = Reader(world, dataclasses.replace(cells, camera=camera))
        data = cv2.imencode(".jpg", image, [cv2.IMWRITE_JPEG_QUALITY, 90])[1]
        start = time.process_time()
        cv2.imdecode(data, cv2.IMREAD_COLOR)
        times["decode"].append(time.process_time() - start)
        start = time.process_time()
        reader.homography(image)
        times["markers"].append(time.process_time() - start)
        start = time.process_time()
        _, reading = judge(reader, image, truth)
        times["reading"].append(time.process_time() - start)
        verdict = (
            "exact" if reading.state == truth else "unsure" if reading.state is None else "wrong"
        )
        up = float(np.degrees(view.pitch))
        rows.append(
            {"seed": seed, "view": view, "up": up, "verdict": verdict, "reason": reading.reason}
        )
    return rows, times


def _ms(seconds: list[float]) -> list[float]:
    return [v * 1000 for v in seconds]


def camera_table(results: Results) -> str:
    f, p = results.of("camera"), results.params("camera")
    width = p["size"].replace("x", " x ")

    def row(name: str, frames: int, exact: float, unsure: float, wrong: float) -> list[str]:
        share = f" ({100 * exact / frames:.1f} %)" if frames else ""
        return [name, f"{exact:,.0f}{share}", f"{unsure:,.0f}", f"{wrong:,.0f}"]

    def whole(part: str) -> list[float]:
        return [results.value("camera", f"{part}: {v}") for v in ("exact", "unsure", "wrong")]

    first, last = p["seed"], p["seed"] + p["frames"] - 1
    rows = [row(f"the whole range, {p['frames']:,} (seeds {first}-{last})", p["frames"],
                *whole("whole range"))]  # fmt: skip
    for detail in results.rows("camera"):
        rows.append(
            row(
                f"of which {detail['condition']}, {detail['frames']:,}",
                detail["frames"],
                detail.get("exact", 0),
                detail.get("unsure", 0),
                detail.get("wrong", 0),
            )
        )
    first, last = p["harsh_seed"], p["harsh_seed"] + p["harsh"] - 1
    rows.append(
        row(f"the harshest setting, {p['harsh']:,} (seeds {first}-{last})", p["harsh"],
            *whole("harshest"))
    )  # fmt: skip
    accuracy = markdown([f"frames ({width})", "read exactly", "unsure", "read wrong"], rows)
    timing = markdown(
        ["what", "figure"],
        [
            [
                f"time per {width} frame, one thread, CPU, median (90th percentile)",
                f"{f.show('reading, CPU')} ({f.show('reading, CPU p90')}), of which markers and "
                f"homography {f.show('markers and homography, CPU')}: "
                f"{f.ratio('reading, CPU')} decoding the frame's JPEG "
                f"({f.show('decoding its JPEG, CPU')}) in the same run",
            ]
        ],
    )
    return accuracy + "\n\n" + timing
