"""`bwplan export vc`: a script for Visual Components' Python Script behaviour (Python 2.7).

It holds what the paper's Fig. 5 types in by hand (the initial and goal B and P vectors, the
colours), the plan and the assignment as data, every step in execution order, and the OPC UA
variables and methods `bwplan execute --opcua` serves (`cell.variables`), so a twin's script
and its connectivity pairing use the same names. The text is plain data plus two small functions,
written to parse as Python 2.7 (VC's interpreter) and as Python 3.
"""

from __future__ import annotations

from collections.abc import Sequence

from ...hrc.actions import Assembly
from ..doors.variables import NAMESPACE, PATH, agent_methods, methods, variables
from ..run.schedule import Schedule
from ..run.state import vectors

_FUNCTIONS = '''

def apply_move(B, P, block, source, target):
    """The paper's vectors after MOVE(block, source, target): new lists, no checks."""
    B, P = list(B), list(P)
    number = BLOCKS.index(block) + 1
    for name, value in ((source, 0), (target, number)):
        if name in BLOCKS:
            B[BLOCKS.index(name)] = value
        else:
            P[PLACES.index(name)] = value
    return B, P


def states():
    """(step, B, P) after each step in execution order, starting with (0, INITIAL_B, INITIAL_P)."""
    B, P = INITIAL_B, INITIAL_P
    result = [(0, B, P)]
    for step in STEPS:
        B, P = apply_move(B, P, step["block"], step["from"], step["to"])
        result.append((step["index"], B, P))
    return result


def OnRun():
    for step in STEPS:
        print("%d. %s: %s" % (step["index"], step["agent"], step["text"]))
'''


def _py(value: object) -> str:
    """A Python literal that reads the same in 2.7 and 3 (ASCII strings, ints, floats, bools)."""
    return repr(value)


def _lines(name: str, values: Sequence[object], comment: str = "") -> list[str]:
    head = f"{name} = [" if not comment else f"# {comment}\n{name} = ["
    return [head] + [f"    {_py(v)}," for v in values] + ["]"]


def script(
    schedule: Schedule, source: str, endpoint: str = "opc.tcp://127.0.0.1:4840" + PATH
) -> str:
    work: Assembly = schedule.assembly
    task = work.task
    world, initial, goal = task.vectors()
    b, p = vectors(world, initial)
    gb, gp = goal.vectors(world)
    colours = {block: colour for block, colour in zip(world.blocks, world.colours, strict=False)}
    agents = tuple(work.cell.agents)
    tree = variables(world.blocks, agents)
    out = [
        "# -*- coding: utf-8 -*-",
        f"# bwplan export vc: {source}, policy {schedule.assignment.policy}.",
        "# For a Python Script behaviour in Visual Components (Python 2.7); data only, plus",
        "# apply_move() and states() to replay the plan. Pair the OPC_UA variables with the",
        "# components' properties and signals (Connectivity > OPC UA server > variable pairing);",
        "# call the methods (Done(Step, PlanVersion), ...) to act: each names the plan or state.",
        "",
        f"PROBLEM = {_py(task.problem.name)}",
        f"BLOCKS = {_py(list(world.blocks))}",
        f"PLACES = {_py(list(world.places))}",
        f"COLOURS = {_py(colours)}",
        "# The paper's vectors: B[i] is the block on block i+1, "
        "P[j] the block on place j+1 (0 = free).",
        f"INITIAL_B = {_py(b)}",
        f"INITIAL_P = {_py(p)}",
        "# -1: the goal leaves the entry open.",
        f"GOAL_B = {_py(gb)}",
        f"GOAL_P = {_py(gp)}",
    ]
    out += _lines(
        "PLAN", [list(s.args) for s in work.plan.steps], "MOVE(block, from, to), in plan order"
    )
    out += _lines(
        "ASSIGNMENT",
        [[a.notation, h] for a, h in zip(work.actions, schedule.assignment.human, strict=False)],
        "the paper's {(A_i, H_i)}: H true = the operator",
    )
    out += _lines(
        "STEPS",
        [
            {
                "index": s.index,
                "agent": s.agent,
                "block": s.action.block,
                "from": s.action.source,
                "to": s.action.target,
                "kind": s.action.kind,
                "text": s.text,
                "start": s.planned_start,
                "end": s.planned_end,
                "waits_for": list(s.waits_for),
            }
            for s in schedule.steps
        ],
        "execution order, planned start and end in seconds",
    )
    out += [
        f"MAKESPAN = {_py(schedule.makespan)}",
        "",
        "# bwplan execute ... --opcua HOST:PORT serves these under Objects/Cell.",
        "OPC_UA = {",
        f"    'endpoint': {_py(endpoint)},",
        f"    'namespace': {_py(NAMESPACE)},",
        "    'variables': [",
    ]
    for v in tree:
        if v.refused:  # served only to refuse an old twin's write with a reason
            continue
        out.append(
            f"        {{'path': {_py('Objects/' + v.node_id)}, "
            f"'node_id': {_py(f'nsu={NAMESPACE};s={v.node_id}')}, "
            f"'type': {_py(v.type + ('[]' if v.array else ''))}, 'writable': {v.writable!r}}},"
        )
    out += ["    ],", "    'methods': ["]
    for m in methods() + agent_methods(agents):
        arguments = [[a.name, a.type + ("[]" if a.array else "")] for a in m.arguments]
        out.append(
            f"        {{'path': {_py('Objects/' + m.node_id)}, "
            f"'node_id': {_py(f'nsu={NAMESPACE};s={m.node_id}')}, "
            f"'object': {_py(f'nsu={NAMESPACE};s={m.object_id}')}, "
            f"'arguments': {_py(arguments)}}},"
        )
    out += ["    ],", "}"]
    return "\n".join(out) + "\n" + _FUNCTIONS
