"""True distances to the goal, by exhaustive search: the yardstick for heuristics."""

from __future__ import annotations

from collections import deque

from ..task.world import Goal, State, World


def distances_to_goal(world: World, initial: State, goal: Goal) -> dict[State, int]:
    """h*(s) for every state reachable from `initial` that can reach the goal.

    Every MOVE can be undone (the block's old support is free right after it), so the
    distances are a breadth-first search outwards from the reachable goal states.
    """
    seen, queue = {initial}, deque([initial])
    while queue:
        for _, child in world.successors(queue.popleft()):
            if child not in seen:
                seen.add(child)
                queue.append(child)
    dist = {s: 0 for s in seen if goal.satisfied_by(world, s)}
    queue = deque(dist)
    while queue:
        state = queue.popleft()
        for _, child in world.successors(state):
            if child not in dist:
                dist[child] = dist[state] + 1
                queue.append(child)
    return dist
