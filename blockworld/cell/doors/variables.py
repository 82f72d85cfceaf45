"""The twin link's variable tree and methods: names, types and which ones a client may write.

One list for the OPC UA server (`cell.opcua`), the Visual Components export (`cell.export.vc`)
and docs/opcua.md, so the names a twin author pairs are the names the server serves. Flat scalar
variables (and a few Int32 arrays), because that is what twin tools pair with signals; the
methods are how a client acts, each naming the plan or the state it acts on (a Done made for
plan 1 must not finish plan 2's step of the same number). Each agent of the cell file has an
object `Agents/NAME` with its own variables and methods (`Refuse`, `Take`: they also name the
allocation they were made for). Light on purpose: no asyncua here, so the export needs no OPC
UA stack.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

NAMESPACE = "urn:bwplan:cell"
PATH = "/bwplan/"
ROOT = "Cell"  # under Objects
INT32, DOUBLE, STRING, BOOLEAN = "Int32", "Double", "String", "Boolean"


@dataclass(frozen=True)
class Variable:
    path: str  # relative to Objects/Cell, '/'-separated: "Step/Index"
    type: str  # INT32, DOUBLE, STRING or BOOLEAN
    array: bool = False  # a one-dimensional array of `type`
    writable: bool = False
    meaning: str = ""
    refused: str = ""  # a write is refused with this reason (it names too little)

    @property
    def node_id(self) -> str:
        """The string identifier of the node, in the namespace NAMESPACE."""
        return f"{ROOT}/{self.path}"


AGENTS = "Agents"  # the folder of the agents' objects, under Objects/Cell


def variables(blocks: Sequence[str], agents: Sequence[str]) -> tuple[Variable, ...]:
    """Every variable served for a problem with these block names and a cell of these agents
    (names, in the cell file's order), in browse order."""
    found = [
        Variable(
            "Status", STRING, meaning="running, replanning, paused, completed, failed or stopped"
        ),
        Variable("PlanVersion", INT32, meaning="1, then + 1 at each replan"),
        Variable("Seq", INT32, meaning="the number of the state's last event: Observe names it"),
        Variable("StepCount", INT32, meaning="steps of the current plan"),
        Variable("Makespan", DOUBLE, meaning="planned seconds of the current plan"),
        Variable("Elapsed", DOUBLE, meaning="seconds since the run started"),
        Variable(
            "AllocationVersion",
            INT32,
            meaning="1 when a plan version starts, + 1 at each refusal or take: Refuse and Take "
            "name it",
        ),
        Variable("State/B", INT32, True, meaning="the paper's B vector: what is on each block"),
        Variable("State/P", INT32, True, meaning="the paper's P vector: what is on each place"),
        Variable("Goal/B", INT32, True, meaning="goal B (-1 where the goal leaves it open)"),
        Variable("Goal/P", INT32, True, meaning="goal P (-1 where the goal leaves it open)"),
    ]
    for block in blocks:
        found.append(Variable(f"Blocks/{block}/Support", STRING, meaning=f"what {block} stands on"))
        found.append(Variable(f"Blocks/{block}/Colour", STRING, meaning=f"{block}'s colour"))
    found += [
        Variable(
            "Step/Index",
            INT32,
            meaning="the operator's current step (the first operator's in a team), 0 when none",
        ),
        Variable("Step/Agent", STRING, meaning="its operator: human in a cell of one"),
        Variable("Step/Block", STRING, meaning="the block to move"),
        Variable("Step/From", STRING, meaning="where it stands"),
        Variable("Step/To", STRING, meaning="where it goes"),
        Variable("Step/Text", STRING, meaning="the instruction, in the paper's words"),
        Variable("Step/Go", BOOLEAN, meaning="true while the cell waits for the operator"),
        Variable(
            "Robot/Index",
            INT32,
            meaning="the robot's current step (the first robot's in a team), 0 when none",
        ),
        Variable("Robot/Block", STRING),
        Variable("Robot/From", STRING),
        Variable("Robot/To", STRING),
        Variable("Robot/Go", BOOLEAN, meaning="true while a robot step is dispatched"),
        Variable("Robot/Busy", BOOLEAN, meaning="the robot is moving"),
        Variable("Robot/Vacuum", BOOLEAN, meaning="the suction cup holds the block"),
        Variable(
            "Ack/Done",
            INT32,
            writable=True,
            meaning="refused: call Done(Step, PlanVersion)",
            refused="Ack/Done names no plan version: call the method Done(Step, PlanVersion)",
        ),
        Variable(
            "Ack/Problem",
            INT32,
            writable=True,
            meaning="refused: call Problem(Step, PlanVersion)",
            refused="Ack/Problem names no plan version: call the method Problem(Step, PlanVersion)",
        ),
        Variable("Observed/B", INT32, True, True, meaning="the B vector the twin sees"),
        Variable("Observed/P", INT32, True, True, meaning="the P vector the twin sees"),
        Variable("Observed/Seq", INT32, writable=True, meaning="the Seq the twin saw them from"),
        Variable(
            "Observed/Commit",
            BOOLEAN,
            writable=True,
            meaning="write true: compare Observed/B, Observed/P with the cell and replan",
        ),
    ]
    for name in agents:
        at = f"{AGENTS}/{name}"
        found += [
            Variable(f"{at}/Role", STRING, meaning=f"what {name} is: human (an operator) or robot"),
            Variable(f"{at}/Step", INT32, meaning=f"{name}'s current step, 0 when none"),
            Variable(f"{at}/Text", STRING, meaning=f"the instruction of {name}'s current step"),
            Variable(f"{at}/Go", BOOLEAN, meaning=f"true while {name}'s step is under way"),
            Variable(f"{at}/Next", INT32, True, meaning=f"{name}'s next steps (up to 3), in order"),
        ]
    return tuple(found)


@dataclass(frozen=True)
class Argument:
    name: str
    type: str  # INT32, ...
    array: bool = False


@dataclass(frozen=True)
class Method:
    name: str  # under Objects/Cell ("Done"), or under an agent's object ("Refuse")
    arguments: tuple[Argument, ...]
    meaning: str
    agent: str = ""  # the agent whose object it is on; "" for Objects/Cell

    @property
    def object_id(self) -> str:
        """The string identifier of the object it is called on."""
        return f"{ROOT}/{AGENTS}/{self.agent}" if self.agent else ROOT

    @property
    def node_id(self) -> str:
        return f"{self.object_id}/{self.name}"


STEP, PLAN = Argument("Step", INT32), Argument("PlanVersion", INT32)
ALLOCATION = Argument("AllocationVersion", INT32)


def methods() -> tuple[Method, ...]:
    """The methods a client calls on Objects/Cell; each answers Good or a Bad code."""
    return (
        Method("Done", (STEP, PLAN), "the operator finished step Step of plan PlanVersion"),
        Method("Problem", (STEP, PLAN), "the operator cannot do step Step of plan PlanVersion"),
        Method(
            "Observe",
            (Argument("B", INT32, True), Argument("P", INT32, True), Argument("Seq", INT32)),
            "the cell looks like B, P, seen from the state at Seq (as POST /api/observed)",
        ),
    )


def agent_methods(agents: Sequence[str]) -> tuple[Method, ...]:
    """The methods on each agent's object (Objects/Cell/Agents/NAME), in the agents' order."""
    found: list[Method] = []
    for name in agents:
        found += [
            Method(
                "Refuse",
                (STEP, PLAN, ALLOCATION),
                f"{name} gives step Step up (as POST /api/steps/N/refuse with agent {name})",
                name,
            ),
            Method(
                "Take",
                (STEP, PLAN, ALLOCATION),
                f"{name} takes step Step from its agent (as POST /api/steps/N/take)",
                name,
            ),
        ]
    return tuple(found)
