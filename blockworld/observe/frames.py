"""Frames of known truth: the cell drawn as the camera contract says, for tests and benchmarks.

The scene, in plane coordinates (u along the markers' plane, v the height, w towards the
camera): a plain backdrop just behind the towers, the markers on white paper standing in the
plane through the places' centres (w = 0), the table top in front, and each block a box
`block_width` wide and deep and `block_height` high, centred on its place: its front face, a
side face when the camera is beside it and the top face of each tower's top block when the
camera is above it, each face lit by its own share of the light (a lit top, shaded sides).

A pinhole camera (yaw, elevation 0-30 degrees, roll, distance, focal length, where it aims)
sees it; the light is a gradient of up to +-40 % across the view around a level whose
brightest point may pass the paper's white (the paper, then the bright channels of blocks,
clip at 255), with a tint; a few front faces carry a glare spot that clips; the lens may
bend it (barrel distortion, k1 down to -0.1: `Painter.lens` gives the calibration a cell
file would state); then Gaussian blur, noise and JPEG. A hand (palm, fingers and forearm in
a skin tone, shaded) may pass in front, carrying a block.

What is not modelled: shadows, reflections of one block in another, a sleeve of a block's
colour, a lens that is bent but not calibrated.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from ..hrc.cellfile import CellFile, camera_plane, plane_offset
from ..task.world import State, World
from .lens import Lens
from .opencv import load
from .palette import BACKDROP_RGB, shades
from .pose import plane_homography

SKIN = [(224, 172, 140), (198, 134, 96), (160, 105, 75), (236, 192, 164), (120, 80, 58)]
ELEVATION = math.radians(30)  # the highest camera: its line of sight 30 degrees down
GRADIENT = 0.4  # the light's largest rise and fall across the view, from its middle
PEAK = (0.75, 1.3)  # the light's brightest point, x the level that makes the paper 255
BARREL = -0.1  # the strongest distortion (k1, in units of the focal length)
TABLE_BGR = (95, 120, 140)  # wood
BACKDROP_GAP = 0.005  # m between the blocks' back faces and the backdrop


@dataclass(frozen=True)
class View:
    """One camera and its light: drawn once per run, or once per still frame."""

    yaw: float  # radians, about the vertical
    pitch: float  # radians, the line of sight's angle down from the horizontal (elevation)
    roll: float
    distance: float  # m from the point aimed at
    fill: float  # share of the frame the region takes
    aim: tuple[float, float]  # where the camera aims, off the region's centre (shares of it)
    peak: float  # the light's brightest point (1: the paper at 255; above, it clips)
    gradient: float  # the light's rise and fall across the view (0.4: +-40 % of its middle)
    direction: float  # radians, the way the light rises across the frame
    tint: tuple[float, float, float]  # per channel gain (B, G, R)
    top: float  # the light on a top face, x that on the front faces
    side: float  # the light on a side face, x that on the front faces
    glare: int  # front faces with a glare spot
    k1: float  # the lens's radial distortion (0: none)
    noise: float  # sigma of the Gaussian noise (0-255 levels)
    blur: float  # sigma of the Gaussian blur (pixels at 1280 wide)
    quality: int  # JPEG quality


def random_view(rng: Any, harsh: bool = False, lens: bool = False) -> View:
    """A view drawn at random; `harsh`: the strongest gradient, highlights that clip and
    the highest camera; `lens`: half the views through a barrel-distorting lens."""
    k1 = float(rng.uniform(BARREL, -0.02)) if lens and rng.uniform() < 0.5 else 0.0
    return View(
        yaw=rng.uniform(-0.45, 0.45),
        pitch=ELEVATION if harsh else rng.uniform(0.0, ELEVATION),
        roll=rng.uniform(-0.08, 0.08),
        distance=rng.uniform(0.9, 1.6),
        fill=rng.uniform(0.7, 0.95),
        aim=(rng.uniform(-0.08, 0.08), rng.uniform(-0.06, 0.06)),
        peak=PEAK[1] if harsh else rng.uniform(*PEAK),
        gradient=GRADIENT if harsh else rng.uniform(0.0, GRADIENT),
        direction=rng.uniform(0, 2 * math.pi),
        tint=(rng.uniform(0.9, 1.05), rng.uniform(0.95, 1.03), rng.uniform(0.9, 1.05)),
        top=rng.uniform(0.7, 1.45),
        side=rng.uniform(0.45, 0.9),
        glare=2 if harsh else int(rng.integers(0, 3)),
        k1=k1,
        noise=rng.uniform(1.0, 5.0),
        blur=rng.uniform(0.0, 1.2),
        quality=int(rng.integers(55, 96)),
    )


@dataclass(frozen=True)
class Hand:
    """A hand in front of the plane: its palm centre (u, v, metres), angle, size and tone,
    and the block it carries (a block number, 0 for none)."""

    u: float
    v: float
    angle: float
    size: float
    tone: tuple[int, int, int]
    carries: int = 0


@dataclass
class Painter:
    """Draws frames of one cell for one world."""

    world: World
    cell: CellFile
    size: tuple[int, int] = (1280, 720)
    _texture_scale: float = field(init=False, default=0.0)
    _base: Any = field(init=False, default=None)

    def __post_init__(self) -> None:
        layout, camera = self.cell.layout, self.cell.camera
        self.palette, _ = shades(self.world, camera, self.cell.source)
        self.colour = {s.name: s for s in self.palette}
        places = layout["places"]
        origin, axis = camera_plane(list(places.values()) + list(camera["markers"].values()))
        self.place_uv = [
            (plane_offset(origin, axis, places[p])[0], places[p][2]) for p in self.world.places
        ]
        self.marker_uv = {
            i: (plane_offset(origin, axis, xyz)[0], xyz[2]) for i, xyz in camera["markers"].items()
        }
        self.w, self.h, self.s = (
            layout["block_width"],
            layout["block_height"],
            camera["marker_size"],
        )
        self.depth = self.w  # a block's footprint is square
        self.table = min(z for _, z in self.place_uv)
        us = [u for u, _ in self.place_uv] + [u for u, _ in self.marker_uv.values()]
        vs = [v for _, v in self.place_uv] + [v for _, v in self.marker_uv.values()]
        top = max(max(v for _, v in self.place_uv) + (self.world.n + 1) * self.h, max(vs) + self.s)
        pad = 1.5 * max(self.w, self.s)
        self.u0, self.u1, self.v0, self.v1 = (
            min(us) - pad,
            max(us) + pad,
            min(vs) - 3 * self.s,
            top + pad,
        )
        # about 1.5 texture pixels a frame pixel where the region fills the frame
        self._texture_scale = 1.5 * min(
            self.size[0] / (self.u1 - self.u0), self.size[1] / (self.v1 - self.v0)
        )

    # ------------------------------------------------------------ the plane's texture
    def _px(self, u: float, v: float) -> tuple[int, int]:
        k = self._texture_scale
        return int(round((u - self.u0) * k)), int(round((self.v1 - v) * k))

    def _paper(self) -> Any:
        """The markers' plane (BGR reflectance x 255): the backdrop, the table's edge below
        it, the markers on white paper."""
        import numpy as np

        cv2 = load()
        k = self._texture_scale
        width, height = int((self.u1 - self.u0) * k), int((self.v1 - self.v0) * k)
        paper = np.array(BACKDROP_RGB[::-1], dtype=np.float32)
        image = np.empty((height, width, 3), dtype=np.float32)
        image[:] = paper
        _, y = self._px(0.0, self.table)
        image[y:] = np.array(TABLE_BGR, dtype=np.float32) * np.float32(0.7)  # its front edge
        dictionary = cv2.aruco.getPredefinedDictionary(
            getattr(cv2.aruco, self.cell.camera["dictionary"])
        )
        side = max(8, int(round(self.s * k)))
        for i, (u, v) in self.marker_uv.items():
            quiet = int(round(side * 0.25))
            x0, y0 = self._px(u - self.s / 2, v + self.s / 2)
            image[y0 - quiet : y0 + side + quiet, x0 - quiet : x0 + side + quiet] = paper
            marker = cv2.aruco.generateImageMarker(dictionary, i, side)
            image[y0 : y0 + side, x0 : x0 + side] = np.where(
                marker[..., None] > 127, paper, np.float32(25.0)
            )
        return image

    def _block_colour(self, block: int, rng: Any) -> Any:
        import numpy as np

        shade = self.colour[self.world.colours[block - 1] or ""]
        rgb = shade.typical
        varied = np.array(rgb[::-1], dtype=np.float32) * rng.uniform(0.94, 1.06, 3)
        return np.clip(varied, 0, 255).astype(np.float32)

    # ------------------------------------------------------------ the camera
    def projection(self, view: View) -> Any:
        """The 3 x 4 matrix taking plane points (u, v, w, 1) to (ideal) pixels."""
        import numpy as np

        width, height = self.size
        span_u, span_v = self.u1 - self.u0, self.v1 - self.v0
        centre = np.array(
            [
                (self.u0 + self.u1) / 2 + view.aim[0] * span_u,
                (self.v0 + self.v1) / 2 + view.aim[1] * span_v,
                0.0,
            ]
        )
        direction = np.array(
            [
                math.sin(view.yaw) * math.cos(view.pitch),
                math.sin(view.pitch),
                math.cos(view.yaw) * math.cos(view.pitch),
            ]
        )
        eye = centre + view.distance * direction
        forward = (centre - eye) / np.linalg.norm(centre - eye)
        right = np.cross(forward, [0.0, 1.0, 0.0])
        right /= np.linalg.norm(right)
        down = np.cross(forward, right)
        c, s = math.cos(view.roll), math.sin(view.roll)
        right, down = c * right + s * down, -s * right + c * down
        rotation = np.vstack([right, down, forward])
        focal = self.focal(view)
        camera = np.array([[focal, 0, width / 2], [0, focal, height / 2], [0, 0, 1]])
        return camera @ np.column_stack([rotation, -rotation @ eye])

    def homography(self, view: View) -> Any:
        """Plane (u, v) -> ideal pixel for this view (the markers' plane, w = 0)."""
        return plane_homography(self.projection(view), 0.0)

    def eye(self, view: View) -> Any:
        """The camera's centre in plane coordinates (u, v, w)."""
        import numpy as np

        p = self.projection(view)
        return -np.linalg.solve(p[:, :3], p[:, 3])

    def focal(self, view: View) -> float:
        """The view's focal length (px): the region fills `fill` of the frame."""
        width, height = self.size
        span = min(width / (self.u1 - self.u0), height / (self.v1 - self.v0))
        return float(view.fill * view.distance * span)

    def lens(self, view: View) -> Lens | None:
        """The calibration of the view's lens, as [camera.distortion] would give it (None for
        a lens that does not bend)."""
        if not view.k1:
            return None
        width, height = self.size
        focal = self.focal(view)
        return Lens(
            (float(width), float(height)),
            (focal, focal),
            (width / 2, height / 2),
            (view.k1, 0.0, 0.0, 0.0, 0.0),
        )

    # ------------------------------------------------------------ the frame
    def render(self, state: State, view: View, rng: Any, hand: Hand | None = None) -> Any:
        """A BGR uint8 frame of `state` (JPEG-compressed and decoded, as a camera would give)."""
        import numpy as np

        cv2 = load()
        width, height = self.size
        k = self._texture_scale
        from_texture = np.array([[1 / k, 0, self.u0], [0, -1 / k, self.v1], [0, 0, 1]])
        p = self.projection(view)
        room = rng.uniform(40, 110, 3).astype(np.float32)
        if self._base is None:
            self._base = self._paper()
        paper = rng.uniform(0.93, 1.0)  # this sheet's white
        frame = cv2.warpPerspective(
            self._base,
            plane_homography(p, 0.0) @ from_texture,
            (width, height),
            flags=cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=tuple(float(c) / paper for c in room),
        )
        frame *= np.float32(paper)
        self._table(frame, p, view, paper * BACKDROP_RGB[0] / 255.0)
        glare = np.zeros((height, width), dtype=np.float32)
        self._blocks(frame, glare, p, view, state, rng, hand.carries if hand else 0)
        if hand is not None:
            self._hand(frame, plane_homography(p, self.depth), hand, rng)
        frame *= self._light(view)[..., None] * np.array(view.tint, dtype=np.float32)
        if view.glare:
            frame += glare[..., None] * np.float32(255.0)
        if view.k1:
            frame = self._bend(frame, view)
        if view.blur > 0.05:
            frame = cv2.GaussianBlur(frame, (0, 0), view.blur * width / 1280)
        frame += rng.standard_normal(frame.shape, dtype=np.float32) * np.float32(view.noise)
        frame = np.clip(frame, 0, 255).astype(np.uint8)
        ok, data = cv2.imencode(".jpg", frame, [cv2.IMWRITE_JPEG_QUALITY, view.quality])
        return cv2.imdecode(data, cv2.IMREAD_COLOR)

    def _light(self, view: View) -> Any:
        """The light over the frame: `peak` at its brightest corner, falling linearly across
        the frame the way `direction` points to (1 - g) / (1 + g) of it at the other."""
        import numpy as np

        width, height = self.size
        c, s = math.cos(view.direction), math.sin(view.direction)
        reach = width / 2 * abs(c) + height / 2 * abs(s)
        xs = (np.arange(width, dtype=np.float32) - width / 2) * np.float32(c / reach)
        ys = (np.arange(height, dtype=np.float32) - height / 2) * np.float32(s / reach)
        along = ys[:, None] + xs[None, :]
        return np.float32(view.peak / (1 + view.gradient)) * (1 + np.float32(view.gradient) * along)

    def _project(self, p: Any, points: list[tuple[float, float, float]]) -> Any:
        """Plane points (u, v, w) -> pixel coordinates (N, 2), as cv2's polygon points."""
        import numpy as np

        homogeneous = np.column_stack([np.array(points, dtype=np.float64), np.ones(len(points))])
        image = homogeneous @ p.T
        return image[:, :2] / image[:, 2:3]

    def _fill(self, frame: Any, p: Any, points: list[tuple[float, float, float]], bgr: Any) -> Any:
        """One flat polygon; its pixel corners (sub-pixel: 4 bits of fraction)."""
        import numpy as np

        cv2 = load()
        corners = np.round(self._project(p, points) * 16).astype(np.int32)
        cv2.fillConvexPoly(frame, corners, tuple(float(c) for c in bgr), cv2.LINE_8, 4)
        return corners

    def _table(self, frame: Any, p: Any, view: View, paper: float) -> None:
        """The table top, from the backdrop's foot to in front of the towers (over the paper
        where it stands in front of it: the markers stand on the table)."""
        import numpy as np

        cv2 = load()
        eye = self.eye(view)
        back = -self.depth / 2 - BACKDROP_GAP
        near = min(0.4, 0.5 * float(eye[2]))
        t = self.table
        mask = np.zeros(frame.shape[:2], dtype=np.uint8)
        corners = [(self.u0, t, back), (self.u1, t, back), (self.u1, t, near), (self.u0, t, near)]
        pixels = np.round(self._project(p, corners) * 16).astype(np.int32)
        cv2.fillConvexPoly(mask, pixels, 1, cv2.LINE_8, 4)
        for u, v in self.marker_uv.values():  # the paper stands in front of the table's back
            r = 0.75 * self.s
            low = max(v - r, t)
            if v + r > low:
                paper_corners = [(u - r, low, 0.0), (u + r, low, 0.0), (u + r, v + r, 0.0)]
                paper_corners.append((u - r, v + r, 0.0))
                pixels = np.round(self._project(p, paper_corners) * 16).astype(np.int32)
                cv2.fillConvexPoly(mask, pixels, 0, cv2.LINE_8, 4)
        frame[mask > 0] = np.array(TABLE_BGR, dtype=np.float32) * np.float32(paper)

    def _blocks(
        self,
        frame: Any,
        glare: Any,
        p: Any,
        view: View,
        state: State,
        rng: Any,
        hidden: int,
    ) -> None:
        """Each block a box: its faces the camera sees, drawn far to near; glare spots on
        `view.glare` front faces (into `glare`, light added after the scene's light)."""
        import numpy as np

        cv2 = load()
        eye = self.eye(view)
        half, d = self.w / 2, self.depth / 2
        boxes = []
        for place, tower in enumerate(self.world.towers(state)):
            u, z = self.place_uv[place]
            shown = []
            for name in tower:
                block = self.world.index(name) + 1
                if block == hidden:
                    break  # what stood on it went with it: never drawn floating
                shown.append(block)
            for level, block in enumerate(shown):
                bottom = z + level * self.h
                boxes.append((u, bottom, block, level == len(shown) - 1))
        boxes.sort(key=lambda b: -math.dist(eye, (b[0], b[1] + self.h / 2, 0.0)))
        fronts = []
        for u, bottom, block, on_top in boxes:
            bgr = self._block_colour(block, rng)
            top = bottom + self.h
            if eye[0] > u + half:
                side = [(u + half, bottom, d), (u + half, bottom, -d), (u + half, top, -d)]
                self._fill(frame, p, side + [(u + half, top, d)], bgr * np.float32(view.side))
            elif eye[0] < u - half:
                side = [(u - half, bottom, d), (u - half, bottom, -d), (u - half, top, -d)]
                self._fill(frame, p, side + [(u - half, top, d)], bgr * np.float32(view.side))
            if on_top and eye[1] > top:
                lid = [(u - half, top, d), (u + half, top, d), (u + half, top, -d)]
                self._fill(frame, p, lid + [(u - half, top, -d)], bgr * np.float32(view.top))
            face = [(u - half, bottom, d), (u + half, bottom, d), (u + half, top, d)]
            corners = self._fill(frame, p, face + [(u - half, top, d)], bgr)
            scale = float(np.linalg.norm(corners[0] - corners[3])) / 16
            edge = max(1, int(round(0.04 * scale)))
            cv2.polylines(
                frame, [corners], True, tuple(float(c) * 0.75 for c in bgr), edge, cv2.LINE_8, 4
            )
            fronts.append((u, bottom, corners, scale))
        for k in rng.permutation(len(fronts))[: view.glare]:
            u, bottom, corners, scale = fronts[int(k)]
            self._glare(glare, p, rng, u, bottom, corners, scale)

    def _glare(
        self, glare: Any, p: Any, rng: Any, u: float, bottom: float, corners: Any, scale: float
    ) -> None:
        """A lamp's highlight on one front face: a spot within the face that clips."""
        import numpy as np

        cv2 = load()
        centre = self._project(
            p,
            [
                (
                    u + rng.uniform(-0.3, 0.3) * self.w,
                    bottom + rng.uniform(0.2, 0.8) * self.h,
                    self.depth / 2,
                )
            ],
        )[0]
        sigma = rng.uniform(0.05, 0.12) * scale
        strength = rng.uniform(0.6, 1.6)
        height, width = glare.shape
        r = int(3 * sigma) + 1
        x0, y0 = max(0, int(centre[0]) - r), max(0, int(centre[1]) - r)
        x1, y1 = min(width, int(centre[0]) + r + 1), min(height, int(centre[1]) + r + 1)
        if x1 <= x0 or y1 <= y0:
            return
        ys, xs = np.mgrid[y0:y1, x0:x1].astype(np.float32)
        # a lamp's image: a bright core with a steep edge (a Gaussian's tails would wash the
        # whole face out, which a lamp's reflection does not)
        r2 = ((xs - centre[0]) ** 2 + (ys - centre[1]) ** 2) / (2 * sigma * sigma)
        spot = np.exp(-r2 * r2)
        face = np.zeros(glare.shape, dtype=np.uint8)
        cv2.fillConvexPoly(face, corners, 1, cv2.LINE_8, 4)
        glare[y0:y1, x0:x1] += np.float32(strength) * spot * face[y0:y1, x0:x1]

    def _bend(self, frame: Any, view: View) -> Any:
        """The frame as the view's lens bends it: each pixel takes the ideal image's colour
        at its undistorted position (found on a coarse grid: the map is smooth)."""
        import numpy as np

        cv2 = load()
        lens = self.lens(view)
        assert lens is not None
        width, height = self.size
        step = 16
        gx = np.arange(0, width + step, step, dtype=np.float64)
        gy = np.arange(0, height + step, step, dtype=np.float64)
        xs, ys = np.meshgrid(gx, gy)
        ideal = lens.undistort(np.column_stack([xs.ravel(), ys.ravel()])).reshape(*xs.shape, 2)
        fine = cv2.resize(
            ideal.astype(np.float32),
            (int(gx[-1]) + 1, int(gy[-1]) + 1),
            interpolation=cv2.INTER_LINEAR,
        )[:height, :width]
        return cv2.remap(
            frame,
            np.ascontiguousarray(fine[..., 0]),
            np.ascontiguousarray(fine[..., 1]),
            cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_REPLICATE,
        )

    def _hand(self, frame: Any, plane: Any, hand: Hand, rng: Any) -> None:
        """Palm, four fingers, a thumb and the forearm up to the frame's top, just in front
        of the blocks (drawn in that plane: the hand is near it), shaded; the carried block
        under the fingers."""
        import numpy as np

        cv2 = load()

        def poly(points: list[tuple[float, float]]) -> Any:
            c, s = math.cos(hand.angle), math.sin(hand.angle)
            placed = [(hand.u + c * x - s * y, hand.v + s * x + c * y) for x, y in points]
            image = cv2.perspectiveTransform(
                np.array(placed, dtype=np.float64).reshape(-1, 1, 2), plane
            )
            return np.round(image.reshape(-1, 2)).astype(np.int32)

        r = hand.size
        if hand.carries:
            shade = self.colour[self.world.colours[hand.carries - 1] or ""]
            rgb = shade.typical
            block = [
                (-self.w / 2, -r * 0.9 - self.h),
                (self.w / 2, -r * 0.9 - self.h),
                (self.w / 2, -r * 0.9),
                (-self.w / 2, -r * 0.9),
            ]
            cv2.fillPoly(frame, [poly(block)], tuple(float(c) for c in rgb[::-1]))
        tone = np.array(hand.tone[::-1], dtype=np.float32)
        parts = [
            [(r * math.cos(a), r * 0.8 * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 24)]
        ]
        for offset in (-0.6, -0.2, 0.2, 0.6):
            parts.append(
                [
                    (offset * r - 0.12 * r, -0.5 * r),
                    (offset * r + 0.12 * r, -0.5 * r),
                    (offset * r + 0.1 * r, -1.6 * r),
                    (offset * r - 0.1 * r, -1.6 * r),
                ]
            )
        parts.append([(0.8 * r, 0.1 * r), (1.0 * r, 0.0), (1.6 * r, -0.7 * r), (1.4 * r, -0.8 * r)])
        parts.append(
            [(-0.55 * r, 0.3 * r), (0.55 * r, 0.3 * r), (0.7 * r, 8 * r), (-0.7 * r, 8 * r)]
        )
        for part in parts:
            shade = tone * rng.uniform(0.8, 1.1)
            cv2.fillPoly(frame, [poly(part)], tuple(float(c) for c in shade))


def random_state(world: World, rng: Any) -> State:
    """A uniformly shuffled order of blocks dealt into random towers (every place may be used)."""
    order = [int(b) for b in rng.permutation(world.n) + 1]
    entries = [0] * (world.n + world.m)
    tops = list(range(world.n, world.n + world.m))  # location each tower's top is
    for block in order:
        p = int(rng.integers(world.m))
        entries[tops[p]] = block
        tops[p] = block - 1
    return world.encode(entries)


@dataclass(frozen=True)
class Shot:
    """One frame of a sequence: the image, the true state (None while a block is in the
    hand), and whether a hand is in the frame."""

    image: Any
    state: State | None
    hand: bool


def sequence(
    painter: Painter, states: list[State], rng: Any, idle: tuple[int, int] = (6, 14)
) -> Iterator[Shot]:
    """A run filmed: between each state and the next (one MOVE apart), a hand comes down to the
    moved block, lifts it (the block leaves its tower), carries it over the towers to its new
    place, lets go and leaves; `idle` frames (a range) of the still cell between moves."""
    world = painter.world
    view = random_view(rng)
    tone = SKIN[int(rng.integers(len(SKIN)))]
    size = painter.w * rng.uniform(0.9, 1.3)

    def top_of(state: State, location: int) -> tuple[float, float]:
        """Where a block standing on `location` would be: (u, v of its centre)."""
        supports = world.supports(state)
        level, x = 0, location
        while world.is_block(x):
            level, x = level + 1, supports[x + 1]
        u, z = painter.place_uv[x - world.n]
        return u, z + (level + 0.5) * painter.h

    def still(state: State) -> Iterator[Shot]:
        for _ in range(int(rng.integers(idle[0], idle[1] + 1))):
            yield Shot(painter.render(state, view, rng), state, False)

    yield from still(states[0])
    for before, after in itertools.pairwise(states):
        moved = next(
            b
            for b in range(1, world.n + 1)
            if world.supports(before)[b] != world.supports(after)[b]
        )
        source = top_of(before, world.supports(before)[moved])
        target = top_of(after, world.supports(after)[moved])
        above = (source[0], painter.v1)
        # (from, to, the block in the hand, frames, the state the towers show, the truth)
        path = [
            (above, source, 0, int(rng.integers(4, 8)), before, before),
            (source, source, moved, 2, after, None),
            (source, target, moved, int(rng.integers(4, 9)), after, None),
            (target, target, 0, 2, after, after),
            (
                target,
                (target[0] + rng.uniform(-0.1, 0.1), painter.v1),
                0,
                int(rng.integers(4, 8)),
                after,
                after,
            ),
        ]
        for start, end, carries, frames, shown, truth in path:
            for f in range(frames):
                t = (f + 1) / frames
                u = start[0] + (end[0] - start[0]) * t
                v = start[1] + (end[1] - start[1]) * t + size * 1.4
                hand = Hand(u, v, rng.uniform(-0.2, 0.2), size, tone, carries)
                yield Shot(painter.render(shown, view, rng, hand), truth, True)
        yield from still(after)
