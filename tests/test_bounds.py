"""The reader's bounds: nesting at the limit works everywhere, beyond it is a clean error."""

import pytest

from blockworld.errors import InputError, ParseError
from blockworld.pddl.bounds import MAX_INPUT_BYTES, MAX_NESTING, MAX_SHOWN, context_line
from blockworld.pddl.check import check_problem
from blockworld.pddl.syntax import parse_pddl, read_text
from blockworld.task.ground import builtin_domain
from blockworld.task.plan import Plan, validate

HEAD = (
    "(define (problem deep) (:domain blockworld) (:objects b1 - block p1 p2 - place)\n"
    " (:init (above p1 b1))\n (:goal "
)


def nested(keyword: str, depth: int) -> str:
    """A problem whose goal nests `depth` brackets deep in all (define, goal, formula)."""
    levels = depth - 3  # define, :goal and the innermost atom
    return HEAD + f"({keyword} " * levels + "(above p1 b1)" + ")" * levels + "))"


@pytest.mark.parametrize("keyword", ["not", "and"])
def test_nesting_at_the_limit_goes_through_every_stage(keyword):
    problem = parse_pddl(nested(keyword, MAX_NESTING), "deep.pddl")
    # Equality, hash and repr of the nested dataclasses recurse once or twice per level.
    assert problem == parse_pddl(nested(keyword, MAX_NESTING))
    assert hash(problem) == hash(parse_pddl(nested(keyword, MAX_NESTING)))
    assert repr(problem).count(keyword.capitalize() + "(") == (
        MAX_NESTING - 3 if keyword == "not" else 1
    )
    check_problem(problem, builtin_domain())
    verdict = validate(builtin_domain(), problem, Plan(()))
    # An even number of negations of a true fact holds; an odd number does not.
    assert verdict.valid == (keyword == "and" or (MAX_NESTING - 3) % 2 == 0)


@pytest.mark.parametrize("keyword", ["not", "and"])
def test_one_level_deeper_is_a_positioned_error(keyword):
    text = nested(keyword, MAX_NESTING + 1)
    with pytest.raises(ParseError) as caught:
        parse_pddl(text, "deep.pddl")
    err = caught.value
    opening = text.index(f"({keyword} ") + len(f"({keyword} ") * (MAX_NESTING - 2)
    assert (err.line, err.column) == (3, opening - text.rindex("\n", 0, opening))
    assert err.message == f"brackets nested more than {MAX_NESTING} deep"


def test_brackets_in_comments_do_not_count():
    text = HEAD + "; " + "(" * (2 * MAX_NESTING) + "\n (above p1 b1)))"
    assert parse_pddl(text).goal.predicate == "above"


def test_oversized_and_endless_files_are_refused_without_reading_them_whole(tmp_path):
    big = tmp_path / "big.pddl"
    big.write_bytes(b" " * (MAX_INPUT_BYTES + 1))
    with pytest.raises(InputError, match="larger than 8 MB"):
        read_text(big)
    with pytest.raises(InputError, match="larger than 8 MB"):
        read_text("/dev/zero")  # never ends: only the limit is read


def test_context_of_a_long_line_is_a_window_with_the_caret_in_place():
    text = "x" * 10_000 + "#" + "y" * 10_000
    shown, caret = context_line(text, 1, 10_001).split("\n")
    assert len(shown) <= MAX_SHOWN + 6 and shown.startswith("...") and shown.endswith("...")
    assert shown[caret.index("^")] == "#"


def test_context_never_prints_control_characters():
    shown, caret = context_line("(define \x1b[2J\x07 #)", 1, 14).split("\n")
    assert shown == "(define ?[2J? #)" and caret.index("^") == 13
