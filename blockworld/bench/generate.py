"""Random problems in the blockworld domain.

Distribution: blocks are taken in a uniformly random order and each is dropped on top of
the tower of a uniformly chosen place (so towers are built by random sequential drops, not
drawn uniformly over all configurations). The goal is a second independent draw; with
`partial`, each goal `above` fact is kept with probability 1/2 (at least one is kept).
"""

from __future__ import annotations

import random

COLOURS = ("green", "cyan", "red", "grey", "pink", "orange", "yellow", "blue", "purple")


def random_towers(rng: random.Random, blocks: list[str], places: int) -> list[list[str]]:
    towers: list[list[str]] = [[] for _ in range(places)]
    for block in rng.sample(blocks, len(blocks)):
        towers[rng.randrange(places)].append(block)
    return towers


def _above_facts(towers: list[list[str]], places: list[str]) -> list[str]:
    facts = []
    for place, tower in zip(places, towers, strict=False):
        below = place
        for block in tower:
            facts.append(f"(above {below} {block})")
            below = block
    return facts


def _free_facts(towers: list[list[str]], places: list[str]) -> list[str]:
    return [
        f"(free {tower[-1] if tower else place})"
        for place, tower in zip(places, towers, strict=False)
    ]


def problem_text(
    name: str,
    initial: list[list[str]],
    goal_facts: list[str],
    blocks: list[str],
    places: list[str],
    colours: dict[str, str] | None = None,
    comment: str = "",
) -> str:
    colours = colours or {}
    used = sorted(set(colours.values()))
    objects = f"{' '.join(blocks)} - block {' '.join(places)} - place"
    if used:
        objects += f" {' '.join(used)} - colour"
    init = _above_facts(initial, places) + _free_facts(initial, places)
    init += [f"(has-colour {b} {c})" for b, c in colours.items()]
    header = "".join(f"; {line}\n" for line in comment.splitlines())
    return (
        f"{header}(define (problem {name})\n  (:domain blockworld)\n  (:objects {objects})\n"
        f"  (:init {' '.join(init)})\n  (:goal (and {' '.join(goal_facts)})))\n"
    )


def generate(
    blocks: int, places: int, seed: int, partial: bool = False, colours: bool = True
) -> str:
    """A random problem as PDDL text; the same arguments always give the same text."""
    rng = random.Random(seed)
    block_names = [f"b{i}" for i in range(1, blocks + 1)]
    place_names = [f"p{i}" for i in range(1, places + 1)]
    initial = random_towers(rng, block_names, places)
    goal_towers = random_towers(rng, block_names, places)
    goal = _above_facts(goal_towers, place_names)
    if partial:
        kept = [f for f in goal if rng.random() < 0.5]
        goal = kept or [rng.choice(goal)]
    colour_of = {b: rng.choice(COLOURS) for b in block_names} if colours else {}
    comment = (
        f"Random problem: {blocks} blocks, {places} places, seed {seed}"
        f"{', partial goal' if partial else ''} (bwplan generate)."
    )
    name = f"random-{blocks}-{places}-{seed}{'-partial' if partial else ''}"
    return problem_text(name, initial, goal, block_names, place_names, colour_of, comment)
