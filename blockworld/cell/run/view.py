"""The shape of the executive's state as one JSON-ready dict (`Executive.snapshot`): GET
/api/state, every SSE message, the OPC UA nodes."""

from __future__ import annotations

from typing import NotRequired, TypedDict

from .camera import CameraView
from .log import Event
from .schedule import StepView


class RobotView(TypedDict):
    driver: str
    now: str | None  # the robot's step under way (or stopped, awaiting a person)
    next: str | None  # its next waiting step


class AgentView(TypedDict):
    """An agent of the cell file and its steps: the one under way and up to 3 next."""

    name: str
    role: str  # "human" (an operator) or "robot"
    label: str
    driver: str | None  # a robot's driver, else None
    base: list[float] | None  # a robot's [x, y, z, yaw], else None (the origin for a robot)
    now: int | None  # the step index it is doing (or stopped at, awaiting a person)
    next: list[int]  # its next waiting steps, in order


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
    camera: NotRequired[CameraView]  # with a camera only: its status and last reading
    plan_version: int
    allocation_version: int  # 1 when a plan version starts, +1 at each re-allocation
    agents: list[AgentView]  # in the cell file's order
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
    equal_observations: int  # observations equal to the state: nothing changed, not logged
