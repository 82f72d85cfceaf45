// The twin's reading of the executive's state: towers from the S(x) vectors B and P, the move
// of a step, a robot's motion through a step (the `ur` driver's poses, in time), and a robot's
// base: the frame of the places to that robot's own frame and back.
// Pure functions of the state and the scene: a reload computes the same.

// B[k]: the block on top of block k+1 (0: free); P[p]: the block on place p+1 (0: free).
export function towers(B, P) {
  return P.map((bottom) => {
    const tower = [];
    for (let b = bottom; b; b = B[b - 1]) tower.push(b);
    return tower;
  });
}

// Where block b (1-based) stands: {place (0-based), level (blocks under it)}.
export function whereIs(B, P, b) {
  const all = towers(B, P);
  for (let p = 0; p < all.length; p++) {
    const level = all[p].indexOf(b);
    if (level >= 0) return { place: p, level };
  }
  return null;
}

// B, P after moving free block b onto `target`: {place: p} or {block: y}.
export function moved(B, P, b, target) {
  const nb = B.slice(), np = P.slice();
  const under = nb.indexOf(b);
  if (under >= 0) nb[under] = 0; else np[np.indexOf(b)] = 0;
  if (target.place !== undefined) np[target.place] = b; else nb[target.block - 1] = b;
  return { B: nb, P: np };
}

// A step's target as {place} or {block}, from the state's names.
export function targetOf(state, name) {
  const p = state.places.indexOf(name);
  if (p >= 0) return { place: p };
  return { block: state.blocks.findIndex((x) => x.name === name) + 1 };
}

export function blockNumber(state, name) {
  return state.blocks.findIndex((x) => x.name === name) + 1;
}

// What the twin shows: the state with each operator step the twin placed (not yet Done) applied
// (only an operator's step is ever placed).
export function shown(state) {
  let B = state.B, P = state.P;
  for (const s of state.steps) {
    if (s.status === "active" && s.placed) {
      ({ B, P } = moved(B, P, blockNumber(state, s.block), targetOf(state, s.to)));
    }
  }
  return { B, P };
}

// The tool tip's waypoints of a robot step (the `ur` driver's poses) and their times, in the
// frame of the places; `home` is where this robot's tool waits, in that frame too.
// The tool starts and ends at home; the phases are: to above the block, down, vacuum on, up,
// travel above the target, down, release, up, back home. Each move's natural time is its
// length over the layout's speed (approach speed near a block), the vacuum's its seconds;
// the whole is scaled to the step's planned seconds, the cell's timing.
export function robotPlan(state, scene, step, home = scene.robot.home) {
  const b = blockNumber(state, step.block);
  const from = whereIs(state.B, state.P, b);
  const target = targetOf(state, step.to);
  let dropPlace, dropLevel;
  if (target.place !== undefined) { dropPlace = target.place; dropLevel = 0; }
  else { const t = whereIs(state.B, state.P, target.block); dropPlace = t.place; dropLevel = t.level + 1; }
  const h = scene.block_height;
  const at = (p) => scene.places[p].position;
  const [px, py, pz] = at(from.place), [dx, dy, dz] = at(dropPlace);
  const pick = [px, py, pz + (from.level + 1) * h], drop = [dx, dy, dz + (dropLevel + 1) * h];
  const travel = Math.max(pick[2], drop[2]) + scene.approach_height;
  const abovePick = [px, py, travel], aboveDrop = [dx, dy, travel];
  const fast = scene.speed, slow = scene.approach_speed, vacuum = scene.suction_seconds;
  const legs = [
    ["above", home, abovePick, fast], ["down", abovePick, pick, slow], ["vacuum", pick, pick, 0],
    ["up", pick, abovePick, slow], ["travel", abovePick, aboveDrop, fast], ["down", aboveDrop, drop, slow],
    ["release", drop, drop, 0], ["up", drop, aboveDrop, slow], ["home", aboveDrop, home, fast],
  ];
  const natural = legs.map(([, a, z, v]) => (v ? Math.hypot(z[0] - a[0], z[1] - a[1], z[2] - a[2]) / v : vacuum));
  const total = natural.reduce((x, y) => x + y, 0) || 1;
  const seconds = step.planned_end - step.planned_start;
  let t = 0;
  const phases = legs.map(([name, a, z], k) => {
    const phase = { name, from: a, to: z, start: t, end: t + natural[k] / total * seconds };
    t = phase.end;
    return phase;
  });
  return { block: b, pick, drop, abovePick, aboveDrop, phases, seconds,
           poses: { above_pick: abovePick, pick, above_drop: aboveDrop, drop } };
}

// The tool tip and the carried block at `t` seconds into the step.
export function robotAt(plan, t) {
  const phases = plan.phases;
  let k = phases.findIndex((p) => t < p.end);
  if (k < 0) k = phases.length - 1;
  const p = phases[k];
  const f = p.end > p.start ? Math.min(1, Math.max(0, (t - p.start) / (p.end - p.start))) : 1;
  const tip = p.from.map((v, i) => v + (p.to[i] - v) * f);
  // the block is held from the vacuum's end to the release's start
  const holding = (k > 2 && k < 6) || (k === 2 && f >= 1);
  const released = k > 6 || (k === 6 && f >= 0);
  return { tip, phase: p.name, holding, released };
}

// A robot on `base` = [x, y, z, yaw] (the frame of the places): a point of that frame in the
// robot's own frame (`toArm`) and back (`fromArm`); `turn(r)` a rotation matrix of the places'
// frame in the robot's (a rotation about z by -yaw first).
export function armFrame(base) {
  const [bx, by, bz, yaw] = base, c = Math.cos(yaw), s = Math.sin(yaw);
  return {
    toArm: ([x, y, z]) => [c * (x - bx) + s * (y - by), -s * (x - bx) + c * (y - by), z - bz],
    fromArm: ([x, y, z]) => [bx + c * x - s * y, by + s * x + c * y, bz + z],
    turn: (r) => [r[0].map((v, j) => c * v + s * r[1][j]), r[1].map((v, j) => -s * r[0][j] + c * v), r[2].slice()],
  };
}
