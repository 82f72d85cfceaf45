"""The colours a camera tells blocks by: one shade per `has-colour` name, and the backdrop.

A shade is an RGB reflectance (0-255, the colour under white light relative to white paper)
compared by CIE Lab distance (Delta E), or an OpenCV HSV range (H 0-179, S and V 0-255; a low
hue above the high one wraps through red) that a colour is inside or not. Defaults cover the
common names; `[camera.colours]` overrides any name.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..errors import InputError
from ..task.world import World
from .opencv import load

# Painted-block colours as a camera sees them against white paper (reflectance x 255).
DEFAULTS: dict[str, tuple[int, int, int]] = {
    "green": (40, 165, 60),
    "cyan": (0, 185, 205),
    "red": (205, 30, 35),
    "pink": (240, 130, 180),
    "grey": (125, 125, 125),
    "gray": (125, 125, 125),
    "orange": (245, 125, 20),
    "yellow": (240, 205, 20),
    "blue": (30, 65, 185),
    "purple": (115, 45, 155),
    "white": (240, 240, 240),
    "black": (30, 30, 30),
}
BACKDROP_RGB = (255, 255, 255)  # the backdrop named "white": the paper itself
ALIKE = 12.0  # Delta E below which two shades cannot be told apart reliably
OUTSIDE = 100.0  # the distance of a colour outside an HSV range


@dataclass(frozen=True)
class Shade:
    name: str
    rgb: tuple[int, int, int] | None = None
    hsv: tuple[tuple[int, int, int], tuple[int, int, int]] | None = None

    @property
    def lab(self) -> tuple[float, float, float]:
        assert self.rgb is not None
        return to_lab(self.rgb)

    @property
    def typical(self) -> tuple[int, int, int]:
        """Its RGB: its own, or the middle of its HSV range (to paint or to scale it)."""
        if self.rgb is not None:
            return self.rgb
        import numpy as np

        cv2 = load()
        assert self.hsv is not None
        (h0, s0, v0), (h1, s1, v1) = self.hsv
        h = (h0 + h1) / 2 if h0 <= h1 else ((h0 + h1 + 180) / 2) % 180
        pixel = np.array([[[h, (s0 + s1) / 2, (v0 + v1) / 2]]], dtype=np.uint8)
        r, g, b = cv2.cvtColor(pixel, cv2.COLOR_HSV2RGB)[0, 0]
        return int(r), int(g), int(b)


def to_lab(rgb: tuple[int, int, int]) -> tuple[float, float, float]:
    import numpy as np

    cv2 = load()
    pixel = np.array([[rgb]], dtype=np.float32) / 255.0
    lab = cv2.cvtColor(pixel, cv2.COLOR_RGB2Lab)[0, 0]
    return float(lab[0]), float(lab[1]), float(lab[2])


def _shade(name: str, spec: Any) -> Shade:
    if "rgb" in spec:
        return Shade(name, rgb=tuple(spec["rgb"]))
    low, high = spec["hsv"]
    return Shade(name, hsv=(tuple(low), tuple(high)))


def shades(world: World, camera: dict[str, Any], source: str) -> tuple[list[Shade], Shade]:
    """(one shade per colour the problem's blocks have, in first-use order; the backdrop).
    InputError (the cell file's) when a block has no colour, a name has no shade, or two
    shades look alike."""
    found: list[Shade] = []
    for block, colour in zip(world.blocks, world.colours, strict=False):
        if not colour:
            raise InputError(
                f"camera: block '{block}' has no has-colour in the problem, and "
                "the camera tells blocks by colour",
                source,
            )
        if any(s.name == colour for s in found):
            continue
        if colour in camera["colours"]:
            found.append(_shade(colour, camera["colours"][colour]))
        elif colour in DEFAULTS:
            found.append(Shade(colour, rgb=DEFAULTS[colour]))
        else:
            raise InputError(
                f"camera.colours.{colour}: the problem's colour '{colour}' has no "
                "default shade: give it as [r, g, b] or {hsv = [[h, s, v], [h, s, v]]}",
                source,
            )
    spec = camera["backdrop"]
    if isinstance(spec, str):
        if spec not in DEFAULTS:
            raise InputError(
                f"camera.backdrop: no default shade for {spec!r}: give [r, g, b]", source
            )
        backdrop = Shade("backdrop", rgb=BACKDROP_RGB if spec == "white" else DEFAULTS[spec])
    else:
        backdrop = _shade("backdrop", spec)
    everything = found + [backdrop]
    for i, one in enumerate(everything):
        for other in everything[i + 1 :]:
            if one.rgb and other.rgb:
                distance = (
                    sum((a - b) ** 2 for a, b in zip(one.lab, other.lab, strict=False)) ** 0.5
                )
                if distance < ALIKE:
                    raise InputError(
                        f"camera.colours: '{one.name}' and '{other.name}' look alike "
                        f"(Delta E {distance:.0f} < {ALIKE:.0f}): the camera cannot "
                        "tell them apart",
                        source,
                    )
    return found, backdrop


def distances(lab: Any, hsv: Any, palette: list[Shade]) -> Any:
    """(N, C) float32: each pixel's distance to each shade (Delta E; 0 or OUTSIDE for an HSV
    range). `lab` and `hsv` are (N, 3) float32 in OpenCV's float units (L 0-100; H 0-360,
    S and V 0-1)."""
    import numpy as np

    result = np.empty((lab.shape[0], len(palette)), dtype=np.float32)
    for k, shade in enumerate(palette):
        if shade.rgb is not None:
            centre = np.array(shade.lab, dtype=np.float32)
            result[:, k] = np.sqrt(((lab - centre) ** 2).sum(axis=1))
        else:
            assert shade.hsv is not None
            (h0, s0, v0), (h1, s1, v1) = shade.hsv
            h = hsv[:, 0] / 2.0  # to OpenCV's 8-bit units: H 0-179
            s, v = hsv[:, 1] * 255.0, hsv[:, 2] * 255.0
            hue = (h >= h0) & (h <= h1) if h0 <= h1 else (h >= h0) | (h <= h1)
            inside = hue & (s >= s0) & (s <= s1) & (v >= v0) & (v <= v1)
            result[:, k] = np.where(inside, 0.0, OUTSIDE)
    return result
