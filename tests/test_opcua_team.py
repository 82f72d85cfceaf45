"""The OPC UA door of a team: an object per agent (Objects/Cell/Agents/NAME) with its step,
instruction and next steps, and the methods Refuse and Take, driven by a real asyncua client;
each refusal of the executive answered with the Bad code every method gets for it, nothing
changed."""

import asyncio
import contextlib

from asyncua import Client, ua
from test_cell_team import SOLO  # only anna may move b1; left cannot reach p4

from aids.cell import ROOT
from aids.doors import StillRobot
from blockworld.cell.doors.opcua import TwinServer
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import EventLog, read_events
from blockworld.cell.run.planning import schedule_for
from blockworld.hrc.report import load_cell
from blockworld.task.load import load_task

LARGER = ROOT / "problems" / "larger.pddl"
I32, STR = ua.VariantType.Int32, ua.VariantType.String
AGENTS = ("anna", "ben", "left", "right")


def run(coroutine, timeout=60):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


def make_team(tmp_path, policy="makespan", cell_text=SOLO):
    """larger.pddl with the SOLO cell (or another), robots that never finish a move: the run
    moves only by the requests."""
    (tmp_path / "solo.toml").write_text(cell_text)
    task, cell = load_task(LARGER), load_cell(str(tmp_path / "solo.toml"))
    settings = Settings(
        str(LARGER), sha256_of(LARGER), policy=policy, cell=str(tmp_path / "solo.toml")
    )
    robots = {name: StillRobot() for name in cell.robots}
    executive = Executive(task, cell, settings, robots, EventLog(tmp_path / "run.jsonl"))
    executive.begin(schedule_for(task, "astar", "paper", policy, cell, 1))
    return executive


class Twin:
    """An asyncua client: reads variables and calls the agents' methods by node id."""

    def __init__(self, endpoint):
        self.client = Client(endpoint, timeout=10)

    async def __aenter__(self):
        await self.client.connect()
        self.ns = await self.client.get_namespace_index("urn:bwplan:cell")
        return self

    async def __aexit__(self, *exc):
        await self.client.disconnect()

    async def read(self, path):
        return await self.client.get_node(ua.NodeId(f"Cell/{path}", self.ns)).read_value()

    async def call(self, agent, method, *arguments):
        """Call Objects/Cell/Agents/AGENT/METHOD with (value, variant type) arguments: its
        status code's name."""
        request = ua.CallMethodRequest()
        request.ObjectId = ua.NodeId(f"Cell/Agents/{agent}", self.ns)
        request.MethodId = ua.NodeId(f"Cell/Agents/{agent}/{method}", self.ns)
        request.InputArguments = [ua.Variant(value, kind) for value, kind in arguments]
        return (await self.client.uaclient.call([request]))[0].StatusCode.name

    async def settled(self, path, want):
        """The value once it is `want` (published after the executive's event), bounded."""
        for _ in range(250):
            value = await self.read(path)
            if value == want:
                return value
            await asyncio.sleep(0.02)
        return value


@contextlib.asynccontextmanager
async def served(tmp_path, policy="makespan", cell_text=SOLO):
    executive = make_team(tmp_path, policy, cell_text)
    door = await TwinServer(executive, "127.0.0.1", 0).start()
    running = asyncio.create_task(executive.run())
    try:
        while not executive.snapshot()["active"]:
            await asyncio.sleep(0.01)
        async with Twin(door.endpoint) as twin:
            yield executive, twin
    finally:
        await executive.close()
        await door.close()
        running.cancel()
        await asyncio.gather(running, return_exceptions=True)


def versions(plan, allocation):
    return (plan, I32), (allocation, I32)


def test_each_agent_has_an_object_with_its_step_and_next_steps(tmp_path):
    async def main():
        async with served(tmp_path) as (executive, twin):
            view = executive.snapshot()
            served_values = {}
            for agent in AGENTS:
                for name in ("Role", "Step", "Text", "Go", "Next"):
                    served_values[agent, name] = await twin.read(f"Agents/{agent}/{name}")
            for name in ("Step/Index", "Step/Agent", "Robot/Index"):
                served_values[name] = await twin.read(name)
            return view, served_values, await twin.read("AllocationVersion")

    view, values, allocation = run(main())
    # Step/* and Robot/*: the first operator's and the first robot's step under way
    busy = [s for s in view["steps"] if s["status"] in ("active", "failed")]
    human = next((s for s in busy if s["role"] == "human"), None)
    robot = next(s for s in busy if s["role"] == "robot")
    assert values["Step/Index"] == (human["index"] if human else 0)
    assert values["Step/Agent"] == (human["agent"] if human else "")
    assert values["Robot/Index"] == robot["index"]
    assert allocation == view["allocation_version"] == 1
    for agent in view["agents"]:
        name, now = agent["name"], agent["now"]
        assert values[name, "Role"] == agent["role"]
        assert values[name, "Step"] == (now or 0)
        assert list(values[name, "Next"]) == agent["next"]
        step = view["steps"][now - 1] if now else None
        assert values[name, "Text"] == (step["text"] if step else "")
        assert values[name, "Go"] == bool(step and step["status"] == "active")
    assert any(values[a, "Go"] for a in ("left", "right"))  # a robot's move under way


def test_refuse_and_take_on_an_agents_object_reallocate_as_over_http(tmp_path):
    async def main():
        async with served(tmp_path) as (executive, twin):
            step = next(
                s for s in executive.schedule.steps if s.status == "waiting" and s.agent == "left"
            )
            refused = await twin.call("left", "Refuse", (step.index, I32), *versions(1, 1))
            after_refuse = executive.snapshot()
            shown = await twin.settled("AllocationVersion", 2)
            taken = await twin.call("left", "Take", (step.index, I32), *versions(1, 2))
            after_take = executive.snapshot()
            left_next = await twin.settled("Agents/left/Next", after_take["agents"][2]["next"])
            return step.index, refused, after_refuse, shown, taken, after_take, left_next

    index, refused, after_refuse, shown, taken, after_take, left_next = run(main())
    assert refused == "Good" and shown == 2
    assert after_refuse["steps"][index - 1]["agent"] != "left"
    assert taken == "Good" and after_take["allocation_version"] == 3
    assert after_take["steps"][index - 1]["agent"] == "left"
    assert index in list(left_next) or after_take["agents"][2]["now"] == index
    logged = [
        (e["event"], e["index"], e["agent"])
        for e in read_events(tmp_path / "run.jsonl")[0]
        if e["event"] in ("refused", "taken")
    ]
    assert logged == [("refused", index, "left"), ("taken", index, "left")]


def test_refusals_get_the_bad_code_of_their_kind_and_change_nothing(tmp_path):
    async def main():
        async with served(tmp_path) as (executive, twin):
            steps = executive.schedule.steps
            only_anna = next(s for s in steps if s.action.block == "b1" and s.status == "waiting")
            active_robot = next(s for s in steps if s.status == "active" and s.role == "robot")
            lefts = next(s for s in steps if s.status == "waiting" and s.agent == "left")
            # a refusal and a take back: allocation 3, so that 1 is an older one
            assert await twin.call("left", "Refuse", (lefts.index, I32), *versions(1, 1)) == "Good"
            assert await twin.call("left", "Take", (lefts.index, I32), *versions(1, 2)) == "Good"
            log = tmp_path / "run.jsonl"
            before = log.read_bytes(), executive.snapshot()["steps"]
            calls = [
                # stale: made for an older allocation; one that never was; a plan not yet
                ("left", "Refuse", (lefts.index, I32), *versions(1, 1)),
                ("left", "Refuse", (lefts.index, I32), *versions(1, 9)),
                ("left", "Refuse", (lefts.index, I32), *versions(2, 3)),
                # no one else can move b1; ben cannot handle it; a robot's move under way
                (only_anna.agent, "Refuse", (only_anna.index, I32), *versions(1, 3)),
                ("ben", "Take", (only_anna.index, I32), *versions(1, 3)),
                (active_robot.agent, "Refuse", (active_robot.index, I32), *versions(1, 3)),
                # not right's step to give up; left has it already
                ("right", "Refuse", (lefts.index, I32), *versions(1, 3)),
                ("left", "Take", (lefts.index, I32), *versions(1, 3)),
                # no such step; an argument left out; too many; a String for an Int32
                ("left", "Refuse", (99, I32), *versions(1, 3)),
                ("left", "Refuse", (lefts.index, I32), (1, I32)),
                ("left", "Take", (lefts.index, I32), *versions(1, 3), (1, I32)),
                ("left", "Refuse", (str(lefts.index), STR), *versions(1, 3)),
            ]
            codes = [await twin.call(agent, method, *args) for agent, method, *args in calls]
            after = log.read_bytes(), executive.snapshot()["steps"]
            return codes, before == after, await twin.settled("AllocationVersion", 3)

    codes, unchanged, allocation = run(main())
    assert codes == [
        "BadInvalidState",
        "BadInvalidArgument",
        "BadInvalidArgument",
        "BadRequestNotAllowed",
        "BadRequestNotAllowed",
        "BadRequestNotAllowed",
        "BadRequestNotAllowed",
        "BadRequestNotAllowed",
        "BadOutOfRange",
        "BadArgumentsMissing",
        "BadTooManyArguments",
        "BadTypeMismatch",
    ]
    assert unchanged and allocation == 3


def test_an_operators_step_shows_on_its_object_and_in_step(tmp_path):
    """cells/team.toml, policy alternate: anna's step 1 is under way, the others wait their
    turn."""
    team = (ROOT / "cells" / "team.toml").read_text()

    async def main():
        async with served(tmp_path, "alternate", team) as (executive, twin):
            view = executive.snapshot()
            read = [
                await twin.read(path)
                for path in (
                    "Step/Index",
                    "Step/Agent",
                    "Agents/anna/Step",
                    "Agents/anna/Go",
                    "Agents/anna/Text",
                    "Agents/ben/Step",
                    "Agents/ben/Next",
                )
            ]
            return view, read

    view, (index, agent, step, go, text, ben, ben_next) = run(main())
    assert (index, agent, step, go) == (1, "anna", 1, True)
    assert text == view["steps"][0]["text"] and text.startswith("Anna, ")
    assert ben == 0 and list(ben_next) == view["agents"][1]["next"] and ben_next
