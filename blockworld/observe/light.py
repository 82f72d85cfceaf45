"""The light where it falls: an affine field per colour channel over the frame, fitted to the
white paper around the markers.

Each marker's margin gives the light at its centre (a high percentile of its pixels: the
paper, not the blur of the black square). A channel at the sensor's top (CLIP) is clipped:
the light there is at least that, not that. The fit is least squares with the clipped
samples as lower bounds: a bound the field already meets is left out, one it misses counts
as a sample at the bound (iterated until the set of such bounds settles). With fewer than
three unclipped samples off one line the bounds decide what the samples cannot, and where
the whole paper clips the field is the lowest light that clips it: the colours seen there
are then known up to a brightness (`Light.clipped`), which `classify` allows for.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

CLIP = 250  # a channel at or above this is taken as clipped (JPEG rings about 255)
PERCENTILE = 75  # of a margin's pixels: the paper's level
ROUNDS = 6  # of the fit with bounds (each round adds or drops bounds; it settles in 2-3)


@dataclass(frozen=True)
class Light:
    """coef[:, c]: channel c's light = coef[0, c] + coef[1, c] x + coef[2, c] y, (x, y) the
    frame's ideal pixels over its width from its centre; `clipped`: some margin clipped."""

    coef: Any  # (3, 3) float64
    clipped: bool
    width: float
    centre: tuple[float, float]

    def at(self, x: Any, y: Any) -> Any:
        """The light (BGR, float32, shape of x + (3,)) at ideal pixels x, y."""
        import numpy as np

        c = self.coef.astype(np.float32)
        xs = ((x - self.centre[0]) / self.width).astype(np.float32)[..., None]
        ys = ((y - self.centre[1]) / self.width).astype(np.float32)[..., None]
        return c[0] + xs * c[1] + ys * c[2]


def fit(
    points: Any, whites: Any, width: float, centre: tuple[float, float], collinear: bool
) -> Light:
    """The light from the margins' levels `whites` (M, 3) at ideal pixels `points` (M, 2);
    `collinear`: the points lie (near) one line, and only a level is fitted."""
    import numpy as np

    whites = np.asarray(whites, dtype=np.float64)
    points = np.asarray(points, dtype=np.float64)
    xs = (points[:, 0] - centre[0]) / width
    ys = (points[:, 1] - centre[1]) / width
    design = (
        np.column_stack([np.ones(len(xs))])
        if collinear or len(xs) < 3
        else np.column_stack([np.ones(len(xs)), xs, ys])
    )
    coef = np.zeros((3, 3))
    bound = whites >= CLIP
    for c in range(3):
        values, censored = whites[:, c], bound[:, c]
        use = np.ones(len(values), dtype=bool)  # first round: bounds as samples
        solution = np.zeros(design.shape[1])
        for _ in range(ROUNDS):
            solution = np.linalg.lstsq(design[use], values[use], rcond=None)[0]
            predicted = design @ solution
            again = ~censored | (predicted < values)
            if (again == use).all() or not again.any():
                break
            use = again
        coef[: design.shape[1], c] = solution
    return Light(coef, bool(bound.any()), width, centre)
