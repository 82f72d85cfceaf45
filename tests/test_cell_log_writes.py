"""The log file: one process per log (an exclusive lock, the holder named), a path that is
not a regular file refused at once in every command, a write that fails cut off again so the
file stays one event a line, and a writer that stops before the size its reader accepts."""

import errno
import json
import os
import threading

import pytest

from aids.cell import EXPERIMENT, Cell, events, run_bwplan
from blockworld.cell.run import log as log_module
from blockworld.cell.run.errors import LogUnavailable
from blockworld.cell.run.log import EventLog, read_events
from blockworld.errors import InputError, UsageError


class FullDisk(EventLog):
    """A log whose writes fail while `failing` is set, as a full disk fails them: part of the
    bytes written, then ENOSPC."""

    failing = False

    def _pwrite(self, data, offset):
        if self.failing:
            if len(data) > 10:
                return super()._pwrite(data[: len(data) // 2], offset)  # a torn line
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        return super()._pwrite(data, offset)


def test_a_write_cut_off_is_cut_back_and_the_chain_goes_on(tmp_path):
    path = tmp_path / "run.jsonl"
    log = FullDisk(path)
    log.append({"event": "started", "t": 0.0})
    size = path.stat().st_size
    log.failing = True
    with pytest.raises(LogUnavailable):
        log.append({"event": "resumed", "t": 1.0})
    assert path.stat().st_size == size and log.seq == 1
    log.failing = False
    log.append({"event": "resumed", "t": 1.0})
    lines = path.read_bytes().splitlines()
    assert [json.loads(line)["seq"] for line in lines] == [1, 2]
    log.close()


def test_the_writer_refuses_before_the_reader_limit_but_lets_a_run_close(tmp_path, monkeypatch):
    monkeypatch.setattr(log_module, "MAX_LOG_BYTES", 8_000)
    monkeypatch.setattr(log_module, "HEADROOM", 2_000)
    path = tmp_path / "run.jsonl"
    log = EventLog(path)
    log.append({"event": "started", "t": 0.0})
    with pytest.raises(LogUnavailable, match="the log is full"):
        for k in range(1000):
            log.append({"event": "observed", "t": float(k), "note": "x" * 100})
    assert path.stat().st_size <= 8_000 - 2_000
    log.append({"event": "recovered", "t": 1.0}, {"event": "stopped", "t": 1.0})  # closing
    with pytest.raises(LogUnavailable):
        log.append({"event": "recovered", "t": 1.0})  # alone, it is no close
    log.close()
    assert path.stat().st_size <= 8_000
    lines = path.read_bytes().splitlines()
    assert [json.loads(line)["seq"] for line in lines] == list(range(1, len(lines) + 1))


def test_a_second_writer_is_refused_naming_the_holder_and_a_reader_reads(tmp_path):
    path = tmp_path / "run.jsonl"
    first = EventLog(path)
    first.append({"event": "started", "t": 0.0})
    with pytest.raises(UsageError, match=f"in use by process {os.getpid()} ") as refused:
        EventLog.resume(path)
    assert "one run per log" in str(refused.value)
    with pytest.raises(UsageError, match="in use"):
        EventLog(path)  # a new log over it: in use, not merely "exists"
    first.close()
    with pytest.raises(InputError, match="log file exists"):
        EventLog(path)


@pytest.mark.parametrize("kind", ["fifo", "device", "folder"])
def test_a_log_that_is_not_a_regular_file_is_refused_without_blocking(tmp_path, kind):
    path = {"fifo": tmp_path / "pipe", "device": "/dev/null", "folder": tmp_path}[kind]
    if kind == "fifo":
        os.mkfifo(path)
    outcome = []

    def read():  # in a thread: a FIFO opened for reading would block it
        try:
            read_events(path)
        except InputError as err:
            outcome.append(str(err))

    thread = threading.Thread(target=read, daemon=True)
    thread.start()
    thread.join(10)
    assert outcome and "not a regular file" in outcome[0]
    for make in (lambda: EventLog(path), lambda: EventLog.resume(path)):
        with pytest.raises(InputError, match="not a regular file"):
            make()


@pytest.mark.slow
def test_two_processes_on_one_log_the_second_exits_2_and_report_reads_it(tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(EXPERIMENT, "--log", log, cwd=tmp_path)
    try:
        cell.wait_state(lambda s: s["active"] == [1])
        for args in (("--resume",), ()):
            second = run_bwplan(
                "execute", EXPERIMENT, "--log", log, *args, "--http", "127.0.0.1:0", timeout=60
            )
            lines = second.stderr.strip().splitlines()
            assert second.returncode == 2, second.stderr
            assert len(lines) == 1 and f"in use by process {cell.proc.pid} (" in lines[0]
        report = run_bwplan("report", log, timeout=60)
        assert report.returncode == 0 and "run of experiment" in report.stdout
        assert cell.proc.poll() is None and cell.state()["active"] == [1]  # untouched
    finally:
        cell.stop()
    assert [e["event"] for e in events(log)][-1] == "stopped"


@pytest.mark.slow
def test_a_fifo_given_as_a_log_is_one_line_exit_3_in_every_command(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    for args in (
        ("report", fifo),
        ("execute", EXPERIMENT, "--log", fifo, "--resume", "--http", "127.0.0.1:0"),
        ("execute", EXPERIMENT, "--log", fifo, "--http", "127.0.0.1:0"),
    ):
        result = run_bwplan(*args, timeout=60)
        lines = result.stderr.strip().splitlines()
        assert result.returncode == 3, (args, result.stderr)
        assert lines == [f"bwplan: error: {fifo}: {log_module.NOT_A_FILE}"]
