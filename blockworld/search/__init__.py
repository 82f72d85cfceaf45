"""Search over the paper's S(x) states: one best-first engine, IDA*, the compact store, the
exhaustive goal-distance search, and the status a search ends with.

May import world and errors only: no networkx, unified-planning, matplotlib, tree or cell.
"""

from .core import Guard, Limits, SearchObserver, SearchResult, best_first, breadth_first
from .status import Status

__all__ = [
    "Guard",
    "Limits",
    "SearchObserver",
    "SearchResult",
    "Status",
    "best_first",
    "breadth_first",
]
