"""Running a plan in the cell, by role: `run/` (the executive, its log, its schedule, the
snapshot, re-planning, the report), `doors/` (HTTP with its guard and body checks, OPC UA with
its variables, the observers' feed), `robots/` (the driver contract, sim, ur), `pages/` (the
operator screen and the digital twin), `export/` (URScript, Visual Components); `session`
wires them into a whole run, as `bwplan execute` does it.

May import the public layer (`api`, `results`) and the parts below it (task, registry, hrc,
search, observe); nothing below imports `cell`, and `cli/` is the only caller above it.
Inside, the roles lean one way: session -> doors -> run -> robots, pages -> robots; export ->
run, doors.variables. Starlette, uvicorn and asyncua come with the `cell` extra.
"""
