"""Frames of known truth: the cell drawn as the camera contract says, for tests and benchmarks.

The plane of the places is painted as a texture (white backdrop, the table below, the
markers on white paper, each block a rectangle of `block_width` x `block_height` in its
column with its shade varied a little), then seen from a random camera pose (a pinhole in
front of the plane: yaw, pitch, roll, distance and focal length drawn at random), lit by a
gradient with a tint, with Gaussian noise, blur and JPEG compression. A hand (palm, fingers
and forearm in a skin tone, shaded) may pass in front, carrying a block.

What is not modelled: the blocks' depth (their faces are drawn in the markers' plane),
shadows, a sleeve of a block's colour, lens distortion.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

from ..hrc.cellfile import CellFile, camera_plane, plane_offset
from ..task.world import State, World
from .opencv import load
from .palette import BACKDROP_RGB, Shade, shades

SKIN = [(224, 172, 140), (198, 134, 96), (160, 105, 75), (236, 192, 164), (120, 80, 58)]


@dataclass(frozen=True)
class View:
    """One camera and its light: drawn once per run, or once per still frame."""

    yaw: float  # radians, about the vertical
    pitch: float  # radians, the camera above (+) or below the plane's centre
    roll: float
    distance: float  # m from the plane's centre
    fill: float  # share of the image width the region takes
    shift: tuple[float, float]  # where the centre falls, as shares of the image
    light: tuple[float, float, float]  # base, x gradient, y gradient
    tint: tuple[float, float, float]  # per channel gain (B, G, R)
    noise: float  # sigma of the Gaussian noise (0-255 levels)
    blur: float  # sigma of the Gaussian blur (pixels at 1280 wide)
    quality: int  # JPEG quality


def random_view(rng: Any) -> View:
    return View(
        yaw=rng.uniform(-0.45, 0.45),
        pitch=rng.uniform(-0.15, 0.45),
        roll=rng.uniform(-0.08, 0.08),
        distance=rng.uniform(0.9, 1.6),
        fill=rng.uniform(0.7, 0.95),
        shift=(rng.uniform(-0.08, 0.08), rng.uniform(-0.06, 0.06)),
        light=(rng.uniform(0.72, 0.95), rng.uniform(-0.25, 0.25), rng.uniform(-0.2, 0.2)),
        tint=(rng.uniform(0.9, 1.05), rng.uniform(0.95, 1.03), rng.uniform(0.9, 1.05)),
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

    def texture(self, state: State, rng: Any, hidden: int = 0) -> Any:
        """The plane painted (BGR reflectance x 255): backdrop, table, markers, towers; the
        block `hidden` (a number) left out: it is in a hand."""
        import numpy as np

        load()  # MissingExtra here when OpenCV is not installed
        if self._base is None:
            self._base = self._paper()
        image = self._base * np.float32(rng.uniform(0.93, 1.0))
        for p, tower in enumerate(self.world.towers(state)):
            u, z = self.place_uv[p]
            level = 0
            for name in tower:
                block = self.world.index(name) + 1
                if block == hidden:
                    break  # what stood on it went with it: never drawn floating
                self._block(image, rng, block, u, z + level * self.h)
                level += 1
        return image

    def _paper(self) -> Any:
        """The still part of the texture: backdrop, table, markers on white paper."""
        import numpy as np

        cv2 = load()
        k = self._texture_scale
        width, height = int((self.u1 - self.u0) * k), int((self.v1 - self.v0) * k)
        paper = np.array(BACKDROP_RGB[::-1], dtype=np.float32)
        image = np.empty((height, width, 3), dtype=np.float32)
        image[:] = paper
        _, y = self._px(0.0, min(v for _, v in self.place_uv))
        image[y:] = np.array([95, 120, 140], dtype=np.float32)  # the table: wood, BGR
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

    def _block(self, image: Any, rng: Any, block: int, u: float, bottom: float) -> None:
        import numpy as np

        cv2 = load()
        shade = self.colour[self.world.colours[block - 1] or ""]
        rgb = shade.rgb if shade.rgb is not None else _hsv_centre(shade)
        bgr = np.array(rgb[::-1], dtype=np.float32) * rng.uniform(0.94, 1.06, 3).astype(np.float32)
        x0, y1 = self._px(u - self.w / 2, bottom)
        x1, y0 = self._px(u + self.w / 2, bottom + self.h)
        image[y0:y1, x0:x1] = np.clip(bgr, 0, 255)
        edge = max(1, int(round(0.04 * (y1 - y0))))
        cv2.rectangle(image, (x0, y0), (x1 - 1, y1 - 1), tuple(float(c) * 0.75 for c in bgr), edge)

    # ------------------------------------------------------------ the camera
    def homography(self, view: View) -> Any:
        """Plane (u, v) -> image pixel for this view."""
        import numpy as np

        width, height = self.size
        centre = np.array([(self.u0 + self.u1) / 2, (self.v0 + self.v1) / 2, 0.0])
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
        focal = (
            view.fill
            * view.distance
            * min(width / (self.u1 - self.u0), height / (self.v1 - self.v0))
        )
        camera = np.array(
            [
                [focal, 0, width * (0.5 + view.shift[0])],
                [0, focal, height * (0.5 + view.shift[1])],
                [0, 0, 1],
            ]
        )
        return camera @ np.column_stack([rotation[:, 0], rotation[:, 1], -rotation @ eye])

    def render(self, state: State, view: View, rng: Any, hand: Hand | None = None) -> Any:
        """A BGR uint8 frame of `state` (JPEG-compressed and decoded, as a camera would give)."""
        import numpy as np

        cv2 = load()
        width, height = self.size
        k = self._texture_scale
        from_texture = np.array([[1 / k, 0, self.u0], [0, -1 / k, self.v1], [0, 0, 1]])
        plane = self.homography(view)
        room = rng.uniform(40, 110, 3).astype(np.float32)
        texture = self.texture(state, rng, hand.carries if hand else 0)
        frame = cv2.warpPerspective(
            texture,
            plane @ from_texture,
            (width, height),
            flags=cv2.INTER_LINEAR,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=tuple(float(c) for c in room),
        )
        if hand is not None:
            self._hand(frame, plane, hand, rng)
        # the light: a plane over the image (drawn small, stretched: it is smooth)
        ys, xs = np.mgrid[0:9, 0:16].astype(np.float32)
        base, gx, gy = view.light
        light = base * (1 + gx * (xs / 15 - 0.5) * 2 + gy * (ys / 8 - 0.5) * 2)
        light = cv2.resize(light, (width, height), interpolation=cv2.INTER_LINEAR)
        frame *= light[..., None]
        frame *= np.array(view.tint, dtype=np.float32)
        if view.blur > 0.05:
            frame = cv2.GaussianBlur(frame, (0, 0), view.blur * width / 1280)
        frame += rng.standard_normal(frame.shape, dtype=np.float32) * np.float32(view.noise)
        frame = np.clip(frame, 0, 255).astype(np.uint8)
        ok, data = cv2.imencode(".jpg", frame, [cv2.IMWRITE_JPEG_QUALITY, view.quality])
        return cv2.imdecode(data, cv2.IMREAD_COLOR)

    def _hand(self, frame: Any, plane: Any, hand: Hand, rng: Any) -> None:
        """Palm, four fingers, a thumb and the forearm up to the frame's top, in front of
        the plane (drawn in its coordinates: the hand is near it), shaded; the carried block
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
            rgb = shade.rgb if shade.rgb is not None else _hsv_centre(shade)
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


def _hsv_centre(shade: Shade) -> tuple[int, int, int]:
    """An RGB colour in the middle of an HSV range (to paint a shade given as one)."""
    import numpy as np

    cv2 = load()
    assert shade.hsv is not None
    (h0, s0, v0), (h1, s1, v1) = shade.hsv
    h = (h0 + h1) / 2 if h0 <= h1 else ((h0 + h1 + 180) / 2) % 180
    pixel = np.array([[[h, (s0 + s1) / 2, (v0 + v1) / 2]]], dtype=np.uint8)
    r, g, b = cv2.cvtColor(pixel, cv2.COLOR_HSV2RGB)[0, 0]
    return int(r), int(g), int(b)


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
