"""Files on disk: writing a user's file whole or not at all, reading an input file within a size
cap as UTF-8, and the private cache folder.

May import `errors` and the standard library only: it lies beneath every other part (the
PDDL reader's table cache too).
"""
