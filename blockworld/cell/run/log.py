"""The event log: JSON Lines, one event a line, on disk before anyone hears of the change.

`append` numbers each event (`seq`, from 1), links it to the line before (`prev`, that line's
SHA-256), seals it (`digest`, the last field: the SHA-256 of the line without it, so an edit
of the last line, which no later `prev` covers, shows too) and writes and fsyncs; only then
does the executive tell the doors, so after a crash the log holds every change anyone was
told of. (The chain holds no secret: it shows edits, and a forger who recomputes it meets the
physics check.) `read_events` believes a log only when the whole of it passes `cell.audit`
(chain, schema, physics): anything else is an InputError naming FILE:LINE (exit 3). A crash
while a line was being written leaves a torn last line (no newline, not JSON): `read_events`
ignores it with a warning and a resumed `EventLog` cuts it off before appending, so the file
stays one event a line.

One process per log: an open `EventLog` holds an exclusive lock (`flock`) on its file until
it is closed, taken before a resumed log is read, so a second run on the same log stops at
once, naming the process that holds it (UsageError, exit 2). Reading (`read_events`, `bwplan
report`) takes no lock. A path that is not a regular file (a FIFO, a device, a folder) is
refused before anything is read from it (opened non-blocking and checked with fstat: a FIFO
cannot hang the reader), exit 3.

A write that fails (a full disk, an I/O error, a file size limit) raises LogUnavailable: the
bytes of the failed write are cut off again (at once, or before the next write when even
that fails), and the chain goes on from the last line written, so a retry writes the same
numbers again and the file stays one event a line. The writer never lets the log grow past
what the reader accepts: a log is read up to `MAX_LOG_BYTES` (64 MB is some 200,000 events,
about 300 bytes each, a thousand times the log of a long run; its events take about 5 bytes
of memory per byte of log), events are written up to `MAX_LOG_BYTES - HEADROOM`, and the
last megabyte is kept for the events that close or reopen a run (`CLOSING`: some 3,000
stops and resumes).
"""

from __future__ import annotations

import errno
import fcntl
import json
import os
import stat
from pathlib import Path
from typing import Any, BinaryIO

from ...errors import BwplanError, InputError, UsageError
from ...storage.files import size_text, too_large
from .audit import KINDS, Audit, LogDamage, check_fields, line_hash
from .errors import LogUnavailable

__all__ = ["KINDS", "MAX_LOG_BYTES", "Event", "EventLog", "read_events"]

# One line of the log: a JSON object whose fields, by its kind, are `audit.FIELDS` (values of
# JSON types, checked by `check_fields` before a log is believed; the executive writes them).
Event = dict[str, Any]
MAX_LOG_BYTES = 64 * 2**20  # the largest log read, and so the largest written
HEADROOM = 2**20  # kept below MAX_LOG_BYTES for the CLOSING events
CLOSING = frozenset({"stopped", "resumed", "interrupted"})
NOT_A_FILE = "not a regular file (a FIFO, a device or a folder): an event log is a file"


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


def _open_file(path: str, flags: int) -> int:
    """A descriptor of `path`, a regular file; InputError for anything else (checked on the
    open descriptor, which O_NONBLOCK keeps a FIFO from blocking on); OSError is the
    caller's."""
    try:
        fd = os.open(path, flags | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as err:
        if err.errno in (errno.EISDIR, errno.ENXIO):  # a folder; a FIFO no one reads
            raise InputError(NOT_A_FILE, path) from None
        raise
    if not stat.S_ISREG(os.fstat(fd).st_mode):
        os.close(fd)
        raise InputError(NOT_A_FILE, path)
    os.set_blocking(fd, True)
    return fd


def read_events(path: str | Path) -> tuple[list[Event], list[str], int]:
    """(events, warnings, byte length of the good part); InputError for a log that is not a
    whole, consistent bwplan run."""
    try:
        fd = _open_file(str(path), os.O_RDONLY)
    except OSError as err:
        raise InputError(f"cannot read log: {err.strerror or err}", str(path)) from None
    with os.fdopen(fd, "rb") as handle:
        try:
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


def holder(fd: int) -> str:
    """Who holds the lock on the file of `fd`, as the message says it: "process PID (its
    command line)" from /proc/locks (Linux), else "another process"."""
    info = os.fstat(fd)
    device = f"{os.major(info.st_dev):02x}:{os.minor(info.st_dev):02x}:{info.st_ino}"
    pids: dict[str, list[str]] = {"device": [], "inode": []}
    try:
        with open("/proc/locks") as locks:
            for line in locks:
                fields = line.split()
                if len(fields) < 6 or fields[1] == "->" or fields[1] != "FLOCK":
                    continue  # a waiter, or another kind of lock
                if fields[5] == device:
                    pids["device"].append(fields[4])
                elif fields[5].rsplit(":", 1)[-1] == str(info.st_ino):
                    pids["inode"].append(fields[4])  # an overlay file system's other device
    except OSError:
        pass
    found = pids["device"] or (pids["inode"] if len(pids["inode"]) == 1 else [])
    if not found or not found[0].isdigit() or found[0] == "0":
        return "another process"
    pid = found[0]
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as cmdline:
            words = cmdline.read(400).rstrip(b"\0").split(b"\0")
        what = " ".join(w.decode("utf-8", "replace") for w in words)
    except OSError:
        return f"process {pid}"
    return f"process {pid} ({what[:120]}{'...' if len(what) > 120 else ''})"


def _in_use(fd: int, path: str) -> UsageError:
    return UsageError(
        f"{path}: the log is in use by {holder(fd)}: one run per log "
        "(stop that run first, or give another --log)"
    )


def _lock(fd: int, path: str) -> None:
    """The exclusive lock for the life of `fd`; UsageError naming the holder when another
    process has it."""
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        error = _in_use(fd, path)
        os.close(fd)
        raise error from None
    except OSError as err:  # a file system without locks: a second run could not be stopped
        os.close(fd)
        raise InputError(f"cannot lock log: {err.strerror or err}", path) from None


def _exists(path: str) -> BwplanError:
    """Why a new log cannot be made at `path`, which exists: not a file, in use, or a log
    to --resume."""
    try:
        fd = _open_file(path, os.O_RDONLY)
    except InputError as err:
        return err
    except OSError:
        fd = -1
    if fd >= 0:
        try:
            fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            return _in_use(fd, path)
        except OSError:
            pass
        finally:
            os.close(fd)
    return InputError("log file exists: give --resume to continue that run, or another --log", path)


def _open_log(path: str, new: bool) -> int:
    """The log's descriptor, opened for appending and locked: a new file (it must not exist:
    nothing is ever overwritten) or an existing one."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL if new else os.O_RDWR
    try:
        fd = _open_file(path, flags)
    except FileExistsError:
        raise _exists(path) from None
    except OSError as err:
        raise InputError(f"cannot open log: {err.strerror or err}", path) from None
    _lock(fd, path)
    return fd


def _last_line(fd: int, size: int) -> bytes:
    """The last line of the file's first `size` bytes (without its newline), read backwards."""
    end = size
    while end and os.pread(fd, 1, end - 1) == b"\n":
        end -= 1
    start, chunk = end, 1 << 16
    while start > 0:
        begin = max(0, start - chunk)
        newline = os.pread(fd, start - begin, begin).rfind(b"\n")
        if newline >= 0:
            start = begin + newline + 1
            break
        start = begin
    return os.pread(fd, end - start, start)


class EventLog:
    """An open, locked log. New: the file must not exist (nothing is ever overwritten).
    Resumed: `resume_at` is the good length `read_events` gave; appending goes on from there
    (`EventLog.resume` locks the file before it reads it, which a run should use)."""

    def __init__(self, path: str | Path, resume_at: int | None = None):
        self.path = Path(path)
        self._start(_open_log(str(path), new=resume_at is None), resume_at)

    @classmethod
    def resume(cls, path: str | Path) -> tuple[EventLog, list[Event], list[str]]:
        """Lock the log, read it whole (audited), open it for appending after its good part:
        (the log, its events, the reader's warnings). The lock comes first, so no other run
        appends between the reading and the appending."""
        log = cls.__new__(cls)
        log.path = Path(path)
        fd = _open_log(str(path), new=False)
        try:
            events, warnings, good = read_events(path)
            log._start(fd, good)
        except BaseException:
            os.close(fd)
            raise
        return log, events, warnings

    def _start(self, fd: int, resume_at: int | None) -> None:
        self._fd = fd
        self.seq, self.previous, self.size = 0, "", 0
        self._cut: int | None = None  # a failed write's bytes to cut off before the next
        if resume_at is None:
            return
        try:
            os.ftruncate(fd, resume_at)  # drop a torn last line
            last = _last_line(fd, resume_at)
            if last:
                self.seq, self.previous = json.loads(last)["seq"], line_hash(last)
            self.size = resume_at
            if resume_at and os.pread(fd, 1, resume_at - 1) != b"\n":
                self._write(b"\n")
        except OSError as err:
            os.close(fd)
            raise InputError(f"cannot open log: {err.strerror or err}", str(self.path)) from None

    def _write(self, data: bytes) -> None:
        """Write `data` at the end of the good part; OSError after cutting it off again."""
        try:
            if self._cut is not None:
                os.ftruncate(self._fd, self._cut)
                self._cut = None
            written = 0
            while written < len(data):
                written += self._pwrite(data[written:], self.size + written)
            os.fsync(self._fd)
        except OSError:
            self._cut = self.size
            try:
                os.ftruncate(self._fd, self.size)
                self._cut = None
            except OSError:
                pass  # cut off before the next write
            raise
        self.size += len(data)

    def _pwrite(self, data: bytes, offset: int) -> int:
        """Write at `offset`; the bytes written (fewer when the disk fills), or OSError."""
        return os.pwrite(self._fd, data, offset)

    def append(self, *events: Event) -> None:
        """Number and chain each event, then make them durable before returning: written and
        fsynced (one fsync for them all); LogUnavailable, with nothing written, when the log
        is full or the write fails."""
        seq, previous, out = self.seq, self.previous, []
        for event in events:
            seq += 1
            event["seq"], event["prev"] = seq, previous
            raw = _line(event)
            previous = line_hash(raw)
            out.append(raw + b"\n")
        data = b"".join(out)
        kinds = {event["event"] for event in events}
        # the room kept is for closing a run: a `recovered` before a close may use it too
        closing = bool(kinds & CLOSING) and kinds <= CLOSING | {"recovered"}
        limit = MAX_LOG_BYTES if closing else MAX_LOG_BYTES - HEADROOM
        if self.size + len(data) > limit:
            raise LogUnavailable(
                f"the log is full: {self.path} holds {self.size / 2**20:.1f} MB of the "
                f"{size_text(MAX_LOG_BYTES)} that report and --resume read; stop the run "
                "and start a new one from the state the cell is in"
            )
        try:
            self._write(data)
        except OSError as err:
            reason = err.strerror or str(err)
            if err.errno == errno.EFBIG:
                reason = "File too large (a file size limit)"
            raise LogUnavailable(f"the log cannot be written: {self.path}: {reason}") from None
        self.seq, self.previous = seq, previous

    def fileno(self) -> int:
        return self._fd

    @property
    def closed(self) -> bool:
        return self._fd < 0

    def close(self) -> None:
        """Close the file and so release the lock."""
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1
