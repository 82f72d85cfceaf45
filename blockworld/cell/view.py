"""The executive's state as one JSON-ready dict: GET /api/state, every SSE message, the OPC UA
nodes. Built from the executive's fields only; it changes nothing."""

from __future__ import annotations

from typing import TYPE_CHECKING, TypedDict

from .log import Event
from .schedule import StepView
from .state import vectors

if TYPE_CHECKING:
    from .executive import Executive


class RobotView(TypedDict):
    driver: str
    now: str | None  # the robot's step under way (or stopped, awaiting a person)
    next: str | None  # its next waiting step


class BlockView(TypedDict):
    name: str
    number: int  # 1-based, the number B and P hold
    colour: str | None


class Snapshot(TypedDict):
    """What the doors show of a run (the HTTP API's state, every SSE message, the OPC UA
    values): the S(x) vectors as B (blocks' supports' contents) and P (places)."""

    status: str
    seq: int
    reason: str | None
    note: str | None
    camera: dict[str, list[int]] | None  # the camera's last reading, as B and P
    plan_version: int
    steps: list[StepView]
    active: list[int]
    B: list[int]
    P: list[int]
    goal: dict[str, list[int | None]]  # B and P; None where the goal says nothing
    elapsed: float
    planned: float
    speed: float
    operator: str
    robot: RobotView
    problem: str
    blocks: list[BlockView]
    places: list[str]
    mistakes: int
    mistake: Event | None


def snapshot(executive: Executive) -> Snapshot:
    world, schedule = executive.world, executive.schedule
    b, p = vectors(world, executive.state)
    gb, gp = executive.goal.vectors(world)
    steps = [s.as_json() for s in schedule.steps]
    robot = [s for s in schedule.steps if s.agent == "robot" and s.status != "done"]
    return {
        "status": executive.status,
        "seq": executive.seq,
        "reason": executive.reason,
        "note": executive.note,
        "camera": None
        if executive.seen is None
        else dict(zip("BP", vectors(world, executive.seen), strict=False)),
        "plan_version": schedule.version,
        "steps": steps,
        "active": [s["index"] for s in steps if s["status"] in ("active", "failed")],
        "B": b,
        "P": p,
        "goal": {"B": gb, "P": gp},
        "elapsed": round(executive.elapsed(), 3),
        "planned": round(executive.version_started + schedule.makespan, 3),
        "speed": executive.settings.speed,
        "operator": executive.settings.operator,
        "robot": {
            "driver": executive.settings.robot,
            "now": next((s.text for s in robot if s.status in ("active", "failed")), None),
            "next": next((s.text for s in robot if s.status == "waiting"), None),
        },
        "problem": executive.task.problem.name,
        "blocks": [
            {"name": name, "number": k + 1, "colour": colour}
            for k, (name, colour) in enumerate(zip(world.blocks, world.colours, strict=False))
        ],
        "places": list(world.places),
        "mistakes": len(executive.mistakes),
        "mistake": executive.mistakes[-1] if executive.mistakes else None,
    }
