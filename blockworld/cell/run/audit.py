"""The whole-log check: a log is believed only if every line fits, before anything replays it.

Three layers, each line in order (a failure names the line: `FILE:LINE: what is wrong`):

1. The chain: line k has `seq` k and `prev`, the SHA-256 of line k-1's bytes (`""` on line
   1). A removed, repeated, reordered or edited line breaks it. The chain has no key: it
   finds damage and careless edits, not a forger who recomputes every hash (see
   docs/security.md).
2. The schema: each kind's fields with their types (`FIELDS`).
3. The physics and the run's rules, replayed on the blocks and places the `started` event
   names: a step is dispatched only while waiting, done only once and only after it was
   dispatched, each move takes a free block from where it stands onto a free location, an
   observed or deviating state is one a real table can be in, plan versions go up by one,
   nothing follows the end of a run, cell time never goes back.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from typing import Any

from ...hrc.cellfile import NAME as AGENT_NAME
from ...task.world import World
from .state import why_not_physical

NUMBER, TEXT, FLAG, WHOLE = "number", "text", "flag", "whole"
VECTOR, OBJECT, MAYBE_TEXT, MAYBE_WHOLE, ANY = "vector", "object", "text|null", "whole|null", "any"
FIELDS: dict[str, dict[str, str]] = {
    "started": {
        "problem": TEXT,
        "problem_sha256": TEXT,
        "name": TEXT,
        "domain": MAYBE_TEXT,
        "planner": TEXT,
        "heuristic": TEXT,
        "policy": TEXT,
        "objective": TEXT,
        "cell": TEXT,
        "robot": TEXT,
        "operator": TEXT,
        "speed": NUMBER,
        "seed": MAYBE_WHOLE,
        "blocks": "names",
        "places": "names",
        "B": VECTOR,
        "P": VECTOR,
        "schedule": OBJECT,
        "planned": NUMBER,
        "team": OBJECT,  # agent name -> kind, in the cell file's order (left out before teams)
    },
    "resumed": {"downtime": NUMBER, "overrides": OBJECT},
    "dispatched": {"plan_version": WHOLE, "index": WHOLE, "agent": TEXT},
    "done": {"plan_version": WHOLE, "index": WHOLE, "by": TEXT},
    "failed": {"plan_version": WHOLE, "index": WHOLE, "reason": TEXT, "retry": FLAG},
    "interrupted": {"plan_version": WHOLE, "index": WHOLE, "reason": TEXT, "then": TEXT},
    "problem": {"plan_version": WHOLE, "index": WHOLE, "reason": TEXT, "to": MAYBE_TEXT},
    "observed": {"B": VECTOR, "P": VECTOR, "matches": FLAG},
    "placed": {"plan_version": WHOLE, "index": WHOLE, "placed": FLAG},
    "mistake": {"plan_version": WHOLE, "index": MAYBE_WHOLE, "expected": ANY, "moved": ANY},
    "deviation": {"B": VECTOR, "P": VECTOR, "expected": OBJECT},
    "replanned": {"plan_version": WHOLE, "schedule": OBJECT, "planned": NUMBER},
    "completed": {"measured": NUMBER, "planned": NUMBER},
    "stopped": {"status": TEXT, "reason": TEXT},
    "recovered": {"reason": TEXT, "since": NUMBER},
    # a re-allocation: allocation is [[agent, planned_start, planned_end]] by step index
    "refused": {
        "plan_version": WHOLE,
        "allocation_version": WHOLE,
        "index": WHOLE,
        "agent": TEXT,
        "to": TEXT,
        "allocation": ANY,
    },
    "taken": {
        "plan_version": WHOLE,
        "allocation_version": WHOLE,
        "index": WHOLE,
        "agent": TEXT,
        "from": TEXT,
        "allocation": ANY,
    },
}
KINDS = tuple(FIELDS)
COMMON = {"event": TEXT, "seq": WHOLE, "prev": TEXT, "t": NUMBER, "wall": NUMBER}
STEP_FIELDS = {
    "index": WHOLE,
    "agent": TEXT,
    "block": TEXT,
    "from": TEXT,
    "to": TEXT,
    "planned_start": NUMBER,
    "planned_end": NUMBER,
}


class LogDamage(Exception):
    """What is wrong with one line (the reader adds the file and line)."""


def line_hash(raw: bytes) -> str:
    return hashlib.sha256(raw).hexdigest()


def _fits(value: Any, kind: str) -> bool:
    whole = isinstance(value, int) and not isinstance(value, bool)
    text = isinstance(value, str)
    return {
        NUMBER: (whole or isinstance(value, float)) and value == value and abs(value) < 1e12,
        TEXT: text,
        FLAG: isinstance(value, bool),
        WHOLE: whole,
        MAYBE_TEXT: value is None or text,
        MAYBE_WHOLE: value is None or whole,
        VECTOR: isinstance(value, list)
        and all(isinstance(v, int) and not isinstance(v, bool) for v in value),
        "names": isinstance(value, list) and all(isinstance(v, str) for v in value),
        OBJECT: isinstance(value, dict),
        ANY: True,
    }[kind]


def check_fields(event: Any) -> None:
    """The schema: LogDamage naming the first field that is missing or of the wrong type."""
    if not isinstance(event, dict):
        raise LogDamage("not a JSON object")
    kind = event.get("event")
    if kind not in FIELDS:
        raise LogDamage(f"unknown event {kind!r}" if isinstance(kind, str) else "no event kind")
    # "objective" is left out by logs of runs for the fewest moves written before it existed
    optional = {"resumed": {"downtime", "overrides"}, "started": {"objective", "team"}}.get(
        kind, set()
    )
    for name, wanted in {**COMMON, **FIELDS[kind]}.items():
        if name not in event:
            if name in optional:
                continue
            raise LogDamage(f"{kind} event without its {name!r} field")
        if not _fits(event[name], wanted):
            raise LogDamage(
                f"{kind} event: {name!r} must be {wanted}, got {str(event[name])[:40]!r}"
            )


@dataclass
class _Step:
    agent: str
    role: str  # "human" or "robot": the step view's `role`, the agent's name in older logs
    block: str
    source: str
    target: str
    status: str = "waiting"  # waiting | active | done | failed


def _steps(schedule: dict[str, Any]) -> dict[int, _Step]:
    rows = schedule.get("steps")
    if not isinstance(rows, list) or not rows:
        raise LogDamage("schedule without steps")
    steps: dict[int, _Step] = {}
    for row in rows:
        if not isinstance(row, dict) or not all(
            k in row and _fits(row[k], t) for k, t in STEP_FIELDS.items()
        ):
            raise LogDamage("schedule step without index, agent, block, from, to or planned times")
        role = row.get("role", row["agent"])  # logs before teams: the agent is its role
        if (
            not AGENT_NAME.fullmatch(row["agent"])
            or role not in ("human", "robot")
            or row["index"] != len(steps) + 1
        ):
            raise LogDamage(
                f"schedule step {row['index']}: agent {row['agent']!r}, role {role!r} "
                "or index out of order"
            )
        steps[row["index"]] = _Step(row["agent"], role, row["block"], row["from"], row["to"])
    return steps


@dataclass
class Audit:
    """The run as far as the log has gone; `check(event)` takes the next line or raises."""

    world: World | None = None
    entries: list[int] = field(default_factory=list)
    version: int = 0
    allocation: int = 1  # the plan version's allocation version
    agents: dict[str, str] = field(default_factory=dict)  # the team: name -> role
    steps: dict[int, _Step] = field(default_factory=dict)
    t: float = 0.0
    ended: str | None = None  # "completed" or "failed": nothing may follow

    def check(self, event: dict[str, Any]) -> None:
        kind = event["event"]
        if (kind == "started") != (self.world is None):
            raise LogDamage("the first event must be 'started', and only the first")
        if self.ended:
            raise LogDamage(f"{kind} event after the run {self.ended}")
        if event["t"] < self.t - 1e-6:
            raise LogDamage(f"cell time goes back from {self.t} to {event['t']}")
        self.t = event["t"]
        getattr(self, f"_{kind}", lambda e: None)(event)

    # ---------------------------------------------------------------- per kind
    def _started(self, e: dict[str, Any]) -> None:
        if (
            not e["blocks"]
            or not e["places"]
            or len(set(e["blocks"] + e["places"])) != len(e["blocks"]) + len(e["places"])
        ):
            raise LogDamage("started: blocks and places must be distinct names")
        self.world = World(tuple(e["blocks"]), tuple(e["places"]), (None,) * len(e["blocks"]))
        self.entries = self._physical(e["B"], e["P"], "started")
        self.version, self.steps = 1, _steps(e["schedule"])
        team = e.get("team", {"human": "human", "robot": "robot"})
        if not team or not all(
            isinstance(k, str) and AGENT_NAME.fullmatch(k) and v in ("human", "robot")
            for k, v in team.items()
        ):
            raise LogDamage("started: team must map agent names to human or robot")
        self.agents = dict(team)
        self._team_steps()

    def _team_steps(self) -> None:
        for index, step in self.steps.items():
            if self.agents.get(step.agent) != step.role:
                raise LogDamage(
                    f"schedule step {index}: {step.agent!r} is no {step.role} of the run"
                )

    def _physical(self, b: list[int], p: list[int], kind: str) -> list[int]:
        world = self.world
        assert world is not None
        if len(b) != world.n or len(p) != world.m or not all(0 <= v <= world.n for v in b + p):
            raise LogDamage(
                f"{kind}: B must have {world.n} and P {world.m} entries, each 0..{world.n}"
            )
        why = why_not_physical(world, b + p)
        if why:
            raise LogDamage(f"{kind}: no table is in that state: {why}")
        return b + p

    def _step(self, e: dict[str, Any], *allowed: str) -> _Step:
        if e["plan_version"] != self.version:
            raise LogDamage(
                f"{e['event']} for plan version {e['plan_version']}, "
                f"the current one is {self.version}"
            )
        step = self.steps.get(e["index"])
        if step is None:
            raise LogDamage(
                f"{e['event']} for step {e['index']}: plan version {self.version} has "
                f"steps 1..{len(self.steps)}"
            )
        if step.status not in allowed:
            raise LogDamage(f"{e['event']} for step {e['index']}, which is {step.status}")
        return step

    def _dispatched(self, e: dict[str, Any]) -> None:
        step = self._step(e, "waiting", "failed")
        if e["agent"] != step.agent:
            raise LogDamage(
                f"dispatched step {e['index']} to {e['agent']}, it is the {step.agent}'s"
            )
        step.status = "active"

    def _done(self, e: dict[str, Any]) -> None:
        step = self._step(e, "active", "failed")
        world = self.world
        assert world is not None
        try:
            x, y, z = world.index(step.block), world.index(step.source), world.index(step.target)
        except KeyError as err:
            raise LogDamage(f"step {e['index']} names {err}, which the run does not have") from None
        if self.entries[y] != x + 1 or self.entries[x] != 0 or self.entries[z] != 0 or x == z:
            raise LogDamage(
                f"done for step {e['index']}: moving {step.block} from {step.source} to "
                f"{step.target} is not possible in the state the log has reached"
            )
        self.entries[y], self.entries[z] = 0, x + 1
        step.status = "done"

    def _failed(self, e: dict[str, Any]) -> None:
        step = self._step(e, "active")
        if not e["retry"]:
            step.status = "failed"

    def _interrupted(self, e: dict[str, Any]) -> None:
        step = self._step(e, "active")
        step.status = "failed" if e["then"] == "ask" else "waiting"

    def _problem(self, e: dict[str, Any]) -> None:
        step = self._step(e, "active")
        if step.role != "human":
            raise LogDamage(f"problem for step {e['index']}, a robot step")
        if e["to"] is not None:
            if self.agents.get(e["to"]) != "robot":
                raise LogDamage(f"problem: step {e['index']} to {e['to']!r}, no robot of the run")
            step.agent, step.role, step.status = e["to"], "robot", "waiting"

    def _reallocation(self, e: dict[str, Any], who: str) -> None:
        """`refused` and `taken`: the new allocation names every step of the plan; only
        waiting steps and the operator step given up change agent."""
        step = self._step(e, "waiting", "active")
        if step.status == "active" and step.role != "human":
            raise LogDamage(f"{e['event']} for step {e['index']}, a robot step under way")
        if e["allocation_version"] != self.allocation + 1:
            raise LogDamage(
                f"{e['event']} to allocation version {e['allocation_version']} after "
                f"version {self.allocation}"
            )
        rows = e["allocation"]
        if not isinstance(rows, list) or len(rows) != len(self.steps):
            raise LogDamage(f"{e['event']}: the allocation must name all {len(self.steps)} steps")
        for index, row in enumerate(rows, 1):
            if (
                not isinstance(row, list)
                or len(row) != 3
                or not isinstance(row[0], str)
                or not all(_fits(v, NUMBER) for v in row[1:])
            ):
                raise LogDamage(f"{e['event']}: step {index}'s row must be [agent, start, end]")
            if row[0] not in self.agents:
                raise LogDamage(f"{e['event']}: step {index} to {row[0]!r}, no agent of the run")
            other = self.steps[index]
            if other.agent != row[0] and other.status != "waiting" and index != e["index"]:
                raise LogDamage(f"{e['event']}: step {index}, {other.status}, changes agent")
        if rows[e["index"] - 1][0] != e[who]:
            raise LogDamage(f"{e['event']}: step {e['index']} is not given to {e[who]}")
        if step.status == "active":
            step.status = "waiting"
        for index, row in enumerate(rows, 1):
            self.steps[index].agent = row[0]
            self.steps[index].role = self.agents[row[0]]
        self.allocation = e["allocation_version"]

    def _refused(self, e: dict[str, Any]) -> None:
        self._reallocation(e, "to")

    def _taken(self, e: dict[str, Any]) -> None:
        self._reallocation(e, "agent")

    def _placed(self, e: dict[str, Any]) -> None:
        step = self._step(e, "active")
        if step.role != "human":
            raise LogDamage(f"placed for step {e['index']}, a robot step")

    def _mistake(self, e: dict[str, Any]) -> None:
        if e["plan_version"] != self.version:
            raise LogDamage(
                f"mistake in plan version {e['plan_version']}, the current one is {self.version}"
            )

    def _observed(self, e: dict[str, Any]) -> None:
        self._physical(e["B"], e["P"], "observed")

    def _deviation(self, e: dict[str, Any]) -> None:
        self.entries = self._physical(e["B"], e["P"], "deviation")

    def _replanned(self, e: dict[str, Any]) -> None:
        if e["plan_version"] != self.version + 1:
            raise LogDamage(
                f"replanned to version {e['plan_version']} after version {self.version}"
            )
        self.version, self.steps = e["plan_version"], _steps(e["schedule"])
        self.allocation = 1
        self._team_steps()

    def _completed(self, e: dict[str, Any]) -> None:
        left = [i for i, s in self.steps.items() if s.status != "done"]
        if left:
            raise LogDamage(f"completed with steps {left} of plan version {self.version} not done")
        self.ended = "completed"

    def _stopped(self, e: dict[str, Any]) -> None:
        if e["status"] not in ("stopped", "failed"):
            raise LogDamage(f"stopped with status {e['status']!r} (stopped or failed)")
        if e["status"] == "failed":
            self.ended = "failed"
