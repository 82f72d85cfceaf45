"""Extensions found through Python entry points: planners, heuristics, assigners, robots.

May import `errors` and `storage/`. `entries` scans the groups (the scan is cached in the
private cache folder) and loads an entry on first use; a plugin that fails to load is
reported, not swallowed.
"""
