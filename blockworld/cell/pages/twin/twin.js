// The digital twin: the cell in 3D (three.js), live from the executive's events (SSE); with
// `--operator twin` the operator moves the blocks here (mouse, touch, or a VR controller) and
// presses the scene's button. Every asset comes from bwplan; `?xr=emulate` loads iwer, Meta's
// WebXR emulation runtime, with a Quest 3 profile. The API for tests and tools is window.bwtwin.
import * as THREE from "./vendor/three.module.js";
import { VRButton } from "./vendor/VRButton.js";
import * as kin from "./kinematics.js";
import { towers, whereIs, moved, targetOf, blockNumber, shown, robotPlan, robotAt, armFrame } from "./cell.js";

const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);
const TABLE_HEIGHT = 0.75;   // m, the table top above the floor (VR: at the operator's hands)
const STAND_OFF = 0.85;      // m, from the robot's base to where the operator stands
const FINAL = ["completed", "failed", "stopped"];
const CAMERA_QUIET = 2;      // s without a camera reading before the panel says so

let emulator = null;
if (params.get("xr") === "emulate") {
  const iwer = await import("./vendor/iwer.module.min.js");
  emulator = new iwer.XRDevice(iwer.metaQuest3);
  emulator.stereoEnabled = false;   // one view on a desktop screen (half the drawing of two eyes)
  emulator.installRuntime({ forceInstall: true });   // over the browser's own navigator.xr (desktop Chromium has one, with no headset)
}

const api = window.bwplanDoor.api;   // /static/door.js, loaded first: the token, as Authorization
const team = window.bwplanTeam;      // /static/team.js: who does what in a team

const cellScene = (await api("/api/scene")).data;
const H = cellScene.block_height, W = cellScene.block_width;

// The team (the cell file's order): the operators, and the robots each on its base. The twin
// is one operator's: `?agent=NAME`, the only operator, or the one a trainee picks on the panel.
const AGENTS = cellScene.agents;
const OPERATORS = AGENTS.filter((a) => a.kind === "human"), ROBOTS = AGENTS.filter((a) => a.kind === "robot");
const agentLabel = (name) => (AGENTS.find((a) => a.name === name) || { label: name }).label;
const subject = (name) => ({ Operator: "The operator", Robot: "The robot" })[agentLabel(name)] || agentLabel(name);
let me = OPERATORS.length === 1 ? OPERATORS[0].name : null;
const asked = params.get("agent");
if (asked !== null && OPERATORS.some((a) => a.name === asked)) me = asked;

// ------------------------------------------------------------------ the world
const renderer = new THREE.WebGLRenderer({ antialias: params.get("antialias") !== "0" });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
renderer.xr.enabled = true;
renderer.xr.setReferenceSpaceType("local-floor");
$("view").appendChild(renderer.domElement);

const world = new THREE.Scene();
world.background = new THREE.Color(0x1d2630);
const camera = new THREE.PerspectiveCamera(42, window.innerWidth / window.innerHeight, 0.01, 30);
camera.position.set(0.0, TABLE_HEIGHT + 0.8, 0.5);
camera.lookAt(0.0, TABLE_HEIGHT + 0.1, -0.62);
world.add(new THREE.HemisphereLight(0xffffff, 0x3a4654, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.7);
sun.position.set(0.6, 3.0, 2.2);
world.add(sun);

// The cell in the robot's base frame (z up), placed so the operator stands at the world's
// origin facing -z (where a VR session starts): robot y -> world x, z -> y, x -> z.
const cell = new THREE.Group();
cell.matrixAutoUpdate = false;
cell.matrix.set(0, 1, 0, 0, 0, 0, 1, TABLE_HEIGHT, 1, 0, 0, -STAND_OFF, 0, 0, 0, 1);
world.add(cell);

const ys = cellScene.places.map((p) => p.position[1]), xs = cellScene.places.map((p) => p.position[0]);
const yMin = Math.min(...ys), yMax = Math.max(...ys), xMax = Math.max(...xs);
const PANEL_Y = yMin - 0.34, BUTTON = [xMax + 0.16, yMax + 0.2, 0];
const baseXs = ROBOTS.map((r) => r.base[0]), baseYs = ROBOTS.map((r) => r.base[1]);
// the panel stands nearer the operator when a robot stands where it would (its arm would pass through it)
const PANEL_X = ROBOTS.some((r) => Math.hypot(r.base[0] - 0.18, r.base[1] - PANEL_Y) < 0.4) ? xMax + 0.18 : 0.18;

function textTexture(width, height, draw) {
  const canvas = document.createElement("canvas");
  canvas.width = width; canvas.height = height;
  draw(canvas.getContext("2d"), width, height);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.anisotropy = 4;
  return texture;
}

// a flat label on the table, read from the operator's side
function tableLabel(text, x, y, width, height, colour = "#e8edf2", background = null) {
  const texture = textTexture(256 * width / height, 256, (g, w, h) => {
    if (background) { g.fillStyle = background; g.fillRect(0, 0, w, h); }
    g.fillStyle = colour;
    let size = 150;
    do { g.font = "600 " + size + "px system-ui, sans-serif"; size -= 10; } while (g.measureText(text).width > w * 0.92 && size > 20);
    g.textAlign = "center"; g.textBaseline = "middle";
    g.fillText(text, w / 2, h / 2 + 8);
  });
  const mesh = new THREE.Mesh(new THREE.PlaneGeometry(width, height),
                              new THREE.MeshBasicMaterial({ map: texture, transparent: !background }));
  mesh.rotation.z = Math.PI / 2;       // plane x -> robot y, plane y -> robot -x: upright for the operator
  mesh.position.set(x, y, 0.0015);
  cell.add(mesh);
  return mesh;
}

// table, legs, floor
{
  const x0 = Math.min(-0.24, ...baseXs.map((x) => x - 0.24)), x1 = Math.max(xMax + 0.34, ...baseXs.map((x) => x + 0.24));
  const y0 = Math.min(PANEL_Y - 0.2, ...baseYs.map((y) => y - 0.24)), y1 = Math.max(BUTTON[1] + 0.14, ...baseYs.map((y) => y + 0.24));
  const top = new THREE.Mesh(new THREE.BoxGeometry(x1 - x0, y1 - y0, 0.04),
                             new THREE.MeshLambertMaterial({ color: 0xc9b08a }));
  top.position.set((x0 + x1) / 2, (y0 + y1) / 2, -0.02);
  cell.add(top);
  const legMaterial = new THREE.MeshLambertMaterial({ color: 0x5a6470 });
  for (const [x, y] of [[x0 + 0.05, y0 + 0.05], [x0 + 0.05, y1 - 0.05], [x1 - 0.05, y0 + 0.05], [x1 - 0.05, y1 - 0.05]]) {
    const leg = new THREE.Mesh(new THREE.BoxGeometry(0.05, 0.05, TABLE_HEIGHT - 0.04), legMaterial);
    leg.position.set(x, y, -0.04 - (TABLE_HEIGHT - 0.04) / 2);
    cell.add(leg);
  }
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(8, 8), new THREE.MeshLambertMaterial({ color: 0x2a333d }));
  floor.rotation.x = -Math.PI / 2;
  world.add(floor);
  const grid = new THREE.GridHelper(8, 32, 0x3b4654, 0x323c47);
  grid.position.y = 0.001;
  world.add(grid);
}

// places: a dark square under each tower and its label "place N" in front
const placeMarks = cellScene.places.map((place) => {
  const [x, y, z] = place.position;
  const mark = new THREE.Mesh(new THREE.PlaneGeometry(W * 1.25, W * 1.25),
                              new THREE.MeshLambertMaterial({ color: 0x3d4a57 }));
  mark.position.set(x, y, z + 0.001);
  cell.add(mark);
  const label = tableLabel("place " + place.number, x + W * 0.62 + 0.03, y, Math.min(spacing() * 0.95, 0.1), 0.034,
                           "#f4f6f8", "#34404d");
  return { mark, label };
});

// the instruction panel (the paper's screen, Fig. 1 label C), standing at the left
const panel = (() => {
  const canvas = document.createElement("canvas");
  canvas.width = 1024; canvas.height = 600;
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const mesh = new THREE.Mesh(new THREE.PlaneGeometry(0.44, 0.26), new THREE.MeshBasicMaterial({ map: texture }));
  const frame = new THREE.Mesh(new THREE.BoxGeometry(0.47, 0.29, 0.015), new THREE.MeshLambertMaterial({ color: 0x1a1f26 }));
  const holder = new THREE.Group();
  const basis = new THREE.Matrix4().makeBasis(new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1),
                                               new THREE.Vector3(1, 0, 0));
  holder.quaternion.setFromRotationMatrix(basis);
  holder.rotateOnWorldAxis(new THREE.Vector3(0, 0, 1), -0.35);
  holder.position.set(PANEL_X, PANEL_Y, 0.25);
  frame.position.z = -0.009;
  holder.add(frame, mesh);
  const post = new THREE.Mesh(new THREE.CylinderGeometry(0.012, 0.012, 0.12), new THREE.MeshLambertMaterial({ color: 0x5a6470 }));
  post.rotation.x = Math.PI / 2;
  post.position.set(PANEL_X, PANEL_Y, 0.06);
  const foot = new THREE.Mesh(new THREE.BoxGeometry(0.12, 0.16, 0.012), new THREE.MeshLambertMaterial({ color: 0x5a6470 }));
  foot.position.set(PANEL_X, PANEL_Y, 0.006);
  cell.add(holder, post, foot);
  return { canvas, texture, mesh, lines: [], buttons: [] };
})();

// The panel's lines, then its buttons in a row along its foot: each {id, text, enabled}; a
// press (the mouse's or a controller's ray on the panel) finds the button by its rectangle.
const PANEL_ROW = [490, 575];   // the buttons' row, canvas pixels from the top
function drawPanel(lines, buttons = []) {
  const key = JSON.stringify([lines, buttons]);
  if (key === panel.key) return;
  panel.key = key;
  panel.lines = lines.map((l) => l.text);
  const g = panel.canvas.getContext("2d"), w = panel.canvas.width, h = panel.canvas.height;
  g.fillStyle = "#0f2236"; g.fillRect(0, 0, w, h);
  g.fillStyle = "#1f4e79"; g.fillRect(0, 0, w, 70);
  let y = 48;
  const bottom = buttons.length ? PANEL_ROW[0] - 10 : h;
  for (const line of lines) {
    g.font = line.font; g.fillStyle = line.colour || "#ffffff"; g.textAlign = "left"; g.textBaseline = "alphabetic";
    for (const row of wrap(g, line.text, w - 72)) {
      if (y > bottom) break;
      g.fillText(row, 36, y);
      y += line.gap;
    }
    y += line.after || 0;
  }
  const gap = 16, width = (w - 72 - gap * (buttons.length - 1)) / Math.max(buttons.length, 1);
  panel.buttons = buttons.map((b, k) => {
    const x = 36 + k * (width + gap), [top, foot] = PANEL_ROW;
    g.fillStyle = b.enabled ? (b.colour || "#2f6f3e") : "#34404d";
    g.fillRect(x, top, width, foot - top);
    g.fillStyle = b.enabled ? "#ffffff" : "#8a96a3";
    let size = 40;
    do { g.font = "600 " + size + "px system-ui, sans-serif"; size -= 2; } while (g.measureText(b.text).width > width - 20 && size > 16);
    g.textAlign = "center"; g.textBaseline = "middle";
    g.fillText(b.text, x + width / 2, (top + foot) / 2 + 2);
    return { ...b, x, y: top, width, height: foot - top };
  });
  panel.texture.needsUpdate = true;
}

// the panel button under a point of the panel's texture (uv: 0..1 from its lower left)
function panelButtonAt(uv) {
  const x = uv.x * panel.canvas.width, y = (1 - uv.y) * panel.canvas.height;
  return panel.buttons.find((b) => x >= b.x && x <= b.x + b.width && y >= b.y && y <= b.y + b.height) || null;
}

function wrap(g, text, width) {
  const words = text.split(" "), rows = [];
  let row = "";
  for (const word of words) {
    const next = row ? row + " " + word : word;
    if (g.measureText(next).width > width && row) { rows.push(row); row = word; } else row = next;
  }
  if (row) rows.push(row);
  return rows;
}

// the operator's button (Fig. 1 label E), on the table at the right
const button = (() => {
  const group = new THREE.Group();
  const box = new THREE.Mesh(new THREE.BoxGeometry(0.09, 0.09, 0.04), new THREE.MeshLambertMaterial({ color: 0xf2c230 }));
  box.position.z = 0.02;
  const cap = new THREE.Mesh(new THREE.CylinderGeometry(0.03, 0.03, 0.022, 40),
                             new THREE.MeshLambertMaterial({ color: 0xc62828, emissive: 0x000000 }));
  cap.rotation.x = Math.PI / 2;
  cap.position.z = 0.051;
  group.add(box, cap);
  group.position.set(...BUTTON);
  cell.add(group);
  tableLabel("Done", BUTTON[0] + 0.075, BUTTON[1], 0.07, 0.028);
  return { group, cap, pressedAt: -1 };
})();

// blocks: prisms in their colours, their number on every face
function ink(colour) {
  const c = new THREE.Color(colour);
  return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b > 0.55 ? "#101418" : "#ffffff";
}
const blockMeshes = [];
function makeBlocks(state) {
  state.blocks.forEach((b) => {
    const colour = b.colour && CSS.supports("color", b.colour) ? b.colour : "#8a96a3";
    const texture = textTexture(256, 256, (g, w, h) => {
      g.fillStyle = colour; g.fillRect(0, 0, w, h);
      g.fillStyle = ink(colour);
      g.font = "700 104px system-ui, sans-serif"; g.textAlign = "center"; g.textBaseline = "middle";
      g.fillText(String(b.number), w / 2, h * 0.42);
    });
    const material = new THREE.MeshLambertMaterial({ map: texture });
    const mesh = new THREE.Mesh(new THREE.BoxGeometry(W, H, W), material);
    mesh.rotation.x = Math.PI / 2;   // box y (its faces' up) -> robot z
    mesh.userData = { block: b.number, name: b.name, colour };
    cell.add(mesh);
    const edges = new THREE.LineSegments(new THREE.EdgesGeometry(mesh.geometry),
                                         new THREE.LineBasicMaterial({ color: 0x101418, transparent: true, opacity: 0.35 }));
    mesh.add(edges);
    blockMeshes.push(mesh);
  });
}

// the ghost where a dragged block would land
const ghost = new THREE.Mesh(new THREE.BoxGeometry(W, H, W),
                             new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.28 }));
ghost.rotation.x = Math.PI / 2;
ghost.visible = false;
cell.add(ghost);

// ------------------------------------------------------------------ the robots: UR3e arms
// Each arm is a group standing on its base (x, y, z, yaw in the frame of the places); its
// parts are posed in its own base frame, where its kinematics work.
const TOOL_ROTATION = kin.rotation(cellScene.tool_orientation);
const joints = new THREE.MeshLambertMaterial({ color: 0x8fb3cf });
const links = new THREE.MeshLambertMaterial({ color: 0xdfe3e8 });
const dark = new THREE.MeshLambertMaterial({ color: 0x2b3138 });
const cylinder = new THREE.CylinderGeometry(1, 1, 1, 28);
function makeArm(agent) {
  const group = new THREE.Group();
  const [bx, by, bz, yaw] = agent.base;
  group.position.set(bx, by, bz);
  group.rotation.z = yaw;
  group.userData = { robot: agent.name };
  cell.add(group);
  const part = (material) => { const m = new THREE.Mesh(cylinder, material); group.add(m); return m; };
  const base = part(joints);
  const housings = [0, 1, 2, 3, 4, 5].map(() => part(joints));
  const segments = [0, 1, 2, 3, 4, 5].map(() => part(links));
  const cup = part(dark), lip = part(dark);
  const up = new THREE.Vector3(0, 1, 0);
  function along(mesh, a, b, radius) {
    const dir = new THREE.Vector3().subVectors(b, a);
    const length = dir.length();
    mesh.position.addVectors(a, b).multiplyScalar(0.5);
    if (length > 1e-9) mesh.quaternion.setFromUnitVectors(up, dir.clone().divideScalar(length));
    mesh.scale.set(radius, Math.max(length, 1e-6), radius);
  }
  function axis(mesh, origin, dir, length, radius) {
    const half = dir.clone().multiplyScalar(length / 2);
    along(mesh, origin.clone().sub(half), origin.clone().add(half), radius);
  }
  const radii = [0.046, 0.046, 0.04, 0.032, 0.032, 0.032];
  const lengths = [0.1, 0.12, 0.1, 0.085, 0.08, 0.05];
  function pose(q) {
    const f = kin.frames(q);
    const origin = (t) => new THREE.Vector3(t[0][3], t[1][3], t[2][3]);
    const z = (t) => new THREE.Vector3(t[0][2], t[1][2], t[2][2]);
    const o = [new THREE.Vector3(0, 0, 0), ...f.map(origin)];
    const zs = [new THREE.Vector3(0, 0, 1), ...f.map(z)];
    along(base, new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, 0.05), 0.064);
    for (let i = 0; i < 6; i++) {
      axis(housings[i], i === 0 ? new THREE.Vector3(0, 0, kin.D[0] * 0.55) : o[i], zs[i], lengths[i], radii[i]);
      along(segments[i], o[i], o[i + 1], i < 3 ? 0.038 : 0.03);
    }
    const tip = o[6].clone().addScaledVector(zs[6], kin.TOOL);
    along(cup, o[6], tip.clone().addScaledVector(zs[6], -0.012), 0.011);
    along(lip, tip.clone().addScaledVector(zs[6], -0.012), tip, 0.019);
  }
  const frame = armFrame(agent.base), rotation = frame.turn(TOOL_ROTATION);
  const home = frame.fromArm(cellScene.robot.home);   // in the frame of the places
  // the joints putting the tip at `tip` (the frame of the places), nearest the arm's pose now
  const reach = (tip, near) => kin.inverseRotation(frame.toArm(tip), rotation, near);
  return { name: agent.name, agent, group, base, lip, pose, frame, home, reach,
           q: reach(home, kin.REST) || kin.REST.slice(), now: null };
}
const arms = ROBOTS.map(makeArm);
const armOf = (name) => arms.find((a) => a.name === name) || null;

// ------------------------------------------------------------------ state from the executive
let state = null, receivedAt = 0, pending = null, hintText = "", plans = {};
let lastShownSeq = -1, drag = null;
const refused = [];
const latencies = [], intervals = [], work = [];
const interactive = () => state && state.operator === "twin" && !FINAL.includes(state.status) &&
  state.status !== "replanning";

function cellNow() {
  if (!state) return 0;
  const running = !FINAL.includes(state.status);
  return state.elapsed + (running ? (performance.now() - receivedAt) / 1000 * state.speed : 0);
}

const label = (s, name) => {
  const b = s.blocks.findIndex((x) => x.name === name);
  if (b >= 0) return "block " + (b + 1);
  const p = s.places.indexOf(name);
  return p >= 0 ? "place " + (p + 1) : name;
};

// the step the twin's operator works on: their active step, else their next waiting one
function operatorStep(s) {
  if (me === null) return null;
  const mine = s.steps.filter((x) => x.agent === me && x.status !== "done");
  return mine.length ? mine[0] : null;
}

function panelLines(s) {
  const big = "600 50px system-ui, sans-serif", small = "400 34px system-ui, sans-serif";
  const head = { font: "600 32px system-ui, sans-serif", gap: 60, colour: "#cfe3f5" };
  const done = s.steps.filter((x) => x.status === "done").length;
  const step = operatorStep(s);
  const lines = [];
  const times = cellNow().toFixed(1) + " s of " + s.planned.toFixed(1) + " s planned";
  if (s.status === "completed") {
    return [{ ...head, text: "bwplan · " + s.problem },
            { font: "700 76px system-ui, sans-serif", gap: 90, text: "Task completed", colour: "#9be39b" },
            { font: small, gap: 46, text: "measured " + s.elapsed.toFixed(1) + " s against planned " +
              s.planned.toFixed(1) + " s" },
            { font: small, gap: 46, text: s.mistakes + (s.mistakes === 1 ? " mistake" : " mistakes") +
              (s.plan_version > 1 ? " · plan " + s.plan_version : ""), colour: "#cfe3f5" }];
  }
  lines.push({ ...head, text: "Step " + Math.min(done + 1, s.steps.length) + " of " + s.steps.length +
               (s.plan_version > 1 ? " · plan " + s.plan_version : "") + " · " + times });
  if (s.status === "failed" || s.status === "stopped") {
    lines.push({ font: big, gap: 62, text: s.status === "failed" ? "The run failed" : "The run is stopped" });
    if (s.reason) lines.push({ font: small, gap: 44, text: s.reason, colour: "#ffb4a8" });
    return lines;
  }
  if (me === null) {
    lines.push({ font: big, gap: 62, text: "Which operator are you?" });
    lines.push({ font: small, gap: 44, text: "Choose below: the panel then gives your instructions.", colour: "#cfe3f5" });
    return lines;
  }
  if (s.status === "replanning") {
    lines.push({ font: big, gap: 62, text: "The cell differs from the plan: planning again…" });
  } else if (step) {
    const active = step.status === "active";
    lines.push({ font: small, gap: 50, text: (active ? agentLabel(me) : "Next for you") + " · step " + step.index,
                 colour: "#cfe3f5" });
    lines.push({ font: big, gap: 62, text: step.text, after: 8 });
    const wait = ROBOTS.length === 1 && OPERATORS.length === 1 ? "wait: the robot works first" : "wait: the steps before it first";
    if (!active) lines.push({ font: small, gap: 44, text: wait, colour: "#cfe3f5" });
    else if (step.placed) lines.push({ font: small, gap: 44, text: "placed: press the button", colour: "#9be39b" });
    const only = notMe(s, step);
    if (only && !only.ok) lines.push({ font: small, gap: 44, text: only.why, colour: "#ffd08a" });
  } else {
    lines.push({ font: big, gap: 62, text: ROBOTS.length === 1 && OPERATORS.length === 1 ?
      "Nothing more for you: the robot finishes" : "Nothing more for you: the others finish" });
  }
  if (s.mistake && s.plan_version > s.mistake.plan_version) {
    const m = s.mistake, what = m.moved.map(([b, , to]) => label(s, b) + " on " + label(s, to)).join(", ");
    const asked = m.expected.map(([b, to]) => label(s, b) + " on " + label(s, to)).join(" or ") || "no move";
    lines.push({ font: small, gap: 44, text: "Mistake: " + what + " (the instruction: " + asked + "); new plan " +
                 s.plan_version, colour: "#ffb4a8" });
  }
  if (s.status === "paused" && s.reason) lines.push({ font: small, gap: 44, text: "paused: " + s.reason, colour: "#ffb4a8" });
  const quiet = cameraQuiet(s);
  if (quiet) lines.push({ font: small, gap: 44, text: quiet, colour: "#ffd08a" });
  if (ROBOTS.length === 1) {
    const robotText = s.robot.now ? "Robot now: " + s.robot.now : s.robot.next ? "Robot next: " + s.robot.next : "Robot: idle";
    lines.push({ font: "400 30px system-ui, sans-serif", gap: 40, text: robotText, colour: "#9fb6c9" });
  } else {
    for (const arm of arms) {
      const now = s.steps.find((x) => x.agent === arm.name && x.status === "active");
      // a pose this arm cannot reach from its base (the cell file's bases and places) is said
      const out = arm.now && arm.now.reachable === false ? " (out of its reach from its base)" : "";
      lines.push({ font: "400 30px system-ui, sans-serif", gap: 40, colour: out ? "#ffd08a" : "#9fb6c9",
                   text: arm.agent.label + (now ? " now: step " + now.index + ", " + label(s, now.block) + " to " +
                         label(s, now.to) + out : ": idle") });
    }
  }
  return lines;
}

// "Not me" on the operator's step, where the executive can re-allocate (a team's state)
function notMe(s, step) {
  if (!s.agents || !step || !me) return null;
  return team.handOn(s, cellScene, step, me);
}

// The panel's buttons: the operators to choose from; else "Not me" on the step it shows,
// "Take N" for the next steps of others this operator may do, and "Switch" to choose again.
function panelButtons(s) {
  if (FINAL.includes(s.status)) return [];
  if (me === null) return OPERATORS.map((a) => ({ id: "agent:" + a.name, text: a.label, enabled: true, colour: "#1f4e79" }));
  const buttons = [];
  const step = operatorStep(s), only = notMe(s, step);
  const open = s.status !== "replanning";
  if (only) buttons.push({ id: "refuse:" + step.index, text: "Not me", enabled: open && only.ok, colour: "#7a4a1c" });
  if (s.agents) {
    for (const x of team.offers(s, me).slice(0, 2)) {
      buttons.push({ id: "take:" + x.index, text: "Take step " + x.index, enabled: open, colour: "#1f4e79" });
    }
  }
  if (OPERATORS.length > 1) buttons.push({ id: "switch", text: "Switch", enabled: true, colour: "#34404d" });
  return buttons;
}

function showPanel() { if (state) drawPanel(panelLines(state), panelButtons(state)); }

function render(s) {
  if (state && s.seq < state.seq) return;   // an older answer overtaken by a newer event
  if (!state) makeBlocks(s);
  state = s;
  receivedAt = performance.now();
  const done = s.steps.filter((x) => x.status === "done").length;
  $("problem").textContent = "bwplan · " + s.problem + " · digital twin" + (s.plan_version > 1 ? " · plan " + s.plan_version : "");
  $("progress").textContent = "step " + Math.min(done + 1, s.steps.length) + " of " + s.steps.length;
  $("planned").textContent = s.planned.toFixed(1);
  $("mistakes").textContent = s.mistakes + (s.mistakes === 1 ? " mistake" : " mistakes");
  $("status").textContent = s.status;
  $("status").className = "badge " + s.status;
  showPanel();
}

// the camera's status, once it has given no reading for more than CAMERA_QUIET s (the
// executive says when that starts and ends; the seconds are counted here in between)
function cameraQuiet(s) {
  const c = s.camera;
  if (!c || c.seconds_since <= CAMERA_QUIET || FINAL.includes(s.status)) return "";
  const seconds = c.seconds_since + (performance.now() - receivedAt) / 1000;
  return "Camera: no reading for " + Math.floor(seconds) + " s: " + (c.reason || "no reason given");
}

function hint(text) { hintText = text; $("hint").textContent = text; }

function refresh() { return api("/api/state").then((r) => { if (r.ok) render(r.data); }); }

// ------------------------------------------------------------------ what the scene shows
function view() {
  if (pending) return pending;
  let v = shown(state);
  // a robot's block drawn where it goes once released, before the robot reports it done:
  // a placement made on this view names that move too (the executive knows it is no mistake)
  for (const arm of arms) {
    const r = arm.now;
    if (r && r.released && r.plan && r.step && r.step.status === "active") {
      const b = r.plan.block, target = targetOf(state, r.step.to);
      const free = target.place !== undefined ? !v.P[target.place] : !v.B[target.block - 1];
      if (!v.B[b - 1] && free) v = moved(v.B, v.P, b, target);
    }
  }
  return v;
}

// the arm's step under way (or stopped, awaiting a person)
function robotStep(s, arm) {
  return s.steps.find((x) => x.agent === arm.name && (x.status === "active" || x.status === "failed")) || null;
}

function robotPose(arm) {
  const step = state && !FINAL.includes(state.status) && state.status !== "replanning" ? robotStep(state, arm) : null;
  if (!step || step.started === null) return { tip: arm.home, phase: "home", holding: false, step: null };
  // the plan's step number names one move for the plan's life; its agent may change
  const key = state.plan_version + ":" + step.index + ":" + arm.name;
  if (!plans[key]) plans[key] = robotPlan(state, cellScene, step, arm.home);
  const plan = plans[key];
  const at = robotAt(plan, cellNow() - step.started);
  return { ...at, step, plan };
}

function blockPosition(p, level) {
  const [x, y, z] = cellScene.places[p].position;
  return [x, y, z + (level + 0.5) * H];
}

function columnTop(v, p) {
  const tower = towers(v.B, v.P)[p];
  const [x, y, z] = cellScene.places[p].position;
  return [x, y, z + tower.length * H];
}

function update() {
  if (!state) return;
  for (const arm of arms) {
    arm.now = robotPose(arm);
    const q = arm.reach(arm.now.tip, arm.q);
    arm.now.reachable = q !== null;
    if (q) arm.q = q;
    arm.pose(arm.q);
  }
  const v = view();
  const all = towers(v.B, v.P);
  all.forEach((tower, p) => tower.forEach((b, level) => blockMeshes[b - 1].position.set(...blockPosition(p, level))));
  for (const { now } of arms) {
    if (!now.step || !now.plan) continue;
    const mesh = blockMeshes[now.plan.block - 1];
    if (now.holding) mesh.position.set(now.tip[0], now.tip[1], now.tip[2] - H / 2);
    else if (now.released) mesh.position.set(now.plan.drop[0], now.plan.drop[1], now.plan.drop[2] - H / 2);
  }
  if (drag && drag.at) blockMeshes[drag.block - 1].position.set(...drag.at);
  const step = operatorStep(state);
  const ready = interactive() && step && step.status === "active" && step.placed;
  button.cap.material.emissive.setHex(ready ? 0x5a0000 : 0x000000);
  const pressed = performance.now() - button.pressedAt < 250;
  button.cap.position.z = pressed ? 0.043 : 0.051;
  $("elapsed").textContent = cellNow().toFixed(1);
}

// ------------------------------------------------------------------ picking and placing
const raycaster = new THREE.Raycaster();
const cellInverse = new THREE.Matrix4();

function toCell(point) {       // world -> robot frame
  cellInverse.copy(cell.matrix).invert();
  return point.clone().applyMatrix4(cellInverse);
}

function hitAt(ray, except = 0) {   // the first block (but block `except`), the button or the panel the ray meets
  raycaster.ray.copy(ray);
  // the blocks' meshes, the button's parts and the panel only (not the blocks' edge lines)
  const blocks = blockMeshes.filter((m) => m.userData.block !== except);
  const hits = raycaster.intersectObjects([...blocks, ...button.group.children, panel.mesh], false);
  if (!hits.length) return null;
  const o = hits[0].object;
  if (o === panel.mesh) return { panel: panelButtonAt(hits[0].uv) };
  return o.parent === button.group ? { button: true } : { block: o.userData.block };
}

function rayAtHeight(ray, z) {  // where the ray crosses the robot frame's plane at height z
  const plane = new THREE.Plane(new THREE.Vector3(0, 1, 0), -(TABLE_HEIGHT + z));
  const point = ray.intersectPlane(plane, new THREE.Vector3());
  return point ? toCell(point) : null;
}

// the column the ray points at: where the ray crosses each column's top, nearest its centre
function columnAt(ray, v) {
  let best = null, distance = Infinity;
  cellScene.places.forEach((place, p) => {
    const top = columnTop(v, p);
    const at = rayAtHeight(ray, top[2] + (drag && towers(v.B, v.P)[p].includes(drag.block) ? -H : 0));
    if (!at) return;
    const d = Math.hypot(at.x - top[0], at.y - top[1]);
    if (d < distance) { best = p; distance = d; }
  });
  const reach = Math.max(W, spacing() * 0.6);
  return distance <= reach ? best : null;
}

function spacing() {
  let gap = Infinity;
  const ps = cellScene.places.map((p) => p.position);
  for (let i = 0; i < ps.length; i++)
    for (let j = i + 1; j < ps.length; j++) gap = Math.min(gap, Math.hypot(ps[i][0] - ps[j][0], ps[i][1] - ps[j][1]));
  return gap === Infinity ? 0.1 : gap;
}

// the robot whose step under way moves block b, or null
function movedBy(b) {
  return arms.find((arm) => { const rs = robotStep(state, arm); return rs && blockNumber(state, rs.block) === b; }) || null;
}

function begin(ray, by) {
  if (!state) return;
  const hit = hitAt(ray);
  if (!hit) return;
  if (hit.button) { press(); return; }
  if (hit.panel !== undefined) { if (hit.panel) panelPress(hit.panel); return; }
  if (!interactive()) {
    hint(state.operator === "twin" ? "The run is " + state.status : "Live view: the blocks move at the real table");
    return;
  }
  if (me === null) { hint("Choose on the panel which operator you are first"); return; }
  const v = view(), b = hit.block;
  const robot = movedBy(b);
  if (robot) { hint(subject(robot.name) + " is moving block " + b); return; }
  if (v.B[b - 1]) {
    hint("Block " + b + " has block " + v.B[b - 1] + " on top: it cannot be picked");
    refused.push(b);
    return;
  }
  const from = whereIs(v.B, v.P, b);
  drag = { block: b, from, by, at: null, target: null, why: "" };
  hint("");
  move(ray);
}

// Where a drop lands: over a block (not the one dragged), on the top of that block's tower;
// else over the column whose top the ray passes nearest. `why`: the drop cannot land there
// (the block pointed at, or the tower's top, is a robot's to move; the block is under the
// dragged one).
function dropTarget(ray, v) {
  const hit = hitAt(ray, drag.block);
  const moving = (b) => { const robot = movedBy(b); return robot && subject(robot.name) + " is moving block " + b + ": not there"; };
  let target;
  if (hit && hit.block !== undefined) {
    const y = hit.block, where = whereIs(v.B, v.P, y);
    if (moving(y)) return { target: null, why: moving(y) };
    if (!where) return { target: null, why: "" };
    if (where.place === drag.from.place) {
      return { target: null, why: "Block " + y + " is under block " + drag.block + ": it stays where it was" };
    }
    target = where.place;
  } else target = columnAt(ray, v);
  if (target === null || target === drag.from.place) return { target, why: "" };
  const tower = towers(v.B, v.P)[target], top = tower[tower.length - 1];
  if (top && moving(top)) return { target: null, why: moving(top) };
  return { target, why: "" };
}

function move(ray) {
  if (!drag) return;
  const v = view();
  const lift = Math.max(...towers(v.B, v.P).map((t) => t.length)) * H + H * 1.5;
  const at = rayAtHeight(ray, lift);
  if (at) drag.at = [at.x, at.y, at.z];
  ({ target: drag.target, why: drag.why } = dropTarget(ray, v));
  hint(drag.why);
  if (drag.target !== null && drag.target !== drag.from.place) {
    const top = columnTop(v, drag.target);
    ghost.position.set(top[0], top[1], top[2] + H / 2);
    ghost.visible = true;
  } else ghost.visible = false;
}

function end(ray) {
  if (!drag) return;
  move(ray);
  const { block, from, target, why } = drag;
  drag = null;
  ghost.visible = false;
  hint(why);
  if (target === null || target === from.place) return;   // back where it was
  const v = view();
  const tower = towers(v.B, v.P)[target];
  const onto = tower.length ? { block: tower[tower.length - 1] } : { place: target };
  pending = moved(v.B, v.P, block, onto);
  const sent = performance.now();
  // named: the plan and the state (seq) the placement was made on; a stale one is refused
  // (409) and the page shows the state now, the current instruction with it
  api("/api/placed", { ...pending, plan_version: state.plan_version, seq: state.seq }).then((r) => {
    pending = null;
    if (r.ok) { render(r.data); latencies.push({ kind: "placed", ms: null, sent, seq: r.data.seq }); }
    else { hint(r.data.error || "refused"); refresh(); }
  });
}

function press() {
  button.pressedAt = performance.now();
  if (!state || !interactive()) {
    hint(state && state.operator !== "twin" ? "Live view: the operator presses the real button" : "");
    return;
  }
  if (me === null) { hint("Choose on the panel which operator you are first"); return; }
  const step = operatorStep(state);
  if (!step || step.status !== "active") {
    hint(ROBOTS.length === 1 && OPERATORS.length === 1 ? "Nothing for you now: the robot works" : "Nothing for you now: the others work");
    return;
  }
  if (!step.placed) { hint("Put " + label(state, step.block) + " on " + label(state, step.to) + " first"); return; }
  const sent = performance.now();
  // a team's executive checks the step is this operator's
  const body = state.agents ? { plan_version: state.plan_version, agent: me } : { plan_version: state.plan_version };
  api("/api/steps/" + step.index + "/done", body).then((r) => {
    if (r.ok) { render(r.data); latencies.push({ kind: "done", ms: null, sent, seq: r.data.seq }); }
    else { hint(r.data.error || "refused"); refresh(); }
  });
}

// A panel button: choose the operator, or switch; "Not me" or take a step (the executive
// re-allocates, or answers 409 with why not: the hint says it and the page shows the state now).
function panelPress(b) {
  if (!b.enabled) return;
  const [what, arg] = b.id.split(":");
  if (what === "agent") { choose(arg); return; }
  if (what === "switch") { choose(null); return; }
  const path = "/api/steps/" + arg + "/" + what;
  const body = what === "refuse" ? team.refuseBody(state, me) : team.takeBody(state, me);
  api(path, body).then((r) => {
    if (r.ok) { hint(""); render(r.data); }
    else { hint(r.data.error || "refused"); refresh(); }
  });
}

// the operator the twin is for (null: ask), kept in the address so a reload keeps it
function choose(name) {
  me = name;
  const url = new URL(location.href);
  if (name === null) url.searchParams.delete("agent"); else url.searchParams.set("agent", name);
  history.replaceState(history.state, "", url.pathname + url.search + url.hash);
  hint("");
  showPanel();
}

const pointer = new THREE.Vector2();
function mouseRay(event) {
  const rect = renderer.domElement.getBoundingClientRect();
  pointer.set((event.clientX - rect.left) / rect.width * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(pointer, camera);
  return raycaster.ray.clone();
}
const canvas = renderer.domElement;
canvas.addEventListener("pointerdown", (e) => { if (!renderer.xr.isPresenting) { canvas.setPointerCapture(e.pointerId); begin(mouseRay(e), "pointer"); } });
canvas.addEventListener("pointermove", (e) => { if (drag && drag.by === "pointer") move(mouseRay(e)); });
canvas.addEventListener("pointerup", (e) => { if (drag && drag.by === "pointer") end(mouseRay(e)); });
canvas.addEventListener("pointercancel", () => { drag = null; ghost.visible = false; });

// ------------------------------------------------------------------ VR: controllers with a ray
const controllers = [0, 1].map((i) => {
  const controller = renderer.xr.getController(i);
  const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -1)]),
                              new THREE.LineBasicMaterial({ color: 0x9fd3ff }));
  line.scale.z = 1.2;
  controller.add(line);
  const grip = new THREE.Mesh(new THREE.BoxGeometry(0.03, 0.03, 0.09), new THREE.MeshLambertMaterial({ color: 0x30363d }));
  grip.position.z = 0.03;
  controller.add(grip);
  const ray = () => { raycaster.setFromXRController(controller); return raycaster.ray.clone(); };
  controller.addEventListener("selectstart", () => begin(ray(), controller));
  controller.addEventListener("selectend", () => { if (drag && drag.by === controller) end(ray()); });
  world.add(controller);
  return { controller, ray };
});

let xrSupported = false;
if (navigator.xr) {
  navigator.xr.isSessionSupported("immersive-vr").then((ok) => { xrSupported = ok; }).catch(() => {});
  document.body.appendChild(VRButton.createButton(renderer));
}

// ------------------------------------------------------------------ the frame loop
let last = null, frameCount = 0;
renderer.setAnimationLoop(() => {
  const start = performance.now();
  frameCount += 1;
  if (last !== null) { intervals.push(start - last); if (intervals.length > 1200) intervals.shift(); }
  last = start;
  for (const c of controllers) if (drag && drag.by === c.controller) move(c.ray());
  update();
  if (state && Math.floor(cellNow() * 2) !== panel.tick) { panel.tick = Math.floor(cellNow() * 2); showPanel(); }
  renderer.render(world, camera);
  const end = performance.now();
  work.push(end - start);
  if (work.length > 1200) work.shift();
  if (state && state.seq !== lastShownSeq) {    // the first frame that shows this state
    lastShownSeq = state.seq;
    for (const l of latencies) if (l.ms === null && l.seq <= state.seq) l.ms = end - l.sent;
    latencies.push({ kind: "event", ms: end - receivedAt, sent: receivedAt, seq: state.seq });
    if (latencies.length > 2000) latencies.shift();
  }
});

window.addEventListener("resize", () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});

// ------------------------------------------------------------------ window.bwtwin
const toWorld = (p) => new THREE.Vector3(...p).applyMatrix4(cell.matrix);

function worldPoint(name) {
  if (name === "button") return toWorld([BUTTON[0], BUTTON[1], 0.062]);
  const on = panel.buttons.find((b) => "panel:" + b.id === name);
  if (on) {             // the middle of a panel button, on the panel's face
    const { width, height } = panel.mesh.geometry.parameters, c = panel.canvas;
    const u = (on.x + on.width / 2) / c.width, v = (on.y + on.height / 2) / c.height;
    world.updateMatrixWorld();
    return panel.mesh.localToWorld(new THREE.Vector3((u - 0.5) * width, (0.5 - v) * height, 0.001));
  }
  const b = state.blocks.findIndex((x) => x.name === name || String(x.number) === String(name));
  if (b >= 0) {        // on the face towards the operator, below its number
    const p = blockMeshes[b].position;
    return toWorld([p.x + W / 2, p.y, p.z - H * 0.3]);
  }
  const p = state.places.indexOf(name);
  if (p >= 0) return toWorld(columnTop(view(), p));
  throw new Error("no block, place, button or panel button named " + name);
}

function screenPoint(name) {
  update();
  world.updateMatrixWorld();
  const v = worldPoint(name).project(camera);
  const rect = canvas.getBoundingClientRect();
  return { x: (v.x + 1) / 2 * rect.width, y: (1 - v.y) / 2 * rect.height };
}

window.bwtwin = {
  ready: () => state !== null,
  blocks() {
    update();
    const result = {};
    state.blocks.forEach((b, k) => {
      const p = blockMeshes[k].position;
      result[b.name] = { number: b.number, colour: blockMeshes[k].userData.colour, position: [p.x, p.y, p.z] };
    });
    return result;
  },
  screenPoint,
  worldPoint: (name) => worldPoint(name).toArray(),
  // a robot (by name; the first of the cell's robots by default) now: its joints, tool tip
  // (the frame of the places), motion phase, step, carried block and the step's four poses
  robot(name) {
    update();
    const arm = name === undefined ? arms[0] : armOf(name), now = arm.now;
    return { name: arm.name, joints: arm.q.slice(), tip: arm.frame.fromArm(kin.tipPosition(arm.q)), phase: now.phase,
             reachable: now.reachable, step: now.step ? now.step.index : null,
             holding: now.holding && now.plan ? state.blocks[now.plan.block - 1].name : null,
             poses: now.plan ? now.plan.poses : null };
  },
  // Every robot as the scene graph draws it: its base (the frame of the places: x, y, z of its
  // foot and the yaw of its x axis) and where its suction cup's lip is, with robot()'s answer.
  robots() {
    update();
    world.updateMatrixWorld();
    cellInverse.copy(cell.matrix).invert();
    return arms.map((arm) => {
      const m = new THREE.Matrix4().multiplyMatrices(cellInverse, arm.group.matrixWorld).elements;
      const lip = toCell(arm.lip.getWorldPosition(new THREE.Vector3()));
      return { ...window.bwtwin.robot(arm.name), label: arm.agent.label, base: arm.agent.base,
               drawn: { position: [m[12], m[13], m[14]], yaw: Math.atan2(m[1], m[0]), lip: [lip.x, lip.y, lip.z] } };
    });
  },
  // a robot's active step at `seconds` into it, by the page's own motion plan and IK
  robotAt(seconds, name) {
    const arm = name === undefined ? arms.find((a) => robotStep(state, a)) || arms[0] : armOf(name);
    const pose = robotPose(arm);
    if (!pose.plan) return null;
    const at = robotAt(pose.plan, seconds);
    const q = arm.reach(at.tip, arm.q);
    return { phase: at.phase, target: at.tip, joints: q, tip: q && arm.frame.fromArm(kin.tipPosition(q)),
             phases: pose.plan.phases.map((p) => ({ name: p.name, start: p.start, end: p.end })),
             step: pose.step.index };
  },
  // the operator the twin is for (null: it asks), and the panel's buttons {id, text, enabled}
  operator: () => me,
  panelButtons: () => panel.buttons.map(({ id, text, enabled }) => ({ id, text, enabled })),
  // the colours (r, g, b, 0-255) drawn at canvas points, read back from a frame drawn now
  pixels(points) {
    update();
    renderer.render(world, camera);
    const gl = renderer.getContext(), ratio = renderer.getPixelRatio(), height = gl.drawingBufferHeight;
    return points.map(({ x, y }) => {
      const out = new Uint8Array(4);
      gl.readPixels(Math.round(x * ratio), Math.round(height - 1 - y * ratio), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
      return [out[0], out[1], out[2]];
    });
  },
  frames: () => frameCount,
  frameTimes: () => ({ intervals: intervals.slice(), work: work.slice() }),
  latencies: () => latencies.filter((l) => l.ms !== null).map(({ kind, ms, seq }) => ({ kind, ms, seq })),
  xr() {
    const session = renderer.xr.getSession();
    return { supported: xrSupported, emulated: emulator !== null, presenting: renderer.xr.isPresenting,
             mode: session ? "immersive-vr" : "inline",
             controllers: session ? [...session.inputSources].filter((s) => s.targetRayMode === "tracked-pointer").length : 0 };
  },
  panel: () => panel.lines.slice(),
  dragging: () => (drag ? drag.block : null),
  hint: () => hintText,
  refused: () => refused.slice(),
  state: () => state,
  kinematics: kin,
  // `?xr=emulate` only: the emulated Quest 3 (iwer's XRDevice) and a helper that points one of
  // its controllers at a named block, place or the button from `from` (metres, world frame)
  emulator,
  // A camera watching the cell (tests and tools): first stands `planes` in the cell, flat things
  // lit as the blocks are (ArUco markers on paper, a backdrop), each {centre, right, up} (robot
  // frame, m: its middle and half its width and height as vectors; it faces right x up) with an
  // `image` (a base64 data URL) or a `colour`; then draws the cell from `eye` looking at `target`
  // (robot frame, m) with a vertical field of view `fov` (degrees), the light scaled by
  // `exposure`. Resolves to the frame (a PNG data URL); the page's view stays there.
  async photo({ eye, target, fov = 40, exposure = 1, planes = [] }) {
    for (const p of planes) {
      const material = new THREE.MeshLambertMaterial({ color: p.colour || "#ffffff" });
      if (p.image) {
        // decoded from its bytes, not loaded as an address: the page's policy loads no data: URL
        const bytes = Uint8Array.from(atob(p.image.split(",", 2)[1]), (ch) => ch.charCodeAt(0));
        const image = await createImageBitmap(new Blob([bytes]), { imageOrientation: "flipY" });
        material.map = new THREE.Texture(image);
        material.map.flipY = false;   // flipped when decoded: WebGL does not flip an ImageBitmap
        material.map.colorSpace = THREE.SRGBColorSpace;
        material.map.needsUpdate = true;
      }
      const [c, r, u] = [p.centre, p.right, p.up].map((v) => new THREE.Vector3(...v));
      const mesh = new THREE.Mesh(new THREE.PlaneGeometry(2, 2), material);
      mesh.matrixAutoUpdate = false;
      mesh.matrix.makeBasis(r, u, new THREE.Vector3().crossVectors(r, u).normalize()).setPosition(c);
      cell.add(mesh);
    }
    camera.position.copy(toWorld(eye));
    camera.lookAt(toWorld(target));
    camera.fov = fov;
    camera.updateProjectionMatrix();
    renderer.toneMapping = THREE.LinearToneMapping;
    renderer.toneMappingExposure = exposure;
    update();
    renderer.render(world, camera);
    return renderer.domElement.toDataURL("image/png");
  },
  aim(hand, name, from = [0.12, 1.15, 0.05]) {
    const controller = emulator.controllers[hand];
    const target = worldPoint(name), eye = new THREE.Vector3(...from);
    const m = new THREE.Matrix4().lookAt(eye, target, new THREE.Vector3(0, 1, 0));
    const q = new THREE.Quaternion().setFromRotationMatrix(m);
    controller.position.set(eye.x, eye.y, eye.z);
    controller.quaternion.set(q.x, q.y, q.z, q.w);
  },
};

// ------------------------------------------------------------------ the live link
const onMessage = (e) => render(JSON.parse(e.data));
function listen() {   // the stream reads with the page's cookie (an EventSource sends no header)
  const events = new EventSource("/api/events");
  ["state", "started", "resumed", "dispatched", "done", "failed", "interrupted", "problem", "observed", "placed",
   "mistake", "deviation", "replanned", "completed", "stopped", "recovered", "refused", "taken"]
    .forEach((kind) => events.addEventListener(kind, onMessage));
  events.onerror = () => {
    if (state) $("status").textContent = "reconnecting";
    if (events.readyState === EventSource.CLOSED) {   // refused (503: too many streams): poll, then retry
      const poll = setInterval(refresh, 2000);
      setTimeout(() => { clearInterval(poll); listen(); }, 10000);
    }
  };
}
listen();
refresh();
if (asked !== null && me !== asked) hint("No operator named " + asked + " in this cell: choose on the panel");
