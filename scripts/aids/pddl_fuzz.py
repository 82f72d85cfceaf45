"""Hypothesis strategies for PDDL-ish text, and the one property every input must have:
it reads as a model or is refused with an InputError, never with any other exception.
Used by tests/test_properties.py and, with many more examples, by scripts/fuzz.py."""

from __future__ import annotations

from pathlib import Path

from hypothesis import strategies as st

from blockworld.errors import InputError
from blockworld.pddl.check import check_domain
from blockworld.pddl.model import Domain
from blockworld.pddl.syntax import parse_pddl, parse_plan
from blockworld.task.ground import builtin_domain, ground

ROOT = Path(__file__).resolve().parents[2]
VALID_FILES = {p.name: p.read_text() for p in sorted((ROOT / "problems").glob("*.pddl"))}
VALID_FILES["blockworld.pddl"] = (ROOT / "domain" / "blockworld.pddl").read_text()

VOCABULARY = [
    "(",
    ")",
    "(",
    ")",
    "define",
    "domain",
    "problem",
    ":domain",
    ":objects",
    ":init",
    ":goal",
    ":requirements",
    ":strips",
    ":typing",
    ":equality",
    ":negative-preconditions",
    ":adl",
    ":types",
    ":constants",
    ":predicates",
    ":action",
    ":parameters",
    ":precondition",
    ":effect",
    ":functions",
    ":metric",
    ":derived",
    "minimize",
    "increase",
    "total-cost",
    "and",
    "or",
    "not",
    "imply",
    "forall",
    "exists",
    "when",
    "either",
    "=",
    "-",
    "number",
    "blockworld",
    "object",
    "location",
    "block",
    "place",
    "colour",
    "above",
    "free",
    "has-colour",
    "move",
    "b1",
    "b2",
    "b3",
    "p1",
    "p2",
    "red",
    "?x",
    "?y",
    "?z",
    "0",
    "1",
    "2.5",
    "-3",
    "; comment\n",
    "\n",
    "\t",
    " ",
    "#",
    "\x00",
    "é",
    "\ufeff",
]

tokens = st.lists(st.sampled_from(VOCABULARY) | st.text(max_size=3), max_size=60).map(" ".join)


@st.composite
def mutated_files(draw) -> str:
    """A valid file of problems/ (or the domain) with a few random edits."""
    text = draw(st.sampled_from(sorted(VALID_FILES.values())))
    for _ in range(draw(st.integers(1, 4))):
        if not text:
            break
        start = draw(st.integers(0, len(text) - 1))
        end = draw(st.integers(start, min(len(text), start + 40)))
        edit = draw(st.sampled_from(["delete", "duplicate", "insert", "replace", "swap"]))
        if edit == "delete":
            text = text[:start] + text[end:]
        elif edit == "duplicate":
            text = text[:end] + text[start:end] + text[end:]
        elif edit == "insert":
            text = text[:start] + " " + draw(st.sampled_from(VOCABULARY)) + " " + text[start:]
        elif edit == "replace":
            text = text[:start] + draw(st.text(max_size=4)) + text[end:]
        else:  # two words change places
            words = text.split(" ")
            i, j = draw(st.integers(0, len(words) - 1)), draw(st.integers(0, len(words) - 1))
            words[i], words[j] = words[j], words[i]
            text = " ".join(words)
    return text


def read_clean(text: str) -> str:
    """Parse, check and ground `text` (a problem against the built-in domain, a domain on
    its own); also read it as a plan file. Returns what came of it; anything but an
    InputError propagates, which is the failure every caller looks for."""
    outcome = "plan file read"
    try:
        parse_plan(text, "fuzz.plan")
    except InputError:
        outcome = "plan file refused"
    try:
        model = parse_pddl(text, "fuzz.pddl")
        if isinstance(model, Domain):
            check_domain(model, warnings=[])
            return outcome + ", domain checked"
        ground(builtin_domain(), model, warnings=[])
        return outcome + ", problem grounded"
    except InputError as err:
        assert str(err) and "\n" not in str(err)
        return outcome + f", {type(err).__name__}"
