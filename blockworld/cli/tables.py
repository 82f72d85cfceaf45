"""The tables `bwplan planners` prints: planners, then heuristics, the defaults starred."""

from __future__ import annotations

from ..results import HeuristicInfo, PlannerInfo


def _yes(value: bool) -> str:
    return "yes" if value else "no"


def _label(listing: PlannerInfo | HeuristicInfo) -> str:
    """`deadlocks*` for the default; aliases are listed in the description column."""
    return listing.name + ("*" if listing.default else "")


def listing_tables(planners: list[PlannerInfo], heuristics: list[HeuristicInfo]) -> str:
    """Two tables; each planner's problem class, and each load error, on a line below it."""
    listings: list[PlannerInfo | HeuristicInfo] = [*planners, *heuristics]
    width = max(len(_label(listing)) for listing in listings)
    source = max([10, *(len(listing.distribution) for listing in listings)])  # FROM column
    lines = [
        f"planners:\n  {'NAME':<{width}}  OPTIMAL  COMPLETE  HEURISTIC  {'FROM':<{source}}"
        "  DESCRIPTION"
    ]
    for p in planners:
        if p.error:
            lines.append(
                f"  {p.name:<{width}}  {'-':<7}  {'-':<8}  {'-':<9}  {p.distribution:<{source}}"
                f"  failed to load: {p.error}"
            )
            continue
        if not p.declared:  # a family with no member installed: what to install
            lines.append(
                f"  {p.name:<{width}}  {'':<30}  {p.distribution:<{source}}  {p.description}"
            )
            continue
        lines.append(
            f"  {_label(p):<{width}}  {_yes(p.optimal):<7}  {_yes(p.complete):<8}"
            f"  {_yes(p.uses_heuristic):<9}  {p.distribution:<{source}}  {p.description}"
        )
        lines.append(f"  {'':<{width}}  takes: {p.problems}")
    lines.append(f"\nheuristics:\n  {'NAME':<{width}}  ADMISSIBLE  {'FROM':<{source}}  DESCRIPTION")
    for h in heuristics:
        if h.error:
            lines.append(
                f"  {h.name:<{width}}  {'-':<10}  {h.distribution:<{source}}"
                f"  failed to load: {h.error}"
            )
        else:
            alias = f" (alias: {', '.join(h.aliases)})" if h.aliases else ""
            lines.append(
                f"  {_label(h):<{width}}  {_yes(h.admissible):<10}"
                f"  {h.distribution:<{source}}  {h.description}{alias}"
            )
    lines.append("\n* the default (bwplan run with no --planner or --heuristic)")
    return "\n".join(lines)
