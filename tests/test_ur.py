"""The `ur` driver against a stand-in controller: the URScript it sends and how it ends a step."""

import asyncio
import re

import pytest
from conftest import ROOT
from ur_standin import StandIn

from blockworld.cell.robots.base import Done, Failed, RobotMove, RobotOptions
from blockworld.cell.robots.ur import UR, parse_host, step_program
from blockworld.errors import InputError, UsageError
from blockworld.hrc.cellfile import parse_cell_file, read_cell_file

LAYOUT = read_cell_file(ROOT / "cells" / "ur3e.toml").layout
# The experiment's first move: green b6 from purple b3 (on p3) to the empty place p4.
FIRST = RobotMove(
    index=1,
    block="b6",
    source="b3",
    target="p4",
    pick_place="p3",
    pick_level=1,
    drop_place="p4",
    drop_level=0,
    seconds=3.2,
)
NUMBER = r"(-?\d+\.\d+)"
MOVEL = re.compile(rf"movel\(p\[{NUMBER}, {NUMBER}, {NUMBER}, {NUMBER}, {NUMBER}, {NUMBER}\]")
SUCTION = re.compile(r"set_standard_digital_out\((\d+), (True|False)\)")


def events(program: str) -> list[tuple]:
    """The program's moves (x, y, z) and suction switches, in order, comments ignored."""
    found = []
    for line in program.splitlines():
        code = line.split("#", 1)[0]
        if m := MOVEL.search(code):
            found.append(("move", *(round(float(v), 4) for v in m.groups()[:3])))
        elif m := SUCTION.search(code):
            found.append(("suction", int(m.group(1)), m.group(2) == "True"))
    return found


def run(coroutine, timeout=20):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


async def with_driver(body, standin=None, layout=LAYOUT):
    standin = standin or StandIn(play_seconds=0.15)
    await standin.start()
    driver = UR.create(RobotOptions(host=standin.host, layout=layout))
    try:
        await driver.start()
        return standin, await body(driver, standin)
    finally:
        await driver.stop()
        await driver.stop()  # safe twice
        await standin.stop()


def test_known_move_poses_order_and_suction():
    async def body(driver, standin):
        return await driver.perform(FIRST)

    standin, outcome = run(with_driver(body))
    assert isinstance(outcome, Done) and outcome.seconds >= 0.15
    assert len(standin.programs) == 1
    program = standin.programs[0]
    assert program.startswith("def bwplan_step_1():") and program.rstrip().endswith("end")
    # block height 0.05: b6 (one block under it) has its top at 0.10, on p4 at 0.05;
    # travel height = the higher touch height + approach 0.10 = 0.20.
    assert events(program) == [
        ("move", 0.30, 0.00, 0.20),
        ("move", 0.30, 0.00, 0.10),
        ("suction", 0, True),
        ("move", 0.30, 0.00, 0.20),
        ("move", 0.30, 0.08, 0.20),
        ("move", 0.30, 0.08, 0.05),
        ("suction", 0, False),
        ("move", 0.30, 0.08, 0.20),
    ]
    assert all(f"{v:.5f}" in program for v in (0.0, 3.1416))  # tool orientation, pointing down
    assert "programState" in standin.commands and "safetystatus" in standin.commands


def test_speeds_outputs_and_stacking_levels():
    layout = dict(
        LAYOUT, suction_output_type="tool", suction_output=1, speed=0.5, approach_speed=0.02
    )
    stack = RobotMove(2, "b9", "b7", "b6", "p1", 3, "p4", 1, 3.0)
    program = step_program(stack, layout)
    assert program.count("set_tool_digital_out(1, True)") == 1
    assert program.count("set_tool_digital_out(1, False)") == 1
    assert "set_standard_digital_out" not in program
    heights = [float(m.group(3)) for m in MOVEL.finditer(program)]
    # b9 stands on 3 blocks (top at 0.20), lands on 1 block (top at 0.10): travel 0.30
    assert heights == pytest.approx([0.30, 0.20, 0.30, 0.30, 0.10, 0.30])
    assert program.count("v=0.5") == 2 and program.count("v=0.02") == 4


def test_protective_stop_fails_the_step_with_the_reason():
    standin = StandIn(play_seconds=0.4)
    standin.protective_stop_on = 1

    async def body(driver, standin):
        return await driver.perform(FIRST)

    standin, outcome = run(with_driver(body, standin))
    assert isinstance(outcome, Failed) and not outcome.retry
    assert "protective stop" in outcome.reason and "step 1" in outcome.reason
    assert "stop" in standin.commands  # the paused program was stopped
    assert standin.state == "STOPPED"


def test_protective_stop_before_the_run_refuses_to_start():
    standin = StandIn()
    standin.safety = "PROTECTIVE_STOP"

    async def body(driver, standin):
        return None

    with pytest.raises(UsageError, match="protective stop"):
        run(with_driver(body, standin))


def test_local_control_and_missing_layout_are_refused():
    with pytest.raises(UsageError, match="remote control"):
        run(with_driver(lambda d, s: None, StandIn(remote_control=False)))
    with pytest.raises(InputError, match=r"\[layout\]"):
        run(with_driver(lambda d, s: None, layout={}))


def test_unreachable_controller_is_a_one_line_error():
    async def main():
        server = await asyncio.start_server(lambda r, w: None, "127.0.0.1", 0)
        port = server.sockets[0].getsockname()[1]
        server.close()
        await server.wait_closed()
        driver = UR.create(RobotOptions(host=f"127.0.0.1:{port}:{port}", layout=LAYOUT))
        await driver.start()

    with pytest.raises(UsageError, match="cannot connect to 127.0.0.1"):
        run(main())


def test_a_place_without_a_position_fails_the_step():
    layout = dict(LAYOUT, places={"p3": [0.3, 0.0, 0.0]})

    async def body(driver, standin):
        return await driver.perform(FIRST)

    standin, outcome = run(with_driver(body, layout=layout))
    assert isinstance(outcome, Failed) and "layout.places.p4" in outcome.reason
    assert standin.programs == []


def test_host_forms():
    assert parse_host("10.0.0.5") == ("10.0.0.5", 30002, 29999)
    assert parse_host("localhost:40002") == ("localhost", 40002, 29999)
    assert parse_host("localhost:1:2") == ("localhost", 1, 2)
    for bad in ("", None, "h:x", "h:0"):
        with pytest.raises(UsageError):
            parse_host(bad)


@pytest.mark.parametrize(
    "line, message",
    [
        ("block_height = 0", "layout.block_height: must be a number > 0"),
        ("suction_output = 9", "layout.suction_output: must be an integer from 0 to 7"),
        ('suction_output_type = "air"', "layout.suction_output_type: must be one of"),
        ('suction_output_type = ["tool"]', "layout.suction_output_type: must be one of"),
        ('speed = "fast"', "layout.speed: must be a number > 0"),
        ("colour = 1", "layout.colour: unknown key"),
    ],
)
def test_layout_errors_name_file_and_key(line, message):
    text = re.sub(
        rf"^{line.split()[0]} = .*\n", "", (ROOT / "cells" / "ur3e.toml").read_text(), flags=re.M
    )
    text = text.replace("[layout]\n", f"[layout]\n{line}\n", 1)
    with pytest.raises(InputError) as err:
        parse_cell_file(text, "my.toml")
    assert str(err.value).startswith("my.toml: " + message)
    assert "\n" not in str(err.value)


def test_layout_place_position_must_be_three_numbers():
    text = (
        (ROOT / "cells" / "ur3e.toml")
        .read_text()
        .replace("p5 = [0.30, 0.16, 0.0]", "p5 = [0.3, 0.16]")
    )
    with pytest.raises(
        InputError, match=r"^my.toml: layout.places.p5: must be a list of 3 numbers"
    ):
        parse_cell_file(text, "my.toml")
    text = (ROOT / "cells" / "ur3e.toml").read_text().replace("block_height = 0.05", "")
    with pytest.raises(InputError, match=r"^my.toml: layout.block_height: missing"):
        parse_cell_file(text, "my.toml")


def test_layout_survives_a_cell_file_bwplan_writes():
    from blockworld.hrc.cellfile import layout_lines

    base = (ROOT / "cells" / "default.toml").read_text()
    again = parse_cell_file(base + "\n".join(layout_lines(LAYOUT)) + "\n", "fitted.toml")
    assert again.layout == LAYOUT
    assert layout_lines({}) == []


def test_a_second_arm_gets_the_places_in_its_own_base_frame():
    """A robot at (0.60, 0, 0) facing back (yaw pi) across the row of places: its program
    names each place where it is for that arm (p4 at x 0.30, y -0.08 instead of +0.08), the
    tool still pointing down; and for any base, the layout frame's point and orientation are
    the base's pose times the robot frame's ones."""
    import math

    import numpy as np

    from blockworld.cell.robots.kinematics import in_base_frame, rotation

    across = in_base_frame(LAYOUT, [0.60, 0.0, 0.0, 3.1416])
    moves = [e[1:] for e in events(step_program(FIRST, across)) if e[0] == "move"]
    assert moves[1] == (0.30, 0.0, 0.10) and moves[4] == (0.30, -0.08, 0.05)
    assert np.allclose(rotation(across["tool_orientation"]) @ [0, 0, 1], [0, 0, -1], atol=1e-5)
    assert across["block_height"] == LAYOUT["block_height"] and LAYOUT["places"]["p4"][1] == 0.08
    rng = np.random.default_rng(7)
    for _ in range(50):
        base = [*rng.uniform(-1, 1, 3), rng.uniform(-math.pi, math.pi)]
        tool = list(rng.uniform(-2, 2, 3))
        seen = in_base_frame({**LAYOUT, "tool_orientation": tool}, base)
        c, s = math.cos(base[3]), math.sin(base[3])
        turn = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])  # Rz(yaw)
        for name, point in LAYOUT["places"].items():
            assert np.allclose(turn @ seen["places"][name] + base[:3], point)
        assert np.allclose(turn @ rotation(seen["tool_orientation"]), rotation(tool), atol=1e-5)
    assert in_base_frame({}, [1.0, 0.0, 0.0, 0.0]) == {}
