"""`bwplan report LOG`: what really happened in a run, from its event log alone.

Per step: agent, instruction, planned and measured seconds (dispatched to done, in cell
seconds: wall seconds x --speed, so comparable with the plan), failures; then the totals,
as Table II gives them, each agent's share (`agents`), and the deviations and replans.
A re-allocation (`refused`, `taken`) gives steps their new agent and planned times; an
operator's active step given up starts again when it is next dispatched, and so does (in a
log written since teams, whose `started` names the team) one handed to a robot after a
problem; logs written before keep the operator's start, as their reports always had it.
`fit_cell` turns the measured means per agent and action kind into a cell file, so the next
plan uses this cell's times.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from statistics import mean
from typing import Any

from ...hrc.cellfile import (
    ACTION_KINDS,
    MAX_SECONDS,
    Agent,
    CellFile,
    camera_lines,
    label,
    layout_lines,
)
from .agents import LEGACY_TEAM, AgentFigures, agent_figures
from .log import read_events


@dataclass
class MeasuredStep:
    version: int
    index: int
    agent: str
    kind: str
    text: str
    planned: float
    start: float | None = None
    end: float | None = None
    failures: int = 0
    problems: list[str] = field(default_factory=list)
    block: str = ""  # the block moved and where to: what a per-block or per-place time names
    target: str = ""

    @property
    def seconds(self) -> float | None:
        return None if self.start is None or self.end is None else self.end - self.start


@dataclass
class RunReport:
    name: str
    policy: str
    planned: float  # the current plan's end: when it began + its total or makespan
    measured: float | None  # end of the run, None when it did not end
    status: str
    steps: list[MeasuredStep]
    deviations: list[dict[str, Any]]
    replans: list[dict[str, Any]]
    warnings: list[str]
    downtime: float = 0.0  # wall seconds the run was down between a stop and --resume
    interrupted: int = 0  # robot steps cut off by a stop, marked on --resume
    mistakes: list[dict[str, Any]] = field(
        default_factory=list
    )  # the digital twin's wrong placements
    held: list[dict[str, Any]] = field(default_factory=list)  # `recovered`: the log took no write
    agents: list[AgentFigures] = field(default_factory=list)  # each agent's share (agents.py)
    reallocations: int = 0  # `refused` and `taken` events

    @property
    def shown(self) -> list[MeasuredStep]:
        """The steps a report lists: every step but those of a plan replaced before they
        started."""
        current = len(self.replans) + 1
        return [
            m
            for m in self.steps
            if m.start is not None or m.end is not None or m.version >= current
        ]


def analyse(events: list[dict[str, Any]], warnings: Sequence[str] = ()) -> RunReport:
    started = events[0]
    steps: dict[
        tuple[int | None, int | None], MeasuredStep
    ] = {}  # (plan version, step index) as logged
    deviations, replans, mistakes, held, status, measured = [], [], [], [], "running", None
    reallocations = 0
    teamed = "team" in started  # written since teams: a step handed on is measured anew
    planned, downtime, interrupted = started["schedule"]["makespan"], 0.0, 0

    def add_schedule(version: int, schedule: dict[str, Any]) -> None:
        for s in schedule["steps"]:
            steps[version, s["index"]] = MeasuredStep(
                version,
                s["index"],
                s["agent"],
                s["kind"],
                s["text"],
                s["planned_end"] - s["planned_start"],
                block=s["block"],
                target=s["to"],
            )

    add_schedule(1, started["schedule"])
    for e in events[1:]:
        kind, key = e["event"], (e.get("plan_version"), e.get("index"))
        if kind == "dispatched":
            step = steps[key]
            if teamed and step.agent != e["agent"]:  # handed on after a problem: the new agent's
                step.text, step.start = _reworded(step.text, step.agent, e["agent"]), None
            if step.start is None:  # taken up again after an interruption: from the first
                step.start = e["t"]
            step.agent = e["agent"]
        elif kind == "interrupted":
            interrupted += 1
        elif kind == "done":
            steps[key].end = e["t"]
        elif kind == "failed":
            steps[key].failures += 1
        elif kind == "problem":
            steps[key].problems.append(e["reason"])
        elif kind == "mistake":
            mistakes.append(e)
        elif kind == "deviation":
            deviations.append(e)
        elif kind == "replanned":
            replans.append(e)
            add_schedule(e["plan_version"], e["schedule"])
            planned = e["t"] + e["planned"]
        elif kind == "completed":
            status, measured, planned = "completed", e["measured"], e["planned"]
        elif kind == "stopped":
            status, measured = e["status"], e["t"]
        elif kind == "resumed":
            status, downtime = "running", downtime + e.get("downtime", 0.0)
        elif kind == "recovered":
            held.append(e)
        elif kind in ("refused", "taken"):
            reallocations += 1
            given = steps[key]
            if given.start is not None and given.end is None:
                given.start = None  # an operator's active step given up: nothing was done
            for index, (agent, start, end) in enumerate(e["allocation"], 1):
                step = steps[e["plan_version"], index]
                if step.agent != agent:
                    step.text = _reworded(step.text, step.agent, agent)
                step.agent, step.planned = agent, end - start
    report = RunReport(
        started["name"],
        started["policy"],
        planned,
        measured,
        status,
        list(steps.values()),
        deviations,
        replans,
        list(warnings),
        downtime,
        interrupted,
        mistakes,
        held,
        reallocations=reallocations,
    )
    run_time = measured if measured is not None else events[-1]["t"]
    report.agents = agent_figures(events, report.shown, run_time)
    return report


def _reworded(text: str, old: str, new: str) -> str:
    """An instruction addressed to its new agent: each starts with the agent's label
    ("Anna, move ...", "Left stacks ..."), as `hrc.instructions` words it."""
    return label(new) + text[len(label(old)) :] if text.startswith(label(old)) else text


def _s(value: float | None) -> str:
    return "-" if value is None else f"{value:.1f}"


def report_lines(report: RunReport) -> list[str]:
    wide = max([5] + [len(a.name) for a in report.agents])  # "human" and "robot" as before
    lines = [
        f"run of {report.name}, policy {report.policy}: {report.status}",
        f"  plan step  {'agent':<{wide}}  planned  measured  fails  instruction",
    ]
    for m in report.shown:
        lines.append(
            f"  v{m.version:<2} {m.index:>4}  {m.agent:<{wide}} {_s(m.planned):>8}"
            f" {_s(m.seconds):>9} {m.failures:>6}  {m.text}"
            + "".join(f" [problem: {p}]" for p in m.problems)
        )
    done = [m for m in report.steps if m.seconds is not None]
    lines.append(
        f"total: planned {_s(report.planned)} s, measured {_s(report.measured)} s"
        f" ({len(done)} steps done, sum of step times {_s(sum(m.seconds or 0.0 for m in done))} s)"
    )
    if report.downtime or report.interrupted:
        lines.append(
            f"down {report.downtime:.1f} s (wall) between stops and resumes, counted in the "
            f"measured time; {report.interrupted} robot step(s) interrupted"
        )
    lines += agent_lines(report.agents, wide)
    if report.mistakes:
        lines.append(f"mistakes: {len(report.mistakes)}")
    for mistake in report.mistakes:
        lines.append("  " + mistake_text(mistake))
    for d in report.deviations:
        lines.append(
            f"deviation at {d['t']:.1f} s: observed B={d['B']} P={d['P']}, "
            f"expected B={d['expected']['B']} P={d['expected']['P']}"
        )
    for r in report.replans:
        lines.append(
            f"replanned at {r['t']:.1f} s: plan version {r['plan_version']}, "
            f"{len(r['schedule']['steps'])} moves, planned {r['planned']:.1f} s more"
        )
    for h in report.held:
        lines.append(
            f"held from {h['since']:.1f} s to {h['t']:.1f} s: the log took no write ({h['reason']})"
        )
    return lines


def agent_lines(agents: list[AgentFigures], wide: int = 5) -> list[str]:
    """Each agent's planned and busy seconds, utilisation, steps done, refusals and takes."""
    lines = [f"per agent:  {'agent':<{wide}}  planned  measured  utilisation  done  refused  taken"]
    for a in agents:
        use = "-" if a.utilisation is None else f"{100 * a.utilisation:.0f} %"
        lines.append(
            f"            {a.name:<{wide}} {_s(a.planned):>8} {_s(a.busy):>9} {use:>12}"
            f" {a.done:>5} {a.refusals:>8} {a.takes:>6}"
        )
    humans, done = operator_share(agents)
    if done:
        share = f"{100 * humans / done:.0f} %"
        lines.append(f"            operators did {humans} of the {done} steps done ({share})")
    return lines


def operator_share(agents: list[AgentFigures]) -> tuple[int, int]:
    """(steps the operators did, steps done): the share `min_operator_share` asked of the
    plan, as reached (an operator's refusal wins over it)."""
    return sum(a.done for a in agents if a.kind == "human"), sum(a.done for a in agents)


def report_json(report: RunReport) -> dict[str, Any]:
    """`bwplan report --json`: the text report's figures, as one object."""
    return {
        "name": report.name,
        "policy": report.policy,
        "status": report.status,
        "planned": round(report.planned, 3),
        "measured": None if report.measured is None else round(report.measured, 3),
        "steps": [
            {
                "plan_version": m.version,
                "index": m.index,
                "agent": m.agent,
                "kind": m.kind,
                "instruction": m.text,
                "planned": round(m.planned, 3),
                "measured": None if m.seconds is None else round(m.seconds, 3),
                "failures": m.failures,
                "problems": m.problems,
            }
            for m in report.shown
        ],
        "agents": [a.as_json() for a in report.agents],
        "operator_share": _share(*operator_share(report.agents)),
        "downtime": round(report.downtime, 3),
        "interrupted": report.interrupted,
        "mistakes": len(report.mistakes),
        "deviations": len(report.deviations),
        "replans": len(report.replans),
        "reallocations": report.reallocations,
        "held": len(report.held),
    }


def _share(humans: int, done: int) -> float | None:
    return round(humans / done, 4) if done else None


def mistake_text(m: dict[str, Any]) -> str:
    """One wrong placement in words: when, at which step, what moved, what was asked."""
    moved = "; ".join(f"{block} from {source} to {target}" for block, source, target in m["moved"])
    asked = " or ".join(f"{block} to {target}" for block, target in m["expected"]) or "nothing"
    step = (
        f"plan v{m['plan_version']} step {m['index']}"
        if m["index"]
        else f"plan v{m['plan_version']}"
    )
    return f"mistake at {m['t']:.1f} s ({step}): moved {moved}; the instruction was {asked}"


def timeline_lines(path: str | Path) -> list[str]:
    events, warnings, _ = read_events(path)
    report = analyse(events, warnings)
    lines = ["measured timeline (cell seconds):"]
    for m in sorted((m for m in report.steps if m.end is not None), key=lambda m: m.start or 0.0):
        lines.append(
            f"  v{m.version} {m.index:>3}. {m.agent:<5} {m.start:7.1f} {m.end:7.1f}  {m.text}"
        )
    lines.append(
        f"{report.status}: measured {_s(report.measured)} s, planned {_s(report.planned)} s"
        + (
            f", {len(report.deviations)} deviation(s), {len(report.replans)} replan(s)"
            if report.deviations
            else ""
        )
        + (f", {len(report.mistakes)} mistake(s)" if report.mistakes else "")
    )
    return lines


def fit_cell(report: RunReport, base: CellFile) -> str:
    """A cell file (TOML text) with the measured mean seconds per agent and kind; kinds this
    run never measured keep the base cell's value, constraints are the base cell's.

    A base with `[agents.NAME]` tables gives one table per agent in its order, each keeping
    every key of the base but the two fitted (`kind`, `driver`, `host`, `base`, the per-block
    and per-place times, probabilities, what it cannot do): a kind's mean then counts only
    the moves no per-block or per-place time covers. A base of `[human]` and `[robot]` gives
    those two tables, the means over every move of the kind, without the overrides."""
    lines = [
        f"# bwplan cell file fitted by `bwplan report --fit-cell` from a run of {report.name}",
        f"# (policy {report.policy}): measured means per agent and action kind; the rest is "
        f"from {base.source}.",
    ]
    for agent in base.agents.values() if base.is_team else (base.agents[n] for n in LEGACY_TEAM):
        team = base.is_team
        table = base.key(agent.name)
        lines += ["", f"[{table}]"]
        if team and table.startswith("agents."):
            lines.append(f'kind = "{agent.kind}"')
            if agent.driver is not None:
                lines.append(f'driver = "{agent.driver}"')
            if agent.host is not None:
                lines.append(f"host = {json.dumps(agent.host)}")
            if agent.base is not None:
                lines.append(f"base = [{', '.join(repr(v) for v in agent.base)}]")
        for kind in ACTION_KINDS:
            values = [
                m.seconds
                for m in report.steps
                if m.seconds is not None
                and m.agent == agent.name
                and m.kind == kind
                and not m.failures
                and not (team and (m.problems or _overridden(agent, m)))
            ]
            value = round(mean(values), 3) if values else agent.durations[kind]
            note = f"mean of {len(values)} measured" if values else "not measured: kept"
            if value > MAX_SECONDS:  # a step left active over a stop: keep the file readable
                value, note = MAX_SECONDS, f"{note}, {value} s cut to the most a cell file allows"
            lines.append(f"{kind} = {value}   # {note}")
        for key in ("drop_probability", "drop_penalty", "mistake_probability", "mistake_penalty"):
            if getattr(agent, key):
                lines.append(f"{key} = {getattr(agent, key)}")
        for key in ("cannot_handle", "cannot_reach"):
            if getattr(agent, key):
                lines.append(f"{key} = [{', '.join(repr(v) for v in sorted(getattr(agent, key)))}]")
        if team:
            lines += _override_lines(table, agent)
    lines += [
        "",
        "[constraints]",
        f"one_agent_per_tower = {str(base.one_agent_per_tower).lower()}",
        f"min_operator_share = {base.min_operator_share}",
    ]
    lines += layout_lines(base.layout)  # a real robot's poses stay with the cell
    lines += camera_lines(base.camera)  # and so does its camera
    return "\n".join(lines) + "\n"


def _overridden(agent: Agent, m: MeasuredStep) -> bool:
    """Whether a per-block or per-place time of the agent gives this move's duration."""
    return m.kind in agent.block_durations.get(m.block, {}) or (
        m.kind == "place" and m.target in agent.place_durations
    )


def _override_lines(table: str, agent: Agent) -> list[str]:
    """The agent's per-block and per-place times, as the base cell gives them."""
    lines = []
    if agent.block_durations:
        lines += ["", f"[{table}.blocks]"]
        for block, kinds in agent.block_durations.items():
            times = ", ".join(f"{kind} = {seconds}" for kind, seconds in kinds.items())
            lines.append(f"{block} = {{ {times} }}")
    if agent.place_durations:
        lines += ["", f"[{table}.places]"]
        lines += [f"{place} = {seconds}" for place, seconds in agent.place_durations.items()]
    return lines
