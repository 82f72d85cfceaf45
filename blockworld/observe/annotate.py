"""What the camera found, drawn on the frame: the markers, each place's column and the
front face of each block read (through the lens when it is calibrated), and the verdict
on top."""

from __future__ import annotations

from typing import Any

from .identity import Reading
from .opencv import load
from .reader import INNER, Reader, Sight


def annotate(reader: Reader, image: Any, sight: Sight, reading: Reading) -> Any:
    """A copy of `image` with the reading drawn on it (BGR)."""
    import numpy as np

    cv2 = load()
    out = image.copy()
    world, h = reader.world, reader.cell.layout["block_height"]
    w = reader.cell.layout["block_width"]
    good, bad = (40, 200, 40), (30, 30, 230)
    towers = world.towers(reading.state) if reading.state is not None else None
    if sight.projection is not None:
        d = reader.depth / 2

        def project(points: list[tuple[float, float]], w: float = d) -> Any:
            plane = np.array([(u, v, w) for u, v in points], dtype=np.float64)
            return np.round(reader.image_points(sight, plane)).astype(np.int32)

        s = reader.size / 2
        for i in sight.markers:
            u, v = reader.marker_uv[i]
            square = project([(u - s, v + s), (u + s, v + s), (u + s, v - s), (u - s, v - s)], 0.0)
            cv2.polylines(out, [square], True, (255, 160, 0), 2)
            cv2.putText(
                out,
                str(i),
                tuple(int(c) for c in square[0]),
                cv2.FONT_HERSHEY_SIMPLEX,
                0.6,
                (255, 160, 0),
                2,
            )
        for p, (u, z) in enumerate(reader.place_uv):
            base = project([(u - w / 2, z), (u + w / 2, z)])
            cv2.line(out, tuple(int(c) for c in base[0]), tuple(int(c) for c in base[1]), good, 2)
            cv2.putText(
                out,
                world.places[p],
                tuple(int(c) for c in project([(u - w / 2, z - h * 0.6)])[0]),
                cv2.FONT_HERSHEY_SIMPLEX,
                0.5,
                good,
                1,
            )
            shown = towers[p] if towers is not None else (sight.towers[p] if sight.towers else ())
            for level, name in enumerate(shown):
                k = INNER / 2
                cell = project(
                    [
                        (u - w * k, z + (level + 0.5 - k) * h),
                        (u + w * k, z + (level + 0.5 - k) * h),
                        (u + w * k, z + (level + 0.5 + k) * h),
                        (u - w * k, z + (level + 0.5 + k) * h),
                    ]
                )
                cv2.polylines(out, [cell], True, (255, 255, 255), 1)
                cv2.putText(
                    out,
                    name,
                    tuple(int(c) for c in cell[0] + np.array([2, -3])),
                    cv2.FONT_HERSHEY_SIMPLEX,
                    0.4,
                    (0, 0, 0),
                    1,
                )
    text = reading.reason or "read: " + "  ".join(
        f"{p}: {' '.join(t) or '-'}" for p, t in zip(world.places, towers or [], strict=False)
    )
    cv2.rectangle(out, (0, 0), (out.shape[1], 26), (255, 255, 255), -1)
    cv2.putText(
        out,
        text[:150],
        (6, 18),
        cv2.FONT_HERSHEY_SIMPLEX,
        0.5,
        good if reading.state is not None else bad,
        1,
    )
    return out
