"""One frame -> the towers it shows, as colour names per place (bottom to top), or why not.

The steps:
1. ArUco markers (OpenCV's detector; their corners undistorted when the lens is calibrated)
   give the homography of the markers' plane, first from the markers' centres (RANSAC when
   five or more), then from their corners; from it the camera in 3D (`pose`): where a point
   off the plane appears, such as the blocks' front faces (block_width / 2 in front of the
   plane: a block's footprint is square) and their top faces.
2. The front faces' plane is sampled at a fixed number of pixels per block (through the
   lens's distortion when it is calibrated).
3. The light where it falls: an affine field per channel fitted to the markers' white
   margins (`light`); each pixel's reflectance is its colour over the light there, and a
   channel at the sensor's top is clipped: a bound, not a hue (`classify`).
4. Each column is read bottom up. Whether a block stands at a level is asked of the strip
   just above what could show there without one: the table between the towers and the
   backdrop at the foot, the top face of the block below higher up (their heights follow
   from the camera's pose): backdrop there, and the tower ends. A block's colour is its
   front face's (a top face is never read: it is lit differently and half hidden).
5. Around the towers as read (their whole outline: front, side and top faces, and the
   blur of their edges), the zone must show the backdrop: a blob of anything else (a hand,
   a sleeve, a block in the air) hides the towers.
6. The cells seen take the problem's colours together (`labelling`): the least-distance
   labelling with the problem's count of each colour, kept only when it is clear.

A frame yields no towers when the markers are not found, when something hides the towers,
or when the colours are ambiguous: a reading is either sure or absent, never a guess.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..errors import InputError
from ..hrc.cellfile import CellFile, camera_plane, plane_offset
from ..task.world import World
from . import classify
from .labelling import Cell, label
from .lens import Lens
from .light import CLIP, PERCENTILE, Light, fit
from .opencv import load
from .palette import Shade, shades
from .pose import focal_length, intrinsics, plane_homography, projection

DETECT_WIDTH = 800  # frames wider than this are searched for markers at this width
PX_PER_BLOCK = 20  # rectified pixels per block height: a cell's median, a top face's strip
MAX_SIDE = 1200  # rectified pixels at most on a side (a very wide cell gets fewer per block)
RING = (1.15, 1.4)  # the white margin sampled around a marker, as multiples of its width
INNER = 0.6  # the part of a cell (each way) whose colour is read: edges blur and mix
PROBE = (0.1, 0.3, 0.15)  # the strip asked whether a block stands: gap, height, least in a face
PROBE_WIDTH = 0.8  # x block_width: the strip's width (a glare spot is then a smaller part)
FACE = 0.9  # x block_height: where the strip ends when it fits below (a top face is above)
EDGE = 0.15  # x block_height: the margin around a tower's outline not checked (blur)
BACKDROP_GAP = 0.01  # m: the backdrop stands at most this far behind the blocks
HIDDEN = 0.3  # x a cell's sampled area: the smallest blob that hides the towers


@dataclass(frozen=True)
class Sight:
    """What one frame shows. `towers`: per place, the shades bottom to top; None when the
    frame cannot say, and `reason` says why. `markers`: the ids found."""

    towers: tuple[tuple[str, ...], ...] | None
    reason: str | None
    markers: tuple[int, ...] = ()
    homography: Any = field(default=None, compare=False, repr=False)  # plane -> ideal pixels
    projection: Any = field(default=None, compare=False, repr=False)  # (u, v, w, 1) -> ideal
    lens: Lens | None = field(default=None, compare=False, repr=False)  # for this frame size


class Reader:
    """Reads frames of one cell for one problem's world (`read`)."""

    def __init__(self, world: World, cell: CellFile):
        import numpy as np

        cv2 = load()
        if not cell.camera:
            raise InputError(
                "the cell file has no [camera] table (markers, dictionary, "
                "marker_size: see cells/camera.toml)",
                cell.source,
            )
        self.world, self.cell, camera, layout = world, cell, cell.camera, cell.layout
        self.palette, self.backdrop = shades(world, camera, cell.source)
        self.shades: tuple[Shade, ...] = tuple(self.palette) + (self.backdrop,)
        self.names = [s.name for s in self.palette]
        places = layout["places"]
        for name in world.places:
            if name not in places:
                raise InputError(
                    f"layout.places: no position for the problem's place '{name}'", cell.source
                )
        self.origin, self.axis = camera_plane(
            list(places.values()) + list(camera["markers"].values())
        )
        self.place_uv = [
            (plane_offset(self.origin, self.axis, places[p])[0], places[p][2]) for p in world.places
        ]
        self.marker_uv = {
            i: (plane_offset(self.origin, self.axis, xyz)[0], xyz[2])
            for i, xyz in camera["markers"].items()
        }
        self.size = camera["marker_size"]
        self.lens = Lens.of(camera.get("distortion") or {})
        self.w, self.h = layout["block_width"], layout["block_height"]
        self.depth = self.w  # a block's footprint is square
        w, h = self.w, self.h
        us = [u for u, _ in self.place_uv]
        zs = [z for _, z in self.place_uv]
        self.u0, u1 = min(us) - w, max(us) + w
        self.v0, self.v1 = min(zs) - 0.25 * h, max(zs) + (world.n + 2.5) * h
        self.scale = min(
            PX_PER_BLOCK / h, MAX_SIDE / (u1 - self.u0), MAX_SIDE / (self.v1 - self.v0)
        )
        self.width = int(round((u1 - self.u0) * self.scale))
        self.height = int(round((self.v1 - self.v0) * self.scale))
        # rectified pixel (x, y) <- plane (u, v): x = (u - u0) * scale, y = (v1 - v) * scale
        self.to_rect = np.array(
            [
                [self.scale, 0, -self.u0 * self.scale],
                [0, -self.scale, self.v1 * self.scale],
                [0, 0, 1],
            ],
            dtype=np.float64,
        )
        ys, xs = np.mgrid[0 : self.height, 0 : self.width].astype(np.float64)
        self.grid = (xs + 0.5, ys + 0.5)  # pixel centres
        self.columns = [self._cols(u, w * INNER) for u, _ in self.place_uv]
        self.probes = [self._cols(u, w * PROBE_WIDTH) for u, _ in self.place_uv]
        self.zone_top = self._row(max(zs) + (world.n + 2) * h)
        # the white paper around each marker, as points of the plane: the light's reference
        # (the margin, not the bits: a bit is a few pixels, and blur greys it)
        steps = np.linspace(-RING[1] / 2, RING[1] / 2, 29)
        du, dv = np.meshgrid(steps, steps)
        keep = np.maximum(np.abs(du), np.abs(dv)) >= RING[0] / 2
        self.ring = np.column_stack([du[keep], dv[keep]]) * self.size
        self.blob = max(6, int(HIDDEN * (w * INNER * self.scale) * (h * INNER * self.scale)))
        dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, camera["dictionary"]))
        classify.table(self.shades)  # made once per palette, here rather than at the first frame
        # a pixel clipped in every channel fits a white backdrop (as any colour bright enough)
        self.white_backdrop = bool(
            classify.censored([[1.0, 1.0, 1.0]], [[True] * 3], self.shades).argmin()
            == len(self.palette)
        )
        parameters = cv2.aruco.DetectorParameters()
        # read each bit from 8 x 8 pixels, away from its edges: small, blurred, JPEG'd markers
        # (20 pixels wide) are then read where the defaults (4, 0.13) miss half of them
        parameters.perspectiveRemovePixelPerCell = 8
        parameters.perspectiveRemoveIgnoredMarginPerCell = 0.2
        self.detector = cv2.aruco.ArucoDetector(dictionary, parameters)

    def _cols(self, u: float, width: float) -> tuple[int, int]:
        x0 = int(round((u - width / 2 - self.u0) * self.scale))
        x1 = int(round((u + width / 2 - self.u0) * self.scale))
        return max(0, x0), min(self.width, max(x1, x0 + 1))

    def _row(self, v: float) -> int:
        return min(self.height, max(0, int(round((self.v1 - v) * self.scale))))

    def frame_lens(self, image: Any) -> tuple[Lens | None, str | None]:
        """The calibrated lens for this frame's size (None without one), or why it has none."""
        if self.lens is None:
            return None, None
        height, width = image.shape[:2]
        lens = self.lens.scaled(width, height)
        if lens is None:
            w, h = self.lens.size
            return None, (
                f"the frame is {width} x {height}, the lens calibration "
                f"([camera.distortion] size) is for {w:.0f} x {h:.0f}"
            )
        return lens, None

    # ------------------------------------------------------------ markers -> homography
    def homography(self, image: Any) -> tuple[Any, tuple[int, ...], str | None]:
        """(plane -> ideal pixel homography or None, the known ids found, why not)."""
        import numpy as np

        cv2 = load()
        lens, why = self.frame_lens(image)
        if why:
            return None, (), why
        grey = image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
        shrink = grey.shape[1] / DETECT_WIDTH
        if shrink > 1.2:
            # found on a smaller copy (the detector's time grows with the pixels), then each
            # corner refined on the whole frame
            small = cv2.resize(
                grey, None, fx=1 / shrink, fy=1 / shrink, interpolation=cv2.INTER_AREA
            )
            corners, ids, _ = self.detector.detectMarkers(small)
            if corners:
                points = (
                    np.concatenate([c.reshape(-1, 2) for c in corners]).astype(np.float32) * shrink
                )
                window = max(2, int(round(shrink * 1.5)))
                points = cv2.cornerSubPix(
                    grey,
                    points.reshape(-1, 1, 2),
                    (window, window),
                    (-1, -1),
                    (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_COUNT, 20, 0.05),
                ).reshape(-1, 2)
                corners = [points[4 * k : 4 * k + 4].reshape(1, 4, 2) for k in range(len(corners))]
        else:
            corners, ids, _ = self.detector.detectMarkers(grey)
            known = 0 if ids is None else sum(int(i) in self.marker_uv for i in ids.ravel())
            if known < 4:  # small markers of a small frame: a second look at twice the size
                large = cv2.resize(grey, None, fx=2, fy=2, interpolation=cv2.INTER_CUBIC)
                more, more_ids, _ = self.detector.detectMarkers(large)
                if more_ids is not None and len(more_ids) > (0 if ids is None else len(ids)):
                    corners, ids = [c / 2 for c in more], more_ids
        found = (
            []
            if ids is None
            else [
                (int(i), c.reshape(4, 2).astype(np.float64))
                for i, c in zip(ids.ravel(), corners, strict=False)
                if int(i) in self.marker_uv
            ]
        )
        if lens is not None:
            found = [(i, lens.undistort(c)) for i, c in found]
        seen = tuple(sorted(i for i, _ in found))
        if len(found) < 4:
            return (
                None,
                seen,
                (
                    f"markers not found: saw {list(seen) or 'none'} of "
                    f"{sorted(self.marker_uv)}, need 4"
                ),
            )
        centres = np.array([_diagonals(c) for _, c in found], dtype=np.float64)
        plane = np.array([self.marker_uv[i] for i, _ in found], dtype=np.float64)
        side = float(np.median([np.linalg.norm(c[0] - c[2]) for _, c in found])) / 1.414
        first, inliers = cv2.findHomography(
            plane, centres, cv2.RANSAC if len(found) >= 5 else 0, max(2.0, side * 0.25)
        )
        if first is None:
            return None, seen, "markers not found where the cell file puts them"
        keep = [k for k in range(len(found)) if inliers is None or inliers[k]]
        if len(keep) < 4 or _collinear(plane[keep], self.size):
            return None, seen, "markers not found off one line: too few to fix the plane"
        half = self.size / 2
        plane_corners, image_corners = [], []
        for k in keep:
            (u, v), detected = self.marker_uv[found[k][0]], found[k][1]
            square = np.array(
                [
                    [u - half, v + half],
                    [u + half, v + half],
                    [u + half, v - half],
                    [u - half, v - half],
                ],
                dtype=np.float64,
            )
            predicted = cv2.perspectiveTransform(square.reshape(-1, 1, 2), first).reshape(4, 2)
            orders = [np.roll(np.arange(4), r) for r in range(4)]
            orders += [o[::-1] for o in orders]
            best = min(orders, key=lambda o: float(((predicted[o] - detected) ** 2).sum()))
            plane_corners.append(square[best])
            image_corners.append(detected)
        src = np.concatenate(plane_corners)
        dst = np.concatenate(image_corners).astype(np.float64)
        matrix, _ = cv2.findHomography(src, dst, 0)
        if matrix is None:
            return None, seen, "markers not found where the cell file puts them"
        error = np.linalg.norm(
            cv2.perspectiveTransform(src.reshape(-1, 1, 2), matrix).reshape(-1, 2) - dst, axis=1
        )
        if float(np.median(error)) > max(1.5, side * 0.08):
            return (
                None,
                seen,
                (
                    f"markers not found where the cell file puts them (off by "
                    f"{float(np.median(error)):.1f} px): has one moved?"
                ),
            )
        return matrix, seen, None

    def camera(self, matrix: Any, image: Any, lens: Lens | None) -> Any:
        """The 3 x 4 projection of plane points (u, v, w) for this frame."""
        height, width = image.shape[:2]
        if lens is not None:
            k = lens.matrix()
        else:
            centre = (width / 2, height / 2)
            k = intrinsics(focal_length(matrix, centre, width), centre)
        return projection(matrix, k)

    # ------------------------------------------------------------ the reading
    def read(self, image: Any) -> Sight:
        """The towers a frame (BGR, as OpenCV reads it) shows, or why it cannot say."""
        import numpy as np

        cv2 = load()
        matrix, seen, why = self.homography(image)
        if matrix is None:
            return Sight(None, why, seen)
        lens, _ = self.frame_lens(image)
        p = self.camera(matrix, image, lens)
        front = plane_homography(p, self.depth / 2)
        x, y = _apply(front @ np.linalg.inv(self.to_rect), *self.grid)  # ideal pixels
        mx, my = lens.distort(x, y) if lens is not None else (x, y)
        rect = cv2.remap(
            image,
            mx.astype(np.float32),
            my.astype(np.float32),
            cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=(0, 0, 0),
        )
        # a 3 x 3 mean: sensor noise and JPEG blocks average out, a block is 20 pixels high
        rect = cv2.blur(rect, (3, 3)).astype(np.float32)
        light = self.light(image, p, seen, lens)
        shine = light.at(x, y)
        refl = rect / np.maximum(shine, np.float32(8.0))
        clipped = rect >= CLIP
        nearest, far = classify.pixels(refl, clipped, self.shades)
        empty = (nearest == len(self.palette)) & ~far
        # where a plane point appears in the rectified front plane: (u, v, w) -> (x, y)
        to_front = self.to_rect @ np.linalg.inv(front) @ p
        heights, hidden = self._heights(refl, clipped, to_front)
        sight = {"markers": seen, "homography": matrix, "projection": p, "lens": lens}
        if hidden is None:
            blob = self._foreign(empty, to_front, heights)
            if blob is not None:  # a rectified column: the place nearest it
                u = self.u0 + blob / self.scale
                hidden = min(range(self.world.m), key=lambda p: abs(self.place_uv[p][0] - u))
        if hidden is not None:
            return Sight(
                None, f"something hides the towers near place {self.world.places[hidden]}", **sight
            )
        uncertain = light.clipped and bool(shine.max() >= 0.9 * CLIP)
        cells = []
        for place, count in enumerate(heights):
            x0, x1 = self.columns[place]
            z = self.place_uv[place][1]
            for level in range(count):
                y0 = self._row(z + (level + 0.5 + INNER / 2) * self.h)
                y1 = self._row(z + (level + 0.5 - INNER / 2) * self.h)
                box = (slice(y0, max(y1, y0 + 1)), slice(x0, x1))
                pixels = refl[box].reshape(-1, 3)
                costs = classify.cell(
                    pixels,
                    clipped[box].reshape(-1, 3),
                    self.shades,
                    uncertain and bool(shine[box].max() >= 0.9 * CLIP),
                )
                if float(costs[-1]) < float(costs[:-1].min()):
                    return Sight(
                        None,
                        f"colours ambiguous: place {self.world.places[place]}, level "
                        f"{level + 1}: a block or the backdrop",
                        **sight,
                    )
                cells.append(Cell(place, level, tuple(float(c) for c in costs[:-1])))
        towers, why = label(self.world, self.names, cells, heights)
        return Sight(towers, why, **sight)

    def light(self, image: Any, p: Any, seen: tuple[int, ...], lens: Lens | None) -> Light:
        """The light fitted to the white margins of the markers found."""
        import numpy as np

        cv2 = load()
        height, width = image.shape[:2]
        points, whites = [], []
        for i in seen:
            u, v = self.marker_uv[i]
            ring = self.ring + (u, v)
            x, y = _apply(plane_homography(p, 0.0), ring[:, 0], ring[:, 1])
            mx, my = lens.distort(x, y) if lens is not None else (x, y)
            inside = (mx >= 0) & (mx <= width - 1) & (my >= 0) & (my <= height - 1)
            if inside.sum() < 8:
                continue
            samples = cv2.remap(
                image,
                mx[inside].astype(np.float32).reshape(1, -1),
                my[inside].astype(np.float32).reshape(1, -1),
                cv2.INTER_LINEAR,
            ).reshape(-1, 3)
            points.append(_apply(plane_homography(p, 0.0), np.array([u]), np.array([v])))
            whites.append(np.percentile(samples, PERCENTILE, axis=0))
        centre = (width / 2, height / 2)
        if not points:
            return fit(np.array([centre]), np.array([[255.0] * 3]), width, centre, True)
        xy = np.array([[float(a[0]), float(b[0])] for a, b in points])
        return fit(xy, np.array(whites), width, centre, _collinear(xy, 0.02 * width))

    def _heights(self, refl: Any, clipped: Any, to_front: Any) -> tuple[list[int], int | None]:
        """The blocks standing on each place, asked bottom up of the strip above whatever
        could show at a level without a block (the table at the foot, the top face of the
        block below higher up); or (heights so far, the place whose tower goes on past the
        problem's blocks)."""
        heights: list[int] = []
        for place, (u, z) in enumerate(self.place_uv):
            x0, x1 = self.probes[place]
            level = 0
            while True:
                bottom = z + level * self.h
                behind = -self.depth / 2 - (BACKDROP_GAP if level == 0 else 0.0)
                lift = self._lift(to_front, u, bottom, behind)
                start = lift + PROBE[0] * self.h
                # the rest of the block's front face when enough of it shows (a glare spot
                # is then a small part), else a strip reaching above it
                end = (
                    FACE * self.h
                    if start <= FACE * self.h - PROBE[2] * self.h
                    else start + PROBE[1] * self.h
                )
                y1, y0 = self._row(bottom + start), self._row(bottom + end)
                box = (slice(y0, max(y1, y0 + 1)), slice(x0, x1))
                strip = refl[box].reshape(-1, 3), clipped[box].reshape(-1, 3)
                if classify.backdrop(*strip, self.shades, self.white_backdrop):
                    break
                if level == self.world.n:
                    return heights, place
                level += 1
            heights.append(level)
        return heights, None

    def _lift(self, to_front: Any, u: float, v: float, w: float) -> float:
        """How far above (u, v) in the front plane the edge from (u - w/2, v, w) to
        (u + w/2, v, w) behind it appears at most (0 when below: the camera is lower)."""
        import numpy as np

        half = self.w / 2
        _, ys = _apply(to_front, np.array([u - half, u + half]), np.array([v, v]), w)
        seen = self.v1 - float(ys.min()) / self.scale
        return max(0.0, seen - v)

    def _foreign(self, empty: Any, to_front: Any, heights: list[int]) -> int | None:
        """The rectified column of a blob that is not the backdrop where the backdrop should
        show (around the towers as read, off the markers' paper), or None."""
        import numpy as np

        cv2 = load()
        zone = np.zeros(empty.shape, dtype=np.uint8)
        foot = max(
            self._lift(to_front, u, z, -self.depth / 2 - BACKDROP_GAP) + z for u, z in self.place_uv
        )
        bottom = self._row(foot + PROBE[0] * self.h)
        zone[self.zone_top : bottom] = 1
        e, d = EDGE * self.h, self.depth / 2 + EDGE * self.h
        for (u, z), count in zip(self.place_uv, heights, strict=True):
            if count:
                self._fill(
                    zone,
                    to_front,
                    u - self.w / 2 - e,
                    u + self.w / 2 + e,
                    z - e,
                    z + count * self.h + e,
                    d,
                )
        r = 0.8 * self.size
        for u, v in self.marker_uv.values():
            self._fill(zone, to_front, u - r, u + r, v - r, v + r, 0.0)
        mask = cv2.morphologyEx(
            (zone.astype(bool) & ~empty).astype(np.uint8),
            cv2.MORPH_OPEN,
            np.ones((5, 5), np.uint8),
        )  # blurred edges and specks are thinner
        if int(mask.sum()) <= self.blob:
            return None
        _, xs = np.nonzero(mask)
        return int(xs.mean())

    def _fill(
        self, mask: Any, to_front: Any, u0: float, u1: float, v0: float, v1: float, d: float
    ) -> None:
        """Clears the outline (convex hull) of the box u0..u1, v0..v1, -d..d (d = 0: the
        rectangle in the markers' plane) as the front plane sees it."""
        import numpy as np

        cv2 = load()
        corners = [(a, b, c) for a in (u0, u1) for b in (v0, v1) for c in {-d, d}]
        us, vs, ws = (np.array(k) for k in zip(*corners, strict=True))
        xs, ys = _apply(to_front, us, vs, ws)
        hull = cv2.convexHull(np.round(np.column_stack([xs, ys]) * 16).astype(np.int32))
        cv2.fillConvexPoly(mask, hull, 0, cv2.LINE_8, 4)

    def image_points(self, sight: Sight, points: Any) -> Any:
        """(N, 2) frame pixels of plane points (N, 3) (u, v, w) as this sight saw them."""
        import numpy as np

        points = np.asarray(points, dtype=np.float64)
        x, y = _apply(sight.projection, points[:, 0], points[:, 1], points[:, 2])
        if sight.lens is not None:
            x, y = sight.lens.distort(x, y)
        return np.column_stack([x, y])


def _apply(matrix: Any, u: Any, v: Any, w: Any = None) -> tuple[Any, Any]:
    """Points through a 3 x 3 homography (u, v) or a 3 x 4 projection (u, v, w)."""
    if w is None:
        terms = [matrix[r, 0] * u + matrix[r, 1] * v + matrix[r, 2] for r in range(3)]
    else:
        terms = [
            matrix[r, 0] * u + matrix[r, 1] * v + matrix[r, 2] * w + matrix[r, 3] for r in range(3)
        ]
    return terms[0] / terms[2], terms[1] / terms[2]


def _diagonals(corners: Any) -> tuple[float, float]:
    """Where a quadrilateral's diagonals cross: the projected centre of a square (the mean
    of the corners is not, under perspective)."""
    (x1, y1), (x2, y2), (x3, y3), (x4, y4) = corners
    denominator = (x1 - x3) * (y2 - y4) - (y1 - y3) * (x2 - x4)
    if abs(denominator) < 1e-9:
        return float((x1 + x3) / 2), float((y1 + y3) / 2)
    a, b = x1 * y3 - y1 * x3, x2 * y4 - y2 * x4
    return (
        float((a * (x2 - x4) - (x1 - x3) * b) / denominator),
        float((a * (y2 - y4) - (y1 - y3) * b) / denominator),
    )


def _collinear(points: Any, tolerance: float) -> bool:
    """All points within `tolerance` of one line (the smaller principal spread)."""
    import numpy as np

    centred = points - points.mean(axis=0)
    if len(points) < 3:
        return True
    smallest = np.linalg.svd(centred, compute_uv=False)[-1] / np.sqrt(len(points))
    return bool(smallest < tolerance / 2)
