"""Grounding into the paper's S(x) vectors, and the physical-state checks."""

import pytest
from conftest import PROBLEMS

from blockworld.bench.generate import generate
from blockworld.errors import StateError
from blockworld.task.load import load_task


def vectors(task):
    b, p = task.world.vectors(task.initial)
    return tuple(b.tolist()), tuple(p.tolist())


def test_paper_example_vectors():
    task = load_task(PROBLEMS / "paper-example.pddl")
    assert vectors(task) == ((0, 3, 0), (1, 0, 2, 0))
    assert task.goal.vectors(task.world) == ([0, 0, 1], [0, 3, 2, 0])
    assert task.world.colours == ("green", "cyan", "red")


def test_experiment_vectors_follow_the_numbering_rule():
    task = load_task(PROBLEMS / "experiment.pddl")
    assert vectors(task) == ((4, 5, 6, 7, 8, 0, 9, 0, 0), (1, 2, 3, 0, 0))
    assert task.world.towers(task.initial) == [
        ["b1", "b4", "b7", "b9"],
        ["b2", "b5", "b8"],
        ["b3", "b6"],
        [],
        [],
    ]


def test_partial_goal_leaves_entries_open():
    task = load_task(PROBLEMS / "partial-goal.pddl")
    assert task.goal.vectors(task.world) == ([None, None, 1], [None, 2, None])


def test_decoding_back_to_facts():
    task = load_task(PROBLEMS / "paper-example.pddl")
    facts = {(a.predicate, *a.args) for a in task.problem.init if a.predicate != "has-colour"}
    assert task.world.facts(task.initial) == facts


def test_free_facts_are_derived_when_omitted(write):
    text = (PROBLEMS / "paper-example.pddl").read_text()
    text = text.replace("(free b1) (free b3) (free p2) (free p4)", "")
    task = load_task(write("p.pddl", text))
    assert vectors(task) == ((0, 3, 0), (1, 0, 2, 0))


BASE = """(define (problem p) (:domain blockworld)
  (:objects b1 b2 b3 - block p1 p2 - place)
  (:init INIT)
  (:goal (and GOAL)))"""


@pytest.mark.parametrize(
    "init, goal, line, column, message",
    [
        (
            "(above p1 b1) (above p2 b1) (above b1 b2) (above b2 b3)",
            "(above p1 b1)",
            3,
            25,
            "block 'b1' is on two supports",
        ),
        (
            "(above p1 b1) (above p1 b2) (above b2 b3)",
            "(above p1 b1)",
            3,
            25,
            "two blocks directly on 'p1'",
        ),
        (
            "(above p1 b1) (above b2 b3) (above b3 b2)",
            "(above p1 b1)",
            3,
            25,
            "blocks b2, b3 stand on each other in a cycle",
        ),
        ("(above p1 b1) (above b1 b2)", "(above p1 b1)", 1, 18, "block 'b3' stands on nothing"),
        (
            "(above p1 b1) (above b1 b2) (above b2 b3) (free b3) (free b1) (free p2)",
            "(above p1 b1)",
            3,
            63,
            "(free b1) contradicts (above b1 b2)",
        ),
        (
            "(above p1 b1) (above b1 b2) (above b2 b3) (free b3)",
            "(above p1 b1)",
            1,
            18,
            "(free p2) is missing",
        ),
        (
            "(above p1 b1) (above b1 b1) (above b2 b3)",
            "(above p1 b1)",
            3,
            25,
            "cannot be on itself",
        ),
        (
            "(above p1 b1) (above b1 b2) (above b2 b3)",
            "(above p1 b1) (above p1 b2)",
            4,
            30,
            "goal: two blocks directly on 'p1'",
        ),
        (
            "(above p1 b1) (above b1 b2) (above b2 b3)",
            "(above b1 b2) (above b2 b1)",
            4,
            16,
            "goal: blocks b1, b2 stand on each other in a cycle",
        ),
        (
            "(above p1 b1) (above b1 b2) (above b2 b3)",
            "(above p1 b1) (above p2 b1)",
            4,
            30,
            "goal: block 'b1' is on two supports",
        ),
        (
            "(above p1 b1) (above b1 b2) (above b2 b3)",
            "(above p1 b1) (free p1)",
            4,
            30,
            "goal: (free p1) contradicts (above p1 b1)",
        ),
    ],
)
def test_impossible_states_are_rejected_with_the_facts_at_fault(
    write, init, goal, line, column, message
):
    path = write("p.pddl", BASE.replace("INIT", init).replace("GOAL", goal))
    with pytest.raises(StateError) as caught:
        load_task(path)
    assert message in caught.value.message
    assert (caught.value.line, caught.value.column) == (line, column)


def test_more_blocks_than_a_state_entry_holds_is_an_input_error_at_the_first_one_over(
    monkeypatch, tmp_path
):
    # The real limit is 65,535 (16-bit entries); reading a problem that large takes half a
    # minute, so the check runs here with the limit lowered to 3.
    import blockworld.task.ground as ground_module
    from blockworld.cli.group import MAX_BLOCKS as CLI_MAX_BLOCKS
    from blockworld.task.world import MAX_BLOCKS

    assert MAX_BLOCKS == CLI_MAX_BLOCKS == 2**16 - 1
    monkeypatch.setattr(ground_module, "MAX_BLOCKS", 3)
    path = tmp_path / "four.pddl"
    path.write_text(generate(4, 2, 1))
    with pytest.raises(StateError) as error:
        load_task(path)
    objects_line = (
        path.read_text()
        .splitlines()
        .index(next(line for line in path.read_text().splitlines() if "b4" in line))
        + 1
    )
    assert error.value.line == objects_line
    assert str(error.value).endswith(
        "4 blocks: bwplan plans for at most 3 (a state stores each block's number in 16 bits)"
    )


def test_generate_refuses_more_blocks_than_bwplan_plans_for(bwplan):
    result = bwplan("generate", "--blocks", "65536", "--places", "3")
    assert result.returncode == 2 and "65536 is not in the range 1<=x<=65535" in result.stderr
