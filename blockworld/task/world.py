"""The paper's world: blocks, places, colours, and states as the S(x) vectors of eq. 3-4.

A state is stored compactly as `bytes`: S(x) for every location x, blocks b1..bn first and
then places p1..pm, one byte an entry (two when there are 256 blocks or more). Entry value i
means block b_i is directly on x; 0 means x is free. The readable vectors B and P (numpy) are
made on demand for output and observers.
"""

from __future__ import annotations

import functools
from array import array
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

State = bytes
# A move as location indices: (block's own location index, from, to).
Move = tuple[int, int, int]
OPEN = -1  # a goal entry the goal leaves open
MAX_BLOCKS = 65_535  # the largest block number a state's 16-bit entries hold (`typecode`)


@dataclass(frozen=True)
class World:
    """A problem's blocks, places and colours, and MOVE over its states: location index i is
    block b_(i+1) for i < n, then the places; a state's entry for a location is the number of
    the block on it (0: free)."""

    blocks: tuple[str, ...]
    places: tuple[str, ...]
    colours: tuple[str | None, ...]  # per block, None when the problem gives none

    @property
    def n(self) -> int:
        return len(self.blocks)

    @property
    def m(self) -> int:
        return len(self.places)

    @functools.cached_property
    def locations(self) -> tuple[str, ...]:
        # Cached: naming each move of a 1,000-block plan must not rebuild it.
        return self.blocks + self.places

    @property
    def typecode(self) -> str:
        return "B" if self.n < 256 else "H"

    def index(self, name: str) -> int:
        """Location index of a block or place name (blocks first, then places)."""
        return self._index[name]

    @property
    def _index(self) -> dict[str, int]:
        cached = self.__dict__.get("_index_cache")
        if cached is None:
            cached = {name: i for i, name in enumerate(self.locations)}
            object.__setattr__(self, "_index_cache", cached)
        return cached

    def is_block(self, location: int) -> bool:
        return location < self.n

    # ------------------------------------------------------------ encoding
    def encode(self, entries: Iterable[int]) -> State:
        return array(self.typecode, entries).tobytes()

    def decode(self, state: State) -> array[int]:
        return array(self.typecode, state)

    def vectors(self, state: State) -> tuple[np.ndarray, np.ndarray]:
        """The paper's (B, P) for a state, as numpy integer arrays."""
        import numpy as np  # only output and observers need it; keeps start-up fast

        values = np.frombuffer(state, dtype=np.uint8 if self.typecode == "B" else np.uint16)
        values = values.astype(np.int64)
        return values[: self.n], values[self.n :]

    def supports(self, state: State) -> list[int]:
        """supports[i] = location index that block b_i stands on (index 0 unused)."""
        result = [0] * (self.n + 1)
        for location, block in enumerate(self.decode(state)):
            if block:
                result[block] = location
        return result

    def towers(self, state: State) -> list[list[str]]:
        """Bottom-to-top block names standing on each place."""
        entries = self.decode(state)
        result = []
        for p in range(self.m):
            tower, block = [], entries[self.n + p]
            while block:
                tower.append(self.blocks[block - 1])
                block = entries[block - 1]
            result.append(tower)
        return result

    def facts(self, state: State) -> set[tuple[str, ...]]:
        """The state back as PDDL facts: (above x y) and (free x)."""
        names = self.locations
        result: set[tuple[str, ...]] = set()
        for location, block in enumerate(self.decode(state)):
            if block:
                result.add(("above", names[location], self.blocks[block - 1]))
            else:
                result.add(("free", names[location]))
        return result

    # ------------------------------------------------------------ the MOVE rule
    def successors(self, state: State) -> Iterator[tuple[Move, State]]:
        """Apply MOVE to every free block, towards every other free block or place.

        Order (it names the search nodes n1, n2, ...): blocks by number; for each, the
        destinations in location order, blocks b1..bn then places p1..pm.
        """
        entries = self.decode(state)
        support = self.supports(state)
        free = [loc for loc, block in enumerate(entries) if block == 0]
        for x in free:
            if x >= self.n:
                break  # free places follow the free blocks
            block, y = x + 1, support[x + 1]
            for z in free:
                if z != x:
                    child = entries[:]
                    child[y] = 0
                    child[z] = block
                    yield (x, y, z), child.tobytes()

    def move_names(self, move: Move) -> tuple[str, str, str]:
        names = self.locations
        return names[move[0]], names[move[1]], names[move[2]]

    def apply(self, state: State, move: Move) -> State:
        entries = self.decode(state)
        x, y, z = move
        entries[y] = 0
        entries[z] = x + 1
        return entries.tobytes()


@dataclass(frozen=True)
class Goal:
    """The goal as S(x) entries; OPEN where a partial goal says nothing."""

    entries: tuple[int, ...]

    @property
    def fixed(self) -> tuple[int, ...]:
        """Location indices the goal fixes."""
        cached = self.__dict__.get("_fixed")
        if cached is None:
            cached = tuple(i for i, v in enumerate(self.entries) if v != OPEN)
            object.__setattr__(self, "_fixed", cached)
        return cached

    def satisfied_by(self, world: World, state: State) -> bool:
        entries = world.decode(state)
        goal = self.entries
        return all(entries[i] == goal[i] for i in self.fixed)

    def vectors(self, world: World) -> tuple[list[int | None], list[int | None]]:
        """B and P of the goal, None where it is open."""
        values = [None if v == OPEN else v for v in self.entries]
        return values[: world.n], values[world.n :]
