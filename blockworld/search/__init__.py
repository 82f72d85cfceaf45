"""Search over the paper's S(x) states. The core imports neither networkx nor unified-planning."""
from .core import Limits, SearchObserver, SearchResult, best_first, breadth_first

__all__ = ["Limits", "SearchObserver", "SearchResult", "best_first", "breadth_first"]
