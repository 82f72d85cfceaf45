// The operator screen: renders the executive's state, live from /api/events (SSE).
// Every asset comes from bwplan; door.js, loaded first, holds the token and makes the calls;
// team.js reads who does what. `/?agent=NAME` is that operator's screen; `/` is the only
// operator's, or with more than one the team's list (each operator's screen, the robots, the twin).
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const SVG = "http://www.w3.org/2000/svg";
  let state = null, receivedAt = 0;
  let pressed = null;        // {index, version, t}: a Done press waiting to be shown done
  const CAMERA_QUIET = 2;    // s without a reading before the screen says so (as the executive)
  window.bwplanLatencies = []; // ms from a Done press to the next instruction on screen

  const api = window.bwplanDoor.api;   // door.js: the token, as Authorization
  const team = window.bwplanTeam;      // team.js: who does what
  const asked = new URLSearchParams(location.search).get("agent");
  let scene = null;                    // the cell's team (GET /api/scene): who cannot do what

  const agents = (s) => s.agents || [{ name: "human", role: "human", label: "Operator" },
                                      { name: "robot", role: "robot", label: "Robot" }];
  const operators = (s) => agents(s).filter((a) => a.role === "human");
  const robots = (s) => agents(s).filter((a) => a.role === "robot");
  const isRobot = (s, name) => robots(s).some((a) => a.name === name);
  const legacy = (s) => operators(s).length === 1 && robots(s).length === 1;

  // whose screen this is: the asked operator, else the only one; null: the team's list
  function whose(s) {
    if (asked !== null) return operators(s).some((a) => a.name === asked) ? asked : null;
    return operators(s).length === 1 ? operators(s)[0].name : null;
  }

  function operatorStep(s, me) {
    // a robot step that stopped (or was cut off by a crash) waits for a person first
    const stuck = s.steps.find((x) => isRobot(s, x.agent) && x.status === "failed");
    if (stuck) return stuck;
    const mine = s.steps.filter((x) => x.agent === me && x.status !== "done");
    return mine.length ? mine[0] : null;
  }

  function render(s) {
    if (state && s.seq < state.seq) return; // an older answer overtaken by a newer event
    state = s;
    receivedAt = performance.now();
    const me = whose(s);
    const listing = me === null && asked === null;
    $("team").hidden = !listing;
    $("screen").hidden = listing;
    const shown = s.allocation_version !== undefined && (!legacy(s) || s.allocation_version > 1);
    $("allocation").hidden = !shown;
    $("allocation").textContent = shown ? "allocation " + s.allocation_version : "";
    if (listing) {
      $("problem").textContent = "bwplan · " + s.problem + " · the team";
      showTeam(s);
    }
    const done = s.steps.filter((x) => x.status === "done").length;
    if (!listing) {
      $("problem").textContent = "bwplan · " + s.problem + (s.plan_version > 1 ? " · plan " + s.plan_version : "") +
        (me !== null && !legacy(s) ? " · " + label(s, me) : "");
    }
    $("progress").textContent = "step " + Math.min(done + 1, s.steps.length) + " of " + s.steps.length;
    $("elapsed").textContent = s.elapsed.toFixed(1);
    $("planned").textContent = s.planned.toFixed(1);
    const badge = $("status");
    badge.textContent = s.status;
    badge.className = "badge " + s.status;
    if (listing) return;
    const step = me === null ? null : operatorStep(s, me);
    const active = step && (step.status === "active" || step.status === "failed");
    const instruction = $("instruction"), note = $("note"), who = $("who");
    const alone = legacy(s);   // one operator and one robot: the paper's words
    note.className = "";
    if (me === null) {
      who.textContent = "";
      instruction.textContent = "No operator named " + asked + " in this cell";
      note.textContent = "the team: " + operators(s).map((a) => a.name).join(", ");
    } else if (s.status === "completed") {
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
      who.textContent = isRobot(s, step.agent) ? label(s, step.agent) + " stopped · step " + step.index + ": check the block"
        : active ? label(s, me) + " · step " + step.index : "Next for you · step " + step.index;
      instruction.textContent = step.text;
      note.textContent = active ? (s.plan_version > 1 ? "new plan " + s.plan_version +
        ": the cell differed from the plan" : "") : alone ? "wait: the robot works first" : "wait: the steps before it first";
    } else {
      who.textContent = "";
      instruction.textContent = alone ? "Nothing more for you: the robot finishes" : "Nothing more for you: the others finish";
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
    const open = s.status !== "replanning" && !["completed", "failed", "stopped"].includes(s.status);
    const canPress = active && open;
    $("done").disabled = !canPress;
    $("done").dataset.step = canPress ? step.index : "";
    $("problem-button").disabled = !canPress || s.status === "paused";
    showChoices(s, me, step && step.agent === me ? step : null, open);
    showAnswer();
    showCamera();
    showRobots(s);
    drawTable(s, step && active ? step : null);
    if (pressed) {
      const was = s.steps[pressed.index - 1];
      if (s.plan_version !== pressed.version || (was && was.status === "done")) {
        window.bwplanLatencies.push(performance.now() - pressed.t);
        pressed = null;
      }
    }
  }

  const label = (s, name) => (agents(s).find((a) => a.name === name) || { label: name }).label;

  function item(list, text, button, extra) {
    const li = document.createElement("li");
    const span = document.createElement("span");
    span.textContent = text;
    li.appendChild(span);
    if (button) li.appendChild(button);
    if (extra) li.appendChild(extra);
    list.appendChild(li);
    return li;
  }

  function choiceButton(text, cls, index, enabled, onClick) {
    const b = document.createElement("button");
    b.type = "button";
    b.className = cls;
    b.textContent = text;
    b.dataset.step = index;
    b.disabled = !enabled;
    b.addEventListener("click", () => { if (!b.disabled) onClick(index, b); });
    return b;
  }

  // "Not me" beside the operator's step and each next one (disabled, and why, where no one
  // else may do it); "I'll take it" beside the next steps of others this operator may do.
  // Only with a team's state (agents, allocation_version) and the cell's team (the scene).
  function showChoices(s, me, step, open) {
    const can = me !== null && s.agents && scene && open;
    const notMe = $("not-me"), why = $("why");
    notMe.hidden = !(can && step);
    why.hidden = true;
    if (can && step) {
      const hand = team.handOn(s, scene, step, me);
      notMe.disabled = !hand.ok;
      notMe.dataset.step = step.index;
      why.hidden = hand.ok;
      why.textContent = hand.why;
    }
    const queue = can ? team.queue(s, me).next.filter((x) => !step || x.index !== step.index) : [];
    const next = $("mine-next");
    next.replaceChildren();
    for (const x of queue) {
      const hand = team.handOn(s, scene, x, me);
      const reason = hand.ok ? null : document.createElement("small");
      if (reason) reason.textContent = hand.why;
      item(next, "step " + x.index + ": " + x.text, choiceButton("Not me", "not-me", x.index, hand.ok, refuse), reason);
    }
    $("mine").hidden = !queue.length;
    const offers = can ? team.offers(s, me) : [];
    const list = $("offers-list");
    list.replaceChildren();
    for (const x of offers) {
      item(list, "step " + x.index + " (" + label(s, x.agent) + "): " + x.text, choiceButton("I'll take it", "take", x.index, true, take));
    }
    $("offers").hidden = !offers.length;
  }

  // what the robots do: the legacy robot's two lines, or a line per robot of a team
  function showRobots(s) {
    const many = robots(s).length > 1;
    $("robot-now").parentElement.hidden = many;
    $("robot-next").parentElement.hidden = many;
    $("robot-now").textContent = s.robot.now || "idle";
    $("robot-next").textContent = s.robot.next || "–";
    const list = $("robots");
    list.hidden = !many;
    list.replaceChildren();
    if (!many) return;
    for (const r of robots(s)) {
      const q = team.queue(s, r.name);
      item(list, r.label + ": " + (q.now ? "now step " + q.now.index + ", " + q.now.text : "idle") +
           (q.next.length ? " · next " + q.next.map((x) => x.index).join(", ") : ""));
    }
  }

  // the team's list: each operator's screen (the token stays in this tab), the robots, the twin
  function showTeam(s) {
    const ops = $("team-operators"), bots = $("team-robots");
    ops.replaceChildren();
    for (const a of operators(s)) {
      const li = document.createElement("li"), link = document.createElement("a"), what = document.createElement("span");
      link.href = "/?agent=" + encodeURIComponent(a.name);
      link.textContent = a.label + "'s screen";
      const q = team.queue(s, a.name);
      what.textContent = q.now ? " · now step " + q.now.index : q.next.length ? " · next step " + q.next[0].index : " · nothing more";
      li.append(link, what);
      ops.appendChild(li);
    }
    bots.replaceChildren();
    for (const r of robots(s)) {
      const q = team.queue(s, r.name);
      item(bots, r.label + (r.driver ? " (" + r.driver + ")" : "") + ": " +
           (q.now ? "now step " + q.now.index : "idle") + (q.next.length ? " · next " + q.next.map((x) => x.index).join(", ") : ""));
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
    // the plan it was pressed on: after a replan, the same step number is another move; in a
    // team, whose step it is (the executive checks it; a stopped robot's step names no one)
    const me = whose(state), step = state.steps[index - 1];
    const body = { plan_version: state.plan_version };
    if (state.agents && me !== null && step && step.agent === me) body.agent = me;
    api("/api/steps/" + index + "/done", body).then((r) => {
      if (r.ok) render(r.data); else refused(r);
    });
  }

  // "Not me" and "I'll take it": the executive re-allocates and answers the new state, or
  // 409 with why not (the screen shows it, and the state now)
  function refuse(index, button) { choice(index, button, "refuse", team.refuseBody(state, whose(state))); }
  function take(index, button) { choice(index, button, "take", team.takeBody(state, whose(state))); }
  function choice(index, button, what, body) {
    if (!state || whose(state) === null) return;
    button.disabled = true;
    answer = null;
    api("/api/steps/" + index + "/" + what, body).then((r) => {
      if (r.ok) { render(r.data); return; }
      answer = { text: r.data.error || "refused", at: performance.now() };
      refresh().then(() => showAnswer());
    });
  }

  // a refused choice's reason, kept on screen a while across the updates that follow
  let answer = null;
  const ANSWER_SHOWN = 8000;   // ms
  function showAnswer() {
    if (!answer || performance.now() - answer.at > ANSWER_SHOWN) { answer = null; return; }
    $("note").textContent = answer.text;
    $("note").className = "alert";
  }

  function refresh() { return api("/api/state").then((r) => { if (r.ok) render(r.data); }); }

  $("done").addEventListener("click", press);
  $("not-me").addEventListener("click", () => {
    const b = $("not-me");
    if (!b.disabled) refuse(Number(b.dataset.step), b);
  });
  document.addEventListener("keydown", (e) => {
    if (e.target.tagName === "INPUT") return;
    if (e.target.tagName === "BUTTON" && e.target.id !== "done") return;   // that button's own press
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
     "placed", "mistake", "deviation", "replanned", "completed", "stopped", "recovered", "refused", "taken"]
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
  // the cell's team (who cannot handle or reach what), then the state
  api("/api/scene").then((r) => { if (r.ok) scene = r.data; refresh(); });
})();
