"""Minimum-cost assignment: each row to a distinct column, at the least total cost.

The camera gives each block cell it sees a column of the problem's blocks (one column per
block, so a colour's count is the number of its columns) and takes the labelling of least
total colour distance, rather than each cell's nearest colour alone.

`assign` is the Hungarian method in its shortest-augmenting-path form (Kuhn, Munkres; the
potentials of Jonker and Volgenant): rows are added one at a time, each along a shortest
path of reduced costs from it to a free column, Dijkstra-fashion over columns. The dual
potentials u, v keep every reduced cost c[i][j] - u[i] - v[j] >= 0 and zero on the matched
pairs, so when all rows are matched the assignment's cost equals the dual bound sum(u) +
sum(v): it is optimal. O(r^2 c) for r rows and c >= r columns.

`runner_up` is the least cost of an assignment whose row labels differ from a given one in
at least one row: any such assignment gives some row i another label, so it is feasible in
the problem where row i's label is forbidden, and the least of those r problems' optima is
the runner-up (exact, r + 1 assignments in all). Labels group columns: columns of one colour
are interchangeable, and a "different" labelling is one of different colours.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

INF = math.inf


def assign(cost: Sequence[Sequence[float]]) -> tuple[list[int], float]:
    """(column of each row, total cost) of a least-cost assignment of the rows to distinct
    columns; rows <= columns. A cost may be `INF` (forbidden); when no finite assignment
    exists the total is INF and the columns are an arbitrary completion."""
    rows = len(cost)
    if rows == 0:
        return [], 0.0
    cols = len(cost[0])
    if cols < rows:
        raise ValueError(f"{rows} rows cannot go to {cols} columns")
    # 1-based arrays, column 0 the virtual start of each augmenting path (e-maxx layout)
    u = [0.0] * (rows + 1)
    v = [0.0] * (cols + 1)
    row_of = [0] * (cols + 1)  # the row matched to each column (0: free)
    way = [0] * (cols + 1)
    for i in range(1, rows + 1):
        row_of[0] = i
        j0 = 0
        reach = [INF] * (cols + 1)
        used = [False] * (cols + 1)
        while True:
            used[j0] = True
            i0, delta, j1 = row_of[j0], INF, -1
            line = cost[i0 - 1]
            for j in range(1, cols + 1):
                if not used[j]:
                    reduced = line[j - 1] - u[i0] - v[j]
                    if reduced < reach[j]:
                        reach[j], way[j] = reduced, j0
                    if reach[j] < delta or j1 < 0:
                        delta, j1 = reach[j], j
            if delta == INF:  # every column left is forbidden to this row: no finite way
                return _complete(cost, row_of, rows, cols), INF
            for j in range(cols + 1):
                if used[j]:
                    u[row_of[j]] += delta
                    v[j] -= delta
                else:
                    reach[j] -= delta
            j0 = j1
            if row_of[j0] == 0:
                break
        while j0:  # flip the path's matches back to its start
            j1 = way[j0]
            row_of[j0] = row_of[j1]
            j0 = j1
    result = [0] * rows
    for j in range(1, cols + 1):
        if row_of[j]:
            result[row_of[j] - 1] = j - 1
    return result, sum(cost[i][result[i]] for i in range(rows))


def _complete(
    cost: Sequence[Sequence[float]], row_of: list[int], rows: int, cols: int
) -> list[int]:
    """Some assignment (any columns) when no finite one exists: rows matched so far keep
    their columns, the others take free ones in order."""
    result = [-1] * rows
    for j in range(1, cols + 1):
        if row_of[j] and result[row_of[j] - 1] < 0:
            result[row_of[j] - 1] = j - 1
    taken = set(result)
    free = iter(j for j in range(cols) if j not in taken)
    return [r if r >= 0 else next(free) for r in result]


def runner_up(
    cost: Sequence[Sequence[float]], labels: Sequence[int], chosen: Sequence[int]
) -> tuple[list[int], float]:
    """The least-cost assignment whose labelling (`labels[column]` for each row's column)
    differs from that of `chosen` in at least one row, and its cost (INF when none)."""
    best: tuple[list[int], float] = ([], INF)
    for i, column in enumerate(chosen):
        label = labels[column]
        barred = [
            [INF if r == i and labels[j] == label else c for j, c in enumerate(line)]
            for r, line in enumerate(cost)
        ]
        found = assign(barred)
        if found[1] < best[1]:
            best = found
    return best
