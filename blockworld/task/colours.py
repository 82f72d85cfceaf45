"""Block colours for pictures (Fig. 3 trees, Gantt charts): the problem's `has-colour` name
where matplotlib knows it (green, cyan, red, pink, ...), a neutral grey otherwise.

Imports matplotlib lazily, and only its colour table.
"""

from __future__ import annotations

FALLBACK = "#d9d9d9"  # blocks without a colour, or with one matplotlib does not know


def fill(colour: str | None) -> str:
    """The colour to paint a block whose `has-colour` is `colour` (None or "" for none)."""
    from matplotlib.colors import is_color_like

    return colour if colour and is_color_like(colour) else FALLBACK


def ink(background: str) -> str:
    """Black or white, whichever reads better on `background` (by relative luminance)."""
    from matplotlib.colors import to_rgb

    red, green, blue = (
        c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in to_rgb(background)
    )
    luminance = 0.2126 * red + 0.7152 * green + 0.0722 * blue
    # the contrast ratios against white and black are equal at luminance 0.179
    return "black" if luminance > 0.179 else "white"
