"""`bwplan import-ipc`: IPC 4-operator blocks problems in the blockworld domain."""

import re

import pytest
from conftest import IPC_DIR

from blockworld.api import solve
from blockworld.bench.ipc import convert, convert_file, instance_name, read_optimal
from blockworld.errors import StateError, UsageError
from blockworld.pddl.syntax import parse_pddl
from blockworld.task.ground import builtin_domain, ground

SMALL = sorted(IPC_DIR.glob("probBLOCKS-[456]-*.pddl"))

IPC = """(define (problem tiny) (:domain BLOCKS) (:objects A B C)
(:INIT (CLEAR A) (ON A B) (ONTABLE B) (CLEAR C) (ONTABLE C) (HANDEMPTY))
(:goal (AND (ON B C) (CLEAR A))))"""


def task_of(text):
    return ground(builtin_domain(), parse_pddl(text, "<converted>"))


def test_conversion_places_facts_and_goal():
    conversion = convert(parse_pddl(IPC, "tiny.pddl"))
    assert (conversion.blocks, conversion.places, conversion.warnings) == (3, 3, ())
    task = task_of(conversion.text)
    assert task.world.places == ("p1", "p2", "p3")
    assert task.world.towers(task.initial) == [["b", "a"], ["c"], []]
    goal = {str(a) for a in task.problem.goal.parts}
    assert goal == {"(above c b)", "(free a)"}
    assert solve(task).length == 2  # a to a free place, b onto c


def test_fewer_places_and_too_few_places():
    conversion = convert(parse_pddl(IPC, "tiny.pddl"), places=2)
    assert task_of(conversion.text).world.places == ("p1", "p2")
    with pytest.raises(UsageError, match="2 towers, more than the 1 places"):
        convert(parse_pddl(IPC, "tiny.pddl"), places=1)


def test_ontable_goal_is_left_open_with_a_warning():
    text = IPC.replace("(CLEAR A))", "(ONTABLE C))")
    conversion = convert(parse_pddl(text, "tiny.pddl"))
    assert len(conversion.warnings) == 1 and "(ontable c) left open" in conversion.warnings[0]
    assert {str(a) for a in task_of(conversion.text).problem.goal.parts} == {"(above c b)"}


def test_place_names_avoid_block_names():
    text = re.sub(r"\bC\b", "P1", IPC)
    places = task_of(convert(parse_pddl(text, "t.pddl")).text).world.places
    assert places == ("place-1", "place-2", "place-3")


@pytest.mark.parametrize(
    "old, new, message",
    [
        (
            "(CLEAR C) (ONTABLE C) (HANDEMPTY)",
            "(HOLDING C)",
            "(holding c): this domain has no hand",
        ),
        ("(ONTABLE B)", "", "block 'b' is neither on the table nor on a block"),
        ("(ONTABLE B)", "(ON B A)", "blocks a, b stand on each other in a cycle"),
        ("(CLEAR C)", "", "nothing is on 'c', but (clear c) is missing"),
        ("(CLEAR C)", "(CLEAR C) (ON C B)", "two blocks on 'b'"),
    ],
)
def test_bad_initial_states_are_state_errors(old, new, message):
    with pytest.raises(StateError, match=re.escape(message)):
        convert(parse_pddl(IPC.replace(old, new), "bad.pddl"))


@pytest.mark.parametrize(
    "goal, message, column",
    [
        ("(ON C B) (ON B C)", "goal: blocks c, b stand on each other in a cycle", 1),
        ("(ON A B) (ON B C) (ON C A)", "goal: blocks a, b, c stand on each other in a cycle", 1),
        ("(ON C C)", "goal: (on c c): a block cannot be on itself", 1),
        ("(ON A C) (ON B C)", "goal: two blocks on 'c': (on a c) at 3:14 and (on b c)", 2),
        ("(ON A B) (ON A C)", "goal: block 'a' on two blocks: (on a b) at 3:14 and (on a c)", 2),
        ("(ON A B) (CLEAR B)", "goal: (clear b) contradicts (on a b) at 3:14", 2),
    ],
)
def test_a_goal_no_table_can_hold_is_a_state_error_at_its_fact(goal, message, column):
    """bwplan would refuse the converted file, so the conversion refuses the goal, at the
    fact that breaks it, before writing anything."""
    text = IPC.replace("(:goal (AND (ON B C) (CLEAR A))))", f"(:goal (AND {goal})))")
    with pytest.raises(StateError, match=re.escape(message)) as error:
        convert(parse_pddl(text, "bad.pddl"))
    facts = [m.start() + 2 for m in re.finditer(r"\(ON|\(CLEAR", text.splitlines()[2])]
    assert (error.value.line, error.value.column) == (3, facts[column - 1])


def test_cli_writes_a_file_or_reports_one_error_line(bwplan, write, tmp_path):
    source = write("tiny.pddl", IPC)
    out = tmp_path / "converted.pddl"
    done = bwplan("import-ipc", source, "-o", out)
    assert done.returncode == 0 and done.stdout == ""
    assert task_of(out.read_text()).world.n == 3
    bad = write("bad.pddl", IPC.replace("(ONTABLE B)", "(ON B A)"))
    failed = bwplan("import-ipc", bad, "-o", tmp_path / "never.pddl")
    assert failed.returncode == 3
    assert failed.stderr.startswith(f"bwplan: error: {bad}:") and failed.stderr.count("\n") == 1
    assert not (tmp_path / "never.pddl").exists()


def test_optimal_table_lists_all_35_instances():
    optimal = read_optimal(IPC_DIR / "OPTIMAL.md")
    assert len(optimal) == 35
    assert {instance_name(p) for p in IPC_DIR.glob("probBLOCKS-*.pddl")} == set(optimal)


@pytest.mark.parametrize("path", SMALL, ids=instance_name)
def test_one_place_per_block_gives_half_the_4_operator_optimum(path):
    task = task_of(convert_file(path).text)
    assert task.world.m == task.world.n
    result = solve(task, "astar", "st")  # admissible, so the plan is optimal
    assert result.status == "solved"
    assert 2 * result.length == read_optimal(IPC_DIR / "OPTIMAL.md")[instance_name(path)]
