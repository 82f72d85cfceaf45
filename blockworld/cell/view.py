"""The executive's state as one JSON-ready dict: GET /api/state, every SSE message, the OPC UA
nodes. Built from the executive's fields only; it changes nothing."""
from __future__ import annotations

from typing import Any

from .state import vectors


def snapshot(executive: Any) -> dict[str, Any]:
    world, schedule = executive.world, executive.schedule
    b, p = vectors(world, executive.state)
    gb, gp = executive.task.goal.vectors(world)
    steps = [s.as_json() for s in schedule.steps] if schedule else []
    robot = [s for s in schedule.steps if s.agent == "robot" and s.status != "done"] if schedule else []
    return {
        "status": executive.status,
        "seq": executive.seq,
        "reason": executive.reason,
        "note": executive.note,
        "camera": None if executive.seen is None else dict(zip("BP", vectors(world, executive.seen))),
        "plan_version": schedule.version if schedule else 0,
        "steps": steps,
        "active": [s["index"] for s in steps if s["status"] in ("active", "failed")],
        "B": b, "P": p,
        "goal": {"B": gb, "P": gp},
        "elapsed": round(executive.elapsed(), 3),
        "planned": round(executive.version_started + (schedule.makespan if schedule else 0.0), 3),
        "speed": executive.settings.speed,
        "operator": executive.settings.operator,
        "robot": {"driver": executive.settings.robot,
                  "now": next((s.text for s in robot if s.status in ("active", "failed")), None),
                  "next": next((s.text for s in robot if s.status == "waiting"), None)},
        "problem": executive.task.problem.name,
        "blocks": [{"name": name, "number": k + 1, "colour": colour}
                   for k, (name, colour) in enumerate(zip(world.blocks, world.colours))],
        "places": list(world.places),
        "mistakes": len(executive.mistakes),
        "mistake": executive.mistakes[-1] if executive.mistakes else None,
    }
