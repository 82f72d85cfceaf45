// UR3e forward and closed-form inverse kinematics: the same numbers and the same algorithm as
// blockworld/cell/robots/kinematics.py (a test compares them). Standard DH, joint i's transform
// Rz(theta) Tz(d) Tx(a) Rx(alpha); base frame z up; the cup's tip TOOL m along the flange's z.
export const D = [0.15185, 0.0, 0.0, 0.13105, 0.08535, 0.0921];
export const A = [0.0, -0.24355, -0.2132, 0.0, 0.0, 0.0];
export const ALPHA = [Math.PI / 2, 0.0, 0.0, Math.PI / 2, -Math.PI / 2, 0.0];
export const TOOL = 0.06;
export const REST = [3.1416, -1.9, 1.9, -1.5708, -1.5708, 0.0];

export function joint(i, theta) {
  const ct = Math.cos(theta), st = Math.sin(theta), ca = Math.cos(ALPHA[i]), sa = Math.sin(ALPHA[i]);
  return [[ct, -st * ca, st * sa, A[i] * ct],
          [st, ct * ca, -ct * sa, A[i] * st],
          [0, sa, ca, D[i]],
          [0, 0, 0, 1]];
}

export function mul(p, q) {
  const r = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]];
  for (let i = 0; i < 4; i++)
    for (let j = 0; j < 4; j++)
      r[i][j] = p[i][0] * q[0][j] + p[i][1] * q[1][j] + p[i][2] * q[2][j] + p[i][3] * q[3][j];
  return r;
}

// The inverse of a rigid transform (rotation and translation): R^T, -R^T p.
export function rigidInverse(t) {
  const r = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 1]];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) r[i][j] = t[j][i];
    r[i][3] = -(t[0][i] * t[0][3] + t[1][i] * t[1][3] + t[2][i] * t[2][3]);
  }
  return r;
}

function toolOffset() {
  return [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, TOOL], [0, 0, 0, 1]];
}

// The base-frame pose of frames 1..6 (6 = the flange).
export function frames(q) {
  const poses = [];
  let pose = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  for (let i = 0; i < 6; i++) {
    pose = mul(pose, joint(i, q[i]));
    poses.push(pose);
  }
  return poses;
}

export function forward(q) {
  return mul(frames(q)[5], toolOffset());
}

export function tipPosition(q) {
  const t = forward(q);
  return [t[0][3], t[1][3], t[2][3]];
}

// A rotation vector (rad) as a 3x3 matrix (Rodrigues).
export function rotation(v) {
  const angle = Math.hypot(v[0], v[1], v[2]);
  if (angle < 1e-12) return [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  const k = v.map((x) => x / angle), s = Math.sin(angle), c = 1 - Math.cos(angle);
  const K = [[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]];
  const r = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (let i = 0; i < 3; i++)
    for (let j = 0; j < 3; j++) {
      let kk = 0;
      for (let m = 0; m < 3; m++) kk += K[i][m] * K[m][j];
      r[i][j] += s * K[i][j] + c * kk;
    }
  return r;
}

const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));

// Every joint solution (wrapped to [-pi, pi]) putting the tool tip at the 4x4 pose `tip`.
export function solutions(tip) {
  const flange = mul(tip, rigidInverse(toolOffset()));
  const [d1, , , d4, , d6] = D, a2 = A[1], a3 = A[2];
  const p6 = [flange[0][3], flange[1][3], flange[2][3]];
  const z6 = [flange[0][2], flange[1][2], flange[2][2]];
  const p5 = [p6[0] - d6 * z6[0], p6[1] - d6 * z6[1], p6[2] - d6 * z6[2]];
  const radius = Math.hypot(p5[0], p5[1]);
  if (radius < Math.abs(d4)) return [];
  const found = [];
  const phi = Math.atan2(p5[1], p5[0]), spread = Math.acos(d4 / radius);
  const inverse = rigidInverse(flange);
  for (const t1 of [phi + spread + Math.PI / 2, phi - spread + Math.PI / 2]) {
    const s1 = Math.sin(t1), c1 = Math.cos(t1);
    const c5 = (p6[0] * s1 - p6[1] * c1 - d4) / d6;
    if (Math.abs(c5) > 1) continue;
    for (const t5 of [Math.acos(c5), -Math.acos(c5)]) {
      const s5 = Math.sin(t5);
      const t6 = Math.abs(s5) < 1e-9 ? 0.0 :
        Math.atan2((-inverse[1][0] * s1 + inverse[1][1] * c1) / s5,
                   (inverse[0][0] * s1 - inverse[0][1] * c1) / s5);
      const t14 = mul(mul(mul(rigidInverse(joint(0, t1)), flange), rigidInverse(joint(5, t6))),
                      rigidInverse(joint(4, t5)));
      const x = t14[0][3], y = t14[1][3];
      const c3 = (x * x + y * y - a2 * a2 - a3 * a3) / (2 * a2 * a3);
      if (Math.abs(c3) > 1) continue;
      for (const t3 of [Math.acos(c3), -Math.acos(c3)]) {
        const t2 = Math.atan2(y, x) - Math.atan2(a3 * Math.sin(t3), a2 + a3 * Math.cos(t3));
        const t34 = mul(rigidInverse(mul(joint(1, t2), joint(2, t3))), t14);
        const t4 = Math.atan2(t34[1][0], t34[0][0]);
        found.push([t1, t2, t3, t4, t5, t6].map(wrap));
      }
    }
  }
  return found;
}

// The solution nearest `near` putting the tip at `position` with orientation `rotvec`; null
// when out of reach.
export function inverse(position, rotvec, near = REST) {
  return inverseRotation(position, rotation(rotvec), near);
}

// The same with the orientation as a 3x3 rotation matrix (a robot on a turned base).
export function inverseRotation(position, r, near = REST) {
  const tip = [[...r[0], position[0]], [...r[1], position[1]], [...r[2], position[2]], [0, 0, 0, 1]];
  let best = null, cost = Infinity;
  for (const q of solutions(tip)) {
    let c = 0;
    for (let i = 0; i < 6; i++) c += wrap(q[i] - near[i]) ** 2;
    if (c < cost) { best = q; cost = c; }
  }
  return best;
}
