"""Requests name what they speak of: a Done, a problem report and a placement the plan they were
made for, an observation and a placement the state (`seq`) they were computed from. Older
and contradicting: 409 with nothing changed; naming nothing: 428; the camera's lagging
readings are not deviations; a placement of the robot's own move is no mistake."""

import asyncio
import threading
import time

import pytest

from aids.doors import EXPERIMENT, TOKEN, StillRobot, asgi, make_executive, stable
from blockworld.cell.doors.http import make_app
from blockworld.cell.doors.watch import door as watch_door
from blockworld.cell.run.errors import BadRequest, Stale, Unnamed
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import EventLog, read_events
from blockworld.cell.run.planning import schedule_for
from blockworld.hrc.cellfile import default_cell_file
from blockworld.task.load import load_task

INITIAL = ([4, 5, 6, 7, 8, 0, 9, 0, 0], [1, 2, 3, 0, 0])
STEP_1 = ([4, 5, 0, 7, 8, 0, 9, 0, 0], [1, 2, 3, 6, 0])  # plan 1's step 1: b6 to p4
ASTRAY = ([4, 5, 0, 7, 8, 0, 9, 0, 0], [1, 2, 3, 0, 6])  # b6 on p5 instead


def run(coroutine, timeout=60):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


async def started(executive):
    runner = asyncio.create_task(executive.run())
    while not any(s.status == "active" for s in executive.schedule.steps):
        await asyncio.sleep(0.01)
    return runner


async def stop(executive, runner):
    runner.cancel()
    await executive.close()


async def listening(executive):
    """(what a subscriber has heard so far, its task): every announcement, in order."""
    heard = []

    async def listen():
        async for item in executive.subscribe():
            heard.append(item)

    task = asyncio.create_task(listen())
    await asyncio.sleep(0)
    return heard, task


def unchanged(executive, log):
    """What a refusal must leave as it was: the state shown and the log's bytes."""
    return stable(executive.snapshot()), log.read_bytes()


def test_a_done_made_for_plan_1_does_not_finish_plan_2s_step(tmp_path):
    """The camera (here: the door) saw b6 put astray; plan 2 began. The operator's Done for
    plan 1's step 1, pressed a moment earlier, arrives now: refused, nothing changed."""
    log = tmp_path / "run.jsonl"

    async def main():
        executive = make_executive(log, robot=StillRobot())
        runner = await started(executive)
        await executive.observe(*ASTRAY, executive.seq)
        assert executive.schedule.version == 2
        before = unchanged(executive, log)
        with pytest.raises(Stale, match="^stale: made for plan 1, plan 2 is current$"):
            await executive.done(1, 1)
        with pytest.raises(Stale, match="made for plan 1"):
            await executive.problem(1, "stuck", 1)
        with pytest.raises(Unnamed, match="plan_version"):
            await executive.done(1, None)
        with pytest.raises(BadRequest, match="no such plan yet"):
            await executive.done(1, 3)
        assert unchanged(executive, log) == before
        human = next(s for s in executive.schedule.steps if s.status == "active")
        if human.agent == "human":  # plan 2's own step, pressed for plan 2: taken
            state = await executive.done(human.index, 2)
            assert state["steps"][human.index - 1]["status"] == "done"
        await stop(executive, runner)

    run(main())
    done = [(e["plan_version"], e["index"]) for e in read_events(log)[0] if e["event"] == "done"]
    assert all(version == 2 for version, _ in done)


def test_an_observation_from_before_a_done_that_contradicts_it_is_stale(tmp_path):
    log = tmp_path / "run.jsonl"

    async def main():
        executive = make_executive(log, robot=StillRobot())
        runner = await started(executive)
        seen_from = executive.seq  # the state the observer computed from: b6 still on b3
        await executive.done(1, 1)  # b6 is on p4 now
        before = unchanged(executive, log)
        with pytest.raises(Stale, match=f"made from the state at seq {seen_from}"):
            await executive.observe(*INITIAL, seen_from)  # lags behind the Done
        with pytest.raises(Stale):
            await executive.observe(*ASTRAY, seen_from)
        assert unchanged(executive, log) == before
        # one equal to the state now is harmless, however old: nothing changes
        state = await executive.observe(*STEP_1, seen_from)
        assert state["equal_observations"] == 1 and unchanged(executive, log)[1] == before[1]
        with pytest.raises(Unnamed, match="^seq: an observation names no seq"):
            await executive.observe(*INITIAL, None)
        with pytest.raises(BadRequest, match="ahead of the run"):
            await executive.observe(*INITIAL, executive.seq + 1)
        # made from the state now, the same observation is believed: a deviation
        state = await executive.observe(*INITIAL, executive.seq)
        assert state["plan_version"] == 2
        await stop(executive, runner)

    run(main())


def twin_executive(log, policy):
    task = load_task(EXPERIMENT)
    cell = default_cell_file()
    settings = Settings(EXPERIMENT, sha256_of(EXPERIMENT), operator="twin", policy=policy)
    executive = Executive(task, cell, settings, StillRobot(), EventLog(log))
    executive.begin(schedule_for(task, "astar", "paper", policy, cell, 1))
    return executive


def test_a_placement_of_the_robots_own_move_is_no_mistake(tmp_path):
    """Only the robot works (policy robot; its move never ends here). The twin drew the
    robot's block where it goes and sends that: no mistake, nothing logged, the robot's step
    goes on."""
    log = tmp_path / "run.jsonl"

    async def main():
        executive = twin_executive(log, "robot")
        runner = await started(executive)
        step = executive.schedule.steps[0]
        assert step.agent == "robot" and step.status == "active"
        drawn = executive.world.apply(executive.state, step.action.move)
        b, p = list(executive.world.decode(drawn))[:9], list(executive.world.decode(drawn))[9:]
        before = unchanged(executive, log)
        state = await executive.placed(b, p, 1, executive.seq)
        assert state["mistakes"] == 0 and state["steps"][0]["status"] == "active"
        assert unchanged(executive, log) == before
        await stop(executive, runner)

    run(main())


def test_a_replayed_placement_is_stale_and_a_fresh_one_is_believed(tmp_path):
    log = tmp_path / "run.jsonl"

    async def main():
        executive = twin_executive(log, "human")
        runner = await started(executive)
        put = executive.seq
        state = await executive.placed(*STEP_1, 1, put)  # b6 put on p4, as asked
        assert state["steps"][0]["placed"]
        state = await executive.placed(*INITIAL, 1, state["seq"])  # and taken back
        assert not state["steps"][0]["placed"]
        before = unchanged(executive, log)
        with pytest.raises(Stale, match="not what the twin shows"):
            await executive.placed(*STEP_1, 1, put)  # the first one, replayed
        with pytest.raises(Stale):
            await executive.placed(*ASTRAY, 1, put)  # an old mistake: not one now
        with pytest.raises(BadRequest, match="plan_version must be a whole number from 1"):
            await executive.placed(*STEP_1, 0, executive.seq)  # no plan 0 ever was
        with pytest.raises(Unnamed, match="plan_version"):
            await executive.placed(*STEP_1, None, executive.seq)
        assert unchanged(executive, log) == before
        state = await executive.placed(*ASTRAY, 1, executive.seq)  # made now: a mistake
        assert state["mistakes"] == 1 and state["plan_version"] == 2
        await stop(executive, runner)

    run(main())


def test_the_http_door_answers_409_428_and_the_current_state_is_one_get_away(tmp_path):
    log = tmp_path / "run.jsonl"
    auth = {"authorization": f"Bearer {TOKEN}", "content-type": "application/json"}

    async def main():
        executive = make_executive(log, robot=StillRobot())
        app = make_app(executive, TOKEN)
        runner = await started(executive)
        await executive.observe(*ASTRAY, executive.seq)  # plan 2
        answers = [
            await asgi(app, "POST", "/api/steps/1/done", auth, b'{"plan_version": 1}'),
            await asgi(app, "POST", "/api/steps/1/done", auth, b"{}"),
            await asgi(app, "POST", "/api/steps/1/done", auth, b""),
            await asgi(app, "POST", "/api/observed", auth, b'{"B": [], "P": []}'),
        ]
        await stop(executive, runner)
        return [(status, body) for status, _, body in answers]

    answers = run(main())
    assert [status for status, _ in answers] == [409, 428, 428, 428]
    assert b"stale: made for plan 1, plan 2 is current" in answers[0][1]
    assert b"plan_version" in answers[1][1] and b"seq" in answers[3][1]


class ScriptedFeed:
    """An observer whose frames are given: (state or None, reason, gate); a frame with a gate
    waits for it (a threading.Event) before it is seen; None when the script ends."""

    steady_frames = 3

    def __init__(self, world, frames):
        self.world, self.frames, self.closed = world, list(frames), False

    def look(self, last):
        from blockworld.observe.camera import Observation
        from blockworld.observe.identity import Reading
        from blockworld.observe.reader import Sight
        from blockworld.observe.sources import Frame

        if not self.frames:
            time.sleep(0.01)
            return None
        entry = self.frames.pop(0)
        if isinstance(entry, Exception):
            raise entry
        state, reason, gate = entry
        if gate is not None:
            assert gate.wait(30)
        encoded = None if state is None else self.world.encode(state[0] + state[1])
        return Observation(
            Frame(0, None, time.monotonic()), Sight(None, reason), Reading(encoded, reason)
        )

    def close(self):
        self.closed = True


async def watched(executive, feed, until, said):
    """Run the observers' door on `feed` until `until()` holds (or the feed ends)."""
    async with asyncio.TaskGroup() as tasks:
        async with watch_door(feed, said.append)(executive, tasks):
            deadline = time.monotonic() + 30
            while not until() and time.monotonic() < deadline:
                await asyncio.sleep(0.01)


def test_a_camera_reading_that_lags_behind_a_done_is_no_deviation(tmp_path):
    """The camera's run of K equal frames showing b6 on b3 began before the operator's Done
    and ends after it: refused as stale, read again, and the frames that follow (b6 on p4)
    agree with the state. With no seq it would have been a deviation and a new plan."""
    log = tmp_path / "run.jsonl"
    pressed = threading.Event()

    async def main():
        executive = make_executive(log, robot=StillRobot())
        runner = await started(executive)
        feed = ScriptedFeed(
            executive.world,
            [(INITIAL, None, None), (INITIAL, None, pressed), (INITIAL, None, None)]
            + [(STEP_1, None, None)] * 3,
        )

        async def press():
            while len(feed.frames) > 5:  # until the first frame is being seen
                await asyncio.sleep(0.005)
            await executive.done(1, 1)
            pressed.set()

        presser = asyncio.create_task(press())
        said = []
        await watched(
            executive, feed, lambda: not feed.frames and executive.equal_observations, said
        )
        await presser
        view = executive.snapshot()
        await stop(executive, runner)
        return view

    view = run(main())
    kinds = [e["event"] for e in read_events(log)[0]]
    assert "deviation" not in kinds and view["plan_version"] == 1
    assert view["equal_observations"] >= 1
    assert view["camera"]["P"] == STEP_1[1]  # the last reading
