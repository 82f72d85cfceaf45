"""`bwplan export urscript`: the robot's part of a plan as one URScript program.

For the teach pendant or URSim. The robot's steps run in the schedule's order, each as the
same pick-and-place the `ur` driver sends (`cell.robots.ur.move_lines`). Wherever a robot
step waits for the operator, the program waits for presses of the operator's button on the
standard digital input `layout.operator_input`: one press (a rising then a falling edge) per
operator step done, counted from the start. A robot step waits until the operator has done
every operator step it depends on in the schedule (`Step.waits_for`).

A team exports the same way when it has one robot (any name; its places in its own base
frame): every operator's steps count on the one button. A team of several robots is refused:
each arm's program would have to wait for the others', which one controller cannot see.
"""

from __future__ import annotations

from typing import Any

from ...errors import InputError, UsageError
from ...hrc.cellfile import CellFile
from ...hrc.instructions import instruction
from ..robots.kinematics import in_base_frame
from ..robots.ur import move_lines, suction
from ..run.schedule import Schedule, robot_move


def operator_waits(schedule: Schedule) -> dict[int, int]:
    """Robot step index -> how many operator steps must be done before it starts."""
    rank: dict[int, int] = {}
    result: dict[int, int] = {}
    needed = 0
    for step in schedule.steps:
        if step.role == "human":
            rank[step.index] = len(rank) + 1
        else:
            needed = max([needed, *(rank[w] for w in step.waits_for if w in rank)])
            result[step.index] = needed
    return result


def the_robot(cell: CellFile) -> tuple[str, dict[str, Any]]:
    """The cell's one robot and the layout in its base frame; UsageError for several."""
    if len(cell.robots) != 1:
        raise UsageError(
            f"the URScript export is one robot's program; {cell.source} has "
            f"{len(cell.robots)} robots ({', '.join(cell.robots) or 'none'}), which would have "
            'to wait for each other: run them with bwplan execute (driver = "ur")'
        )
    name = cell.robots[0]
    base = cell.agents[name].base
    return name, cell.layout if base is None else in_base_frame(cell.layout, base)


def program(schedule: Schedule, layout: dict[str, Any], name: str, source: str = "") -> str:
    """The whole program (the layout in the robot's base frame: `the_robot`); InputError when
    the layout lacks a place the robot works on."""
    if not layout:
        raise InputError(
            "the URScript export needs a [layout] table in the cell file (poses, "
            "block height, suction output; see cells/ur3e.toml): give it with --cell"
        )
    world, state, _ = schedule.assembly.task.vectors()
    waits, pin = operator_waits(schedule), layout["operator_input"]
    robot_steps = [s for s in schedule.steps if s.role == "robot"]
    ident = "".join(c if c.isalnum() else "_" for c in name) or "plan"
    lines = [
        f"# bwplan export urscript: {source or name}, policy {schedule.assignment.policy}",
        f"# {len(schedule.steps)} steps, {len(robot_steps)} by the robot. The operator presses the "
        f"button on standard digital input {pin} after each of their steps.",
        "# Send it to the controller's port 30002 (it runs on arrival), "
        "or insert it on the pendant",
        f"# with a Script node and call bwplan_{ident}().",
        f"def bwplan_{ident}():",
        "  def wait_for_operator(done, count):",
        "    while done < count:",
        '      textmsg("bwplan: waiting for the operator\'s step ", done + 1)',
        f"      while not get_standard_digital_in({pin}):",
        "        sleep(0.02)",
        "      end",
        f"      while get_standard_digital_in({pin}):",
        "        sleep(0.02)",
        "      end",
        "      done = done + 1",
        "    end",
        "    return done",
        "  end",
        "  operator_done = 0",
        "  " + suction(layout, False),
    ]
    done = 0
    for step in schedule.steps:
        if step.role == "robot":
            if waits[step.index] > done:
                done = waits[step.index]
                lines.append(f"  operator_done = wait_for_operator(operator_done, {done})")
            text = instruction(world, step.action, step.agent)
            lines.append(f'  textmsg("bwplan step {step.index}: {text}")')
            lines += move_lines(robot_move(world, state, step, step.planned), layout)
        else:
            lines.append(f"  # step {step.index} (operator): {step.text}")
        state = world.apply(state, step.action.move)
    lines += ['  textmsg("bwplan: the robot\'s part is done")', "end", ""]
    return "\n".join(lines)
