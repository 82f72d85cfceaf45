"""The camera's figures: accuracy on frames of known truth and the time to read one frame on
one core. The frames come from the frame generator (blockworld.observe.frames): each a random
state from its own random camera pose, light, glare, lens, noise, blur and JPEG.

    python scripts/camera_bench.py [--frames 1000] [--harsh 300] [--size 1280x720] [--json FILE]

Two sets, on seeds no tuning used: the generator's whole range (seeds from 20000; half the
frames through a barrel-distorting lens, read with its calibration in the cell file) and its
harshest setting (seeds from 30000: a +-40 % gradient, highlights that clip, the camera 30
degrees up). For each: frames read exactly, unsure (no state given, with the commonest
reasons) and read as a wrong state; the first set is also broken down by condition. Time:
the median and 90th percentile of the CPU time of a whole reading (markers, homography,
rectification, light, colours, identity) and of the markers' part, against decoding the
same frame's JPEG in the same run. One core: OpenCV and numpy are held to one thread.
Timings depend on the machine and its load: the script prints the load average with them.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import statistics
import time
from collections import Counter
from pathlib import Path
from typing import Any

for variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(variable, "1")

# numpy's BLAS and OpenCV read the thread variables when they load: imported after them
import numpy as np  # noqa: E402

import blockworld as bw  # noqa: E402
from blockworld.hrc.cellfile import read_cell_file  # noqa: E402
from blockworld.observe.camera import judge  # noqa: E402
from blockworld.observe.frames import Painter, View, random_state, random_view  # noqa: E402
from blockworld.observe.opencv import load  # noqa: E402
from blockworld.observe.reader import Reader  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_SEED, HARSH_SEED = 20_000, 30_000


def measure(
    painter: Painter, cell: Any, seeds: range, harsh: bool
) -> tuple[list[dict[str, Any]], dict[str, list[float]]]:
    """(one row per frame: its view and verdict, the times of its reading)."""
    cv2 = load()
    world = painter.world
    plain = Reader(world, cell)
    rows, times = [], {"reading": [], "markers": [], "decode": []}
    for seed in seeds:
        rng = np.random.default_rng(seed)
        truth = random_state(world, rng)
        view = random_view(rng, harsh=harsh, lens=True)
        image = painter.render(truth, view, rng)
        lens = painter.lens(view)
        reader = plain
        if lens is not None:  # the calibrated lens, as the cell file states it
            camera = {**cell.camera, "distortion": lens.spec()}
            reader = Reader(world, dataclasses.replace(cell, camera=camera))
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
        rows.append({"seed": seed, "view": view, "verdict": verdict, "reason": reading.reason})
    return rows, times


def summary(name: str, rows: list[dict[str, Any]]) -> dict[str, Any]:
    count = Counter(r["verdict"] for r in rows)
    reasons = Counter((r["reason"] or "").split(" near ")[0] for r in rows if r["reason"])
    return {
        "set": name,
        "frames": len(rows),
        "exact": count["exact"],
        "unsure": count["unsure"],
        "wrong": count["wrong"],
        "exact_share": count["exact"] / len(rows) if rows else None,
        "unsure_reasons": dict(reasons.most_common(5)),
        "wrong_seeds": [r["seed"] for r in rows if r["verdict"] == "wrong"],
    }


def conditions(rows: list[dict[str, Any]]) -> list[tuple[str, list[dict[str, Any]]]]:
    """The first set's frames grouped by what their view had."""

    def where(check: Any) -> list[dict[str, Any]]:
        return [r for r in rows if check(r["view"])]

    def up(view: View) -> float:
        return float(np.degrees(view.pitch))

    return [
        ("camera 0-10 degrees up", where(lambda v: up(v) < 10)),
        ("camera 10-20 degrees up", where(lambda v: 10 <= up(v) < 20)),
        ("camera 20-30 degrees up", where(lambda v: up(v) >= 20)),
        ("gradient over +-30 %", where(lambda v: v.gradient > 0.3)),
        ("highlights clip (the light peaks above the paper's)", where(lambda v: v.peak > 1)),
        ("a glare spot on 1-2 blocks", where(lambda v: v.glare > 0)),
        ("barrel lens (k1 -0.02 to -0.1), calibrated", where(lambda v: v.k1 != 0)),
    ]


def ms(values: list[float], q: float) -> float:
    return round(float(np.percentile(values, q)) * 1000, 2)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=1000, help="frames of the whole range")
    parser.add_argument("--harsh", type=int, default=300, help="frames of the harshest setting")
    parser.add_argument("--size", default="1280x720")
    parser.add_argument("--problem", default=str(ROOT / "problems" / "experiment.pddl"))
    parser.add_argument("--cell", default=str(ROOT / "cells" / "camera.toml"))
    parser.add_argument("--json", dest="json_path", help="also write the figures as JSON")
    args = parser.parse_args()
    cv2 = load()
    cv2.setNumThreads(1)
    width, height = map(int, args.size.split("x"))
    task, cell = bw.load(args.problem), read_cell_file(args.cell)
    painter = Painter(task.world, cell, (width, height))
    whole, whole_times = measure(
        painter, cell, range(DEFAULT_SEED, DEFAULT_SEED + args.frames), False
    )
    harsh, harsh_times = measure(painter, cell, range(HARSH_SEED, HARSH_SEED + args.harsh), True)
    sets = [summary(f"whole range, seeds {DEFAULT_SEED}+", whole)]
    sets += [summary(f"  of which: {name}", part) for name, part in conditions(whole)]
    sets.append(summary(f"harshest setting, seeds {HARSH_SEED}+", harsh))
    times = {k: whole_times[k] + harsh_times[k] for k in whole_times}
    timing = {
        "reading_ms": {"median": ms(times["reading"], 50), "p90": ms(times["reading"], 90)},
        "markers_ms": {"median": ms(times["markers"], 50), "p90": ms(times["markers"], 90)},
        "jpeg_decode_ms": {"median": ms(times["decode"], 50), "p90": ms(times["decode"], 90)},
        "reading_over_decode": round(
            statistics.median(times["reading"]) / statistics.median(times["decode"]), 1
        ),
    }
    print(
        f"{Path(args.problem).name} in {Path(args.cell).name}, frames {width}x{height}, "
        f"OpenCV {cv2.__version__}, one thread, load average {os.getloadavg()[0]:.1f} "
        f"on {os.cpu_count()} cores"
    )
    print(f"{'set':<62} {'frames':>6} {'exact':>14} {'unsure':>6} {'wrong':>5}")
    for row in sets:
        share = f"{row['exact']} ({100 * row['exact_share']:.1f} %)" if row["frames"] else "-"
        print(
            f"{row['set']:<62} {row['frames']:>6} {share:>14} {row['unsure']:>6} {row['wrong']:>5}"
        )
    for row in (sets[0], sets[-1]):
        for reason, count in row["unsure_reasons"].items():
            print(f"  unsure x{count} ({row['set'].split(',')[0]}): {reason}")
    t = timing
    print(
        f"time per frame (CPU, median / p90): reading {t['reading_ms']['median']} / "
        f"{t['reading_ms']['p90']} ms, of which markers {t['markers_ms']['median']} / "
        f"{t['markers_ms']['p90']} ms; decoding its JPEG {t['jpeg_decode_ms']['median']} ms: "
        f"reading = {t['reading_over_decode']} x decoding"
    )
    if args.json_path:
        figures = {
            "script": "scripts/camera_bench.py",
            "problem": Path(args.problem).name,
            "cell": Path(args.cell).name,
            "size": [width, height],
            "opencv": cv2.__version__,
            "threads": 1,
            "load_average": os.getloadavg()[0],
            "cores": os.cpu_count(),
            "sets": sets,
            "time": timing,
        }
        Path(args.json_path).write_text(json.dumps(figures, indent=1) + "\n")


if __name__ == "__main__":
    main()
