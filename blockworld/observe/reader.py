"""One frame -> the towers it shows, as colour names per place (bottom to top), or why not.

The steps: ArUco markers (OpenCV's detector) -> the homography of the places' plane, first
from the markers' centres (RANSAC when five or more), then from their corners -> a rectified
front view of the plane at a fixed number of pixels per block -> the light at each point,
fitted (an affine field per channel) to the markers' white -> each pixel's reflectance, its
nearest shade (CIE Lab, through a table of 64 levels a channel made once) or "foreign" when
none is near -> each column's cells, bottom up.

A frame yields no towers when the markers are not found, when foreign pixels (a hand, a
sleeve) form a blob in the towers' zone, or when a cell is not clearly one shade: a reading
is either sure or absent, never a guess.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from ..errors import InputError
from ..hrc.cellfile import CellFile, camera_plane, plane_offset
from ..task.world import World
from .opencv import load
from .palette import Shade, distances, shades

DETECT_WIDTH = 800  # frames wider than this are searched for markers at this width
PX_PER_BLOCK = 16  # rectified pixels per block height: enough for a cell's median
MAX_SIDE = 1200  # rectified pixels at most on a side (a very wide cell gets fewer per block)
FAR = 25.0  # Delta E beyond which a pixel is no shade's ("foreign")
CELL_SHARE = 0.6  # the share of a cell's pixels its shade must have
RING = (1.15, 1.4)  # the white margin sampled around a marker, as multiples of its width
LEVELS = 64  # reflectance levels a channel in the shade table (Delta E error about 1)
EDGE = 0.4  # the band along a block's edge (a share of its size) not checked for foreign pixels
INNER = 0.6  # the part of a cell (each way) that is sampled: edges blur and mix


@dataclass(frozen=True)
class Sight:
    """What one frame shows. `towers`: per place, the shades bottom to top; None when the
    frame cannot say, and `reason` says why. `markers`: the ids found."""

    towers: tuple[tuple[str, ...], ...] | None
    reason: str | None
    markers: tuple[int, ...] = ()
    homography: Any = field(default=None, compare=False, repr=False)  # plane (u, v) -> image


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
        self.shades: list[Shade] = self.palette + [self.backdrop]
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
        w, h, s = layout["block_width"], layout["block_height"], self.size
        us = [u for u, _ in self.place_uv] + [u for u, _ in self.marker_uv.values()]
        vs = [v for _, v in self.place_uv] + [v for _, v in self.marker_uv.values()]
        margin = max(w, s)
        self.u0, u1 = min(us) - margin, max(us) + margin
        v0 = min(vs) - s
        self.v1 = max(max(v for _, v in self.place_uv) + (world.n + 1) * h, max(vs) + s)
        self.scale = min(PX_PER_BLOCK / h, MAX_SIDE / (u1 - self.u0), MAX_SIDE / (self.v1 - v0))
        self.width = int(round((u1 - self.u0) * self.scale))
        self.height = int(round((self.v1 - v0) * self.scale))
        # rectified pixel (x, y) <- plane (u, v): x = (u - u0) * scale, y = (v1 - v) * scale
        self.to_rect = np.array(
            [
                [self.scale, 0, -self.u0 * self.scale],
                [0, -self.scale, self.v1 * self.scale],
                [0, 0, 1],
            ],
            dtype=np.float64,
        )
        self.cells = [
            [self._box(u, z + (k + 0.5) * h, w * INNER, h * INNER) for k in range(world.n + 1)]
            for u, z in self.place_uv
        ]
        # the towers' zone (where nothing foreign may be), less the markers' squares
        zone = np.zeros((self.height, self.width), dtype=bool)
        top = max(z for _, z in self.place_uv) + world.n * h
        x0, y0, x1, y1 = self._box(
            (min(us[: world.m]) + max(us[: world.m])) / 2,
            (min(z for _, z in self.place_uv) + top) / 2,
            max(us[: world.m]) - min(us[: world.m]) + w,
            top - min(z for _, z in self.place_uv),
        )
        zone[y0:y1, x0:x1] = True
        self.marker_boxes = {i: self._box(u, v, s, s) for i, (u, v) in self.marker_uv.items()}
        # the white paper around each marker: the light's reference (the margin, not the bits:
        # a bit is a few rectified pixels, and blur greys it)
        self.rings = {}
        for i, (u, v) in self.marker_uv.items():
            ring = np.zeros((self.height, self.width), dtype=bool)
            ox0, oy0, ox1, oy1 = self._box(u, v, s * RING[1], s * RING[1])
            ix0, iy0, ix1, iy1 = self._box(u, v, s * RING[0], s * RING[0])
            ring[oy0:oy1, ox0:ox1] = True
            ring[iy0:iy1, ix0:ix1] = False
            self.rings[i] = ring
        for _, (u, v) in self.marker_uv.items():
            mx0, my0, mx1, my1 = self._box(u, v, s * 1.6, s * 1.6)
            zone[my0:my1, mx0:mx1] = False
        # less the blocks' edges: blur and JPEG's half-resolution colour mix two shades there
        for u, z in self.place_uv:
            for side in (u - w / 2, u + w / 2):
                ex0, ey0, ex1, ey1 = self._box(side, z + world.n * h / 2, w * EDGE, world.n * h)
                zone[ey0:ey1, ex0:ex1] = False
            for k in range(world.n + 1):
                ex0, ey0, ex1, ey1 = self._box(u, z + k * h, w * (1 + EDGE), h * EDGE)
                zone[ey0:ey1, ex0:ex1] = False
        self.zone = zone
        ys, xs = np.mgrid[0 : self.height, 0 : self.width].astype(np.float32)
        self.grid = (xs[..., None], ys[..., None])
        self.blob = max(6, int(0.3 * (w * INNER * self.scale) * (h * INNER * self.scale)))
        dictionary = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, camera["dictionary"]))
        # the shade of every reflectance, 64 levels a channel (BGR): a table lookup per pixel
        centres = (
            np.indices((LEVELS, LEVELS, LEVELS)).reshape(3, -1).T.astype(np.float32) + 0.5
        ) / LEVELS
        bgr = centres.reshape(-1, 1, 3)
        lab = cv2.cvtColor(bgr, cv2.COLOR_BGR2Lab).reshape(-1, 3)
        hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV).reshape(-1, 3)
        d = distances(lab, hsv, self.shades)
        self.lut_label = d.argmin(axis=1).astype(np.uint8)
        self.lut_foreign = d.min(axis=1) > FAR
        parameters = cv2.aruco.DetectorParameters()
        # read each bit from 8 x 8 pixels, away from its edges: small, blurred, JPEG'd markers
        # (20 pixels wide) are then read where the defaults (4, 0.13) miss half of them
        parameters.perspectiveRemovePixelPerCell = 8
        parameters.perspectiveRemoveIgnoredMarginPerCell = 0.2
        self.detector = cv2.aruco.ArucoDetector(dictionary, parameters)

    def _box(self, u: float, v: float, width: float, height: float) -> tuple[int, int, int, int]:
        """Rectified pixel box (x0, y0, x1, y1) of a plane rectangle centred on (u, v)."""
        x0 = int(round((u - width / 2 - self.u0) * self.scale))
        x1 = int(round((u + width / 2 - self.u0) * self.scale))
        y0 = int(round((self.v1 - v - height / 2) * self.scale))
        y1 = int(round((self.v1 - v + height / 2) * self.scale))
        return (
            max(0, x0),
            max(0, y0),
            min(self.width, max(x1, x0 + 1)),
            min(self.height, max(y1, y0 + 1)),
        )

    # ------------------------------------------------------------ markers -> homography
    def homography(self, image: Any) -> tuple[Any, tuple[int, ...], str | None]:
        """(plane -> image homography or None, the known ids found, why not)."""
        import numpy as np

        cv2 = load()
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
        found = (
            []
            if ids is None
            else [
                (int(i), c.reshape(4, 2))
                for i, c in zip(ids.ravel(), corners, strict=False)
                if int(i) in self.marker_uv
            ]
        )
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
            return None, seen, "markers seen do not fit the cell file's positions"
        keep = [k for k in range(len(found)) if inliers is None or inliers[k]]
        if len(keep) < 4 or _collinear(plane[keep], self.size):
            return None, seen, "too few markers off one line to fix the plane"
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
            return None, seen, "markers seen do not fit the cell file's positions"
        error = np.linalg.norm(
            cv2.perspectiveTransform(src.reshape(-1, 1, 2), matrix).reshape(-1, 2) - dst, axis=1
        )
        if float(np.median(error)) > max(1.5, side * 0.08):
            return (
                None,
                seen,
                (
                    f"markers do not fit the cell file's positions (off by "
                    f"{float(np.median(error)):.1f} px): has one moved?"
                ),
            )
        return matrix, seen, None

    # ------------------------------------------------------------ the reading
    def rectify(self, image: Any, matrix: Any) -> Any:
        """The plane seen from the front: rectified pixels (float32 BGR, 0-255)."""
        import numpy as np

        cv2 = load()
        inverse = matrix @ np.linalg.inv(self.to_rect)  # rectified pixel -> image pixel
        rect = cv2.warpPerspective(
            image,
            inverse,
            (self.width, self.height),
            flags=cv2.INTER_LINEAR | cv2.WARP_INVERSE_MAP,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=(0, 0, 0),
        )
        # a 3 x 3 mean: sensor noise and JPEG blocks average out, a block is 16 pixels high
        return cv2.blur(rect, (3, 3)).astype(np.float32)

    def labels(self, rect: Any, seen: tuple[int, ...]) -> tuple[Any, Any]:
        """(shade index per rectified pixel, foreign mask): reflectance against the light
        fitted to the markers' white."""
        import numpy as np

        load()  # MissingExtra here when OpenCV is not installed
        points, whites = [], []
        for i in seen:
            ring = rect[self.rings[i]]
            if len(ring) >= 4:
                x0, y0, x1, y1 = self.marker_boxes[i]
                points.append(((x0 + x1) / 2, (y0 + y1) / 2))
                whites.append(np.percentile(ring, 75, axis=0))
        white = np.array(whites, dtype=np.float64)
        if len(points) >= 3 and not _collinear(np.array(points), 2.0):
            design = np.column_stack([np.ones(len(points)), np.array(points)])
            coef, *_ = np.linalg.lstsq(design, white, rcond=None)  # (3, 3): 1, x, y
        else:
            coef = np.vstack([white.mean(axis=0), np.zeros((2, 3))])
        xs, ys = self.grid
        light = (
            coef[0].astype(np.float32)
            + xs * coef[1].astype(np.float32)
            + ys * coef[2].astype(np.float32)
        )
        # reflectance to 6 bits a channel, then each pixel's shade from the table made once
        levels = rect * (LEVELS / np.maximum(light, 8.0).astype(np.float32))
        q = np.clip(levels, 0, LEVELS - 1).astype(np.int32)
        index = (q[..., 0] << 12) | (q[..., 1] << 6) | q[..., 2]
        return self.lut_label[index], self.lut_foreign[index]

    def read(self, image: Any) -> Sight:
        """The towers a frame (BGR, as OpenCV reads it) shows, or why it cannot say."""
        import numpy as np

        cv2 = load()
        matrix, seen, why = self.homography(image)
        if matrix is None:
            return Sight(None, why, seen)
        label, foreign = self.labels(self.rectify(image, matrix), seen)
        mask = cv2.morphologyEx(
            (foreign & self.zone).astype(np.uint8), cv2.MORPH_OPEN, np.ones((5, 5), np.uint8)
        )  # blurred edges are thinner
        if int(mask.sum()) > self.blob:
            ys, xs = np.nonzero(mask)
            u = self.u0 + float(xs.mean()) / self.scale
            near = min(range(self.world.m), key=lambda p: abs(self.place_uv[p][0] - u))
            return Sight(
                None,
                f"something hides the towers near place {self.world.places[near]}",
                seen,
                matrix,
            )
        backdrop = len(self.palette)
        towers = []
        for p, boxes in enumerate(self.cells):
            tower: list[str] = []
            ended = False
            for level, (x0, y0, x1, y1) in enumerate(boxes):
                cell = label[y0:y1, x0:x1][~foreign[y0:y1, x0:x1]]
                counts = np.bincount(cell.ravel(), minlength=len(self.shades))
                best = int(counts.argmax())
                if counts[best] < CELL_SHARE * (y1 - y0) * (x1 - x0):
                    return Sight(
                        None,
                        f"place {self.world.places[p]}, level {level + 1}: "
                        "not clearly one colour (hidden?)",
                        seen,
                        matrix,
                    )
                if best == backdrop:
                    ended = True
                elif ended:
                    return Sight(
                        None,
                        f"place {self.world.places[p]}: a block above an empty "
                        f"level {level} (hidden?)",
                        seen,
                        matrix,
                    )
                else:
                    tower.append(self.palette[best].name)
            towers.append(tuple(tower))
        return Sight(tuple(towers), None, seen, matrix)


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
