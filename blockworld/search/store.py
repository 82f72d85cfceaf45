"""Compact bookkeeping for the searches: the table of reached states and the open list.

Memory is what limits an optimal search, so a stored state costs one dict slot and its key:
the key is the state's S(x) entries packed into one integer, just wide enough a field for a
block number (a child's key is its parent's plus two field changes, no packing needed), and
the value is a *record* integer
packing the best g, the move that reached the state that way and a closed flag. Records
repeat (there are few g values and moves), so equal records share one int object, and the
parent state is not kept: undoing the recorded move gives it back.
"""

from __future__ import annotations

import heapq
from collections import deque

from ..task.world import Move, State, World


class StateTable:
    """Every state reached: best g, the move that reached it with that g, closed or not."""

    def __init__(self, world: World, initial: State) -> None:
        self.world = world
        self.locations = world.n + world.m
        self.bits = world.n.bit_length()  # a field holds 0..n
        self.move_codes = world.n * self.locations + 1  # 0 = no move (the root)
        self.records: dict[int, int] = {}
        self._shared: dict[int, int] = {}

    def __len__(self) -> int:
        return len(self.records)

    def key(self, state: State) -> int:
        bits = self.bits
        return sum(block << bits * x for x, block in enumerate(self.world.decode(state)))

    def child_key(self, key: int, move: Move) -> int:
        """The key after `move` (block x from y to z): field y empties, field z gets x.
        XOR, not + and -: CPython sizes a sum one digit wider, which would stay allocated."""
        block, bits = move[0] + 1, self.bits
        return key ^ (block << bits * move[1]) ^ (block << bits * move[2])

    def state(self, key: int) -> State:
        mask, bits = (1 << self.bits) - 1, self.bits
        return self.world.encode([key >> bits * x & mask for x in range(self.locations)])

    def _store(self, key: int, record: int) -> None:
        self.records[key] = self._shared.setdefault(record, record)

    def record(self, key: int, g: int, move: Move | None) -> None:
        """Reached with g by `move` (None for the root): the new best, and open again."""
        code = 0 if move is None else move[0] * self.locations + move[1] + 1
        self._store(key, (g * self.move_codes + code) << 1)

    def g(self, key: int) -> int | None:
        record = self.records.get(key)
        return None if record is None else (record >> 1) // self.move_codes

    def last_block(self, key: int) -> int | None:
        """The block the recorded move moved (None for the root)."""
        code = (self.records[key] >> 1) % self.move_codes
        return None if code == 0 else (code - 1) // self.locations

    def close(self, key: int) -> None:
        self._store(key, self.records[key] | 1)

    def is_closed(self, key: int) -> bool:
        return self.records[key] & 1 == 1

    def path(self, key: int) -> tuple[tuple[Move, ...], list[int]]:
        """The moves from the root to this state, and the keys of the states on the way."""
        moves, keys = [], [key]
        code = (self.records[key] >> 1) % self.move_codes
        while code:
            block, source = divmod(code - 1, self.locations)
            target = self.world.decode(self.state(key)).index(block + 1)  # where it went
            moves.append((block, source, target))
            key = self.child_key(key, (block, target, source))  # undo the move
            keys.append(key)
            code = (self.records[key] >> 1) % self.move_codes
        return tuple(reversed(moves)), keys[::-1]


PriorityKey = tuple[float, ...]  # compared lexicographically: f, then the tie-breakers


class OpenList:
    """States by priority key; first in, first out among equal keys, so the node generated
    first wins ties. One FIFO bucket a key and a heap of the distinct keys: an open state
    costs one pointer."""

    def __init__(self) -> None:
        self._buckets: dict[PriorityKey, deque[int]] = {}
        self._keys: list[PriorityKey] = []

    def __bool__(self) -> bool:
        return bool(self._keys)

    def push(self, priority: PriorityKey, key: int) -> None:
        bucket = self._buckets.get(priority)
        if bucket is None:
            bucket = self._buckets[priority] = deque()
            heapq.heappush(self._keys, priority)
        bucket.append(key)

    def pop(self) -> tuple[PriorityKey, int]:
        priority = self._keys[0]
        bucket = self._buckets[priority]
        key = bucket.popleft()
        if not bucket:
            heapq.heappop(self._keys)
            del self._buckets[priority]
        return priority, key
