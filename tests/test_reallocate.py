"""hrc.reallocate against an independent check of the executive's waits and a replay through
the timeline, on the experiment and on random problems, for every policy."""

import itertools
import random

import pytest
from conftest import PROBLEMS, ROOT

from blockworld.api import solve
from blockworld.bench.generate import generate
from blockworld.errors import UsageError
from blockworld.hrc import reallocate as solver
from blockworld.hrc.actions import assembly
from blockworld.hrc.assign import Allocation
from blockworld.hrc.cellfile import parse_cell_file, read_cell_file
from blockworld.hrc.reallocate import NoAgent, Reallocation, reallocate
from blockworld.hrc.report import run_policy
from blockworld.hrc.timeline import execute
from blockworld.task.load import load_task

DEFAULT = read_cell_file(ROOT / "cells" / "default.toml")
TEAM = read_cell_file(ROOT / "cells" / "team.toml")
# Durations that make parallel work pay off (as in test_hrc_schedule)
SPLIT = parse_cell_file(
    "[human]\nplace = 4.0\nstack = 5.5\n[robot]\nplace = 3.0\nstack = 6.5\n", "split.toml"
)
RULES = ("trial1", "trial2", "human", "robot", "alternate")


def experiment():
    task = load_task(PROBLEMS / "experiment.pddl")
    return task, solve(task, "astar", "paper").plan


def random_task(write, blocks, places, seed):
    task = load_task(write(f"r{blocks}-{places}-{seed}.pddl", generate(blocks, places, seed)))
    return task, solve(task, "astar", "paper").plan


class Running:
    """A policy's schedule stopped at the start of the step `fraction` of the way in: the
    steps started before then are fixed (done or under way)."""

    def __init__(self, task, plan, policy, cell, fraction=0.25, run=None):
        run = run or run_policy(task, plan, policy, cell)
        self.run = run
        self.work, self.allocation = run.assembly, run.assignment
        entries = run.timeline.entries
        self.order = [e.index for e in entries]  # the executive's step order
        self.planned = [(0, 0)] * len(entries)
        for e in entries:
            self.planned[e.index] = (e.start, e.end)
        at = entries[min(len(entries) - 1, int(len(entries) * fraction))]
        self.now = at.start
        self.fixed = frozenset(e.index for e in entries if e.start < self.now)
        self.next = at.index  # a step not started yet

    def agent(self, i):
        return self.allocation.agent(i)

    def refuse(self, i=None, forbid=frozenset(), pin=None):
        i = self.next if i is None else i
        forbid = frozenset(forbid) | {(i, self.agent(i))}
        return reallocate(
            self.work,
            self.allocation,
            self.planned,
            self.fixed,
            forbid,
            pin or {},
            self.now,
            order=self.order,
        )


def earliest(work, order, agents, planned, fixed, now, sequential):
    """Every free step as early as the executive would start it: after `now`, its agent's
    earlier steps in `order`, its agent's fixed steps and the steps it waits for."""
    times = list(planned)
    free_at = {}
    for i in fixed:
        free_at[agents[i]] = max(free_at.get(agents[i], 0), planned[i][1])
    for k, i in enumerate(order):
        if i in fixed:
            continue
        if sequential:
            before = order[k - 1 : k]
        else:
            before = [j for j in order[:k] if set(work.actions[i].move) & set(work.actions[j].move)]
        start = max([now, free_at.get(agents[i], 0), *(times[j][1] for j in before)])
        times[i] = (start, start + work.durations[i][agents[i]])
        free_at[agents[i]] = times[i][1]
    return times


def makespan(times):
    return max(end for _, end in times)


def check(case, result, forbid=(), pin=None):
    """What the executive relies on, checked independently of the solver."""
    work, n = case.work, case.work.n
    assert isinstance(result, Reallocation)
    new = result.allocation
    agents = [new.agent(i) for i in range(n)]
    times = list(result.planned)
    sequential = case.allocation.starts is None
    assert new.policy == case.allocation.policy and new.status == "reallocated"
    assert (new.starts is None) == sequential
    if not sequential:
        assert list(new.starts) == [s for s, _ in times]
    for i in case.fixed:  # done or under way: untouched
        assert agents[i] == case.agent(i) and times[i] == case.planned[i]
    for i in set(range(n)) - case.fixed:
        assert times[i][0] >= case.now
        assert times[i][1] - times[i][0] == work.durations[i][agents[i]]
        assert work.refusal(i, agents[i]) is None
    for i, agent in forbid:
        assert agents[i] != agent
    for i, agent in (pin or {}).items():
        assert agents[i] == agent
    # the executive's waits and each agent's order, in its step order
    for k, i in enumerate(case.order):
        for j in case.order[:k]:
            touch = set(work.actions[i].move) & set(work.actions[j].move)
            waits = case.order[k - 1] == j if sequential else bool(touch)
            mine = agents[i] == agents[j] and i not in case.fixed
            if waits or mine:
                assert times[i][0] >= times[j][1], (i, j)
    # every step at its time: a valid plan, physical states, the cell's constraints, nobody
    # doing two things at once, no two overlapping steps sharing an S(x) entry
    timed = Allocation(new.policy, new.human, tuple(s for s, _ in times), "", new.agents)
    execute(work, timed).check()
    # and what the executive replays to check the new schedule
    execute(work, new).check()
    assert times == earliest(
        work, case.order, agents, case.planned, case.fixed, case.now, sequential
    )


def kept_baseline(case):
    """The least makespan keeping every free step's agent but the refused one's, which goes to
    any agent that may do it."""
    i, work, n = case.next, case.work, case.work.n
    best = None
    for agent in work.cell.agents:
        if agent == case.agent(i) or work.refusal(i, agent):
            continue
        agents = [case.agent(j) for j in range(n)]
        agents[i] = agent
        times = earliest(
            work,
            case.order,
            agents,
            case.planned,
            case.fixed,
            case.now,
            case.allocation.starts is None,
        )
        best = makespan(times) if best is None else min(best, makespan(times))
    return best


def problems(write):
    task, plan = experiment()
    yield task, plan
    for seed in range(8):
        yield random_task(write, 4 + seed % 2, 3, 500 + seed)


@pytest.mark.parametrize("cell", [DEFAULT, TEAM, SPLIT], ids=["default", "team", "split"])
def test_every_policy_reallocates_to_a_schedule_the_executive_can_run(write, cell):
    for task, plan in problems(write):
        for policy in ("fastest", "makespan", *RULES):
            if policy.startswith("trial") and cell is TEAM:
                continue  # the trials are defined for one operator and one robot
            run = None
            for fraction in (0.0, 0.25, 0.6):
                case = Running(task, plan, policy, cell, fraction, run)
                run = case.run
                forbid = {(case.next, case.agent(case.next))}
                check(case, case.refuse(), forbid)


@pytest.mark.parametrize("cell", [DEFAULT, TEAM, SPLIT], ids=["default", "team", "split"])
def test_makespan_is_never_worse_than_moving_only_the_refused_step(write, cell):
    for task, plan in problems(write):
        run = None
        for fraction in (0.0, 0.25, 0.5):
            case = Running(task, plan, "makespan", cell, fraction, run)
            run = case.run
            result = case.refuse()
            assert makespan(result.planned) <= kept_baseline(case)


def list_schedules(case, forbid):
    """The solver's two answers before CP-SAT: kept agents, and greedy list scheduling."""
    problem = solver._problem(
        case.work, case.allocation, case.planned, case.fixed, forbid, {}, case.now, case.order
    )
    return problem, [
        makespan(problem.times(a)) for a in (solver._keep(problem), solver._greedy(problem))
    ]


def least_makespan(problem):
    """Brute force: the least makespan over every allowed agent for every free step."""
    best = None
    for combination in itertools.product(*(problem.choices[i] for i in problem.free)):
        agents = list(problem.kept)
        for i, agent in zip(problem.free, combination, strict=True):
            agents[i] = agent
        times = makespan(problem.times(agents))
        best = times if best is None else min(best, times)
    return best


def random_cell(rng, blocks):
    """Three agents of random speeds, each maybe unable to handle a block."""
    text = ""
    for name, kind, base in (
        ("anna", "human", ""),
        ("left", "robot", "[0.0, -0.4, 0.0, 0.0]"),
        ("right", "robot", "[0.0, 0.4, 0.0, 3.1]"),
    ):
        text += f'[agents.{name}]\nkind = "{kind}"\n'
        if base:
            text += f'driver = "sim"\nbase = {base}\n'
        text += (
            f"place = {rng.choice((2, 3, 4, 5, 6))}.0\nstack = {rng.choice((2, 3, 4, 5, 6))}.0\n"
        )
        if rng.random() < 0.5:
            text += f'cannot_handle = ["b{rng.randrange(1, blocks + 1)}"]\n'
    return parse_cell_file(text, "random.toml")


def test_makespan_finds_the_least_makespan_on_small_problems(write):
    rng = random.Random(7)
    tried = 0
    while tried < 12:
        blocks = rng.choice((4, 5))
        cell = random_cell(rng, blocks)
        task, plan = random_task(write, blocks, rng.choice((4, 5)), rng.randrange(1000))
        try:
            case = Running(task, plan, "makespan", cell, rng.choice((0.0, 0.3)))
            forbid = frozenset({(case.next, case.agent(case.next))})
            problem, listed = list_schedules(case, forbid)
        except UsageError:  # nobody may do some step, or nobody else the refused one
            continue
        if len(problem.free) > 8:
            continue
        tried += 1
        result = case.refuse()
        check(case, result, forbid)
        assert makespan(result.planned) == least_makespan(problem) <= min(listed)


SHARED = """
[agents.anna]
kind = "human"
place = 3.0
stack = 2.0
cannot_handle = ["b3"]
[agents.left]
kind = "robot"
driver = "sim"
base = [0.0, -0.4, 0.0, 0.0]
place = 6.0
stack = 4.0
cannot_handle = ["b2"]
[agents.right]
kind = "robot"
driver = "sim"
base = [0.0, 0.4, 0.0, 3.1]
place = 3.0
stack = 4.0
cannot_handle = ["b1"]
"""


def test_cp_sat_beats_both_list_schedules_when_they_miss(write):
    task, plan = random_task(write, 4, 4, 519)
    case = Running(task, plan, "makespan", parse_cell_file(SHARED, "shared.toml"), 0.3)
    forbid = frozenset({(case.next, case.agent(case.next))})
    problem, listed = list_schedules(case, forbid)
    result = case.refuse(forbid=forbid)
    check(case, result, forbid)
    assert makespan(result.planned) == least_makespan(problem) < min(listed)


def test_rule_policies_move_only_the_refused_step(write):
    for task, plan in problems(write):
        for policy in RULES:
            case = Running(task, plan, policy, DEFAULT, 0.25)
            new = case.refuse().allocation
            changed = [i for i in range(case.work.n) if new.agent(i) != case.agent(i)]
            assert changed == [case.next]


def test_fastest_gives_each_free_step_to_its_quickest_agent(write):
    for task, plan in problems(write):
        case = Running(task, plan, "fastest", TEAM, 0.25)
        new = case.refuse().allocation
        durations = case.work.durations
        for i in set(range(case.work.n)) - case.fixed:
            allowed = [a for a in TEAM.agents if not (i == case.next and a == case.agent(i))]
            assert durations[i][new.agent(i)] == min(durations[i][a] for a in allowed)


def test_a_taken_step_goes_to_its_taker_and_a_refused_one_never_back(write):
    task, plan = experiment()
    case = Running(task, plan, "makespan", TEAM, 0.25)
    free = [i for i in case.order if i not in case.fixed]
    for i in free:
        for taker in TEAM.agents:
            if taker != case.agent(i) and case.work.refusal(i, taker) is None:
                result = reallocate(
                    case.work,
                    case.allocation,
                    case.planned,
                    case.fixed,
                    frozenset(),
                    {i: taker},
                    case.now,
                    order=case.order,
                )
                check(case, result, pin={i: taker})
    # two agents gave the step up: it goes to neither
    i = free[0]
    others = [a for a in TEAM.agents if a != case.agent(i)]
    forbid = {(i, case.agent(i)), (i, others[0])}
    check(case, case.refuse(i, forbid), forbid)


def test_successive_reallocations_keep_the_executive_order(write):
    """After a re-allocation the planned times need not follow the step order; the next one
    works in the order it is given."""
    task, plan = random_task(write, 5, 3, 501)
    case = Running(task, plan, "makespan", TEAM, 0.0)
    forbid = set()
    for _ in range(4):
        free = [i for i in case.order if i not in case.fixed]
        i = free[len(free) // 2]
        forbid.add((i, case.agent(i)))
        result = reallocate(
            case.work,
            case.allocation,
            case.planned,
            case.fixed,
            frozenset(forbid),
            {},
            case.now,
            order=case.order,
        )
        check(case, result, forbid)
        case.allocation, case.planned = result.allocation, list(result.planned)
        case.fixed = case.fixed | {free[0]}  # one more step under way
        case.now = case.planned[free[0]][0]


def test_the_same_question_gets_the_same_answer(write):
    task, plan = random_task(write, 5, 3, 503)
    case = Running(task, plan, "makespan", TEAM, 0.25)
    assert case.refuse() == case.refuse()


NOBODY = """
[agents.anna]
kind = "human"
place = 10.5
stack = 16.3

[agents.ben]
kind = "human"
place = 12.0
stack = 18.0
cannot_handle = ["b9"]

[agents.left]
kind = "robot"
driver = "sim"
base = [0.0, -0.40, 0.0, 0.0]
place = 3.2
stack = 3.0
cannot_reach = ["p4"]

[agents.right]
kind = "robot"
driver = "sim"
base = [0.0, 0.40, 0.0, 3.1416]
place = 4.0
stack = 3.8
"""


def test_no_agent_left_says_why_for_each_and_changes_nothing():
    task, plan = experiment()
    work = assembly(task, plan, parse_cell_file(NOBODY, "nobody.toml"))
    i = next(k for k, a in enumerate(work.actions) if a.block == "b9")
    agents = tuple("anna" if k == i else work.allowed(k)[0] for k in range(work.n))
    allocation = Allocation.of("alternate", work, agents, None)
    planned, t = [], 0
    for k in range(work.n):
        planned.append((t, t + work.durations[k][agents[k]]))
        t = planned[-1][1]
    forbid = frozenset({(i, "anna"), (i, "right")})
    with pytest.raises(NoAgent) as err:
        reallocate(work, allocation, planned, frozenset(), forbid, {}, 0)
    assert str(err.value) == (
        "no other agent may move b9: Ben cannot handle b9; Left cannot reach p4; Right gave it up"
    )
    with pytest.raises(NoAgent, match="^Ben may not move b9: Ben cannot handle b9$"):
        reallocate(work, allocation, planned, frozenset(), frozenset(), {i: "ben"}, 0)
    # right may still: it gets the step
    result = reallocate(work, allocation, planned, frozenset(), frozenset({(i, "anna")}), {}, 0)
    assert result.allocation.agent(i) == "right"


def test_one_agent_alone_has_nobody_to_give_a_step_to(write):
    task, plan = experiment()
    alone = parse_cell_file('[agents.anna]\nkind = "human"\nplace = 10.5\nstack = 16.3\n', "a.toml")
    case = Running(task, plan, "human", alone)
    with pytest.raises(NoAgent, match="^no other agent may move b.: the cell has no other agent$"):
        case.refuse()


def test_inputs_that_do_not_fit_the_plan_are_refused(write):
    task, plan = experiment()
    case = Running(task, plan, "makespan", DEFAULT)
    args = (case.work, case.allocation, case.planned, case.fixed, frozenset(), {}, case.now)
    with pytest.raises(ValueError, match="planned has 3 steps, the plan 4"):
        reallocate(*args[:2], case.planned[:3], *args[3:])
    with pytest.raises(ValueError, match="not a permutation"):
        reallocate(*args, order=[0, 0, 1, 2])
    with pytest.raises(ValueError, match="agents \\['nobody'\\]"):
        reallocate(*args[:5], {0: "nobody"}, case.now)
