// The operator screen: renders the executive's state, live from /api/events (SSE).
// Every asset comes from bwplan; door.js, loaded first, holds the token and makes the calls.
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const SVG = "http://www.w3.org/2000/svg";
  let state = null, receivedAt = 0;
  let pressed = null;        // {index, version, t}: a Done press waiting to be shown done
  const CAMERA_QUIET = 2;    // s without a reading before the screen says so (as the executive)
  window.bwplanLatencies = []; // ms from a Done press to the next instruction on screen

  const api = window.bwplanDoor.api;   // door.js: the token, as Authorization

  function operatorStep(s) {
    // a robot step that stopped (or was cut off by a crash) waits for a person first
    const stuck = s.steps.find((x) => x.agent === "robot" && x.status === "failed");
    if (stuck) return stuck;
    const mine = s.steps.filter((x) => x.agent === "human" && x.status !== "done");
    return mine.length ? mine[0] : null;
  }

  function render(s) {
    if (state && s.seq < state.seq) return; // an older answer overtaken by a newer event
    state = s;
    receivedAt = performance.now();
    const done = s.steps.filter((x) => x.status === "done").length;
    $("problem").textContent = "bwplan · " + s.problem + (s.plan_version > 1 ? " · plan " + s.plan_version : "");
    $("progress").textContent = "step " + Math.min(done + 1, s.steps.length) + " of " + s.steps.length;
    $("elapsed").textContent = s.elapsed.toFixed(1);
    $("planned").textContent = s.planned.toFixed(1);
    const badge = $("status");
    badge.textContent = s.status;
    badge.className = "badge " + s.status;
    const step = operatorStep(s);
    const active = step && (step.status === "active" || step.status === "failed");
    const instruction = $("instruction"), note = $("note"), who = $("who");
    note.className = "";
    if (s.status === "completed") {
      who.textContent = "";
      instruction.textContent = "Task completed";
      note.textContent = "measured " + s.elapsed.toFixed(1) + " s against planned " + s.planned.toFixed(1) + " s";
    } else if (s.status === "failed" || s.status === "stopped") {
      who.textContent = "";
      instruction.textContent = s.status === "failed" ? "The run failed" : "The run is stopped";
      note.textContent = s.reason || "";
      note.className = "alert";
    } else if (s.status === "replanning") {
      who.textContent = "";
      instruction.textContent = "The cell differs from the plan: planning again…";
      note.textContent = "";
    } else if (step) {
      who.textContent = step.agent === "robot" ? "Robot stopped · step " + step.index + ": check the block"
        : active ? "Operator · step " + step.index : "Next for you · step " + step.index;
      instruction.textContent = step.text;
      note.textContent = active ? (s.plan_version > 1 ? "new plan " + s.plan_version +
        ": the cell differed from the plan" : "") : "wait: the robot works first";
    } else {
      who.textContent = "";
      instruction.textContent = "Nothing more for you: the robot finishes";
      note.textContent = "";
    }
    if (s.note && !["completed", "failed", "stopped"].includes(s.status)) {
      note.textContent = s.note;   // what an observer saw differ from the plan
      note.className = "alert";
    }
    if (s.status === "paused" && s.reason) {
      note.textContent = "paused: " + s.reason;
      note.className = "alert";
    }
    const canPress = active && s.status !== "replanning" && !["completed", "failed", "stopped"].includes(s.status);
    $("done").disabled = !canPress;
    $("done").dataset.step = canPress ? step.index : "";
    $("problem-button").disabled = !canPress || s.status === "paused";
    showCamera();
    $("robot-now").textContent = s.robot.now || "idle";
    $("robot-next").textContent = s.robot.next || "–";
    drawTable(s, step && active ? step : null);
    if (pressed) {
      const was = s.steps[pressed.index - 1];
      if (s.plan_version !== pressed.version || (was && was.status === "done")) {
        window.bwplanLatencies.push(performance.now() - pressed.t);
        pressed = null;
      }
    }
  }

  // the camera's status: said once it has given no reading for more than CAMERA_QUIET s (the
  // executive tells the screens when that starts and ends; the seconds are counted here)
  function showCamera() {
    const c = state && state.camera, line = $("camera");
    const quiet = c && c.seconds_since > CAMERA_QUIET && !["completed", "failed", "stopped"].includes(state.status);
    line.hidden = !quiet;
    if (!quiet) { line.textContent = ""; return; }
    const seconds = c.seconds_since + (performance.now() - receivedAt) / 1000;
    line.textContent = "Camera: no reading for " + Math.floor(seconds) + " s: " + (c.reason || "no reason given");
  }

  const probe = document.createElement("span");
  function textColour(colour) {
    probe.style.color = "";
    probe.style.color = colour;
    if (!probe.style.color) return ["#8a96a3", "#0b0f14"];
    document.body.appendChild(probe);
    const rgb = getComputedStyle(probe).color.match(/\d+/g).map(Number);
    probe.remove();
    const light = 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2] > 140;
    return [colour, light ? "#0b0f14" : "#ffffff"];
  }

  function el(name, attrs, text) {
    const node = document.createElementNS(SVG, name);
    for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
    if (text !== undefined) node.textContent = text;
    return node;
  }

  function towers(s) {
    const result = [];
    for (let p = 0; p < s.P.length; p++) {
      const tower = [];
      let block = s.P[p];
      while (block) { tower.push(block); block = s.B[block - 1]; }
      result.push(tower);
    }
    return result;
  }

  function drawTable(s, step) {
    const svg = $("table");
    const m = s.places.length, all = towers(s);
    const highest = Math.max(4, ...all.map((t) => t.length + 1));
    const width = 600, height = 320, base = height - 40;
    const slot = width / m, bw = Math.min(90, slot * 0.75), bh = Math.min(44, (base - 20) / highest);
    svg.replaceChildren();
    const moving = step ? s.blocks.findIndex((b) => b.name === step.block) + 1 : 0;
    const robotStep = s.steps.find((x) => x.agent === "robot" && x.status === "active");
    const robotBlock = robotStep ? s.blocks.findIndex((b) => b.name === robotStep.block) + 1 : 0;
    const where = {};
    all.forEach((tower, p) => {
      const cx = slot * p + slot / 2;
      svg.appendChild(el("rect", { class: "place", x: cx - bw / 2 - 6, y: base, width: bw + 12, height: 10, rx: 3 }));
      svg.appendChild(el("text", { class: "place-label", x: cx, y: base + 26 }, "place " + (p + 1)));
      where[s.places[p]] = [cx, base];
      tower.forEach((block, level) => {
        const y = base - (level + 1) * bh;
        const info = s.blocks[block - 1];
        const [fill, ink] = textColour(info.colour || "");
        const cls = "block" + (block === moving ? " moving" : "") + (block === robotBlock ? " robot-block" : "");
        svg.appendChild(el("rect", { class: cls, x: cx - bw / 2, y, width: bw, height: bh - 3, rx: 5, fill,
                                     "data-block": info.name }));
        svg.appendChild(el("text", { class: "block-label", x: cx, y: y + bh / 2, fill: ink }, String(block)));
        where[info.name] = [cx, y];
      });
    });
    if (step && where[step.to]) {
      const [cx, top] = where[step.to];
      svg.appendChild(el("rect", { class: "target", x: cx - bw / 2, y: top - bh, width: bw, height: bh - 3, rx: 5,
                                   "data-target": step.to }));
    }
  }

  // A refused request (409 stale or not now, 503 the log held, ...): the state now, which
  // shows the current instruction, and why the request was refused.
  function refused(r) {
    return refresh().then(() => { $("note").textContent = r.data.error || "refused"; $("note").className = "alert"; });
  }

  function press() {
    const button = $("done");
    if (button.disabled || !state) return;
    const index = Number(button.dataset.step);
    pressed = { index, version: state.plan_version, t: performance.now() };
    button.disabled = true;
    // the plan it was pressed on: after a replan, the same step number is another move
    api("/api/steps/" + index + "/done", { plan_version: state.plan_version }).then((r) => {
      if (r.ok) render(r.data); else refused(r);
    });
  }

  function refresh() { return api("/api/state").then((r) => { if (r.ok) render(r.data); }); }

  $("done").addEventListener("click", press);
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT") return;
    if (e.key === " " || e.key === "Enter") { e.preventDefault(); press(); }
  });
  $("problem-button").addEventListener("click", () => { $("problem-form").hidden = false; $("reason").focus(); });
  $("problem-cancel").addEventListener("click", () => { $("problem-form").hidden = true; });
  $("problem-form").addEventListener("submit", (e) => {
    e.preventDefault();
    const index = Number($("done").dataset.step);
    const reason = $("reason").value.trim();
    if (!index || !reason) return;
    api("/api/steps/" + index + "/problem", { reason, plan_version: state.plan_version }).then((r) => {
      $("problem-form").hidden = true;
      $("reason").value = "";
      if (r.ok) render(r.data); else refused(r);
    });
  });

  const onMessage = (e) => render(JSON.parse(e.data));
  function listen() {   // the stream reads with the page's cookie (an EventSource sends no header)
    const events = new EventSource("/api/events");
    ["state", "started", "resumed", "dispatched", "done", "failed", "interrupted", "problem", "observed",
     "placed", "mistake", "deviation", "replanned", "completed", "stopped", "recovered"]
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
  setInterval(() => {   // the clock between events (the state itself comes by SSE)
    if (state && ["running", "paused"].includes(state.status)) {
      const shown = Number($("elapsed").textContent) + 0.25 * state.speed;
      $("elapsed").textContent = shown.toFixed(1);
    }
    showCamera();
  }, 250);
  refresh();
})();
