"""The event log: JSON Lines, one event a line, on disk before anyone hears of the change.

`append` numbers each event (`seq`, from 1), links it to the line before (`prev`, that line's
SHA-256), seals it (`digest`, the last field: the SHA-256 of the line without it, so an edit
of the last line, which no later `prev` covers, shows too) and writes, flushes and fsyncs;
only then does the executive tell the doors, so after a crash the log holds every change
anyone was told of. (The chain holds no secret: it shows edits, and a forger who recomputes
it meets the physics check.) `read_events` believes a log only when
the whole of it passes `cell.audit` (chain, schema, physics): anything else is an InputError
naming FILE:LINE (exit 3). A crash while a line was being written leaves a torn last line (no
newline, not JSON): `read_events` ignores it with a warning and `EventLog(resume_at=...)` cuts
it off before appending, so the file stays one event a line. A log is read up to
`MAX_LOG_BYTES`, line by line, so a larger file (or /dev/zero) is refused without holding more
than that: 64 MB is some 200,000 events (about 300 bytes each), a thousand times the log of a
long run, and its events take about 5 bytes of memory per byte of log.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Any, BinaryIO

from ...errors import InputError
from ...storage.files import too_large
from .audit import KINDS, Audit, LogDamage, check_fields, line_hash

__all__ = ["KINDS", "Event", "EventLog", "read_events"]

# One line of the log: a JSON object whose fields, by its kind, are `audit.FIELDS` (values of
# JSON types, checked by `check_fields` before a log is believed; the executive writes them).
Event = dict[str, Any]
MAX_LOG_BYTES = 64 * 2**20  # the largest log read


def _line(event: Event) -> bytes:
    """The event as its sealed line: its JSON, then `"digest"`, the SHA-256 of that JSON."""
    # ensure_ascii: whatever text an event holds, the file is ASCII and every reader can print it
    body = json.dumps(event, separators=(",", ":"), ensure_ascii=True).encode()
    return body[:-1] + b',"digest":"' + line_hash(body).encode() + b'"}'


_SEAL = len(b',"digest":""}') + 64


def _unsealed(raw: bytes, event: Event) -> None:
    """Take the digest out of `event`; LogDamage unless it is the last field and the hash of
    the rest of the line."""
    digest = event.pop("digest", None)
    body = raw[:-_SEAL] + b"}"
    if (
        not isinstance(digest, str)
        or raw[-_SEAL:] != b',"digest":"' + digest.encode() + b'"}'
        or line_hash(body) != digest
    ):
        raise LogDamage(
            "the line is not the one that was written (its digest does not match: "
            "the log was edited)"
        )


def read_events(path: str | Path) -> tuple[list[Event], list[str], int]:
    """(events, warnings, byte length of the good part); InputError for a log that is not a
    whole, consistent bwplan run."""
    try:
        with open(path, "rb") as handle:
            return _read_events(handle, str(path))
    except OSError as err:
        raise InputError(f"cannot read log: {err.strerror or err}", str(path)) from None


def _read_events(handle: BinaryIO, path: str) -> tuple[list[Event], list[str], int]:
    events: list[Event] = []
    warnings: list[str] = []
    good, size, previous, audit = 0, 0, "", Audit()
    number = 0
    while raw := handle.readline(MAX_LOG_BYTES + 1 - size):  # never more than the cap in all
        size += len(raw)
        if size > MAX_LOG_BYTES:
            raise too_large(path, MAX_LOG_BYTES, "event log")
        number += 1
        complete = raw.endswith(b"\n")  # only the last line can lack its newline
        raw = raw.removesuffix(b"\n")
        try:
            try:
                event = json.loads(raw)
            except (ValueError, RecursionError):
                if not complete and number > 1:
                    warnings.append(
                        f"{path}:{number}: torn last line ignored (the run was cut off "
                        "while writing it)"
                    )
                    break
                raise LogDamage("not a JSON line") from None
            check_fields(event)
            _unsealed(raw, event)
            if event["seq"] != number:
                raise LogDamage(
                    f"sequence number {event['seq']} on line {number}: a line was "
                    "removed, repeated or moved"
                )
            if event["prev"] != previous:
                raise LogDamage(
                    "the line before is not the one this line was written after "
                    "(the hash chain breaks: the log was edited)"
                )
            audit.check(event)
        except LogDamage as damage:
            raise InputError(f"not a consistent bwplan event log: {damage}", path, number) from None
        events.append(event)
        previous = line_hash(raw)
        good += len(raw) + complete
    if not events:
        raise InputError("not a bwplan event log (it is empty)", path, 1)
    return events, warnings, good


class EventLog:
    """An open log. New: the file must not exist (nothing is ever overwritten). Resumed:
    `resume_at` is the good length `read_events` gave; appending goes on from there."""

    def __init__(self, path: str | Path, resume_at: int | None = None):
        self.path = Path(path)
        self.seq, self.previous = 0, ""
        self._file: BinaryIO
        try:
            if resume_at is None:
                self._file = open(self.path, "xb")
            else:
                self._file = open(self.path, "r+b")
                self._file.truncate(resume_at)  # drop a torn last line
                self._continue(resume_at)
        except FileExistsError:
            raise InputError(
                "log file exists: give --resume to continue that run, or another --log", str(path)
            ) from None
        except OSError as err:
            raise InputError(f"cannot open log: {err.strerror or err}", str(path)) from None

    def _continue(self, size: int) -> None:
        """Read the last good line back: the chain goes on from its number and hash."""
        self._file.seek(0)
        lines = self._file.read(size).rstrip(b"\n").split(b"\n")
        last = lines[-1] if lines and lines[-1] else b""
        if last:
            self.seq, self.previous = json.loads(last)["seq"], line_hash(last)
        self._file.seek(size)
        if size and not self._ends_with_newline(size):
            self._file.write(b"\n")

    def _ends_with_newline(self, size: int) -> bool:
        self._file.seek(size - 1)
        last = self._file.read(1)
        self._file.seek(size)
        return last == b"\n"

    def append(self, *events: Event) -> None:
        """Number and chain each event, then make them durable before returning: written,
        flushed, fsynced (one fsync for them all)."""
        out = []
        for event in events:
            self.seq += 1
            event["seq"], event["prev"] = self.seq, self.previous
            raw = _line(event)
            self.previous = line_hash(raw)
            out.append(raw + b"\n")
        self._file.write(b"".join(out))
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self) -> None:
        if not self._file.closed:
            self._file.close()
