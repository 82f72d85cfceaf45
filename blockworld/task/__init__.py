"""The task model: the paper's world (blocks, places, colours, the S(x) vectors and the
physics of MOVE), grounding a checked PDDL model into a World, initial State and Goal, and
plans with their independent validator.

May import `pddl/`, `storage/` and `errors` only; every part above planning stands on it.
"""
