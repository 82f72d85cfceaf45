"""bwplan's bridge to unified-planning: the planner family `up`, members `up:ENGINE`.

Importing this package is cheap: unified-planning is imported only when the family is asked
for its members or one of them solves a problem.
"""
from .family import FAMILY, EngineError, UPFamily, UPPlanner

__all__ = ["FAMILY", "EngineError", "UPFamily", "UPPlanner"]
