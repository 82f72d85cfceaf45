"""Minimum feedback vertex sets (heuristics/feedback.py) against brute force."""

import itertools
import random

import pytest

from blockworld.heuristics.feedback import cycle_packing, min_feedback


def acyclic(edges, keep):
    """Kahn's algorithm on the vertices in `keep`."""
    vertices = [v for v in edges if keep >> (v - 1) & 1]
    into = {v: sum(1 for u in vertices if edges[u] >> (v - 1) & 1) for v in vertices}
    ready = [v for v in vertices if into[v] == 0]
    done = 0
    while ready:
        u = ready.pop()
        done += 1
        for v in vertices:
            if edges[u] >> (v - 1) & 1:
                into[v] -= 1
                if into[v] == 0:
                    ready.append(v)
    return done == len(vertices)


def smallest(edges, n):
    full = (1 << n) - 1
    for k in range(n + 1):
        for chosen in itertools.combinations(range(1, n + 1), k):
            if acyclic(edges, full & ~sum(1 << (v - 1) for v in chosen)):
                return k


@pytest.mark.parametrize("seed", range(4))
def test_minimum_and_a_set_that_breaks_every_cycle(seed):
    rng = random.Random(seed)
    for _ in range(250):
        n, density = rng.randint(1, 9), rng.choice([0.1, 0.2, 0.3, 0.5])
        edges = {
            v: sum(
                1 << (w - 1)
                for w in range(1, n + 1)
                if (w != v and rng.random() < density) or (w == v and rng.random() < 0.05)
            )
            for v in range(1, n + 1)
        }
        chosen = min_feedback(edges, (1 << n) - 1)
        assert chosen.bit_count() == smallest(edges, n), edges
        assert acyclic(edges, ((1 << n) - 1) & ~chosen), edges


def test_a_long_cycle_of_two_cycles():
    # Like the deadlock graphs of 100-block problems: ~40 vertices, ~2 edges each.
    n = 40
    edges = {v: 1 << (v % n) for v in range(1, n + 1)}  # the long cycle
    for v in range(1, n + 1, 2):
        edges[v] |= 1 << v  # v -> v+1
        edges[v + 1] |= 1 << (v - 1)  # v+1 -> v
    assert min_feedback(edges, (1 << n) - 1).bit_count() == n // 2


def is_cycle(edges, vertices):
    """Do these vertices (a mask) carry a cycle that passes through every one of them?"""
    members = [v for v in edges if vertices >> (v - 1) & 1]
    for order in itertools.permutations(members[1:]):
        ring = [members[0], *order]
        if all(edges[u] >> (w - 1) & 1 for u, w in zip(ring, ring[1:] + ring[:1], strict=False)):
            return True
    return False


def split_cycles(edges, used, count):
    """Can `used` be split into `count` disjoint sets, each the vertices of a cycle?"""
    if not used:
        return count == 0
    first = (used & -used).bit_length()
    rest = [v for v in edges if used >> (v - 1) & 1 and v != first]
    for k in range(len(rest) + 1):
        for others in itertools.combinations(rest, k):
            part = 1 << (first - 1) | sum(1 << (v - 1) for v in others)
            if is_cycle(edges, part) and split_cycles(edges, used & ~part, count - 1):
                return True
    return False


@pytest.mark.parametrize("seed", range(3))
def test_a_cycle_packing_is_disjoint_cycles_and_at_most_the_minimum(seed):
    rng = random.Random(seed)
    for _ in range(150):
        n, density = rng.randint(1, 7), rng.choice([0.1, 0.2, 0.3, 0.5])
        edges = {
            v: sum(
                1 << (w - 1)
                for w in range(1, n + 1)
                if (w != v and rng.random() < density) or (w == v and rng.random() < 0.05)
            )
            for v in range(1, n + 1)
        }
        within = rng.randrange(1 << n)
        count, used = cycle_packing(edges, within)
        assert used & ~within == 0
        inside = {v: edges[v] & within for v in edges if within >> (v - 1) & 1}
        assert count <= smallest_within(edges, within)
        assert split_cycles(inside, used, count), (edges, within)
        # greedy, but maximal: what is left has no cycle
        assert acyclic(edges, within & ~used)


def smallest_within(edges, within):
    members = [v for v in edges if within >> (v - 1) & 1]
    for k in range(len(members) + 1):
        for chosen in itertools.combinations(members, k):
            if acyclic(edges, within & ~sum(1 << (v - 1) for v in chosen)):
                return k


@pytest.mark.parametrize("seed", range(3))
def test_fits_decides_a_set_of_k_on_a_strong_component(seed):
    from blockworld.heuristics.feedback import component_of, fits

    rng = random.Random(100 + seed)
    for _ in range(150):
        n, density = rng.randint(2, 8), rng.choice([0.2, 0.3, 0.5])
        edges = {
            v: sum(1 << (w - 1) for w in range(1, n + 1) if w != v and rng.random() < density)
            for v in range(1, n + 1)
        }
        full = (1 << n) - 1
        v = rng.randint(1, n)
        component = component_of(edges, v, full)
        # v's component: every vertex of it reaches v and is reached from it
        for w in range(1, n + 1):
            inside = component >> (w - 1) & 1
            assert inside == (w == v or (_reaches(edges, v, w) and _reaches(edges, w, v)))
        sub = {w: edges[w] & component if component >> (w - 1) & 1 else 0 for w in edges}
        best = smallest(sub, n)
        for k in range(best + 2):
            found = fits(edges, component, k)
            assert (found is not None) == (k >= best)
            if found is not None:
                assert found & ~component == 0 and found.bit_count() <= k
                assert acyclic(sub, component & ~found)


def _reaches(edges, a, b):
    seen, todo = {a}, [a]
    while todo:
        u = todo.pop()
        for w in edges:
            if edges[u] >> (w - 1) & 1 and w not in seen:
                seen.add(w)
                todo.append(w)
    return b in seen
