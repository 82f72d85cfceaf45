"""`sim`: a robot that takes the cell file's time for each move, divided by --speed.

With the cell's robot `drop_probability` a move fails now and then (the block is dropped:
`Failed(retry=True)` after the time of the attempt), drawn from a generator seeded with
--seed, so a seeded run drops the same moves every time.
"""

from __future__ import annotations

import asyncio
import random

from .base import Done, Failed, Outcome, RobotMove, RobotOptions, RobotPlugin


class SimRobot:
    # a simulated move happens exactly when its `done` is logged: after a crash, do it again
    atomic = True

    def __init__(self, options: RobotOptions):
        self.speed = options.speed
        self.drop_probability = options.drop_probability
        self.random = random.Random(options.seed)
        self.moves = 0

    async def start(self) -> None:
        return None

    async def perform(self, move: RobotMove) -> Outcome:
        seconds = move.seconds / self.speed
        await asyncio.sleep(seconds)
        self.moves += 1
        if self.random.random() < self.drop_probability:
            return Failed(f"dropped {move.block} (simulated)", retry=True, seconds=move.seconds)
        return Done(move.seconds)

    async def stop(self) -> None:
        return None


SIM = RobotPlugin(
    "sim",
    "a simulated robot: the cell's times divided by --speed, drops from "
    "the cell's drop_probability",
    SimRobot,
)
