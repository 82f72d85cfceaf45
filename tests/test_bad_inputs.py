"""The bad-input corpus, run through the CLI as a user would: one positioned line, exit 3.

The static cases and their exact messages are in bad_inputs/expected.toml; the huge ones
(10 MB, 50,000-deep nesting) are generated here. Each runs in a fresh process with a memory
ceiling and a time-out, so a hang or a memory blow-up fails the test instead of the machine
(slow); the static cases also run through the command line in this process (the quick loop).
"""

import resource
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest
from conftest import run_here

from blockworld.cell.run.log import NOT_A_FILE
from blockworld.pddl.bounds import MAX_NESTING

CORPUS = Path(__file__).resolve().parent / "bad_inputs"
CASES = tomllib.loads((CORPUS / "expected.toml").read_text())["case"]
MEMORY_CEILING = 2 * 2**30  # bytes of address space for each run


def _ceiling():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CEILING, MEMORY_CEILING))


def _with_outputs(args, out_dir):
    """For `run`, ask for a plan and a tree file in out_dir that must never appear."""
    if args[0] != "run":
        return args
    return [*args, "--plan-file", str(out_dir / "sas_plan"), "--tree", str(out_dir / "tree.json")]


def run_bad(args, cwd, out_dir):
    """Run bwplan in a fresh process."""
    return subprocess.run(
        [sys.executable, "-m", "blockworld", *_with_outputs(args, out_dir)],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=120,
        preexec_fn=_ceiling,
    )


def assert_clean_input_error(out, error, out_dir):
    assert out.returncode == 3, out.stderr
    assert "Traceback" not in out.stderr and out.stdout == ""
    first, *context = out.stderr.splitlines()
    assert first == f"bwplan: error: {error}"
    # At most the offending line and a caret under it follow the error line.
    assert len(context) in (0, 2) and (not context or context[1].strip() == "^"), out.stderr
    assert list(out_dir.iterdir()) == []  # no plan or tree file, not even a temporary one


def test_the_corpus_is_large_and_every_file_has_a_case():
    named = {arg for case in CASES for arg in case["args"]}
    files = {p.name for p in CORPUS.iterdir() if p.name != "expected.toml"}
    assert len(CASES) >= 40
    assert files <= named


@pytest.mark.slow
@pytest.mark.parametrize("case", CASES, ids=[c["args"][-1] for c in CASES])
def test_bad_input(case, tmp_path):
    out = run_bad(case["args"], CORPUS, tmp_path)
    assert_clean_input_error(out, case["error"], tmp_path)


@pytest.mark.parametrize("case", CASES, ids=[c["args"][-1] for c in CASES])
def test_bad_input_in_process(case, tmp_path):
    out = run_here(*_with_outputs(case["args"], tmp_path), cwd=CORPUS)
    assert_clean_input_error(out, case["error"], tmp_path)


@pytest.mark.slow
def test_the_valid_base_of_the_corpus_is_valid(tmp_path):
    # Each bad file is one edit away from this one, so the edit is what the error is about.
    out = run_bad(["run", "valid-towers.pddl"], CORPUS, tmp_path)
    assert out.returncode == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sas_plan", "tree.json"]


HEAD = (
    "(define (problem deep)\n  (:domain blockworld)\n  (:objects b1 - block p1 - place)\n"
    "  (:init (above p1 b1))\n  (:goal "
)
DEPTH = 50_000


def _deep(keyword: str) -> tuple[str, str]:
    text = HEAD + f"({keyword} " * DEPTH + "(above p1 b1)" + ")" * DEPTH + "))\n"
    # Levels 1 and 2 are (define and (:goal; the '(' of level MAX_NESTING + 1 is the error.
    column = len("  (:goal ") + 1 + len(f"({keyword} ") * (MAX_NESTING - 2)
    return text, f"5:{column}: brackets nested more than {MAX_NESTING} deep"


GENERATED = {
    "deep-not.pddl": lambda: _deep("not"),
    "deep-and.pddl": lambda: _deep("and"),
    "deep-brackets.pddl": lambda: (
        "(" * DEPTH + ")" * DEPTH,
        f"1:{MAX_NESTING + 1}: brackets nested more than {MAX_NESTING} deep",
    ),
    # 10 MB of well-formed facts: refused by size before anything is parsed.
    "ten-mb.pddl": lambda: (
        HEAD.replace("(above p1 b1)", "(above p1 b1)\n" + "(free p1)\n" * 1_000_000)
        + "(above p1 b1))\n",
        "file is larger than 8 MB, the most bwplan reads (is it the right file?)",
    ),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", GENERATED)
def test_generated_bad_input(name, tmp_path):
    text, error = GENERATED[name]()
    (tmp_path / "in").mkdir()
    (tmp_path / "in" / name).write_text(text)
    (tmp_path / "out").mkdir()
    out = run_bad(["run", name], tmp_path / "in", tmp_path / "out")
    where = ":" if error[0].isdigit() else ": "
    assert_clean_input_error(out, f"{name}{where}{error}", tmp_path / "out")


@pytest.mark.slow
def test_deep_nesting_in_a_domain_and_a_huge_plan_file(tmp_path):
    domain = (CORPUS.parent.parent / "domain" / "blockworld.pddl").read_text()
    deep = domain.replace(
        "(free ?x) (free ?z)", "(not " * DEPTH + "(free ?x)" + ")" * DEPTH + " (free ?z)"
    )
    (tmp_path / "deep-domain.pddl").write_text(deep)
    line = deep[: deep.index("(not ")].count("\n") + 1
    column = (
        deep.index("(not ")
        - deep.rindex("\n", 0, deep.index("(not "))
        + len("(not ") * (MAX_NESTING - 3)
    )
    (tmp_path / "out").mkdir()
    out = run_bad(
        ["run", str(CORPUS / "valid-towers.pddl"), "--domain", "deep-domain.pddl"],
        tmp_path,
        tmp_path / "out",
    )
    assert out.returncode == 3
    assert out.stderr.splitlines()[0] == (
        f"bwplan: error: deep-domain.pddl:{line}:{column}: "
        f"brackets nested more than {MAX_NESTING} deep"
    )
    (tmp_path / "huge.plan").write_text("(move b2 b1 p2)\n" * 700_000)
    out = run_bad(
        ["validate", str(CORPUS / "valid-towers.pddl"), "huge.plan"], tmp_path, tmp_path / "out"
    )
    assert out.returncode == 3
    assert out.stderr.splitlines() == [
        "bwplan: error: huge.plan: file is larger than 8 MB, "
        "the most bwplan reads (is it the right file?)"
    ]


ENDLESS = "/dev/zero"  # an endless file: each reader must stop at its cap, not read it all


@pytest.mark.slow
@pytest.mark.skipif(not Path(ENDLESS).exists(), reason="no /dev/zero")
@pytest.mark.parametrize(
    "args, error",
    [
        (["assign", "valid-towers.pddl", "--cell", ENDLESS], "cell file is larger than 1 MB"),
        (["report", ENDLESS], NOT_A_FILE),  # a device: refused before a byte is read
        (
            ["execute", "valid-towers.pddl", "--exit-when-done", "--cell", ENDLESS],
            "cell file is larger than 1 MB",
        ),
        (
            ["execute", "valid-towers.pddl", "--exit-when-done", "--log", ENDLESS, "--resume"],
            NOT_A_FILE,
        ),
        (
            ["execute", "valid-towers.pddl", "--exit-when-done", "--token-file", ENDLESS],
            "token file is larger than 64 KB",
        ),
    ],
    ids=["assign-cell", "report-log", "execute-cell", "execute-resume-log", "execute-token-file"],
)
def test_an_endless_cell_file_log_or_token_file_is_refused_by_its_size(args, error, tmp_path):
    out = run_bad(args, CORPUS, tmp_path)
    if error != NOT_A_FILE:
        error += ", the most bwplan reads (is it the right file?)"
    assert_clean_input_error(out, f"{ENDLESS}: {error}", tmp_path)
