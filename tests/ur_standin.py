"""A stand-in UR controller for the tests: the secondary interface and the Dashboard Server.

Two asyncio TCP servers on free loopback ports. The secondary interface records every URScript
program it receives (a top-level `def ... end` block) and "plays" it for `play_seconds`; the
dashboard answers `programState`, `safetystatus`, `safetymode`, `robotmode`, `running`,
`is in remote control` and `stop` as an e-series controller does. `protective_stop_on = k`
makes the k-th program (1-based) hit a protective stop halfway through: the program pauses
and `safetystatus` says PROTECTIVE_STOP until `clear()`.

    standin = StandIn(); await standin.start()
    ... RobotOptions(host=standin.host, layout=...) ...
    await standin.stop()
"""

from __future__ import annotations

import asyncio


class StandIn:
    def __init__(self, play_seconds: float = 0.2, remote_control: bool = True):
        self.play_seconds = play_seconds
        self.remote_control = remote_control
        self.protective_stop_on: int | None = None
        self.programs: list[str] = []
        self.commands: list[str] = []  # dashboard commands, in order
        self.state = "STOPPED"
        self.safety = "NORMAL"
        self._servers: list[asyncio.base_events.Server] = []
        self._writers: list[asyncio.StreamWriter] = []
        self._play: asyncio.Task | None = None
        self.secondary_port = self.dashboard_port = 0

    @property
    def host(self) -> str:
        return f"127.0.0.1:{self.secondary_port}:{self.dashboard_port}"

    async def start(self) -> StandIn:
        secondary = await asyncio.start_server(self._secondary, "127.0.0.1", 0)
        dashboard = await asyncio.start_server(self._dashboard, "127.0.0.1", 0)
        self._servers = [secondary, dashboard]
        self.secondary_port = secondary.sockets[0].getsockname()[1]
        self.dashboard_port = dashboard.sockets[0].getsockname()[1]
        return self

    async def stop(self) -> None:
        if self._play is not None:
            self._play.cancel()
        for writer in self._writers:
            writer.close()
        for server in self._servers:
            server.close()
            await asyncio.wait_for(server.wait_closed(), 2.0)

    def clear(self) -> None:
        """The operator clears the protective stop on the pendant."""
        self.safety = "NORMAL"

    # ------------------------------------------------------------ secondary interface
    async def _secondary(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self._writers.append(writer)
        lines: list[str] = []
        while line := await reader.readline():
            text = line.decode().rstrip("\n")
            lines.append(text)
            if text == "end":  # a top-level block closes at column 0
                self.programs.append("\n".join(lines) + "\n")
                lines = []
                self._play = asyncio.create_task(self._run(len(self.programs)))

    async def _run(self, number: int) -> None:
        self.state = "PLAYING"
        if self.protective_stop_on == number:
            await asyncio.sleep(self.play_seconds / 2)
            self.safety, self.state = "PROTECTIVE_STOP", "PAUSED"
            return
        await asyncio.sleep(self.play_seconds)
        self.state = "STOPPED"

    # ------------------------------------------------------------ dashboard server
    def _answer(self, command: str) -> str:
        if command == "programState":
            return f"{self.state} <unnamed>"
        if command == "safetystatus":
            return f"Safetystatus: {self.safety}"
        if command == "safetymode":
            return f"Safetymode: {self.safety}"
        if command == "robotmode":
            return "Robotmode: RUNNING"
        if command == "running":
            return f"Program running: {str(self.state == 'PLAYING').lower()}"
        if command == "is in remote control":
            return str(self.remote_control).lower()
        if command == "stop":
            if self.state == "STOPPED":
                return "Failed to execute: stop"
            if self._play is not None:
                self._play.cancel()
            self.state = "STOPPED"
            return "Stopped"
        return f"could not understand: '{command}'"

    async def _dashboard(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        self._writers.append(writer)
        writer.write(b"Connected: Universal Robots Dashboard Server\n")
        await writer.drain()
        while line := await reader.readline():
            command = line.decode().strip()
            self.commands.append(command)
            writer.write(self._answer(command).encode() + b"\n")
            await writer.drain()
