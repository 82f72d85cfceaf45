"""The run: the executive (the one owner of the run's state), its event log (hash-chained,
audited, on disk before anyone hears of a change), the schedule it dispatches, observed states
checked, the snapshot the doors show, planning and re-planning, and the report of a log.

May import the public layer (`api`), the parts below it (task, registry, hrc, search) and
`cell.robots` (the driver contract); nothing of `cell.doors`, `cell.pages` or `cell.session`.
"""
