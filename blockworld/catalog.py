"""What is installed (`bwplan planners`): every planner and heuristic, what it declares, the
distribution it comes from, and the error of any that failed to load. A broken plugin gets
a row of its own; the others are listed as usual."""
from __future__ import annotations

from dataclasses import dataclass, field

from .registry.entries import DEFAULT_HEURISTIC, DEFAULT_PLANNER, HEURISTICS, PLANNERS, Entry, is_family


@dataclass
class Listing:
    name: str
    distribution: str
    description: str = ""
    properties: dict = field(default_factory=dict)
    error: str | None = None

    def as_json(self) -> dict:
        return {"name": self.name, "distribution": self.distribution,
                "description": self.description, **self.properties, "error": self.error}


def _planner(name: str, entry: Entry, planner) -> Listing:
    return Listing(name, entry.distribution, planner.description,
                   {"optimal": planner.optimal, "complete": planner.complete,
                    "uses_heuristic": planner.uses_heuristic, "problems": planner.problems,
                    "default": name == DEFAULT_PLANNER})


def _members(entry: Entry) -> list[Listing]:
    members = PLANNERS.members(entry)
    if not members and entry.error is None:
        hint = getattr(entry.loaded, "install_hint", "a planner family; no members installed")
        return [Listing(f"{entry.name}:*", entry.distribution, hint)]
    listings = []
    for member in members:
        name = f"{entry.name}:{member}"
        try:
            listings.append(_planner(name, entry, entry.loaded.resolve(member)))
        except Exception as err:  # one broken member does not hide the others
            listings.append(Listing(name, entry.distribution, error=f"{type(err).__name__}: {err}"))
    return listings


def planner_listings() -> list[Listing]:
    listings = []
    for entry in PLANNERS.load_all():
        family = entry.error is None and is_family(entry.loaded)
        if family:
            listings += _members(entry)  # may record the family's own error
        if entry.error is not None:
            listings.append(Listing(entry.name, entry.distribution, error=entry.error))
        elif not family:
            listings.append(_planner(entry.name, entry, entry.loaded))
    return listings


def heuristic_listings() -> list[Listing]:
    """One row per heuristic; entry points naming a heuristic under another name (`st` for
    `deadlocks`) are its aliases, shown on its row."""
    listings, by_name = [], {}
    loaded = HEURISTICS.load_all()
    canonical = {entry.loaded.name for entry in loaded if entry.error is None}
    for entry in sorted(loaded, key=lambda e: e.error is None and e.name != e.loaded.name):
        if entry.error is not None:
            listings.append(Listing(entry.name, entry.distribution, error=entry.error))
            continue
        info = entry.loaded
        if info.name in by_name and entry.name != info.name:
            by_name[info.name].properties["aliases"].append(entry.name)
            continue
        if entry.name != info.name and info.name in canonical:
            continue  # listed under its own name
        listing = Listing(info.name, entry.distribution, info.description,
                          {"admissible": info.admissible, "default": info.name == DEFAULT_HEURISTIC,
                           "aliases": [] if entry.name == info.name else [entry.name]})
        by_name[info.name] = listing
        listings.append(listing)
    return sorted(listings, key=lambda listing: listing.name)


def _yes(value: bool) -> str:
    return "yes" if value else "no"


def _label(listing: Listing) -> str:
    """`deadlocks*` for the default; aliases are listed in the description column."""
    return listing.name + ("*" if listing.properties.get("default") else "")


def format_listings(planners: list[Listing], heuristics: list[Listing]) -> str:
    """Two tables; each planner's problem class, and each load error, on a line below it."""
    width = max(len(_label(listing)) for listing in planners + heuristics)
    lines = [f"planners:\n  {'NAME':<{width}}  OPTIMAL  COMPLETE  HEURISTIC  {'FROM':<10}  DESCRIPTION"]
    for p in planners:
        if p.error:
            lines.append(f"  {p.name:<{width}}  {'-':<7}  {'-':<8}  {'-':<9}  {p.distribution:<10}"
                         f"  failed to load: {p.error}")
            continue
        props = p.properties
        if not props:
            lines.append(f"  {p.name:<{width}}  {'':<30}  {p.distribution:<10}  {p.description}")
            continue
        lines.append(f"  {_label(p):<{width}}  {_yes(props['optimal']):<7}  {_yes(props['complete']):<8}"
                     f"  {_yes(props['uses_heuristic']):<9}  {p.distribution:<10}  {p.description}")
        lines.append(f"  {'':<{width}}  takes: {props['problems']}")
    lines.append(f"\nheuristics:\n  {'NAME':<{width}}  ADMISSIBLE  {'FROM':<10}  DESCRIPTION")
    for h in heuristics:
        if h.error:
            lines.append(f"  {h.name:<{width}}  {'-':<10}  {h.distribution:<10}  failed to load: {h.error}")
        else:
            aliases = h.properties["aliases"]
            alias = f" (alias: {', '.join(aliases)})" if aliases else ""
            lines.append(f"  {_label(h):<{width}}  {_yes(h.properties['admissible']):<10}"
                         f"  {h.distribution:<10}  {h.description}{alias}")
    lines.append("\n* the default (bwplan run with no --planner or --heuristic)")
    return "\n".join(lines)
