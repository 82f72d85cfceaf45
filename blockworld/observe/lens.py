"""A calibrated lens (`[camera.distortion]`): OpenCV's pinhole camera with radial and
tangential distortion, for frames of the size it was calibrated on (a frame of another size
with the same shape is scaled to it).

Ideal pixels are where a pinhole would put a point; distorted pixels are where the lens does.
The reader finds the markers in the frame as it is, undistorts their corners, fits the plane
in ideal pixels, and samples the frame through `distort`: the frame itself is never remapped.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .opencv import load

SHAPE_TOLERANCE = 0.01  # relative: how far a frame's aspect may be from the calibration's


@dataclass(frozen=True)
class Lens:
    size: tuple[float, float]  # px, the frames the calibration is for
    focal: tuple[float, float]  # px, fx, fy
    centre: tuple[float, float]  # px, cx, cy
    coefficients: tuple[float, ...]  # k1, k2, p1, p2, k3

    @classmethod
    def of(cls, spec: dict[str, list[float]]) -> Lens | None:
        """The lens of a cell file's [camera.distortion] (normalised), None when it has none."""
        if not spec:
            return None
        w, h = spec["size"]
        fx, fy = spec["focal"]
        cx, cy = spec["centre"]
        return cls((w, h), (fx, fy), (cx, cy), tuple(spec["coefficients"]))

    def scaled(self, width: int, height: int) -> Lens | None:
        """This lens for frames of `width` x `height` (None when their shape differs)."""
        k = width / self.size[0]
        if abs(height / self.size[1] - k) > SHAPE_TOLERANCE * k:
            return None
        return Lens(
            (float(width), float(height)),
            (self.focal[0] * k, self.focal[1] * k),
            (self.centre[0] * k, self.centre[1] * k),
            self.coefficients,
        )

    def matrix(self) -> Any:
        import numpy as np

        (fx, fy), (cx, cy) = self.focal, self.centre
        return np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]], dtype=np.float64)

    def undistort(self, points: Any) -> Any:
        """(N, 2) distorted pixels -> ideal pixels (OpenCV's iterative inverse)."""
        import numpy as np

        cv2 = load()
        k = self.matrix()
        ideal = cv2.undistortPoints(
            np.asarray(points, dtype=np.float64).reshape(-1, 1, 2),
            k,
            np.array(self.coefficients, dtype=np.float64),
            P=k,
        )
        return ideal.reshape(-1, 2)

    def distort(self, x: Any, y: Any) -> tuple[Any, Any]:
        """Ideal pixels (arrays x, y of any shape) -> distorted pixels (the closed form)."""
        (fx, fy), (cx, cy) = self.focal, self.centre
        k1, k2, p1, p2, k3 = self.coefficients
        a, b = (x - cx) / fx, (y - cy) / fy
        r2 = a * a + b * b
        radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3))
        da = a * radial + 2 * p1 * a * b + p2 * (r2 + 2 * a * a)
        db = b * radial + p1 * (r2 + 2 * b * b) + 2 * p2 * a * b
        return da * fx + cx, db * fy + cy

    def spec(self) -> dict[str, list[float]]:
        """As a normalised [camera.distortion] table."""
        return {
            "size": list(self.size),
            "focal": list(self.focal),
            "centre": list(self.centre),
            "coefficients": list(self.coefficients),
        }
