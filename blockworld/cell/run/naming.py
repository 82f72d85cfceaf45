"""What a request names: the plan it was made for and the state it was made from.

A Done, a problem report and a placement name the plan they were made for (`plan_version`),
a refusal and a take also its allocation (`allocation_version`);
an observation and a placement name the state they were computed from (`seq`, the number of
the snapshot's last event). The executive checks both here, before anything changes:

- a request that names nothing cannot be told from a stale one: `Unnamed` (428), naming the
  field;
- made for an older plan: `Stale` (409): its step index means another move now (after a
  replan, plan 1's step 1 is not plan 2's);
- made from a state the run has since changed (a `done`, a `deviation`, a placement), it is
  stale only when it contradicts the state now: one equal to the state now changes nothing
  anyway, and one the plan explains (a step under way) is no deviation. The executive
  decides that; `older` says whether the request predates the last change.

A plan or seq ahead of the run names something that never was: BadRequest (400).
"""

from __future__ import annotations

from .errors import BadRequest, Stale, Unnamed


def whole(value: object, field: str, what: str, least: int = 0) -> int:
    """The number a request names in `field`: Unnamed when absent (None), BadRequest unless a
    whole number of at least `least`."""
    if value is None:
        raise Unnamed(
            f'{field}: {what} names no {field}: give the "{field}" of the state it was made for'
        )
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise BadRequest(f"{field} must be a whole number from {least}, got {str(value)[:40]!r}")
    return value


def check_plan(value: object, current: int, what: str) -> None:
    """Stale unless `value` names the current plan version."""
    version = whole(value, "plan_version", what, least=1)
    if version < current:
        raise Stale(f"stale: made for plan {version}, plan {current} is current")
    if version > current:
        raise BadRequest(f"plan_version {version}: no such plan yet (plan {current} is current)")


def check_allocation(value: object, current: int, what: str) -> None:
    """Stale unless `value` names the plan's current allocation (a refusal or a take made
    before a re-allocation speaks of agents and times since changed)."""
    version = whole(value, "allocation_version", what, least=1)
    if version < current:
        raise Stale(f"stale: made for allocation {version}, allocation {current} is current")
    if version > current:
        raise BadRequest(
            f"allocation_version {version}: no such allocation yet (allocation {current} is "
            "current)"
        )


def older(value: object, last: int, changed_at: int, what: str) -> bool:
    """Whether the state `value` names (a seq) predates the last change of the believed
    state (the event `changed_at`); BadRequest for a seq past the run's last event `last`."""
    seq = whole(value, "seq", what)
    if seq > last:
        raise BadRequest(f"seq {seq} is ahead of the run (its last event is {last})")
    return seq < changed_at


def stale_state(seq: object, changed_at: int, now: str) -> Stale:
    """The refusal of a request from an older state that contradicts the state now."""
    return Stale(
        f"stale: made from the state at seq {seq}; the state changed at seq {changed_at} and {now}"
    )
