"""Plans chosen for the cell's time (`--objective makespan`): the search's optimum against an
exhaustive search over every plan up to the fewest moves + 2, its bounds never above the
optimum, its schedules replayed by the timeline, teams of any size, the API and the CLI."""

import dataclasses
import json

import pytest
from conftest import PROBLEMS, run_cli

import blockworld as bw
from blockworld.bench.generate import generate
from blockworld.cell.robots.base import RobotOptions
from blockworld.hrc.actions import base
from blockworld.hrc.bounds import MakespanBound
from blockworld.hrc.cellfile import CellFile, default_cell_file, parse_cell_file
from blockworld.hrc.crew import CANNOT, crew
from blockworld.hrc.objective import OBJECTIVE, choose
from blockworld.hrc.timed import search
from blockworld.search.exact import distances_to_goal
from blockworld.task.load import load_task
from blockworld.task.plan import validate_task

DEFAULT = default_cell_file()
# Durations that make parallel work pay off (with Table II's means the robot is faster at all).
SPLIT = parse_cell_file(
    "[human]\nplace = 4.0\nstack = 5.5\n[robot]\nplace = 3.0\nstack = 6.5\n", "split"
)
SHARE = dataclasses.replace(DEFAULT, min_operator_share=0.5)
SPLIT_SHARE = dataclasses.replace(SPLIT, min_operator_share=0.5)


def team(*spec: tuple[str, str]) -> CellFile:
    """A cell of any agents, each with the default cell's human or robot durations."""
    agents = {name: dataclasses.replace(DEFAULT.agents[like], name=name) for name, like in spec}
    return CellFile("<team>", agents)


TWO_AND_TWO = team(("human", "human"), ("robot", "robot"), ("human2", "human"), ("robot2", "robot"))
# three agents, none interchangeable: the operator, the robot and a slower second robot
SLOW_ROBOT = dataclasses.replace(
    DEFAULT.agents["robot"], name="robot2", durations={"place": 5.0, "stack": 4.5}
)
THREE = CellFile("<three>", {**DEFAULT.agents, "robot2": SLOW_ROBOT})
# who may do what: the robot cannot handle b1, the operator cannot reach p3
LIMITED = parse_cell_file(
    "[human]\nplace = 4.0\nstack = 5.5\ncannot_reach = ['p3']\n"
    "[robot]\nplace = 3.0\nstack = 6.5\ncannot_handle = ['b1']\n"
    "[constraints]\nmin_operator_share = 0.25\n",
    "limited",
)


def random_task(write, blocks, places, seed):
    return load_task(write(f"r{blocks}-{places}-{seed}.pddl", generate(blocks, places, seed)))


# ---------------------------------------------------------------- the exhaustive reference


def exhaustive(task, cell, extra=2):
    """The least makespan over every plan of at most (fewest moves + extra) moves and every
    assignment of its moves to the cell's agents, each move as early as its agent and the
    earlier moves that touch one of its locations allow (every schedule of a plan is as long
    as one of these: order its moves by start time). Only the S(x) model, the true distances
    and the cell's numbers: none of the search's code. Returns (makespan or None, the most
    moves allowed)."""
    world, initial, goal = task.vectors()
    distance = distances_to_goal(world, initial, goal)
    most = distance[initial] + extra
    names = list(cell.agents)
    agents = [cell.agents[name] for name in names]
    share = cell.min_operator_share
    best = [None]

    def walk(state, touched, free, operators, length):
        if best[0] is not None and max(free) >= best[0]:
            return
        done = goal.satisfied_by(world, state)
        if done and operators >= -(-round(share * length * 1000) // 1000):
            best[0] = max(free)
        if length == most:
            return
        for (x, y, z), child in world.successors(state):
            if distance.get(child, most) > most - length - 1:
                continue
            block, kind = world.blocks[x], "stack" if world.is_block(z) else "place"
            towers = {world.locations[base(world, state, loc)] for loc in (y, z)}
            for a, agent in enumerate(agents):
                if block in agent.cannot_handle or towers & agent.cannot_reach:
                    continue
                start = max(free[a], touched[x], touched[y], touched[z])
                end = start + round(agent.duration(kind, block, world.locations[z]) * 1000)
                after = list(touched)
                after[x] = after[y] = after[z] = end
                busy = list(free)
                busy[a] = end
                walk(child, after, busy, operators + (names[a] == "human"), length + 1)

    walk(initial, [0] * (world.n + world.m), [0] * len(names), 0, 0)
    return best[0], most


def root_bound(task, cell):
    world, initial, goal = task.vectors()
    team_ = crew(world, cell)
    return MakespanBound(world, goal, team_).at(initial, 0, [0] * team_.size, 0, 0)


def check_choice(task, cell, choice):
    """The chosen schedule replays: the timeline's checks, the validator, the share."""
    run = choice.run
    assert run.timeline.violations == ()
    assert run.assignment.policy == OBJECTIVE
    assert validate_task(task, run.assembly.plan).valid
    operators = sum(run.assembly.operator(run.assignment.agent(i)) for i in range(run.assembly.n))
    assert operators >= run.assembly.min_operator_actions
    assert choice.lower_bound <= run.timeline.makespan


# (blocks, places, seed, cell): in most of them the plan chosen for time ends sooner than the
# fewest-moves plan scheduled by `makespan`, some with one or two moves more
CASES = [
    (3, 3, 11, SHARE),
    (4, 3, 0, DEFAULT),
    (4, 4, 2, SPLIT),
    (4, 4, 6, SPLIT_SHARE),
    (4, 4, 8, SPLIT),
    (4, 4, 11, SPLIT),
    (3, 3, 2, TWO_AND_TWO),
    (3, 3, 5, THREE),
    (3, 4, 1, LIMITED),
    (3, 5, 2, TWO_AND_TWO),
]
SLOW_CASES = [
    (4, 3, 5, SHARE),
    (4, 4, 1, SPLIT),
    (4, 4, 3, SPLIT),
    (4, 4, 7, SPLIT_SHARE),
    (4, 4, 9, SPLIT_SHARE),
    (3, 3, 7, TWO_AND_TWO),
    (3, 3, 10, TWO_AND_TWO),
    (4, 3, 4, THREE),
    (4, 4, 5, LIMITED),
    (4, 4, 10, LIMITED),
    (4, 5, 0, TWO_AND_TWO),
]
ALL_CASES = CASES + [pytest.param(*case, marks=pytest.mark.slow) for case in SLOW_CASES]


def _confirm(write, blocks, places, seed, cell):
    task = random_task(write, blocks, places, seed)
    best, most = exhaustive(task, cell)
    choice = choose(task, cell, bw.solve(task).plan, None)
    check_choice(task, cell, choice)
    assert choice.proven
    mine = choice.run.timeline.makespan
    if choice.run.assembly.n <= most:
        assert mine == best  # no plan up to the fewest moves + 2 ends sooner, and it is one
    else:
        assert best is None or mine <= best  # a longer plan: no longer than those
    assert root_bound(task, cell) <= mine
    return choice


@pytest.mark.parametrize("blocks, places, seed, cell", ALL_CASES)
def test_the_optimum_is_confirmed_by_an_exhaustive_search(write, blocks, places, seed, cell):
    _confirm(write, blocks, places, seed, cell)


def test_time_optimal_beats_fewest_moves_with_more_moves(write):
    """4 blocks on 4 places, seed 3, operator and robot about as quick: two moves more than
    the fewest end 2 s sooner (the exhaustive search agrees)."""
    choice = _confirm(write, 4, 4, 3, SPLIT)
    fewest = choice.fewest
    assert choice.run.assembly.n == fewest.assembly.n + 2
    assert choice.run.timeline.makespan == 23500 < fewest.timeline.makespan == 25500


@pytest.mark.parametrize("blocks, places, seed, cell", ALL_CASES)
def test_a_stopped_search_keeps_a_valid_bound(write, blocks, places, seed, cell):
    """Stopped after a few nodes, the search's bound is still at most the optimum."""
    task = random_task(write, blocks, places, seed)
    world, initial, goal = task.vectors()
    best, _ = exhaustive(task, cell)
    outcome = search(world, initial, goal, crew(world, cell), max_nodes=20)
    assert outcome.lower_bound <= best
    if not outcome.proven:
        assert outcome.stopped == "node limit"
    if outcome.found is not None:
        assert outcome.found.makespan >= best


@pytest.mark.slow
def test_bounds_hold_on_every_state_of_small_problems(write):
    """The bound at time 0 of every configuration reachable in 3 moves, against the
    exhaustive optimum from it (with every agent free)."""
    task = random_task(write, 3, 3, 4)
    world, initial, goal = task.vectors()
    states = {initial}
    for _ in range(3):
        states |= {child for s in states for _, child in world.successors(s)}
    for cell in (DEFAULT, SPLIT_SHARE, TWO_AND_TWO):
        team_ = crew(world, cell)
        bound = MakespanBound(world, goal, team_)
        for state in sorted(states):
            moved = dataclasses.replace(task, initial=state)
            best, _ = exhaustive(moved, cell, extra=2)
            value = bound.at(state, 0, [0] * team_.size, 0, 0)
            assert value is not None and best is not None and value <= best


def test_the_incremental_deadlock_count_is_the_full_one(write):
    """A configuration reached by one move gets F from its parent's deadlock graph: every
    child of every state two moves from the start of an 8-block problem has the same
    part of the bound as when worked out on its own."""
    task = random_task(write, 8, 5, 5)
    world, initial, goal = task.vectors()
    team_ = crew(world, DEFAULT)
    states = {initial}
    for _ in range(2):
        states |= {child for s in states for _, child in world.successors(s)}
    fresh, handed = MakespanBound(world, goal, team_), MakespanBound(world, goal, team_)
    compared = deadlocked = 0
    for state in sorted(states):
        for move, child in world.successors(state):
            alone = fresh.configuration(child)
            assert handed.configuration(child, state, move) == alone
            handed._known.clear()  # the next parent works it out again
            if alone is not None and alone.moves:
                compared += 1
                deadlocked += alone.moves > fresh.analysis.count(child)  # F > 0
    assert compared > 1000 and deadlocked > 100


def test_on_three_places_one_move_runs_at_a_time(write):
    """Two moves at once touch four towers: on three places the bound counts every move
    still needed at least the quickest move's time, one after another, even for four
    agents (3 blocks, seed 2: 4 moves of at least 3 s), and is still at most the optimum."""
    task = random_task(write, 3, 3, 2)
    world, initial, goal = task.vectors()
    team_ = crew(world, TWO_AND_TWO)
    bound = MakespanBound(world, goal, team_)
    durations = [
        team_.duration(a, b, t)
        for a in range(team_.size)
        for b in range(world.n)
        for t in range(world.n + world.m)
    ]
    quickest = min(d for d in durations if d != CANNOT)
    needed = bound.configuration(initial).moves
    value = bound.at(initial, 0, [0] * team_.size, 0, 0)
    best, _ = exhaustive(task, TWO_AND_TWO)
    assert needed == 4 and quickest == 3000
    assert needed * quickest <= value <= best


def test_two_lanes_make_whole_moves(write):
    """Four agents on five places: at most two moves at once, so the moves run in two lanes
    and one lane makes two of the three moves still needed (3 blocks, seed 2): the bound is
    two whole moves, above the room's average (three moves' time over two), and it is the
    exhaustive optimum."""
    task = random_task(write, 3, 5, 2)
    world, initial, goal = task.vectors()
    team_ = crew(world, TWO_AND_TWO)
    known = MakespanBound(world, goal, team_).configuration(initial)
    best, _ = exhaustive(task, TWO_AND_TWO)
    assert known.moves == 3 and len(known.lanes) == 3
    assert -(-known.work // 2) < known.lanes[1] == root_bound(task, TWO_AND_TWO) == best == 6400


# ---------------------------------------------------------------- larger problems, teams


def test_the_experiment_with_an_operator_share(write):
    """Half the moves for the operator: 24.0 s, proven, with or without one agent per
    tower (two moves on one tower at once would share its top: the towers never clash)."""
    task = bw.load(PROBLEMS / "experiment.pddl")
    for exclusive in (True, False):
        cell = dataclasses.replace(SHARE, one_agent_per_tower=exclusive)
        choice = choose(task, cell, bw.solve(task).plan)
        check_choice(task, cell, choice)
        assert choice.proven and choice.run.timeline.makespan == choice.lower_bound == 24000


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_two_operators_and_two_robots(write, seed):
    """2 + 2 agents on 6 blocks: proven, replayed, never later than 1 + 1, and the makespan
    policy's schedule of the fewest-moves plan for the team is never sooner."""
    task = random_task(write, 6, 5, seed)
    plan = bw.solve(task).plan
    pair = choose(task, DEFAULT, plan, None)
    four = choose(task, TWO_AND_TWO, plan, None)
    check_choice(task, TWO_AND_TWO, four)
    assert four.proven and pair.proven
    assert four.run.timeline.makespan <= pair.run.timeline.makespan
    assert four.run.timeline.makespan <= four.fewest.timeline.makespan
    assert set(four.run.assignment.agents) <= set(TWO_AND_TWO.agents)


def test_constraints_of_a_cell_file_are_honoured():
    task = bw.load(PROBLEMS / "experiment.pddl")
    constrained = parse_cell_file(
        (PROBLEMS.parent / "cells" / "constrained.toml").read_text(), "constrained.toml"
    )
    choice = choose(task, constrained, bw.solve(task).plan)
    check_choice(task, constrained, choice)
    run = choice.run
    for i, action in enumerate(run.assembly.actions):
        agent = run.assignment.agent(i)
        assert not (agent == "robot" and action.block == "b8")  # the robot cannot handle b8
    assert choice.proven


def test_no_plan_honours_an_impossible_cell():
    task = bw.load(PROBLEMS / "experiment.pddl")
    cell = parse_cell_file(
        "[human]\nplace = 1\nstack = 1\ncannot_handle = ['b9']\n"
        "[robot]\nplace = 1\nstack = 1\ncannot_handle = ['b9']\n",
        "stuck",
    )
    with pytest.raises(bw.UsageError, match="no plan honours the cell"):
        choose(task, cell, bw.solve(task).plan)


# ---------------------------------------------------------------- the public API


def test_plan_for_makespan_in_the_api():
    task = bw.load(PROBLEMS / "larger.pddl")
    best = bw.plan_for_makespan(task)
    assert isinstance(best, bw.MakespanPlan)
    assert best.status == "solved" and best.proven_optimal
    assert best.makespan_seconds == best.lower_bound_seconds == 21.2
    assert best.fewest_moves.makespan_seconds == 21.2 and best.fewest_plan.cost == 8
    assert bw.validate(task, best.plan).valid
    payload = best.as_json()
    assert payload["objective"] == "makespan" and payload["proven_optimal"] is True
    assert payload["policy"] == OBJECTIVE and payload["length"] == 8
    assert payload["fewest_moves"]["length"] == 8
    assert [step["agent"] for step in payload["assignment"]].count("human") == 1
    assert "proven optimal" in str(best)


def test_the_report_puts_the_fewest_moves_beside_the_choice(write):
    """Moves and seconds side by side, in the text and in the JSON: the plan chosen for time
    has two moves more than the fewest and ends 2 s sooner."""
    task = random_task(write, 4, 4, 3)
    best = bw.plan_for_makespan(task, SPLIT, timeout=None)
    lines = str(best).splitlines()
    assert lines[-2].split() == ["fewest", "moves", "6", "25.5", "s", "(scheduled", "by",
                                 "makespan,", "optimal)"]  # fmt: skip
    assert lines[-1].split() == ["objective", "makespan", "8", "23.5", "s", "(2.0", "s",
                                 "sooner,", "+2", "moves)"]  # fmt: skip
    payload = best.as_json()
    assert payload["length"] == 8 and payload["makespan_seconds"] == 23.5
    assert payload["lower_bound_seconds"] == 23.5 and payload["proven_optimal"] is True
    assert len(payload["plan"]) == len(payload["assignment"]) == 8
    assert payload["schedule"] == "optimal"
    fewest = payload["fewest_moves"]
    assert fewest["length"] == len(fewest["plan"]) == 6 and fewest["makespan_seconds"] == 25.5


def test_plan_for_makespan_takes_a_team_and_reports_unsolvable(write):
    task = random_task(write, 4, 4, 2)
    best = bw.plan_for_makespan(task, THREE, timeout=None)
    assert best.proven_optimal and {s.agent for s in best.assignment.steps} <= set(THREE.agents)
    unsolvable = bw.plan_for_makespan(bw.load(PROBLEMS / "unsolvable.pddl"))
    assert unsolvable.status == "unsolvable" and unsolvable.plan is None


# ---------------------------------------------------------------- the command line


@pytest.mark.slow
def test_cli_run_with_the_makespan_objective(write):
    cell = write(
        "share.toml",
        (PROBLEMS.parent / "cells" / "default.toml")
        .read_text()
        .replace("min_operator_share = 0.0", "min_operator_share = 0.5"),
    )
    out = run_cli(
        "run",
        PROBLEMS / "experiment.pddl",
        "--objective",
        "makespan",
        "--cell",
        cell,
        "--json",
        timeout=120,
    )
    assert out.returncode == 0, out.stderr
    found = json.loads(out.stdout)
    assert found["status"] == "solved" and found["proven_optimal"] is True
    assert found["makespan_seconds"] == found["lower_bound_seconds"] == 24.0
    assert found["fewest_moves"]["length"] == 4 and found["initial"]["B"]
    out = run_cli("run", PROBLEMS / "experiment.pddl", "--objective", "makespan", timeout=120)
    assert out.returncode == 0 and "proven optimal" in out.stdout
    assert "fewest moves" in out.stdout and "objective makespan" in out.stdout


@pytest.mark.slow
def test_cli_timeout_gives_the_best_plan_so_far_and_its_bound(write):
    """20 blocks: a plan at once (A* with deadlocks expands 66 nodes), then the search runs
    into --timeout: the best plan so far, valid, with a bound below it."""
    problem = write("r20.pddl", generate(20, 5, 1001))
    out = run_cli(
        "run", problem, "--objective", "makespan", "--timeout", "3", "--json", timeout=120
    )
    assert out.returncode == 0, out.stderr
    found = json.loads(out.stdout)
    assert found["status"] == "solved" and found["proven_optimal"] is False
    assert found["reason"] == "time limit"
    assert 0 < found["lower_bound_seconds"] < found["makespan_seconds"]
    plan = write("plan", "".join(f"(move {' '.join(step)})\n" for step in found["plan"]))
    assert run_cli("validate", problem, plan).returncode == 0


@pytest.mark.slow
def test_cli_assign_with_the_objective_and_its_row(write):
    out = run_cli("assign", PROBLEMS / "larger.pddl", "--objective", "makespan", timeout=120)
    assert out.returncode == 0, out.stderr
    assert "plan chosen for the cell's time (8 moves)" in out.stdout
    out = run_cli("assign", PROBLEMS / "larger.pddl", "--json", timeout=120)
    rows = {row["policy"]: row for row in json.loads(out.stdout)["policies"]}
    assert rows[OBJECTIVE]["makespan_seconds"] == rows["makespan"]["makespan_seconds"] == 21.2
    assert rows[OBJECTIVE]["moves"] == 8 and rows[OBJECTIVE]["proven_optimal"] is True
    for args in (["--policy", "trial1"], ["--compare"]):
        out = run_cli("assign", PROBLEMS / "larger.pddl", "--objective", "makespan", *args)
        assert out.returncode == 2 and "Traceback" not in out.stderr
        assert "--objective makespan chooses the plan" in out.stderr
    out = run_cli("run", PROBLEMS / "larger.pddl", "--objective", "makespan", "--assign", "fastest")
    assert out.returncode == 2 and out.stderr.count("\n") == 1
    assert "cannot be combined with --assign" in out.stderr


# ---------------------------------------------------------------- the cell's executive


def _execute_in_process(tmp_path, task, cell, objective):
    """A simulated run of `task` by the executive (sim robot and operator), to its end."""
    import asyncio

    from blockworld.cell.run.executive import Executive, Settings
    from blockworld.cell.run.log import EventLog
    from blockworld.cell.run.planning import schedule_for
    from blockworld.registry.entries import ROBOTS

    settings = Settings("p.pddl", "-", operator="sim", speed=500.0, objective=objective)
    robot = ROBOTS.get("sim").create(RobotOptions(speed=500.0, drop_probability=0.0))
    log = tmp_path / f"{objective}.jsonl"
    executive = Executive(task, cell, settings, robot, EventLog(log))
    executive.begin(schedule_for(task, "astar", "deadlocks", "trial1", cell, 1, None, objective))

    async def run():
        status = await executive.run()
        await executive.close()
        return status

    return executive, asyncio.run(asyncio.wait_for(run(), 60)), log


def test_the_executive_runs_the_plan_chosen_for_time(write, tmp_path):
    """4 blocks on 4 places, seed 3: the plan chosen for time has two moves more than the
    fewest and ends 2 s sooner; the executive runs it, with its agents and start times, and
    a resumed log rebuilds the same schedule."""
    from blockworld.cell.run.log import read_events
    from blockworld.cell.run.schedule import rebuild_schedule

    task = random_task(write, 4, 4, 3)
    chosen = choose(task, SPLIT, bw.solve(task).plan, None).run
    executive, status, log = _execute_in_process(tmp_path, task, SPLIT, "makespan")
    assert status == "completed" and task.goal.satisfied_by(executive.world, executive.state)
    schedule = executive.schedule
    assert schedule.assignment.policy == OBJECTIVE and schedule.makespan == 23.5
    assert schedule.assembly.plan == chosen.assembly.plan
    assert [s.agent for s in schedule.steps] == [e.agent for e in chosen.timeline.entries]
    events = read_events(log)[0]
    started = events[0]
    assert started["objective"] == "makespan" and started["planned"] == 23.5
    done = [e for e in events if e["event"] == "done"]
    assert len(done) == chosen.assembly.n == 8
    again = rebuild_schedule(task, started["schedule"], SPLIT, 1)
    assert [(s.agent, s.planned_start) for s in again.steps] == [
        (s.agent, s.planned_start) for s in schedule.steps
    ]
    # the default objective runs the fewest-moves plan, assigned by the policy
    executive, status, log = _execute_in_process(tmp_path, task, SPLIT, "moves")
    assert status == "completed" and executive.schedule.assembly.n == 6
    assert read_events(log)[0][0]["objective"] == "moves"


def test_a_log_without_the_objective_is_still_read(tmp_path, write):
    """Logs written before the objective existed lack the field: they ran for the fewest
    moves, and the schema takes them; every other field of `started` is still required."""
    from blockworld.cell.run.audit import LogDamage, check_fields
    from blockworld.cell.run.log import read_events

    _, _, log = _execute_in_process(tmp_path, random_task(write, 4, 4, 3), SPLIT, "moves")
    started = read_events(log)[0][0]
    check_fields({k: v for k, v in started.items() if k != "objective"})
    with pytest.raises(LogDamage, match="'policy'"):
        check_fields({k: v for k, v in started.items() if k != "policy"})


@pytest.mark.slow
def test_cli_execute_with_the_makespan_objective(write, tmp_path):
    cell = write(
        "split.toml", "[human]\nplace = 4.0\nstack = 5.5\n[robot]\nplace = 3.0\nstack = 6.5\n"
    )
    problem = write("r4.pddl", generate(4, 4, 3))
    log = tmp_path / "run.jsonl"
    args = ["execute", problem, "--cell", cell, "--operator", "sim", "--speed", "200"]
    args += ["--exit-when-done", "--http", "127.0.0.1:0", "--log", log]
    out = run_cli(*args, "--objective", "makespan", cwd=tmp_path, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "chosen for the cell's time (objective makespan)" in out.stdout
    assert "planned makespan 23.5 s" in out.stdout and "completed" in out.stdout
    out = run_cli(
        *args[:-1], tmp_path / "other.jsonl", "--objective", "makespan", "--policy", "human"
    )
    assert out.returncode == 2 and out.stderr.count("\n") == 1
    assert (
        "cannot be combined with --policy" in out.stderr and not (tmp_path / "other.jsonl").exists()
    )


@pytest.mark.parametrize("command", ["run", "assign", "execute"])
def test_help_names_the_objective(command):
    from click.testing import CliRunner

    from blockworld.cli import main

    out = CliRunner().invoke(main, [command, "--help"], terminal_width=100)
    assert out.exit_code == 0 and "--objective [moves|makespan]" in out.output
