"""bwplan export urscript / vc: what a twin author pastes into a model."""

import ast
import re

from conftest import PROBLEMS, ROOT
from test_ur import events
from typed_ast import ast27

EXPERIMENT = PROBLEMS / "experiment.pddl"
UR3E = ROOT / "cells" / "ur3e.toml"


def _namespace(text: str) -> dict:
    scope: dict = {}
    exec(compile(text, "vc.py", "exec"), scope)
    return scope


def test_vc_script_is_python_2_7_and_3_with_the_plan_and_the_variables(bwplan):
    out = bwplan("export", "vc", EXPERIMENT, "--opcua", "127.0.0.1:4841", "--heuristic", "paper")
    assert out.returncode == 0, out.stderr
    text = out.stdout
    ast27.parse(text)  # Visual Components' Python 2.7
    ast.parse(text)  # and Python 3
    data = _namespace(text)
    assert data["INITIAL_B"] == [4, 5, 6, 7, 8, 0, 9, 0, 0] and data["INITIAL_P"] == [1, 2, 3, 0, 0]
    assert data["GOAL_B"] == [4, 5, 0, 0, 7, 9, 0, 0, 0] and data["GOAL_P"] == [1, 2, 3, 6, 8]
    assert data["COLOURS"]["b6"] == "green" and len(data["PLAN"]) == 4
    assert [h for _, h in data["ASSIGNMENT"]] == [True, False, True, False]  # trial1: place / stack
    # replaying the plan with the script's own function ends at the goal
    last = data["states"]()[-1]
    assert (last[1], last[2]) == (data["GOAL_B"], data["GOAL_P"])
    opcua = data["OPC_UA"]
    assert (
        opcua["endpoint"] == "opc.tcp://127.0.0.1:4841/bwplan/"
        and opcua["namespace"] == "urn:bwplan:cell"
    )
    names = {v["path"]: v for v in opcua["variables"]}
    assert (
        names["Objects/Cell/Observed/Seq"]["writable"]
        and not names["Objects/Cell/Step/Go"]["writable"]
    )
    assert "Objects/Cell/Ack/Done" not in names  # refused: it names no plan; Done does
    calls = {m["path"]: m for m in opcua["methods"]}
    assert calls["Objects/Cell/Done"]["arguments"] == [["Step", "Int32"], ["PlanVersion", "Int32"]]
    assert calls["Objects/Cell/Observe"]["arguments"] == [
        ["B", "Int32[]"],
        ["P", "Int32[]"],
        ["Seq", "Int32"],
    ]
    assert calls["Objects/Cell/Done"]["node_id"] == "nsu=urn:bwplan:cell;s=Cell/Done"
    assert (
        names["Objects/Cell/Blocks/b9/Colour"]["node_id"]
        == "nsu=urn:bwplan:cell;s=Cell/Blocks/b9/Colour"
    )
    assert len(names) == 57  # 47 of the cell, 5 for each of the agents human and robot
    assert names["Objects/Cell/Agents/human/Step"]["type"] == "Int32"
    refuse = calls["Objects/Cell/Agents/human/Refuse"]
    assert refuse["object"] == "nsu=urn:bwplan:cell;s=Cell/Agents/human"
    assert refuse["arguments"] == [
        ["Step", "Int32"],
        ["PlanVersion", "Int32"],
        ["AllocationVersion", "Int32"],
    ]
    assert calls["Objects/Cell/Done"]["object"] == "nsu=urn:bwplan:cell;s=Cell"


def test_vc_script_written_to_a_file(bwplan, tmp_path):
    target = tmp_path / "twin.py"
    out = bwplan("export", "vc", EXPERIMENT, "--policy", "makespan", "-o", target)
    assert out.returncode == 0 and out.stdout == ""
    ast27.parse(target.read_text())
    assert "policy makespan" in target.read_text()


def test_urscript_waits_for_the_operator_before_each_robot_step(bwplan):
    out = bwplan("export", "urscript", EXPERIMENT, "--cell", UR3E, "--heuristic", "paper")
    assert out.returncode == 0, out.stderr
    text = out.stdout
    body = [
        line.strip()
        for line in text.splitlines()
        if line.strip() and not line.strip().startswith("#")
    ]
    waits = [
        int(m.group(1)) for m in re.finditer(r"wait_for_operator\(operator_done, (\d+)\)", text)
    ]
    assert waits == [1, 2]  # the paper's order, trial1: operator, robot, operator, robot
    # the robot's two stacks, in order, each after its wait: 2 x (6 moves, 2 suction switches)
    moves = events(text)
    assert [e for e in moves if e[0] == "suction"] == [("suction", 0, False)] + [
        ("suction", 0, True),
        ("suction", 0, False),
    ] * 2
    assert sum(e[0] == "move" for e in moves) == 12
    first_wait = next(
        i for i, line in enumerate(body) if "wait_for_operator(operator_done, 1)" in line
    )
    first_move = next(i for i, line in enumerate(body) if line.startswith("movel("))
    assert first_wait < first_move
    # b9 picked from p1 on top of three blocks: its top at 4 x 0.05
    assert moves[2] == ("move", 0.30, -0.16, 0.20)
    openers = sum(line.split("(")[0].split()[0] in ("def", "while", "if") for line in body)
    assert openers == sum(line == "end" for line in body)  # every block closed
    assert body[-1] == "end"


def test_urscript_without_a_layout_is_a_one_line_input_error(bwplan):
    out = bwplan("export", "urscript", EXPERIMENT)
    assert out.returncode == 3
    assert "[layout]" in out.stderr and len(out.stderr.strip().splitlines()) == 1


def test_urscript_waits_cover_every_operator_step_a_robot_step_depends_on():
    from blockworld.cell.export.urscript import operator_waits
    from blockworld.cell.run.planning import schedule_for
    from blockworld.hrc.cellfile import read_cell_file
    from blockworld.task.load import load_task

    task = load_task(EXPERIMENT)
    cell = read_cell_file(
        ROOT / "cells" / "constrained.toml"
    )  # at least half for the operator, in parallel
    schedule = schedule_for(task, "astar", "paper", "makespan", cell, 1)
    agents = [s.agent for s in schedule.steps]
    assert "human" in agents and "robot" in agents
    rank = {s.index: k for k, s in enumerate((s for s in schedule.steps if s.agent == "human"), 1)}
    waits = operator_waits(schedule)
    robot = [s for s in schedule.steps if s.agent == "robot"]
    for position, step in enumerate(robot):
        for before in step.waits_for:
            if before in rank:
                assert rank[before] <= waits[step.index]
            else:
                assert before in [r.index for r in robot[:position]]
    assert [waits[s.index] for s in robot] == sorted(
        waits[s.index] for s in robot
    )  # never fewer later


def test_urscript_of_a_team_with_one_robot_and_refused_for_two(bwplan, tmp_path):
    """Two operators and one robot `arm` standing at y = -0.08: the program is the arm's, in
    its own base frame (p5 at y 0.24 instead of 0.16), and the two operators' steps count on
    the one button; a team of two robots is a one-line usage error."""
    layout = (ROOT / "cells" / "ur3e.toml").read_text().split("[layout]", 1)[1]
    team = tmp_path / "team.toml"
    team.write_text(
        '[agents.anna]\nkind = "human"\nplace = 10.5\nstack = 16.3\n\n'
        '[agents.ben]\nkind = "human"\nplace = 12.0\nstack = 18.0\n\n'
        '[agents.arm]\nkind = "robot"\ndriver = "sim"\nbase = [0.0, -0.08, 0.0, 0.0]\n'
        f"place = 3.2\nstack = 3.0\n\n[layout]{layout}"
    )
    out = bwplan(
        "export",
        "urscript",
        EXPERIMENT,
        "--cell",
        team,
        "--policy",
        "alternate",
        "--heuristic",
        "paper",
    )
    assert out.returncode == 0, out.stderr
    assert "4 steps, 1 by the robot" in out.stdout and "step 3: Arm, move" in out.stdout
    moves = [e[1:] for e in events(out.stdout) if e[0] == "move"]
    assert (0.30, 0.24, 0.05) in moves and (0.30, 0.16, 0.05) not in moves
    assert "wait_for_operator(operator_done," in out.stdout
    two = bwplan(
        "export",
        "urscript",
        EXPERIMENT,
        "--cell",
        ROOT / "cells" / "two-robots.toml",
        "--policy",
        "alternate",
    )
    assert two.returncode == 2 and "2 robots (left, right)" in two.stderr
    assert len(two.stderr.strip().splitlines()) == 1 and "Traceback" not in two.stderr
