"""Starting and stopping `bwplan execute` for the cell tests and measurements: free loopback
ports, bounded waits, nothing left running."""

from __future__ import annotations

import json
import queue
import signal
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXPERIMENT = ROOT / "problems" / "experiment.pddl"


class Cell:
    """A running `bwplan execute` process and its HTTP address."""

    def __init__(self, *args, cwd=None, timeout=30.0):
        self.proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "blockworld",
                "execute",
                *map(str, args),
                "--http",
                "127.0.0.1:0",
            ],
            cwd=cwd,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        self.lines: queue.Queue = queue.Queue()
        self.output: list[str] = []
        self._reader = threading.Thread(target=self._read, daemon=True)
        self._reader.start()
        self.url = self.wait_for_line("operator screen: ", timeout).split(": ", 1)[1]
        self.base, self.token = self.url.split("/?token=")

    def _read(self) -> None:
        for line in self.proc.stdout:
            self.lines.put(line.rstrip("\n"))
        self.lines.put(None)

    def wait_for_line(self, prefix: str, timeout: float = 30.0) -> str:
        deadline = time.monotonic() + timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise AssertionError(
                    f"no line starting {prefix!r} within {timeout} s: {self.output}"
                )
            try:
                line = self.lines.get(timeout=left)
            except queue.Empty:
                continue
            if line is None:
                raise AssertionError(
                    f"bwplan execute ended ({self.proc.wait(5)}) before {prefix!r}: "
                    f"{self.output} {self.proc.stderr.read()}"
                )
            self.output.append(line)
            if line.startswith(prefix):
                return line

    def request(
        self,
        method: str,
        path: str,
        body=None,
        token: str | None = "",
        raw: bytes | None = None,
        cookie: str | None = None,
    ):
        """(status, JSON answer); token "" means the right one, None none at all; `cookie`: a
        Cookie header to send. A body goes as JSON (Content-Type: application/json), as the
        server takes only that."""
        data = raw if raw is not None else (None if body is None else json.dumps(body).encode())
        request = urllib.request.Request(self.base + path, data=data, method=method)
        if data is not None:
            request.add_header("Content-Type", "application/json")
        if cookie is not None:
            request.add_header("Cookie", cookie)
        if token is not None:
            request.add_header("Authorization", f"Bearer {token or self.token}")
        try:
            with urllib.request.urlopen(request, timeout=10) as answer:
                return answer.status, json.loads(answer.read())
        except urllib.error.HTTPError as err:
            return err.code, json.loads(err.read())

    def state(self) -> dict:
        status, body = self.request("GET", "/api/state")
        assert status == 200, body
        return body

    def wait_state(self, check, timeout: float = 30.0) -> dict:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            state = self.state()
            if check(state):
                return state
            time.sleep(0.02)
        raise AssertionError(f"state never matched within {timeout} s: {self.state()}")

    def wait(self, timeout: float = 60.0) -> int:
        try:
            return self.proc.wait(timeout)
        finally:
            self.stop()

    def rest(self) -> list[str]:
        """Every line printed so far and to the end (after the process ended)."""
        while (line := self.lines.get(timeout=10)) is not None:
            self.output.append(line)
        return self.output

    def stop(self) -> None:
        if self.proc.stdout.closed:
            return
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        self._reader.join(10)
        self.stderr = self.proc.stderr.read()
        for stream in (self.proc.stdout, self.proc.stderr):
            stream.close()


def run_bwplan(*args, cwd=None, timeout: float = 120.0) -> subprocess.CompletedProcess:
    """`bwplan ARGS` in a fresh process, bounded in time."""
    return subprocess.run(
        [sys.executable, "-m", "blockworld", *map(str, args)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=timeout,
    )


def events(log: Path) -> list[dict]:
    """The log's events, read as --resume reads them (a line being written is left out)."""
    from blockworld.cell.run.log import read_events

    return read_events(log)[0] if log.exists() and log.stat().st_size else []
