"""The canonical writer: parse -> write -> parse gives an equal model; `bwplan fmt`."""

from pathlib import Path

import pytest
from conftest import DOMAIN, PROBLEMS
from hypothesis import given, settings
from hypothesis import strategies as st

from blockworld.bench.generate import generate
from blockworld.pddl.syntax import parse_pddl, read_text
from blockworld.pddl.write import write_pddl

FIXTURES = Path(__file__).parent / "pddl_fixtures"
IPC2000 = Path(__file__).resolve().parent.parent / "problems" / "ipc2000-blocks"
FILES = [
    DOMAIN,
    *sorted(PROBLEMS.glob("*.pddl")),
    *sorted(FIXTURES.glob("*.pddl")),
    *sorted(IPC2000.glob("*.pddl")),
]


def round_trip(text: str):
    model = parse_pddl(text, "a.pddl")
    written = write_pddl(model)
    again = parse_pddl(written, "b.pddl")
    assert again == model
    assert write_pddl(again) == written  # canonical: writing is idempotent
    return model, written


@pytest.mark.parametrize("path", FILES, ids=lambda p: f"{p.parent.name}/{p.name}")
def test_round_trip_of_every_file(path):
    round_trip(read_text(path))


def test_every_ipc2000_file_is_in_the_round_trip():
    assert sum(p.parent == IPC2000 for p in FILES) == len(list(IPC2000.glob("*.pddl"))) >= 30


@settings(max_examples=40, deadline=None)
@given(
    blocks=st.integers(1, 30),
    places=st.integers(1, 8),
    seed=st.integers(0, 10**6),
    partial=st.booleans(),
    colours=st.booleans(),
)
def test_round_trip_of_generated_problems(blocks, places, seed, partial, colours):
    model, written = round_trip(generate(blocks, places, seed, partial, colours))
    assert len(model.objects) >= blocks + places
    assert written.startswith("; Random problem:")  # the header comment is kept


def test_canonical_layout():
    _, written = round_trip(
        "(DEFINE (PROBLEM P) (:DOMAIN D) (:OBJECTS A B - T C)"
        "(:INIT (ON A B) (= (COST A) 2)) (:GOAL (AND (ON B A) (NOT (ON A B)))))"
    )
    assert written == (
        "(define (problem p)\n"
        "  (:domain d)\n"
        "  (:objects\n"
        "    a b - t\n"
        "    c)\n"
        "  (:init\n"
        "    (on a b)\n"
        "    (= (cost a) 2))\n"
        "  (:goal (and (on b a) (not (on a b)))))\n"
    )


def test_numbers_keep_their_value():
    model, written = round_trip(
        "(define (problem p) (:domain d) (:init (= (f) -2) (= (g) 0.25) "
        "(= (h) 3.0)) (:goal (and)) (:metric maximize (f)))"
    )
    assert [fact.value for fact in model.numeric_init] == [-2, 0.25, 3]
    assert "(= (f) -2)\n    (= (g) 0.25)\n    (= (h) 3))" in written
    assert written.endswith("(:goal (and))\n  (:metric maximize (f)))\n")


def test_object_type_is_written_where_it_matters():
    model, written = round_trip("(define (domain d) (:types a b - object c - a))")
    assert "a b - object\n    c - a)" in written


def test_long_formulas_break_over_lines():
    atoms = " ".join(f"(on block-{i} block-{i + 1})" for i in range(8))
    _, written = round_trip(f"(define (problem p) (:domain d) (:init) (:goal (and {atoms})))")
    assert "  (:goal (and\n           (on block-0 block-1)\n" in written
    assert max(map(len, written.splitlines())) <= 90


def test_fmt_prints_and_rewrites_in_place(bwplan, tmp_path):
    source = PROBLEMS / "paper-example.pddl"
    printed = bwplan("fmt", source)
    assert printed.returncode == 0, printed.stderr
    assert parse_pddl(printed.stdout) == parse_pddl(read_text(source))
    copy = tmp_path / "paper-example.pddl"
    shouting = [
        line if line.startswith(";") else line.upper() for line in source.read_text().splitlines()
    ]
    copy.write_text("\n".join(shouting).replace("PAPER-EXAMPLE", "Paper-Example"))
    rewritten = bwplan("fmt", copy, "--in-place", "--domain", DOMAIN)
    assert (rewritten.returncode, rewritten.stdout) == (0, "")
    assert copy.read_text() == printed.stdout
    assert [p.name for p in tmp_path.iterdir()] == ["paper-example.pddl"]  # no temporary left


def test_fmt_leaves_a_bad_file_untouched(bwplan, tmp_path):
    bad = tmp_path / "bad.pddl"
    bad.write_text("(define (problem p) (:domain blockworld) (:objects b1 - block)\n")
    out = bwplan("fmt", bad, "--in-place")
    assert out.returncode == 3 and out.stderr.startswith(f"bwplan: error: {bad}:")
    assert bad.read_text().endswith("- block)\n")
