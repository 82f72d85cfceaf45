"""Cross-check with the field's tools: unified-planning reads the domain as bwplan does.
Fast Downward's plans are compared with bwplan's in test_planners.py, where it runs as the
planner up:fast-downward-opt over the problem files and the seeded random problems."""
import pytest

from conftest import DOMAIN

up = pytest.importorskip("unified_planning", reason="cross-check needs unified-planning")
from unified_planning.io import PDDLReader  # noqa: E402

pytestmark = pytest.mark.crosscheck


def test_domain_parses_with_unified_planning():
    problem = PDDLReader().parse_problem(str(DOMAIN))
    assert [a.name for a in problem.actions] == ["move"]
    assert {f.name for f in problem.fluents} == {"free", "above", "has-colour"}
