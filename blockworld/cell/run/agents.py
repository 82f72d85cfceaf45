"""Each agent's share of a run, from its event log: for `bwplan report`.

An agent is busy from the `dispatched` that hands it a step until that step is done, given
up (`refused`, `taken`: an operator's active step goes back to waiting), handed to a robot
(`problem` with `to`), cut off (`interrupted`), or the run stops; a resumed run picks up the
steps held at the stop again where it goes on. Planned time is the sum of the planned seconds
of the steps the report lists as the agent's (their last allocation); utilisation is busy
time over the run's time so far, less the time it was down between a stop and its resume.
Refusals and takes count the `refused` and `taken` events an agent gave (`agent`).

The team is the `started` event's `team` (name -> kind, in the cell file's order); a log
written before teams has none: its agents are `human` and `robot`. An agent the team does
not name but the steps do (it cannot happen in a log the audit passed) is listed after.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

LEGACY_TEAM = {"human": "human", "robot": "robot"}


@dataclass(frozen=True)
class AgentFigures:
    name: str
    kind: str  # "human" (an operator) or "robot"
    planned: float  # seconds: the planned times of its steps
    busy: float  # seconds it held a step
    utilisation: float | None  # busy / the run's time; None for a run of no time
    done: int  # steps it finished
    refusals: int  # steps it gave up (`refused`)
    takes: int  # steps it took from another agent (`taken`)

    def as_json(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "kind": self.kind,
            "planned": round(self.planned, 3),
            "measured": round(self.busy, 3),
            "utilisation": None if self.utilisation is None else round(self.utilisation, 4),
            "steps_done": self.done,
            "refusals": self.refusals,
            "takes": self.takes,
        }


class ReportedStep(Protocol):
    """What a row needs of a step of the report (`report.MeasuredStep`, which imports this)."""

    agent: str
    planned: float
    end: float | None


def team_of(started: dict[str, Any]) -> dict[str, str]:
    """The run's agents and their kinds, in the cell file's order."""
    team = started.get("team")
    return dict(team) if isinstance(team, dict) and team else dict(LEGACY_TEAM)


def busy_seconds(events: Sequence[dict[str, Any]]) -> tuple[dict[str, float], float]:
    """Seconds each agent held a step, from the events' times (module docstring), and the
    cell seconds the run was down: the clock runs on across a stop, so the first event after
    a `resumed` is where the run goes on (the steps held at the stop are held again from it)."""
    busy: dict[str, float] = {}
    held: dict[tuple[Any, Any], tuple[str, float]] = {}  # (plan version, index) -> (agent, since)
    paused: dict[tuple[Any, Any], str] = {}  # held at a stop: picked up again after the resume
    down, resumed_at = 0.0, None  # the cell seconds down; the resume's time, until the next event

    def release(key: tuple[Any, Any], t: float) -> None:
        if key in held:
            agent, since = held.pop(key)
            busy[agent] = busy.get(agent, 0.0) + max(0.0, t - since)

    for e in events[1:]:
        kind, key, t = e["event"], (e.get("plan_version"), e.get("index")), e["t"]
        if resumed_at is not None and kind != "resumed":
            down += max(0.0, t - resumed_at)
            for k, agent in paused.items():
                held[k] = (agent, t)
            paused.clear()
            resumed_at = None
        if kind == "dispatched":
            if key in held and held[key][0] == e["agent"]:
                continue  # taken up again by the same agent: it held it all along
            release(key, t)
            held[key] = (e["agent"], t)
        elif kind in ("done", "refused", "taken", "interrupted"):
            release(key, t)
        elif kind == "problem" and e.get("to"):
            release(key, t)
        elif kind == "stopped":
            for k in list(held):
                paused[k] = held[k][0]
                release(k, t)
        elif kind == "resumed":
            resumed_at = t
        elif kind == "replanned":
            for k in [k for k in held if k[0] != e["plan_version"]]:
                release(k, t)  # a step of the old plan ends with it
    end = events[-1]["t"]
    for k in list(held):
        release(k, end)  # still under way when the log ends
    return busy, down


def agent_figures(
    events: Sequence[dict[str, Any]], steps: Sequence[ReportedStep], run_time: float
) -> list[AgentFigures]:
    """One row per agent of the run (module docstring); `steps` as the report lists them."""
    team = team_of(events[0])
    for m in steps:
        team.setdefault(m.agent, m.agent if m.agent in LEGACY_TEAM else "?")
    busy, down = busy_seconds(events)
    running = run_time - down
    gave = {
        kind: [e["agent"] for e in events if e["event"] == kind] for kind in ("refused", "taken")
    }
    rows = []
    for name, kind in team.items():
        mine = [m for m in steps if m.agent == name]
        rows.append(
            AgentFigures(
                name,
                kind,
                sum(m.planned for m in mine),
                busy.get(name, 0.0),
                busy.get(name, 0.0) / running if running > 0 else None,
                sum(m.end is not None for m in mine),
                gave["refused"].count(name),
                gave["taken"].count(name),
            )
        )
    return rows
