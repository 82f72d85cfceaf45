"""The camera's figures: time to read one frame on one core, and accuracy on frames of known
truth (the frame generator: a random state, camera pose, light, noise, blur and JPEG each).

    python scripts/camera_bench.py [--frames 100] [--size 1280x720] [--seed 20000]

Prints the median and 90th percentile of the read time (marker detection, and all of it:
markers, homography, rectification, light, shades, identity), and how many frames were read
exactly, were unsure (no state given), or were read wrong. One core: OpenCV and numpy are
held to one thread. Timings depend on the machine and its load: say which when quoting them.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from pathlib import Path

for variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(variable, "1")

# numpy's BLAS and OpenCV read the thread variables when they load: imported after them
import numpy as np  # noqa: E402

import blockworld as bw  # noqa: E402
from blockworld.hrc.cellfile import read_cell_file  # noqa: E402
from blockworld.observe.camera import judge  # noqa: E402
from blockworld.observe.frames import Painter, random_state, random_view  # noqa: E402
from blockworld.observe.opencv import load  # noqa: E402
from blockworld.observe.reader import Reader  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--size", default="1280x720")
    parser.add_argument("--seed", type=int, default=20_000)
    parser.add_argument("--problem", default=str(ROOT / "problems" / "experiment.pddl"))
    parser.add_argument("--cell", default=str(ROOT / "cells" / "camera.toml"))
    args = parser.parse_args()
    cv2 = load()
    cv2.setNumThreads(1)
    width, height = map(int, args.size.split("x"))
    task, cell = bw.load(args.problem), read_cell_file(args.cell)
    world = task.world
    painter, reader = Painter(world, cell, (width, height)), Reader(world, cell)
    detect, total, cpu, exact, unsure, wrong = [], [], [], 0, [], 0
    for k in range(args.frames):
        rng = np.random.default_rng(args.seed + k)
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

    def ms(values: list[float], q: float) -> str:
        return f"{np.percentile(values, q) * 1000:.1f}"

    print(
        f"{args.frames} frames {width}x{height} of {Path(args.problem).name} "
        f"in {Path(args.cell).name}, OpenCV {cv2.__version__}, one thread, "
        f"seeds {args.seed}..{args.seed + args.frames - 1}"
    )
    print(f"  markers+homography median {ms(detect, 50)} ms   p90 {ms(detect, 90)} ms (CPU time)")
    print(f"  whole reading      median {ms(total, 50)} ms   p90 {ms(total, 90)} ms (wall)")
    print(
        f"  whole reading      median {ms(cpu, 50)} ms   p90 {ms(cpu, 90)} ms "
        "(CPU time of the process)"
    )
    print(
        f"  read exactly {exact} ({100 * exact / args.frames:.1f} %), "
        f"unsure {len(unsure)}, wrong {wrong}"
    )
    commonest = sorted(((r, unsure.count(r)) for r in set(unsure)), key=lambda x: -x[1])[:5]
    for reason, count in commonest:
        print(f"    unsure x{count}: {reason}")
    print(
        f"  load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores "
        f"(median of {statistics.median(total) * 1000:.1f} ms)"
    )


if __name__ == "__main__":
    main()
