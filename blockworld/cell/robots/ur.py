"""The `ur` driver: a Universal Robots e-series arm (the paper's UR3e) with a suction cup.

Each robot step becomes one URScript program (move above the block, lower, suction on, lift,
move above the target, lower, suction off, lift), sent to the controller's secondary interface
(TCP 30002). Completion is read from the Dashboard Server (TCP 29999): `programState` turns
PLAYING when the program starts and STOPPED when it ends; `safetystatus` (`safetymode` on
controllers that lack it) reports a protective stop, which fails the step without retry, so
the executive pauses the run with the reason. Poses come from the cell file's `[layout]`
table (`hrc.cellfile`), handed over as `RobotOptions.layout`.

`--robot-host HOST` uses the standard ports; `HOST:SECONDARY` or `HOST:SECONDARY:DASHBOARD`
names others (URSim in a container, the tests' stand-in controller).
"""

from __future__ import annotations

import asyncio
import time
from collections.abc import Sequence
from typing import Any

from ...errors import InputError, UsageError
from .base import Done, Failed, Outcome, RobotMove, RobotOptions, RobotPlugin

SECONDARY_PORT, DASHBOARD_PORT = 30002, 29999
CONNECT_TIMEOUT = 5.0  # s, to reach the controller
REPLY_TIMEOUT = 5.0  # s, for one dashboard answer
START_TIMEOUT = 5.0  # s, from sending a program to the controller playing it
POLL_SECONDS = 0.05  # dashboard polling period while a program runs
SAFE = {"NORMAL", "REDUCED"}
_OUTPUT_CALLS = {
    "standard": "set_standard_digital_out",
    "configurable": "set_configurable_digital_out",
    "tool": "set_tool_digital_out",
}


# ------------------------------------------------------------------ URScript
def _pose(xyz: Sequence[float], rotation: Sequence[float]) -> str:
    return "p[" + ", ".join(f"{v:.5f}" for v in (*xyz, *rotation)) + "]"


def suction(layout: dict[str, Any], on: bool) -> str:
    return f"{_OUTPUT_CALLS[layout['suction_output_type']]}({layout['suction_output']}, {on})"


def place_position(layout: dict[str, Any], place: str) -> list[float]:
    try:
        return list(layout["places"][place])
    except KeyError:
        raise InputError(
            f"layout.places.{place}: missing (the robot needs the position of "
            f"every place it works on)"
        ) from None


def poses(move: RobotMove, layout: dict[str, Any]) -> dict[str, list[float]]:
    """The four tool positions of a move: above and at the block, above and at the target.

    The tool touches the block's top face: a block with k blocks under it has its top at
    place z + (k + 1) * block height. Both "above" poses share one travel height, the higher
    of the two touch heights plus the approach height, so a lift never drags the block
    into a taller tower at the target.
    """
    height = layout["block_height"]
    pick_x, pick_y, pick_z = place_position(layout, move.pick_place)
    drop_x, drop_y, drop_z = place_position(layout, move.drop_place)
    pick = [pick_x, pick_y, pick_z + (move.pick_level + 1) * height]
    drop = [drop_x, drop_y, drop_z + (move.drop_level + 1) * height]
    travel = max(pick[2], drop[2]) + layout["approach_height"]
    return {
        "above_pick": [pick_x, pick_y, travel],
        "pick": pick,
        "above_drop": [drop_x, drop_y, travel],
        "drop": drop,
    }


def move_lines(move: RobotMove, layout: dict[str, Any], indent: str = "  ") -> list[str]:
    """The URScript statements of one pick-and-place, each commented with its purpose."""
    at = poses(move, layout)
    rotation = layout["tool_orientation"]
    fast = f"a={layout['acceleration']:g}, v={layout['speed']:g}"
    slow = f"a={layout['approach_acceleration']:g}, v={layout['approach_speed']:g}"
    wait = f"sleep({layout['suction_seconds']:g})"

    def movel(name: str, how: str) -> str:
        return f"movel({_pose(at[name], rotation)}, {how})"

    lines = [
        f"# step {move.index}: {move.block} from {move.source} to {move.target} "
        f"({move.pick_place} level {move.pick_level} -> {move.drop_place} level {move.drop_level})",
        movel("above_pick", fast) + f"  # above {move.block}",
        movel("pick", slow) + f"  # down to {move.block}",
        suction(layout, True) + "  # suction on",
        wait,
        movel("above_pick", slow) + "  # lift",
        movel("above_drop", fast) + f"  # above {move.target}",
        movel("drop", slow) + f"  # down onto {move.target}",
        suction(layout, False) + "  # suction off",
        wait,
        movel("above_drop", slow) + "  # lift",
    ]
    return [indent + line for line in lines]


def step_program(move: RobotMove, layout: dict[str, Any]) -> str:
    """One step as a URScript program the secondary interface runs on arrival."""
    return "\n".join([f"def bwplan_step_{move.index}():", *move_lines(move, layout), "end", ""])


# ------------------------------------------------------------------ the driver
def parse_host(text: str | None) -> tuple[str, int, int]:
    if not text:
        raise UsageError("robot 'ur' needs --robot-host HOST (the controller's address)")
    host, *ports = text.rsplit(":", 2) if text.count(":") <= 2 else (text,)
    try:
        numbers = [int(p) for p in ports]
    except ValueError:
        raise UsageError(
            f"--robot-host {text}: expected HOST, HOST:SECONDARY or "
            f"HOST:SECONDARY:DASHBOARD with port numbers"
        ) from None
    if any(not 0 < p < 65536 for p in numbers):
        raise UsageError(f"--robot-host {text}: port numbers must be 1-65535")
    numbers += [SECONDARY_PORT, DASHBOARD_PORT][len(numbers) :]
    return host, numbers[0], numbers[1]


class URDriver:
    def __init__(self, options: RobotOptions) -> None:
        self.host, self.secondary_port, self.dashboard_port = parse_host(options.host)
        self.layout = options.layout
        self._dashboard: tuple[asyncio.StreamReader, asyncio.StreamWriter] | None = None
        self._secondary: asyncio.StreamWriter | None = None
        self._drain: asyncio.Task[None] | None = None
        self._lock = asyncio.Lock()
        self._safety_command = "safetystatus"
        self._playing = False

    async def _connect(self, port: int) -> tuple[asyncio.StreamReader, asyncio.StreamWriter]:
        try:
            return await asyncio.wait_for(asyncio.open_connection(self.host, port), CONNECT_TIMEOUT)
        except (TimeoutError, OSError) as err:
            reason = (
                "timed out" if isinstance(err, asyncio.TimeoutError) else (err.strerror or str(err))
            )
            raise UsageError(
                f"robot 'ur': cannot connect to {self.host}:{port}: {reason}"
            ) from None

    async def _ask(self, command: str) -> str:
        """One dashboard command and its one-line answer."""
        if self._dashboard is None:
            raise ConnectionError("not connected")
        reader, writer = self._dashboard
        async with self._lock:
            writer.write(command.encode() + b"\n")
            await writer.drain()
            line = await asyncio.wait_for(reader.readline(), REPLY_TIMEOUT)
        if not line:
            raise ConnectionError("the dashboard server closed the connection")
        return line.decode(errors="replace").strip()

    async def start(self) -> None:
        if not self.layout:
            raise InputError(
                "robot 'ur' needs a [layout] table in the cell file (poses, block "
                "height, suction output; see cells/ur3e.toml): give it with --cell"
            )
        reader, writer = await self._connect(self.dashboard_port)
        self._dashboard = (reader, writer)
        try:
            welcome = (await asyncio.wait_for(reader.readline(), REPLY_TIMEOUT)).decode(
                errors="replace"
            )
            if "dashboard" not in welcome.lower():
                raise UsageError(
                    f"robot 'ur': {self.host}:{self.dashboard_port} is not a UR dashboard "
                    f"server (it said {welcome.strip()!r})"
                )
            mode = await self._ask("robotmode")
            if not mode.upper().endswith("RUNNING"):
                raise UsageError(
                    f"robot 'ur': the arm is not ready ({mode}): power it on and release the brakes"
                )
            safety = await self._safety()
            if safety not in SAFE:
                raise UsageError(
                    f"robot 'ur': the robot is in {safety.lower().replace('_', ' ')}: "
                    "clear it on the teach pendant"
                )
            remote = await self._ask("is in remote control")
            if remote.lower() == "false":
                raise UsageError(
                    "robot 'ur': the controller is in local control: switch it to "
                    "remote control on the teach pendant"
                )
        except (TimeoutError, ConnectionError) as err:
            await self.stop()
            raise UsageError(
                f"robot 'ur': no answer from the dashboard server at "
                f"{self.host}:{self.dashboard_port} ({err or 'timed out'})"
            ) from None
        except UsageError:
            await self.stop()
            raise
        secondary_reader, self._secondary = await self._connect(self.secondary_port)
        # The secondary interface streams robot state packets; read and drop them so the
        # controller never blocks on a full socket.
        self._drain = asyncio.create_task(self._discard(secondary_reader))

    @staticmethod
    async def _discard(reader: asyncio.StreamReader) -> None:
        try:
            while await reader.read(65536):
                pass
        except OSError:
            pass  # the next dashboard query reports the lost controller

    async def _safety(self) -> str:
        """NORMAL, REDUCED, PROTECTIVE_STOP, ... from `safetystatus` (or `safetymode`)."""
        answer = await self._ask(self._safety_command)
        if ":" not in answer and self._safety_command == "safetystatus":
            self._safety_command = "safetymode"  # CB3 controllers know only this one
            answer = await self._ask(self._safety_command)
        return answer.split(":", 1)[-1].strip().upper()

    async def _state(self) -> str:
        """PLAYING, PAUSED or STOPPED."""
        return (await self._ask("programState")).split(" ", 1)[0].upper()

    async def perform(self, move: RobotMove) -> Outcome:
        try:
            program = step_program(move, self.layout)
        except InputError as err:
            return Failed(str(err), retry=False)
        began = time.monotonic()
        assert self._secondary is not None, "dispatch comes after connect"
        try:
            self._secondary.write(program.encode())
            await self._secondary.drain()
            self._playing = True
            return await self._watch(move, began)
        except (TimeoutError, OSError, ConnectionError) as err:
            return Failed(
                f"lost the robot controller at {self.host}: {err or 'no answer'}",
                retry=False,
                seconds=time.monotonic() - began,
            )

    async def _watch(self, move: RobotMove, began: float) -> Outcome:
        started = False
        while True:
            elapsed = time.monotonic() - began
            safety = await self._safety()
            if safety not in SAFE:
                await self._halt()
                return Failed(
                    f"robot {safety.lower().replace('_', ' ')} during step {move.index} "
                    f"(moving {move.block}): clear it on the teach pendant",
                    False,
                    elapsed,
                )
            state = await self._state()
            if state in ("PLAYING", "PAUSED"):
                started = True  # paused from the pendant: wait, bounded by the step timeout
            elif started:
                self._playing = False
                return Done(elapsed)
            elif elapsed > START_TIMEOUT:
                self._playing = False
                return Failed(
                    f"the controller did not start step {move.index}'s program within "
                    f"{START_TIMEOUT:g} s (is it in remote control?)",
                    False,
                    elapsed,
                )
            if elapsed > self.layout["step_timeout"]:
                await self._halt()
                return Failed(
                    f"step {move.index} did not finish within "
                    f"{self.layout['step_timeout']:g} s (layout.step_timeout)",
                    False,
                    elapsed,
                )
            await asyncio.sleep(POLL_SECONDS)

    async def _halt(self) -> None:
        """Stop the running program (the arm stays where it is)."""
        if self._playing and self._dashboard is not None:
            try:
                await self._ask("stop")
            except (TimeoutError, OSError, ConnectionError):
                pass  # the connection is gone: the controller stops the program itself
        self._playing = False

    async def stop(self) -> None:
        await self._halt()
        if self._drain is not None:
            self._drain.cancel()
            self._drain = None
        for writer in (self._secondary, self._dashboard[1] if self._dashboard else None):
            if writer is not None:
                writer.close()
                try:
                    await asyncio.wait_for(writer.wait_closed(), 1.0)
                except (TimeoutError, OSError):
                    pass
        self._secondary = self._dashboard = None


UR = RobotPlugin(
    "ur",
    "a Universal Robots e-series arm with a suction cup (URScript over "
    "TCP 30002, Dashboard Server 29999); needs --robot-host and a [layout]",
    URDriver,
)
