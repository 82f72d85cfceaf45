"""The event log as a record to trust: a hash chain and a whole-log check (schema and
physics) on every read, torn last lines, robot steps cut off by a crash, the clock across
a crash, --resume with other options, and `report` after a replan."""

import asyncio
import json

import pytest

from aids.cell import EXPERIMENT, run_bwplan
from aids.doors import StillRobot, make_executive
from blockworld.cell.run.log import EventLog, read_events
from blockworld.cell.run.report import analyse, report_lines
from blockworld.errors import InputError


def run(coroutine, timeout=60):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


@pytest.fixture
def finished(tmp_path):
    """The log of a whole simulated run: started, 4 x (dispatched, done), completed."""
    log = tmp_path / "run.jsonl"

    async def main():
        executive = make_executive(log, operator="sim", speed=500)
        await executive.run()
        await executive.close()

    run(main())
    return log


def _sealed(event: dict) -> bytes:
    """The event's line with its digest, as a forger who knows the format writes it."""
    from blockworld.cell.run.audit import line_hash

    event = {k: v for k, v in event.items() if k != "digest"}
    body = json.dumps(event, separators=(",", ":")).encode()
    return body[:-1] + b',"digest":"' + line_hash(body).encode() + b'"}'


def rechain(lines: list[bytes]) -> bytes:
    """The lines with seq, prev and digest made consistent again (what a careful forger does)."""
    from blockworld.cell.run.audit import line_hash

    out, previous = [], ""
    for k, raw in enumerate(lines, 1):
        raw = _sealed({**json.loads(raw), "seq": k, "prev": previous})
        previous = line_hash(raw)
        out.append(raw)
    return b"\n".join(out) + b"\n"


def _edited(raw: bytes, **fields) -> bytes:
    return json.dumps({**json.loads(raw), **fields}).encode()


def refused(log, match):
    with pytest.raises(InputError, match=match) as error:
        read_events(log)
    return error.value


def lines_of(log):
    return log.read_bytes().rstrip(b"\n").split(b"\n")


def test_every_line_is_numbered_and_chained(finished):
    events = read_events(finished)[0]
    assert [e["seq"] for e in events] == list(range(1, len(events) + 1))
    assert events[0]["prev"] == "" and all(len(e["prev"]) == 64 for e in events[1:])
    assert all(isinstance(e["wall"], float) for e in events)
    # each line is sealed by its last field, and the events read back carry no seal
    assert all(line.endswith(b'"}') and b',"digest":"' in line for line in lines_of(finished))
    assert not any("digest" in e for e in events)


@pytest.mark.parametrize(
    "edit, line, match",
    [
        (lambda ls: ls[:4] + ls[5:], 5, "sequence number 6 on line 5"),  # a done removed
        (lambda ls: ls[:5] + [ls[4]] + ls[5:], 6, "sequence number 5 on line 6"),  # a done twice
        (lambda ls: ls[:3] + ls[4:], 4, "sequence number"),  # a dispatched removed
        (lambda ls: ls + [b'{"event":"done"}'], 11, "without its 'seq'"),
        (
            lambda ls: ls[:2] + [ls[2].replace(b'"t":', b'"t":1')] + ls[3:],
            3,
            "digest does not match",
        ),
        (
            lambda ls: ls[:-1] + [ls[-1].replace(b'"t":', b'"t":1')],
            10,
            "digest does not match",
        ),  # the last
        (
            lambda ls: ls[:2] + [_sealed(json.loads(ls[2].replace(b'"t":', b'"t":1')))] + ls[3:],
            4,
            "hash chain breaks",
        ),
    ],
)
def test_a_tampered_log_is_refused_naming_the_line(finished, edit, line, match):
    finished.write_bytes(b"\n".join(edit(lines_of(finished))) + b"\n")
    error = refused(finished, match)
    assert error.line == line and str(error).startswith(f"{finished}:{line}: ")


@pytest.mark.parametrize(
    "edit, line, match",
    [
        (
            lambda ls: ls[:4] + ls[5:],
            8,
            "moving b7 from b4 to b5 is not possible",
        ),  # b9 still on b7
        (lambda ls: ls[:5] + [ls[4]] + ls[5:], 6, "done for step 2, which is done"),
        (lambda ls: ls[:3] + ls[4:], 4, "done for step 2, which is waiting"),
        (
            lambda ls: ls[:-1] + [_edited(ls[4], index=99, t=json.loads(ls[-1])["t"])],
            10,
            "has steps 1..4",
        ),
        (lambda ls: ls + [ls[-1]], 11, "after the run completed"),
        (
            lambda ls: [ls[0].replace(b'"B":[4,5,6', b'"B":[4,4,6')] + ls[1:],
            1,
            "no table is in that state",
        ),
        (
            lambda ls: [ls[0].replace(b'"block":"b6"', b'"block":"b7"', 1)] + ls[1:],
            3,
            "not possible",
        ),
    ],
)
def test_a_consistently_rechained_edit_is_caught_by_the_physics(finished, edit, line, match):
    finished.write_bytes(rechain(edit(lines_of(finished))))
    error = refused(finished, match)
    assert error.line == line


@pytest.mark.slow
def test_report_and_resume_refuse_a_tampered_log_with_exit_3(finished, tmp_path):
    lines = lines_of(finished)
    finished.write_bytes(b"\n".join(lines[:4] + lines[5:]) + b"\n")
    for args in (
        ["report", finished],
        [
            "execute",
            EXPERIMENT,
            "--log",
            finished,
            "--resume",
            "--exit-when-done",
            "--http",
            "127.0.0.1:0",
        ],
    ):
        result = run_bwplan(*args, cwd=tmp_path)
        assert result.returncode == 3, result.stderr
        assert (
            result.stderr.strip()
            == f"bwplan: error: {finished}:5: not a consistent bwplan event log: "
            "sequence number 6 on line 5: a line was removed, repeated or moved"
        )


def test_a_torn_last_line_is_a_warning_and_resume_cuts_it_off(finished):
    whole = finished.read_bytes()
    finished.write_bytes(whole + b'{"event":"stopped","t":3')
    events, warnings, good = read_events(finished)
    assert len(events) == 10 and good == len(whole)
    assert warnings == [
        f"{finished}:11: torn last line ignored (the run was cut off while writing it)"
    ]
    log = EventLog(finished, resume_at=good)
    log.close()
    assert finished.read_bytes() == whole


def test_a_log_larger_than_the_cap_is_refused_and_one_at_the_cap_is_read(finished, monkeypatch):
    from blockworld.cell.run import log as log_module

    size = finished.stat().st_size
    monkeypatch.setattr(log_module, "MAX_LOG_BYTES", size)
    assert len(read_events(finished)[0]) == 10
    monkeypatch.setattr(log_module, "MAX_LOG_BYTES", size - 1)
    error = refused(finished, "event log is larger than")
    assert (error.source, error.line) == (str(finished), 0)  # the file, not one of its lines
    assert str(error).endswith("the most bwplan reads (is it the right file?)")


def test_fit_cell_cuts_a_mean_longer_than_a_day_to_what_a_cell_file_allows():
    # a step taken up again after a week's stop spans the downtime: the fitted file stays readable
    from blockworld.cell.run.report import MeasuredStep, RunReport, fit_cell
    from blockworld.hrc.cellfile import default_cell_file, parse_cell_file

    week = MeasuredStep(
        1, 1, "human", "place", "Operator, move ...", 10.5, start=0.0, end=7 * 86400.0
    )
    quick = MeasuredStep(
        1, 2, "robot", "stack", "Robot stacks ...", 3.0, start=7 * 86400.0, end=7 * 86400.0 + 3.5
    )
    report = RunReport(
        "experiment", "trial1", 13.5, 7 * 86400.0 + 3.5, "completed", [week, quick], [], [], []
    )
    text = fit_cell(report, default_cell_file())
    cell = parse_cell_file(text, "fitted.toml")
    assert cell.agents["human"].durations["place"] == 86400.0
    assert cell.agents["robot"].durations["stack"] == 3.5
    assert "mean of 1 measured, 604800.0 s cut to the most a cell file allows" in text


def _crash_during_a_robot_step(log):
    """Run until the robot's step 2 is under way, then stop as a crash does: no `stopped`."""

    async def main():
        executive = make_executive(log, robot=StillRobot())
        running = asyncio.create_task(executive.run())
        while executive.snapshot()["active"] != [1]:
            await asyncio.sleep(0.01)
        await executive.done(1, executive.schedule.version)
        assert executive.snapshot()["active"] == [2]
        running.cancel()
        executive.log.close()  # the process is gone

    run(main())


def _resume(log, robot, operator="screen"):
    """What `--resume` does: the log read whole, replayed, appended to."""
    from blockworld.cell.run.executive import Executive

    events, _, good = read_events(log)
    template = make_executive(log.with_name("scratch.jsonl"), robot=robot, operator=operator)
    template.log.close()
    executive = Executive(
        template.task, template.cell, template.settings, robot, EventLog(log, resume_at=good)
    )
    executive.replay(events)
    return executive


def test_a_robot_step_cut_off_by_a_crash_asks_a_person_then_goes_on(tmp_path):
    log = tmp_path / "run.jsonl"
    _crash_during_a_robot_step(log)

    async def main():
        executive = _resume(log, StillRobot())  # a real robot: nobody knows
        view = executive.snapshot()
        # the block is still where it was: the person sends the state, the robot goes again
        again = await executive.observe(view["B"], view["P"], executive.seq)
        await executive.close()
        return view, again

    view, again = run(main())
    assert (
        view["status"] == "paused"
        and "robot step 2" in view["reason"]
        and "press Done" in view["reason"]
    )
    assert view["steps"][1]["status"] == "failed"
    assert again["status"] == "running" and again["steps"][1]["status"] == "active"
    kinds = [(e["event"], e.get("index"), e.get("then")) for e in read_events(log)[0]]
    assert kinds[-5:] == [
        ("resumed", None, None),
        ("interrupted", 2, "ask"),
        ("observed", None, None),
        ("dispatched", 2, None),
        ("stopped", None, None),
    ]


def test_done_answers_an_interrupted_robot_step(tmp_path):
    log = tmp_path / "run.jsonl"
    _crash_during_a_robot_step(log)

    async def main():
        executive = _resume(log, StillRobot())
        after = await executive.done(2, executive.schedule.version)  # the block reached its target
        await executive.close()
        return after

    after = run(main())
    assert after["status"] == "running" and after["steps"][1]["status"] == "done"
    assert after["active"] == [3]


def test_a_simulated_robot_step_cut_off_is_done_again_and_the_clock_runs_on(tmp_path):
    from blockworld.cell.robots.base import RobotOptions
    from blockworld.registry.entries import ROBOTS

    log = tmp_path / "run.jsonl"
    _crash_during_a_robot_step(log)
    last = read_events(log)[0][-1]

    async def main():
        executive = _resume(log, ROBOTS.get("sim").create(RobotOptions(speed=1000)), operator="sim")
        await executive.run()
        await executive.close()

    run(main())
    events = read_events(log)[0]
    resumed = next(e for e in events if e["event"] == "resumed")
    assert resumed["downtime"] >= 0 and resumed["t"] >= last["t"]
    # cell time resumes the downtime (x speed) after the last event: it never rewinds
    assert abs(resumed["t"] - (last["t"] + resumed["downtime"] * 1000)) < 1.0
    interrupted = next(e for e in events if e["event"] == "interrupted")
    assert (interrupted["index"], interrupted["then"]) == (2, "redo")
    assert [e["index"] for e in events if e["event"] == "done"] == [1, 2, 3, 4]
    assert events[-1]["event"] == "completed"
    times = [e["t"] for e in events]
    assert times == sorted(times)
    report = analyse(events)
    assert report.interrupted == 1 and report.downtime == resumed["downtime"]


@pytest.mark.slow
def test_resume_with_other_options_names_them_or_logs_the_override(tmp_path):
    log = tmp_path / "run.jsonl"
    first = run_bwplan(
        "execute",
        EXPERIMENT,
        "--operator",
        "sim",
        "--speed",
        "1000",
        "--log",
        log,
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        "--token",
        "x" * 8,
        cwd=tmp_path,
    )
    assert first.returncode == 0, first.stderr
    # make it resumable: cut the run after its first done (the chain stays whole)
    lines = lines_of(log)
    log.write_bytes(b"\n".join(lines[:3]) + b"\n")
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--log",
        log,
        "--resume",
        "--speed",
        "100",
        "--policy",
        "makespan",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        cwd=tmp_path,
    )
    assert result.returncode == 2
    assert (
        "--speed 100.0 (the log has 1000.0)" in result.stderr
        and "--policy makespan (the log has trial1)" in result.stderr
        and "--override" in result.stderr
    )
    assert len(lines_of(log)) == 3  # nothing written
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--log",
        log,
        "--resume",
        "--cell",
        "nosuch.toml",
        "--override",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        cwd=tmp_path,
    )
    assert result.returncode == 2 and "--cell cannot change within a run" in result.stderr
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--log",
        log,
        "--resume",
        "--speed",
        "2000",
        "--override",
        "--operator",
        "sim",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        cwd=tmp_path,
    )
    assert result.returncode == 0, result.stderr
    resumed = next(e for e in read_events(log)[0] if e["event"] == "resumed")
    assert resumed["overrides"] == {"speed": 2000.0}
    same = run_bwplan(
        "execute",
        EXPERIMENT,
        "--log",
        log,
        "--resume",
        "--speed",
        "2000",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        cwd=tmp_path,
    )
    assert same.returncode == 0, same.stderr  # as the log now has it: no override needed


@pytest.mark.slow
def test_report_after_a_replan_gives_the_current_plan_and_fit_cell_needs_force(tmp_path):
    log = tmp_path / "run.jsonl"

    async def main():
        executive = make_executive(log, operator="sim", speed=500)
        running = asyncio.create_task(executive.run())
        while executive.snapshot()["active"] != [1]:
            await asyncio.sleep(0.01)
        await executive.observe(
            [4, 5, 0, 7, 8, 0, 9, 0, 0], [1, 2, 3, 0, 6], executive.seq
        )  # b6 on p5, not p4
        await asyncio.wait_for(running, 30)
        await executive.close()

    run(main())
    events = read_events(log)[0]
    completed = events[-1]
    assert completed["event"] == "completed" and any(e["event"] == "replanned" for e in events)
    report = analyse(events)
    assert report.planned == completed["planned"] != events[0]["planned"]
    assert f"total: planned {completed['planned']:.1f} s" in "\n".join(report_lines(report))
    fitted = tmp_path / "fitted.toml"
    fitted.write_text("mine\n")
    result = run_bwplan("report", log, "--fit-cell", fitted)
    assert (
        result.returncode == 2
        and "give --force" in result.stderr
        and fitted.read_text() == "mine\n"
    )
    result = run_bwplan("report", log, "--fit-cell", fitted, "--force")
    assert result.returncode == 0 and fitted.read_text().startswith("# bwplan cell file")
