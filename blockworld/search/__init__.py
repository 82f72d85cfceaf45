"""Search over the paper's S(x) states: one best-first engine, IDA*, the compact store, and the
exhaustive goal-distance search.

May import world and errors only: no networkx, unified-planning, matplotlib, tree or cell.
"""

from .core import Guard, Limits, SearchObserver, SearchResult, best_first, breadth_first

__all__ = ["Guard", "Limits", "SearchObserver", "SearchResult", "best_first", "breadth_first"]
