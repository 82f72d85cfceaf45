"""Running a plan in the cell: the executive, its event log, and its two doors (HTTP, OPC UA).

May import the public layer (`api`, `results`) and the parts below it (task, registry, hrc,
search); nothing below imports `cell`, and `cli/` is the only caller above it. Starlette,
uvicorn and asyncua come with the `cell` extra.
"""
