// Who does what in a team, read from the executive's state and the cell's scene: the pure part
// the operator screen and the twin share (an agent's steps, whether "Not me" can hand a step
// on and why not, what "I'll take it" offers). It calls nothing: door.js makes the calls.
"use strict";
window.bwplanTeam = (function () {
  // a block or place in the screen's words: "block 3", "place 2"
  function named(s, name) {
    const b = s.blocks.findIndex((x) => x.name === name);
    if (b >= 0) return "block " + (b + 1);
    const p = s.places.indexOf(name);
    return p >= 0 ? "place " + (p + 1) : name;
  }

  // the agent's entry of the state (`agents`: now, next), or null
  function agent(s, name) {
    return (s.agents || []).find((a) => a.name === name) || null;
  }

  function step(s, index) {
    return index === null || index === undefined ? null : s.steps[index - 1] || null;
  }

  // the agent's active step, then its next waiting ones (up to three), from the state
  function queue(s, name) {
    const a = agent(s, name);
    if (!a) return { now: null, next: [] };
    return { now: step(s, a.now), next: a.next.map((i) => step(s, i)).filter(Boolean) };
  }

  // The place at the foot of each tower step `index` touches (its block's and its target's),
  // as the plan has them just before that step: the state now with every step not done before
  // it applied in the plan's order (the order the cell works in).
  function touched(s, index) {
    const B = s.B.slice(), P = s.P.slice();
    const number = (name) => s.blocks.findIndex((x) => x.name === name) + 1;
    const foot = (b) => {
      for (let p = 0; p < P.length; p++)
        for (let x = P[p]; x; x = B[x - 1]) if (x === b) return p;
      return -1;
    };
    const target = (to) => {
      const p = s.places.indexOf(to);
      return p >= 0 ? { place: p } : { block: number(to) };
    };
    const move = (b, to) => {
      const under = B.indexOf(b);
      if (under >= 0) B[under] = 0; else if (P.indexOf(b) >= 0) P[P.indexOf(b)] = 0;
      const t = target(to);
      if (t.place !== undefined) P[t.place] = b; else B[t.block - 1] = b;
    };
    for (const x of s.steps) {
      if (x.index >= index) break;
      if (x.status !== "done") move(number(x.block), x.to);
    }
    const here = s.steps[index - 1], t = target(here.to);
    const places = [foot(number(here.block)), t.place !== undefined ? t.place : foot(t.block)];
    return [...new Set(places.filter((p) => p >= 0))].sort((a, b) => a - b).map((p) => s.places[p]);
  }

  // Why `who` (a scene agent: cannot_handle, cannot_reach) may not do step `index`, or "".
  function refusal(s, scene, who, index) {
    const here = s.steps[index - 1];
    if ((who.cannot_handle || []).includes(here.block)) return who.label + " cannot handle " + named(s, here.block);
    const out = touched(s, index).filter((p) => (who.cannot_reach || []).includes(p));
    return out.length ? who.label + " cannot reach " + out.map((p) => named(s, p)).join(", ") : "";
  }

  // "Not me" on `me`'s step: {ok: true}, or {ok: false, why} when no other agent may do it.
  function handOn(s, scene, here, me) {
    const others = (here.able || []).filter((n) => n !== me);
    if (others.length) return { ok: true, why: "" };
    const reasons = scene.agents.filter((a) => a.name !== me).map((a) => refusal(s, scene, a, here.index))
      .filter(Boolean);
    return { ok: false, why: "Only you can do step " + here.index + (reasons.length ? ": " + reasons.join("; ") : "") };
  }

  // "I'll take it": the next waiting steps of every other agent that `me` may do, by index.
  function offers(s, me) {
    const found = [];
    for (const a of s.agents || []) {
      if (a.name === me) continue;
      for (const i of a.next) {
        const x = step(s, i);
        if (x && x.status === "waiting" && (x.able || []).includes(me)) found.push(x);
      }
    }
    return found.sort((a, b) => a.index - b.index);
  }

  // the bodies of the two requests, naming the plan and the allocation they were made on
  function refuseBody(s, me) {
    return { plan_version: s.plan_version, allocation_version: s.allocation_version, agent: me };
  }
  function takeBody(s, me) {
    return { agent: me, plan_version: s.plan_version, allocation_version: s.allocation_version };
  }

  return { named, agent, queue, touched, refusal, handOn, offers, refuseBody, takeBody };
})();
