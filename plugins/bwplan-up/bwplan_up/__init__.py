"""bwplan's bridge to unified-planning, both ways.

- The planner family `up`, members `up:ENGINE`: every installed unified-planning
  OneshotPlanner engine as a bwplan planner (`family`, `convert`).
- The unified-planning engine `bwplan` (`engine`, `shape`, `translate`): bwplan's optimal
  search for unified-planning problems in a blocks world, `OneshotPlanner(name="bwplan")`.

Importing this package is cheap: unified-planning (seconds to import) is imported only when
the family is asked for its members, one of them solves a problem, or the user imports it.
The engine is added to unified-planning's factory as soon as both are imported, in either
order: at once when unified-planning already is, else right after it is (unified-planning
1.3 has no entry points for engines, so a plugin must add itself).
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import importlib.util
import sys
from collections.abc import Sequence
from types import ModuleType

from .family import FAMILY, EngineError, UPFamily, UPPlanner

__all__ = ["FAMILY", "EngineError", "UPFamily", "UPPlanner", "register_engine"]

ENGINE_NAME = "bwplan"


def register_engine() -> None:
    """Add the engine `bwplan` to unified-planning's factory (once)."""
    from unified_planning.shortcuts import get_environment

    factory = get_environment().factory
    if ENGINE_NAME not in factory.engines:
        factory.add_engine(ENGINE_NAME, f"{__name__}.engine", "BwplanEngine")


class _RegisterAfterImport(importlib.abc.MetaPathFinder):
    """Finds nothing itself: when `unified_planning` is about to be imported, it wraps that
    module's loader so the engine is registered once the package has run."""

    def find_spec(
        self, name: str, path: Sequence[str] | None = None, target: ModuleType | None = None
    ) -> importlib.machinery.ModuleSpec | None:
        if name != "unified_planning":
            return None
        sys.meta_path.remove(self)
        spec = importlib.util.find_spec(name)  # by the other finders
        loader = None if spec is None else spec.loader
        if loader is None or not hasattr(loader, "exec_module"):
            return spec
        run = loader.exec_module

        def exec_module(module: ModuleType) -> None:
            run(module)
            register_engine()

        loader.exec_module = exec_module  # type: ignore[method-assign]
        return spec


if "unified_planning" in sys.modules:
    register_engine()
elif not any(isinstance(f, _RegisterAfterImport) for f in sys.meta_path):
    sys.meta_path.insert(0, _RegisterAfterImport())
