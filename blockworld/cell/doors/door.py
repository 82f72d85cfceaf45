"""A door: a way into the running executive (HTTP, OPC UA, an observer's feed).

`door(executive, tasks)` is an async context manager: entered, the door listens, its background
work a task of `tasks`; left, it has stopped. A door holds no state of the cell of its own: it
reads the executive's snapshots and hands every change to the executive.
"""

from __future__ import annotations

import asyncio
import contextlib
from collections.abc import Callable

from ..run.executive import Executive

Door = Callable[[Executive, asyncio.TaskGroup], contextlib.AbstractAsyncContextManager[object]]
