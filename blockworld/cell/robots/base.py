"""The interface between the executive and a robot: one move at a time, answered by an outcome.

The executive computes the geometry a driver needs (which place each tower stands on and at
which level the block is picked and put down), so a driver needs no planner state of its own.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol


@dataclass(frozen=True)
class RobotMove:
    """One robot step: move `block` from `source` onto `target`.

    `pick_place` / `drop_place` name the place at the foot of the source / target tower;
    `pick_level` is the number of blocks under `block` before the move, `drop_level` the
    number of blocks it will stand on after it (0 = on the place itself).
    """

    index: int
    block: str
    source: str
    target: str
    pick_place: str
    pick_level: int
    drop_place: str
    drop_level: int
    seconds: float  # the cell file's planned duration for this move


@dataclass(frozen=True)
class Done:
    seconds: float  # measured duration


@dataclass(frozen=True)
class Failed:
    reason: str
    retry: bool  # True: the block was dropped, the step may be tried again;
    # False: the robot needs a person (protective stop, error): pause the run
    seconds: float = 0.0


Outcome = Done | Failed


@dataclass(frozen=True)
class RobotOptions:
    """What `bwplan execute` hands every driver factory."""

    speed: float = 1.0  # durations are divided by this (simulation only)
    seed: int | None = None
    host: str | None = None  # --robot-host
    drop_probability: float = 0.0  # the cell file's robot drop probability
    layout: dict[str, Any] = field(default_factory=dict)  # the cell file's [layout] table, as read


class RobotDriver(Protocol):
    """A driver may set `atomic = True` when a move has no effect in the cell until it
    reports Done (a simulation): a move cut off by a crash is then simply done again on
    --resume. Without it, --resume asks a person where the block is."""

    async def start(self) -> None:
        """Connect (a real robot) or get ready; raise InputError/UsageError with a one-line
        reason."""

    async def perform(self, move: RobotMove) -> Outcome:
        """Carry out one move and answer how it went; cancelled when the run stops."""

    async def stop(self) -> None:
        """Stop at once and release what start() took; safe to call twice."""


@dataclass(frozen=True)
class RobotPlugin:
    """An entry in the `bwplan.robots` group."""

    name: str
    description: str
    factory: Callable[[RobotOptions], RobotDriver]

    def create(self, options: RobotOptions) -> RobotDriver:
        return self.factory(options)
