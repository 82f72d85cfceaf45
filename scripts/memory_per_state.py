"""Bytes per stored state: resident memory grown by one search / distinct states it kept.

Usage: python scripts/memory_per_state.py BLOCKS PLACES SEED MAX_EXPANSIONS [HEURISTIC]"""

import gc
import resource
import sys
import time

from blockworld.bench.generate import generate
from blockworld.pddl.check import check_domain
from blockworld.pddl.syntax import parse_pddl
from blockworld.planners.builtin import ASTAR
from blockworld.registry.entries import HEURISTICS
from blockworld.search import Limits
from blockworld.search.core import _rss_mb
from blockworld.task.ground import builtin_domain, ground

blocks, places, seed, expansions = (int(a) for a in sys.argv[1:5])
heuristic = sys.argv[5] if len(sys.argv) > 5 else "blind"
domain = builtin_domain()
task = ground(domain, parse_pddl(generate(blocks, places, seed)), check_domain(domain))
gc.collect()
before = _rss_mb()
start = time.perf_counter()
result = ASTAR.solve(
    task, HEURISTICS.get(heuristic).make(task.world, task.goal), Limits(max_expansions=expansions)
)
seconds = time.perf_counter() - start
grown = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 - before) * 2**20  # peak
print(
    f"{blocks} blocks, {places} places, {heuristic}: {result.status}, "
    f"expanded {result.expanded:,}, "
    f"generated {result.generated:,}, stored {result.stored:,}, {seconds:.1f} s, "
    f"peak RSS grown {grown / 2**20:.0f} MB = {grown / result.stored:.0f} bytes per stored state"
)
