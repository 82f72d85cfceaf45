"""Colours of pixels and of cells: a reflectance (a colour over the light where it falls)
against the problem's shades and the backdrop.

A pixel takes its nearest shade by a table of 64 levels a channel, made once per palette
(Delta E error about 1), or none when no shade is within FAR. A clipped channel (at the
sensor's top) says only that the reflectance is at least what it shows: against a shade,
such a channel counts as the shade's own value when that is higher (it could be), as its
value when lower (it cannot be). A cell's colour is its pixels' per-channel median, pixels
clipped in every channel (a glare spot: no hue) left out and a speck outvoted, a channel
clipped in most of them taken as clipped; its distance to each shade is the least over the
light's uncertainty where the paper clipped.
"""

from __future__ import annotations

import functools
from typing import Any

from .opencv import load
from .palette import OUTSIDE, Shade, distances

LEVELS = 64  # reflectance levels a channel in the pixel table
FAR = 25.0  # Delta E beyond which a pixel is no shade's
WHITE = 0.5  # the share of a strip's pixels clipped white that makes it a white backdrop
HUED = 0.25  # the least share of a cell's pixels with a hue for the others to be left out
FACES = tuple(k / 10 for k in range(6, 17))  # a face's light over the paper's: lit or shaded
BRIGHTER = (1.0, 1.1, 1.2, 1.3, 1.4, 1.5)  # the light over its fit, where the paper clipped


@functools.lru_cache(maxsize=8)
def table(shades: tuple[Shade, ...]) -> tuple[Any, Any]:
    """(nearest shade of each 6-bit BGR reflectance, whether it is farther than FAR)."""
    import numpy as np

    cv2 = load()
    centres = (
        np.indices((LEVELS, LEVELS, LEVELS)).reshape(3, -1).T.astype(np.float32) + 0.5
    ) / LEVELS
    bgr = centres.reshape(-1, 1, 3)
    lab = cv2.cvtColor(bgr, cv2.COLOR_BGR2Lab).reshape(-1, 3)
    hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV).reshape(-1, 3)
    d = distances(lab, hsv, list(shades))
    return d.argmin(axis=1).astype(np.uint8), d.min(axis=1) > FAR


@functools.lru_cache(maxsize=8)
def reflectances(shades: tuple[Shade, ...]) -> Any:
    """(S, 3) float32: each shade's BGR reflectance (0-1); an HSV range's middle colour."""
    import numpy as np

    return np.array([s.typical[::-1] for s in shades], dtype=np.float32) / 255


def censored(colours: Any, clipped: Any, shades: tuple[Shade, ...]) -> Any:
    """(N, S) Delta E of BGR reflectances (N, 3) to each shade, clipped channels (N, 3) at
    least what they show (an HSV range: the colour as shown, in it or not)."""
    import numpy as np

    cv2 = load()
    colours = np.asarray(colours, dtype=np.float32)
    clipped = np.asarray(clipped, dtype=bool)
    refl, centres = reflectances(shades), labs(shades)
    # each colour as each shade would allow it: (N, S, 3), converted in one call
    adjusted = np.where(
        clipped[:, None, :], np.maximum(colours[:, None, :], refl), colours[:, None]
    )
    lab = cv2.cvtColor(np.clip(adjusted, 0, 1).reshape(-1, 1, 3), cv2.COLOR_BGR2Lab)
    result: Any = np.sqrt(((lab.reshape(len(colours), len(shades), 3) - centres) ** 2).sum(axis=2))
    for k, shade in enumerate(shades):
        if shade.rgb is None:  # an HSV range: in it or not, as shown
            shown = np.clip(colours, 0, 1).reshape(-1, 1, 3)
            lab = cv2.cvtColor(shown, cv2.COLOR_BGR2Lab).reshape(-1, 3)
            hsv = cv2.cvtColor(shown, cv2.COLOR_BGR2HSV).reshape(-1, 3)
            result[:, k] = distances(lab, hsv, [shade])[:, 0]
    return result


@functools.lru_cache(maxsize=8)
def labs(shades: tuple[Shade, ...]) -> Any:
    """(S, 3) float32: each shade's CIE Lab (an HSV range's: unused, zeros)."""
    import numpy as np

    return np.array([s.lab if s.rgb is not None else (0, 0, 0) for s in shades], dtype=np.float32)


def pixels(refl: Any, clipped: Any, shades: tuple[Shade, ...]) -> tuple[Any, Any]:
    """(nearest shade, no shade within FAR) of each pixel of an (H, W, 3) reflectance image,
    its clipped channels (H, W, 3) taken as bounds."""
    import numpy as np

    label_of, far_of = table(shades)
    q = np.clip(refl * LEVELS, 0, LEVELS - 1).astype(np.int32)
    index = (q[..., 0] << 12) | (q[..., 1] << 6) | q[..., 2]
    label, far = label_of[index], far_of[index]
    some = clipped.any(axis=2)
    if some.any():
        # quantised as the table is, and each distinct (levels, clipped channels) once: a
        # clipped backdrop is thousands of pixels of a handful of values
        bits = clipped[some].astype(np.int32) @ np.array([1 << 18, 1 << 19, 1 << 20])
        distinct, back = np.unique(index[some] | bits, return_inverse=True)
        levels = np.column_stack([(distinct >> 12) & 63, (distinct >> 6) & 63, distinct & 63])
        flags = np.column_stack([(distinct >> k) & 1 for k in (18, 19, 20)]).astype(bool)
        d = censored((levels + 0.5) / LEVELS, flags, shades)
        label[some] = d.argmin(axis=1)[back]
        far[some] = (d.min(axis=1) > FAR)[back]
    return label, far


def cell(refl: Any, clipped: Any, shades: tuple[Shade, ...], uncertain: bool) -> Any:
    """(S,) a cell's distance to each shade, from its pixels' reflectances (N, 3) and
    clipped channels (N, 3); `uncertain`: the light there is a lower bound (the paper
    clipped), and the least distance over BRIGHTER lights counts."""
    import numpy as np

    coloured = ~clipped.all(axis=1)  # a pixel clipped in every channel has no hue
    if coloured.mean() >= HUED:
        refl, clipped = refl[coloured], clipped[coloured]
    if len(refl) == 0:
        return np.full(len(shades), OUTSIDE, dtype=np.float32)
    colour = np.median(refl, axis=0)
    bound = clipped.mean(axis=0) >= 0.5
    lights = BRIGHTER if uncertain else BRIGHTER[:1]
    colours = np.array([colour / k for k in lights], dtype=np.float32)
    d = censored(colours, np.broadcast_to(bound, colours.shape), shades)
    result: Any = d.min(axis=0)
    return result


def backdrop(refl: Any, clipped: Any, shades: tuple[Shade, ...], white: bool) -> bool:
    """Whether a strip's pixels show the backdrop (the last of `shades`, lit as the paper)
    rather than a face of a block, lit or shaded (a top face catches more light, a side
    face less): its median colour is nearer the backdrop than any colour at any light of
    FACES. Pixels clipped in every channel (a white backdrop in bright light, a glare spot:
    a small part of a face) have no hue: when they are half the strip or more, it is the
    backdrop if that is `white`."""
    import numpy as np

    coloured = ~clipped.all(axis=1)
    if len(refl) == 0 or coloured.mean() <= 1 - WHITE:
        return white
    refl, clipped = refl[coloured], clipped[coloured]
    colour = np.median(refl, axis=0)
    bound = clipped.mean(axis=0) >= 0.5
    colours = np.array([colour] + [colour / k for k in FACES], dtype=np.float32)
    d = censored(colours, np.broadcast_to(bound, colours.shape), shades)
    to_backdrop = float(d[0, -1])
    return to_backdrop <= FAR and to_backdrop < float(d[1:, :-1].min())
