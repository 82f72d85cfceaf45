"""Why the executive refused a request. Each door maps these to its own codes in one place
(HTTP status in `cell.http`, OPC UA Bad codes in the OPC UA server); on any of them the
executive has changed nothing and logged nothing."""

from __future__ import annotations

from ...errors import BwplanError, ExitCode


class CellError(BwplanError):
    """A request the executive refuses; `status` is the HTTP status it maps to."""

    status = 400
    exit_code = ExitCode.INPUT


class BadRequest(CellError):
    """Malformed: wrong JSON, wrong types, wrong vector lengths (400)."""

    status = 400


class Unauthorized(CellError):
    """No token, or the wrong one (401; raised by the doors, never by the executive)."""

    status = 401


class UnknownStep(CellError):
    """No step with that index in the current plan (404)."""

    status = 404


class NotActive(CellError):
    """The step exists but is not in a state that takes this request (409): a second Done
    press, a Done for a step still waiting, anything while replanning or after the end."""

    status = 409


class CannotReallocate(CellError):
    """A step cannot change agent (409): it is done or under way, the agent named cannot do
    it or already has it, or no other agent may do it ("no other agent may move b3: ...")."""

    status = 409


class Stale(CellError):
    """A request made for another plan, or from a state since changed that it contradicts
    (409): "stale: made for plan 1, plan 2 is current". The door shows the state now."""

    status = 409


class Unnamed(CellError):
    """A write that does not name what it speaks of (428): a Done, a problem or a placement
    without its `plan_version`, an observation or a placement without its `seq`."""

    status = 428


class LogUnavailable(CellError):
    """The change could not be written to the log (503: a full disk, an I/O error, the log at
    the size its reader accepts): it is not applied, and the run waits until a write
    succeeds."""

    status = 503


class NotPhysical(CellError):
    """An observed state that no real table can be in (422): the grounding check's message."""

    status = 422


class NotSeen(CellError):
    """A Done press the camera does not confirm (409, with --confirm camera): it does not see
    the step's expected state; the message says what it sees."""

    status = 409
