"""The search in process: heuristics, large problems, the IPC instances, memory per state and
how far past a timeout a search stops (docs/performance.md#heuristics-and-search-in-process,
#memory, #limits)."""

from __future__ import annotations

import gc
import multiprocessing
import resource
import time
from collections.abc import Iterable
from concurrent.futures import ProcessPoolExecutor

from .core import (
    PROBLEMS,
    Figure,
    Result,
    Results,
    count,
    largest,
    markdown,
    median,
    number,
    random_task,
    say,
)


def heuristics(
    blocks: int = 9, places: int = 5, problems: int = 10, names: str = "deadlocks,in-position"
) -> Result:
    """A* with each heuristic on seeded random problems (seeds 0..problems-1): expansions
    and seconds of the search; the plan lengths must agree."""
    from blockworld.api import solve
    from blockworld.search import Limits

    found: dict[str, list[tuple[float, int]]] = {name: [] for name in names.split(",")}
    agree = 0
    for seed in range(problems):
        task = random_task(blocks, places, seed)
        lengths = set()
        for name, runs in found.items():
            start = time.perf_counter()
            r = solve(task, "astar", name, Limits(timeout=120))
            runs.append((time.perf_counter() - start, r.expanded))
            lengths.add(r.length)
        agree += len(lengths) == 1
        say(f"heuristics seed {seed}: " + ", ".join(f"{n} {v[-1][1]}" for n, v in found.items()))
    figures: dict[str, Figure] = {"same length": count(agree, problems)}
    for name, runs in found.items():
        figures[f"{name} expanded"] = median((e for _, e in runs), "")
        figures[f"{name} seconds"] = median(s for s, _ in runs)
    return Result(figures)


def search_large(
    blocks: str = "50,100,200", problems: int = 10, heuristic: str = "deadlocks"
) -> Result:
    """A* in process on random problems with one place per block (seeds 0..problems-1): the
    search's seconds and expansions, and how many plans have the initial state's bound as
    their length (h0 exact)."""
    from blockworld.api import solve
    from blockworld.registry.entries import HEURISTICS
    from blockworld.search import Limits

    figures: dict[str, Figure] = {}
    for n in map(int, blocks.split(",")):
        seconds, expanded, lengths, exact = [], [], [], 0
        for seed in range(problems):
            task = random_task(n, n, seed)
            h0 = HEURISTICS.get(heuristic).make(task.world, task.goal)(task.initial)
            start = time.perf_counter()
            r = solve(task, "astar", heuristic, Limits(timeout=120))
            seconds.append(time.perf_counter() - start)
            expanded.append(r.expanded)
            lengths.append(r.length)
            exact += r.length == h0
        figures[f"{n} blocks seconds"] = median(seconds)
        figures[f"{n} blocks expanded"] = median(expanded, "")
        figures[f"{n} blocks length"] = median(lengths, "")
        figures[f"{n} blocks length = h0"] = count(exact, problems)
        say(f"search-large: {n} blocks done")
    return Result(figures)


def ipc_search(heuristic: str = "deadlocks") -> Result:
    """A* in process on the 35 IPC-2000 instances, one place per block: parse, ground and
    search timed, the length against half OPTIMAL.md's. The first instance (4-0) carries
    the first call's set-up, so it has its own figure."""
    from blockworld.api import solve
    from blockworld.bench.ipc import convert_file, read_optimal
    from blockworld.pddl.check import check_domain
    from blockworld.pddl.syntax import parse_pddl
    from blockworld.search import Limits
    from blockworld.task.ground import builtin_domain, ground

    folder = PROBLEMS / "ipc2000-blocks"
    best = read_optimal(folder / "OPTIMAL.md")
    domain = builtin_domain()
    times, optimal, rows = [], 0, []
    for name in sorted(best, key=lambda k: tuple(map(int, k.split("-")))):
        text = convert_file(folder / f"probBLOCKS-{name}.pddl").text
        start = time.perf_counter()
        task = ground(domain, parse_pddl(text), check_domain(domain))
        r = solve(task, "astar", heuristic, Limits(timeout=10))
        times.append(time.perf_counter() - start)
        optimal += r.length == best[name] // 2
        rows.append(
            {
                "instance": name,
                "length": r.length,
                "optimum": best[name] // 2,
                "expanded": r.expanded,
                "seconds": times[-1],
            }
        )
    return Result(
        {
            "optimal": count(optimal, len(times)),
            "seconds": median(times[1:], "s"),
            "first instance seconds": Figure(times[0], 1, "s", "max"),
            "expanded": largest((row["expanded"] for row in rows), ""),
        },
        rows,
    )


MEMORY = "10x5:0:200000,12x6:0:150000"


def memory(problems: str = MEMORY, heuristic: str = "blind") -> Result:
    """Bytes per stored state: peak resident memory grown by one search over the distinct
    states it kept, for each BLOCKSxPLACES:SEED:MAX_EXPANSIONS, each in a fresh process
    (the peak is per process)."""
    figures: dict[str, Figure] = {}
    spawn = multiprocessing.get_context("spawn")
    for spec in problems.split(","):
        shape, seed, expansions = spec.split(":")
        blocks, places = map(int, shape.split("x"))
        with ProcessPoolExecutor(1, mp_context=spawn) as pool:
            stored, grown, seconds = pool.submit(
                _grown, blocks, places, int(seed), int(expansions), heuristic
            ).result()
        figures[f"{shape} stored states"] = Figure(stored, 1, "", "total")
        figures[f"{shape} bytes per state"] = Figure(grown / stored, 1, "B", "total")
        figures[f"{shape} seconds"] = Figure(seconds, 1, "s", "total")
        say(f"memory {shape}: {grown / stored:.0f} B per state, {stored:,} states")
    return Result(figures)


def _grown(
    blocks: int, places: int, seed: int, expansions: int, heuristic: str
) -> tuple[int, float, float]:
    from blockworld.planners.builtin import ASTAR
    from blockworld.registry.entries import HEURISTICS
    from blockworld.search import Limits
    from blockworld.search.core import _rss_mb

    task = random_task(blocks, places, seed)
    gc.collect()
    before = _rss_mb()
    start = time.perf_counter()
    result = ASTAR.solve(
        task,
        HEURISTICS.get(heuristic).make(task.world, task.goal),
        Limits(max_expansions=expansions),
    )
    seconds = time.perf_counter() - start
    grown = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 - before) * 2**20
    return result.stored, grown, seconds


def overshoot(timeout: float = 0.5, problems: str = "12x4,40x40,100x100") -> Result:
    """How far past --timeout each search runs: every registered planner (families left out:
    their engines keep their own clocks) with every heuristic it takes, on seeded random
    problems (seed 1) where one expansion of a large state calls the heuristic for
    thousands of children. The overshoot is the wall time of `solve` minus the timeout."""
    from blockworld.api import solve
    from blockworld.bench.generate import generate
    from blockworld.pddl.syntax import parse_pddl
    from blockworld.registry.entries import HEURISTICS, PLANNERS, is_family
    from blockworld.search import Limits
    from blockworld.task.ground import builtin_domain, ground

    names = [e.name for e in HEURISTICS.load_all() if e.loaded is not None]
    configurations = [
        (entry.name, heuristic)
        for entry in PLANNERS.load_all()
        if entry.loaded is not None and not is_family(entry.loaded)
        for heuristic in (names if entry.loaded.uses_heuristic else [None])
    ]
    overshoots, rows = [], []
    for shape in problems.split(","):
        blocks, places = map(int, shape.split("x"))
        task = ground(builtin_domain(), parse_pddl(generate(blocks, places, seed=1)))
        for planner, heuristic in configurations:
            start = time.perf_counter()
            result = solve(task, planner, heuristic or "paper", Limits(timeout=timeout))
            over = time.perf_counter() - start - timeout
            if result.status == "timeout":
                overshoots.append(over)
            rows.append(
                {
                    "problem": shape,
                    "planner": planner,
                    "heuristic": heuristic,
                    "status": result.status,
                    "overshoot": over,
                }
            )
        say(f"overshoot: {shape} done, {len(overshoots)} timed out so far")
    return Result({"overshoot": median(overshoots), "worst overshoot": largest(overshoots)}, rows)


# ------------------------------------------------------------------ tables
def memory_table(results: Results) -> str:
    p, rows = results.params("memory"), []
    for spec in p["problems"].split(","):
        shape, seed, expansions = spec.split(":")
        blocks, places = shape.split("x")
        f = results.of("memory", f"{shape} ")
        rows.append(
            [
                f"bytes per stored state, {p['heuristic']} A* on a random {blocks}-block / "
                f"{places}-place problem (seed {seed}, {int(expansions):,} expansions)",
                "`memory`",
                f"**{f.show('bytes per state')}** at {f.plain('stored states')} states, "
                "peak RSS growth / states",
            ]
        )
    return markdown(["what", "measurement", "result"], rows)


def in_process_table(results: Results) -> str:
    r = results
    adm, pa = r.of("admissible"), r.params("admissible")
    names = pa["heuristics"].split(",")
    violated = sum(adm(f"{n} h > h*")["value"] for n in names)
    size = f"{pa['blocks']}/{pa['places']}"
    means = ", ".join(f"`{n}` {adm(f'{n} h/h* at {size}')['value']:.2f}" for n in names)
    heur, ph = r.of("heuristics"), r.params("heuristics")
    expanded = ", ".join(
        f"median {heur.plain(f'{n} expanded')} expanded with `{n}`" for n in ph["names"].split(",")
    )
    ipc = r.of("ipc-search")
    first = r.params("search-large")["blocks"].split(",")[0]
    large = r.of("search-large", f"{first} blocks ")
    cons, pc = r.of("constructive"), r.params("constructive")
    held = (
        "h ≤ h* on every reachable state" if not violated else f"**h > h* on {violated:g} states**"
    )
    rows = [
        [
            "admissibility of " + _and(f"`{n}`" for n in names),
            "`admissible`",
            f"{held} of {adm('states')['runs']} random problems (2–{pa['blocks']} blocks, "
            f"1–{pa['places']} places, complete and partial goals); mean h/h* at "
            f"{pa['blocks']} blocks / {pa['places']} places: {means}",
        ],
        [
            f"{ph['problems']} random {ph['blocks']}-block / {ph['places']}-place problems",
            "`heuristics`",
            f"{expanded}; same length {heur.show('same length')}",
        ],
        [
            "the 35 IPC-2000 instances, one place per block, `astar/deadlocks`",
            "`ipc-search`",
            f"{ipc.show('optimal')} at half the OPTIMAL.md length, median "
            f"{number(ipc('seconds')['value'] * 1000, 'ms')}, max "
            f"{number(ipc('seconds')['high'] * 1000, 'ms')} but for the first "
            f"({number(ipc('first instance seconds')['value'] * 1000, 'ms', 0)} with first-call "
            "set-up)",
        ],
        [
            f"random {first}-block problems, one place per block",
            "`search-large`",
            f"length = h0 on {large.show('length = h0')} (median {large.plain('length')} moves, "
            f"{large.plain('expanded')} expanded) in {large.spread('seconds', 2)}",
        ],
        [
            "constructive moves with named places (evidence for the lazy search's move order)",
            "`constructive`",
            "on every reachable state that can reach the goal, over "
            f"{cons('constructive moves')['runs']} random problems (2–{pc['blocks']} blocks, "
            f"{_span(pc['places'])} places, seeds 0–{pc['seeds'] - 1}, complete and "
            f"partial goals), {cons.plain('not on an optimal plan')} of "
            f"{cons.plain('constructive moves')} constructive moves are not on an optimal plan",
        ],
    ]
    return markdown(["what", "measurement", "result"], rows)


def _and(items: Iterable[str]) -> str:
    found = list(items)
    return ", ".join(found[:-1]) + " and " + found[-1] if len(found) > 1 else "".join(found)


def _span(numbers: str) -> str:
    """ "2,3,4" as 2–4; others as they are."""
    found = [int(n) for n in numbers.split(",")]
    consecutive = len(found) > 2 and found == list(range(found[0], found[-1] + 1))
    return f"{found[0]}–{found[-1]}" if consecutive else ", ".join(map(str, found))
