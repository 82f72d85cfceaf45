"""bwplan as a library: optimal blocks-world plans for human-robot collaborative assembly.

```python
import blockworld as bw

task = bw.load("problems/paper-example.pddl")
result = bw.solve(task)                        # A*, the planner's default heuristic
print(result.status, result.length)            # solved 2
print(bw.validate(task, result.plan).message)  # plan valid: 2 steps reach the goal
```

The names listed in `__all__` are the promise: their signatures and documented attributes
change only with notice. So are those of `blockworld.plugin.__all__`, the contract that
planner, heuristic, assigner, robot and observer plugins implement. Everything else below
`blockworld` (its modules and packages) is free to change. Errors are the exception classes
exported here, all subclasses of `BwplanError`.

Importing `blockworld` is cheap: each public name is imported on first use (PEP 562), so
`bwplan run` starts as fast as before. No module of the package shares a name with a public
function, so importing one never hides a function.
"""

TYPE_CHECKING = False  # typing.TYPE_CHECKING without importing typing (type checkers read it)
if TYPE_CHECKING:
    from .api import (
        assign,
        compare,
        list_heuristics,
        list_planners,
        load,
        plan_for_makespan,
        solve,
        validate,
    )
    from .errors import (
        BwplanError,
        InputError,
        MissingExtra,
        OutputError,
        ParseError,
        SemanticError,
        StateError,
        UsageError,
    )
    from .registry.entries import PluginLoadError
    from .results import (
        AssignedStep,
        Assignment,
        Comparison,
        ComparisonRow,
        HeuristicInfo,
        MakespanPlan,
        PlannerInfo,
        Result,
        Status,
    )
    from .search import Limits
    from .task.ground import Task
    from .task.plan import Plan, Validation

# public name -> the module that defines it (imported on first use)
_HOMES = {
    **dict.fromkeys(
        (
            "load",
            "solve",
            "validate",
            "compare",
            "assign",
            "plan_for_makespan",
            "list_planners",
            "list_heuristics",
        ),
        "api",
    ),
    **dict.fromkeys(
        (
            "Result",
            "Status",
            "Comparison",
            "ComparisonRow",
            "Assignment",
            "AssignedStep",
            "MakespanPlan",
            "PlannerInfo",
            "HeuristicInfo",
        ),
        "results",
    ),
    "Limits": "search",
    "Task": "task.ground",
    "Plan": "task.plan",
    "Validation": "task.plan",
    **dict.fromkeys(
        (
            "BwplanError",
            "UsageError",
            "MissingExtra",
            "OutputError",
            "InputError",
            "ParseError",
            "SemanticError",
            "StateError",
        ),
        "errors",
    ),
    "PluginLoadError": "registry.entries",
}

__all__ = [
    "load",
    "solve",
    "validate",
    "compare",
    "assign",
    "plan_for_makespan",
    "list_planners",
    "list_heuristics",
    "Task",
    "Limits",
    "Result",
    "Status",
    "Plan",
    "Validation",
    "Comparison",
    "ComparisonRow",
    "Assignment",
    "AssignedStep",
    "MakespanPlan",
    "PlannerInfo",
    "HeuristicInfo",
    "BwplanError",
    "UsageError",
    "MissingExtra",
    "PluginLoadError",
    "OutputError",
    "InputError",
    "ParseError",
    "SemanticError",
    "StateError",
]


def _imported(namespace: dict[str, object], homes: dict[str, str], name: str) -> object:
    """PEP 562, for the package and for `blockworld.plugin`: `name` imported on first use from
    the module `homes` names (below the package), and kept in `namespace`."""
    home = homes.get(name)
    if home is None:
        raise AttributeError(f"module {namespace['__name__']!r} has no attribute {name!r}")
    from importlib import import_module  # here, on first use: the package imports nothing

    value = getattr(import_module(f"{__name__}.{home}"), name)
    namespace[name] = value
    return value


def __getattr__(name: str) -> object:
    return _imported(globals(), _HOMES, name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
