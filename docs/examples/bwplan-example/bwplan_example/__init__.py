"""An example bwplan plugin distribution: one planner, one heuristic and one assigner.

Each module defines one plugin and the object its entry point names (see pyproject.toml):
`hill.EHC`, `misplaced.MISPLACED`, `balanced.BALANCED`. It imports only `blockworld` and
`blockworld.plugin`, the public contract.
"""
