"""The camera in 3D from the markers' plane: where a point off that plane appears.

Plane coordinates are (u, v, w): u along the plane, v the height, w the distance off the
plane towards the camera. The homography H of the plane (w = 0) to ideal pixels is
K [a b t] up to scale, with a = s r1, b = s r2 the plane's axes in the camera's frame, s the
scale and K the intrinsics. The plane's normal in the camera's frame, at the same scale, is
n = a x b / s (s = sqrt(|a| |b|)), so the point (u, v, w) appears at K (u a + v b + w n + t):
the 3 x 4 matrix [h1 h2 K n h3] projects any point of the cell, such as the blocks' front
faces (w = depth / 2) and their top faces.

K is the lens's when it is calibrated. Otherwise the principal point is taken as the
frame's centre, pixels as square, and the focal length follows from H alone: r1 and r2 are
orthogonal and of one length, two equations linear in 1 / f^2 (Zhang's calibration from one
view), solved together by least squares. A camera square-on to the plane leaves f
undetermined (both equations vanish); then the offset a focal length moves a point by is
(nearly) a scaling about the centre by w / distance, small at any f, and FALLBACK_FOCAL
stands in.
"""

from __future__ import annotations

from typing import Any

FALLBACK_FOCAL = 1.0  # x the frame's width: the focal length when H cannot fix it
FOCAL_RANGE = (0.25, 6.0)  # x the frame's width: the focal lengths believed from H
SQUARE_ON = 3e-3  # the equations' size (about tan^2 of the tilt) below which H is square-on


def focal_length(h: Any, centre: tuple[float, float], width: float) -> float:
    """The focal length (px) that makes H a rotation's first two columns; FALLBACK_FOCAL x
    width when the view is too square-on to say or the answer is implausible."""
    import numpy as np

    shift = np.array([[1, 0, -centre[0]], [0, 1, -centre[1]], [0, 0, 1]], dtype=np.float64)
    g = shift @ h
    g = g / np.linalg.norm(g[:, :2])
    (a1, a2), (b1, b2), (c1, c2) = g[0, :2], g[1, :2], g[2, :2]
    # x = 1 / f^2:  (a1 a2 + b1 b2) x + c1 c2 = 0  (orthogonal)  and
    #               (a1^2 + b1^2 - a2^2 - b2^2) x + c1^2 - c2^2 = 0  (of one length)
    p = np.array([a1 * a2 + b1 * b2, a1 * a1 + b1 * b1 - a2 * a2 - b2 * b2])
    q = np.array([c1 * c2, c1 * c1 - c2 * c2])
    scale = float(p @ p)
    if scale <= 0 or float(np.abs(q).max()) * width * width < SQUARE_ON * float(np.sqrt(scale)):
        return FALLBACK_FOCAL * width
    x = -float(p @ q) / scale
    if x <= 0:
        return FALLBACK_FOCAL * width
    f = 1 / np.sqrt(x)
    low, high = FOCAL_RANGE
    return float(f) if low * width <= f <= high * width else FALLBACK_FOCAL * width


def intrinsics(focal: float, centre: tuple[float, float]) -> Any:
    import numpy as np

    return np.array([[focal, 0, centre[0]], [0, focal, centre[1]], [0, 0, 1]], dtype=np.float64)


def projection(h: Any, k: Any) -> Any:
    """The 3 x 4 matrix taking (u, v, w, 1) to ideal pixels, w > 0 on the camera's side."""
    import numpy as np

    kinv = np.linalg.inv(k)
    a, b, t = kinv @ h[:, 0], kinv @ h[:, 1], kinv @ h[:, 2]
    if t[2] < 0:  # H is known up to sign: take the one with the plane in front of the camera
        h, a, b, t = -h, -a, -b, -t
    s = float(np.sqrt(np.linalg.norm(a) * np.linalg.norm(b)))
    n = np.cross(a, b) / s
    if float(n @ t) > 0:  # the camera, at -R^T t, on the normal's positive side
        n = -n
    return np.column_stack([h[:, 0], h[:, 1], k @ n, h[:, 2]])


def plane_homography(p: Any, w: float) -> Any:
    """The homography (u, v, 1) -> ideal pixels of the plane at distance w off the markers'."""
    import numpy as np

    return np.column_stack([p[:, 0], p[:, 1], p[:, 3] + w * p[:, 2]])
