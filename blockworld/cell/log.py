"""The event log: JSON Lines, one event a line, on disk before anyone hears of the change.

`append` writes, flushes and fsyncs; only then does the executive apply the event and tell
the doors, so after a crash the log holds every change anyone was told of. A crash while a
line was being written leaves a torn last line: `read` ignores it with a warning and
`EventLog(resume=True)` cuts it off before appending, so the file stays one event a line.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from ..errors import InputError

KINDS = ("started", "resumed", "dispatched", "done", "failed", "problem", "observed",
         "placed", "mistake", "deviation", "replanned", "completed", "stopped")


def read_events(path: str | Path) -> tuple[list[dict], list[str], int]:
    """(events, warnings, byte length of the good part); InputError for a broken log."""
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise InputError(f"cannot read log: {err.strerror or err}", str(path)) from None
    events, warnings, good = [], [], 0
    lines = data.split(b"\n")
    if lines and not lines[-1]:
        lines.pop()  # the file ends with a newline, as it should
    for number, raw in enumerate(lines, 1):
        try:
            event = json.loads(raw)
            if not isinstance(event, dict) or event.get("event") not in KINDS:
                raise ValueError("not a bwplan event")
        except ValueError as err:
            if number == len(lines):
                warnings.append(f"{path}:{number}: torn last line ignored (the run was cut off "
                                "while writing it)")
                break
            raise InputError(f"not a bwplan event log line: {err}", str(path), number, 1) from None
        events.append(event)
        good = min(good + len(raw) + 1, len(data))
    if not events or events[0]["event"] != "started":
        raise InputError("not a bwplan event log (the first event must be 'started')", str(path), 1, 1)
    return events, warnings, good


class EventLog:
    """An open log. New: the file must not exist (nothing is ever overwritten)."""

    def __init__(self, path: str | Path, resume_at: int | None = None):
        self.path = Path(path)
        try:
            if resume_at is None:
                self._file = open(self.path, "xb")
            else:
                self._file = open(self.path, "r+b")
                self._file.truncate(resume_at)  # drop a torn last line
                self._file.seek(resume_at)
                if resume_at and not self._ends_with_newline(resume_at):
                    self._file.write(b"\n")
        except FileExistsError:
            raise InputError("log file exists: give --resume to continue that run, or another "
                             "--log", str(path)) from None
        except OSError as err:
            raise InputError(f"cannot open log: {err.strerror or err}", str(path)) from None

    def _ends_with_newline(self, size: int) -> bool:
        self._file.seek(size - 1)
        last = self._file.read(1)
        self._file.seek(size)
        return last == b"\n"

    def append(self, *events: dict) -> None:
        """Durable before it returns: written, flushed, fsynced (one fsync for them all)."""
        self._file.write(b"".join(json.dumps(e, separators=(",", ":")).encode() + b"\n" for e in events))
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()
