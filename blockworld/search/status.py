"""How a search ends: the one status type, which every planner's result and `bw.Result` carry.

It sits here, beneath the search core, so that `search/` names it without importing the public
layer; `blockworld.results` and `blockworld.plugin` re-export it (`bw.Status`).
"""

from __future__ import annotations

from typing import Literal

Status = Literal["solved", "unsolvable", "timeout", "limit"]
"""How a search ended: a plan found, the problem proven unsolvable, or a limit reached
(`timeout`: `Limits.timeout`; `limit`: any other limit, or a planner's own)."""
