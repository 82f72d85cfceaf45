"""The doors: ways into the running executive, holding no state of the cell of their own. The
HTTP door (`http`: the JSON API, event streams, the two pages) with its one guard (`guard`:
Host, then token) and its one body check (`body`); the OPC UA door (`opcua`) with its variable
tree (`variables`); the observers' door (`watch`); and what a door is (`door`).

May import `cell.run` (the executive they open onto), `cell.pages`, `observe.feed`, the task
model, `hrc.cellfile`, `registry` and `errors`; Starlette, uvicorn and asyncua come with the
`cell` extra. Nothing in `cell.run` imports a door.
"""
