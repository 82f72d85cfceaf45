"""UR3e kinematics from its published Denavit-Hartenberg parameters: forward (six joint angles
to the tool tip's pose) and closed-form inverse (a tool pose to the six angles).

The twin's page (`cell/pages/twin/kinematics.js`) holds the same numbers and the same algorithm
line for line; a test compares the two. Standard DH: joint i's transform is
Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i); the base frame is the robot's base frame of the
cell file's `[layout]` (z up), the flange is frame 6 and the suction cup's tip lies `TOOL`
metres further along the flange's z axis.

Inverse kinematics (after Hawkins, "Analytic inverse kinematics for the Universal Robots
UR-5/UR-10 arms", 2013): the wrist centre p5 = p6 - d6 z6 fixes theta1 (two shoulder
solutions), the flange's position across the shoulder plane fixes theta5 (two wrist
solutions), the flange's orientation theta6, and the planar three-link chain left in frame 1
theta2..theta4 (two elbow solutions). Of the up to eight solutions the one nearest `REST`
(the posture the twin starts in, elbow up, wrist down) is kept, so consecutive poses along a
straight move give neighbouring solutions and the arm never flips mid-move.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

Matrix = NDArray[np.float64]

D = (0.15185, 0.0, 0.0, 0.13105, 0.08535, 0.0921)  # m, UR3e d1..d6
A = (0.0, -0.24355, -0.2132, 0.0, 0.0, 0.0)  # m, UR3e a1..a6
ALPHA = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)
TOOL = 0.06  # m, flange to the suction cup's tip (the twin's cup)
REST = (3.1416, -1.9, 1.9, -1.5708, -1.5708, 0.0)  # rad: facing +x, elbow up, tool down


def joint(i: int, theta: float) -> Matrix:
    """The DH transform of joint i (0-based) at angle theta."""
    ct, st = math.cos(theta), math.sin(theta)
    ca, sa = math.cos(ALPHA[i]), math.sin(ALPHA[i])
    return np.array(
        [
            [ct, -st * ca, st * sa, A[i] * ct],
            [st, ct * ca, -ct * sa, A[i] * st],
            [0.0, sa, ca, D[i]],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


def frames(q: tuple[float, ...] | list[float]) -> list[Matrix]:
    """The base-frame pose of frames 1..6 (6 = the flange)."""
    poses, pose = [], np.eye(4)
    for i, theta in enumerate(q):
        pose = pose @ joint(i, theta)
        poses.append(pose)
    return poses


def tool_offset() -> Matrix:
    offset = np.eye(4)
    offset[2, 3] = TOOL
    return offset


def forward(q: tuple[float, ...] | list[float]) -> Matrix:
    """The tool tip's pose (4x4) in the base frame for joint angles q (rad)."""
    return frames(q)[-1] @ tool_offset()


def rotation(rotvec: list[float] | tuple[float, ...]) -> Matrix:
    """A rotation vector (URScript's pose orientation, rad) as a 3x3 matrix (Rodrigues)."""
    v = np.asarray(rotvec, dtype=float)
    angle = float(np.linalg.norm(v))
    if angle < 1e-12:
        return np.eye(3)
    k = v / angle
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    rotation: np.ndarray[tuple[Any, ...], np.dtype[np.float64]] = (
        np.eye(3) + math.sin(angle) * cross + (1 - math.cos(angle)) * cross @ cross
    )
    return rotation


def _wrap(angle: float) -> float:
    return math.atan2(math.sin(angle), math.cos(angle))


def solutions(tip: Matrix) -> list[tuple[float, ...]]:
    """Every joint solution (rad, wrapped to [-pi, pi]) that puts the tool tip at `tip`."""
    flange = tip @ np.linalg.inv(tool_offset())
    d1, _, _, d4, d5, d6 = D
    a2, a3 = A[1], A[2]
    p6, z6 = flange[:3, 3], flange[:3, 2]
    p5 = p6 - d6 * z6
    radius = math.hypot(p5[0], p5[1])
    if radius < abs(d4):
        return []  # the wrist centre inside the shoulder's cylinder
    found = []
    phi = math.atan2(p5[1], p5[0])
    spread = math.acos(d4 / radius)
    for t1 in (phi + spread + math.pi / 2, phi - spread + math.pi / 2):
        s1, c1 = math.sin(t1), math.cos(t1)
        c5 = (p6[0] * s1 - p6[1] * c1 - d4) / d6
        if abs(c5) > 1:
            continue
        for t5 in (math.acos(c5), -math.acos(c5)):
            s5 = math.sin(t5)
            inverse = np.linalg.inv(flange)  # rows of the flange's rotation: base axes in frame 6
            if abs(s5) < 1e-9:
                t6 = 0.0  # wrist singular: theta6 is free, keep 0
            else:
                t6 = math.atan2(
                    (-inverse[1, 0] * s1 + inverse[1, 1] * c1) / s5,
                    (inverse[0, 0] * s1 - inverse[0, 1] * c1) / s5,
                )
            t14 = (
                np.linalg.inv(joint(0, t1))
                @ flange
                @ np.linalg.inv(joint(5, t6))
                @ np.linalg.inv(joint(4, t5))
            )
            x, y = t14[0, 3], t14[1, 3]
            c3 = (x * x + y * y - a2 * a2 - a3 * a3) / (2 * a2 * a3)
            if abs(c3) > 1:
                continue
            for t3 in (math.acos(c3), -math.acos(c3)):
                t2 = math.atan2(y, x) - math.atan2(a3 * math.sin(t3), a2 + a3 * math.cos(t3))
                t34 = np.linalg.inv(joint(1, t2) @ joint(2, t3)) @ t14
                t4 = math.atan2(t34[1, 0], t34[0, 0])
                found.append(tuple(_wrap(t) for t in (t1, t2, t3, t4, t5, t6)))
    return found


def inverse(
    position: list[float] | tuple[float, ...],
    rotvec: list[float] | tuple[float, ...],
    near: tuple[float, ...] = REST,
) -> tuple[float, ...] | None:
    """Joint angles putting the tool tip at `position` with orientation `rotvec`: the solution
    nearest `near` (least summed squared angle difference); None when out of reach."""
    tip = np.eye(4)
    tip[:3, :3] = rotation(rotvec)
    tip[:3, 3] = position
    best, cost = None, math.inf
    for q in solutions(tip):
        c = sum(_wrap(a - b) ** 2 for a, b in zip(q, near, strict=False))
        if c < cost:
            best, cost = q, c
    return best


def tip_position(q: tuple[float, ...] | list[float]) -> list[float]:
    return [float(v) for v in forward(q)[:3, 3]]


def rotation_vector(matrix: Matrix) -> list[float]:
    """A 3x3 rotation matrix as a rotation vector (the inverse of `rotation`), exact at a half
    turn too (the tool pointing down is one): there the axis comes from the diagonal."""
    cosine = max(-1.0, min(1.0, (float(np.trace(matrix)) - 1.0) / 2.0))
    angle = math.acos(cosine)
    if angle < 1e-9:
        return [0.0, 0.0, 0.0]
    if math.pi - angle < 1e-6:
        axis = np.sqrt(np.maximum((np.diag(matrix) + 1.0) / 2.0, 0.0))
        first = int(np.argmax(axis))  # the largest component's sign is free: the others follow
        for i in range(3):
            if i != first and matrix[first, i] + matrix[i, first] < 0:
                axis[i] = -axis[i]
        return [float(angle * a) for a in axis / np.linalg.norm(axis)]
    skew = np.array(
        [matrix[2, 1] - matrix[1, 2], matrix[0, 2] - matrix[2, 0], matrix[1, 0] - matrix[0, 1]]
    )
    return [float(angle * s / (2.0 * math.sin(angle))) for s in skew]


def in_base_frame(layout: dict[str, Any], base: tuple[float, ...] | list[float]) -> dict[str, Any]:
    """The cell file's `[layout]` as a robot standing at `base` (x, y, z, yaw in the frame of
    `[layout.places]`) must be given it: every place's position and the tool's orientation in
    that robot's own base frame, where its poses are (a second arm on the table gets its
    places, not the first arm's)."""
    if not layout:
        return layout
    bx, by, bz, yaw = (float(v) for v in base)
    c, s = math.cos(yaw), math.sin(yaw)
    places = {
        name: [c * (x - bx) + s * (y - by), -s * (x - bx) + c * (y - by), z - bz]
        for name, (x, y, z) in layout["places"].items()
    }
    turn = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])  # Rz(-yaw)
    tool = rotation_vector(turn @ rotation(layout["tool_orientation"]))
    return {**layout, "places": places, "tool_orientation": [round(v, 6) for v in tool]}
