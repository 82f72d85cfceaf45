"""What an HTTP request may carry, checked in one place before the executive sees it: a JSON
object of bounded size, depth, integers and text, whole-number step indexes and agent names.

Python's own JSON reader recurses once per nesting level and converts integers of any length,
so a body nested a thousand deep or a 5,000-digit number would end in an internal error; here
they are refused (400) before or while parsing. Text must be Unicode that UTF-8 can encode
(JSON's `\\ud800` escape gives a lone surrogate, which no log or page can write).
"""

from __future__ import annotations

import itertools
import json
import math
import re
from typing import Any

from ..run.errors import BadRequest

MAX_BODY = 64 * 1024  # bytes
MAX_DEPTH = 8  # nesting of arrays and objects: the API needs 2
MAX_DIGITS = 18  # an integer's digits: any step or block number fits in far fewer
_STRINGS = re.compile(rb'"(?:[^"\\]|\\.)*"', re.DOTALL)
_BRACKETS = re.compile(rb"[\[\]{}]")
_INDEX = re.compile(r"[0-9]{1,9}")
_AGENT = re.compile(r"[A-Za-z][A-Za-z0-9_-]{0,31}")  # a cell file's agent name


def _integer(text: str) -> int:
    if len(text.lstrip("-")) > MAX_DIGITS:
        raise BadRequest(
            f"body holds an integer of {len(text.lstrip('-'))} digits (at most {MAX_DIGITS})"
        )
    return int(text)


def _number(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise BadRequest(f"body holds a number out of range: {text[:20]}")
    return value


def _constant(text: str) -> float:
    raise BadRequest(f"body holds {text}, which is not JSON")


def _depth(raw: bytes) -> int:
    """The deepest nesting of arrays and objects, strings left out (no recursion)."""
    steps = (1 if b in b"[{" else -1 for b in _BRACKETS.findall(_STRINGS.sub(b"", raw)))
    return max(itertools.accumulate(steps, initial=0))


def _check_text(data: object) -> None:
    """Every string (keys too) is encodable text; iterative, the depth is already bounded."""
    pending = [data]
    while pending:
        item = pending.pop()
        if isinstance(item, dict):
            pending += list(item.keys()) + list(item.values())
        elif isinstance(item, list):
            pending += item
        elif isinstance(item, str):
            try:
                item.encode("utf-8")
            except UnicodeEncodeError:
                raise BadRequest(
                    "body holds a lone surrogate (a \\ud800-\\udfff escape): not text"
                ) from None


def parse_object(raw: bytes) -> dict[str, Any]:
    """The JSON object a body holds; BadRequest (one line) for anything else."""
    if len(raw) > MAX_BODY:
        raise BadRequest(f"body larger than {MAX_BODY} bytes")
    if _depth(raw) > MAX_DEPTH:
        raise BadRequest(f"body is nested deeper than {MAX_DEPTH} levels")
    try:
        data = json.loads(
            raw.decode("utf-8"), parse_int=_integer, parse_float=_number, parse_constant=_constant
        )
    except UnicodeDecodeError as err:
        raise BadRequest(f"body is not UTF-8: {err.reason} at byte {err.start}") from None
    except (ValueError, RecursionError) as err:
        raise BadRequest(f"body is not JSON: {str(err).splitlines()[0]}") from None
    if not isinstance(data, dict):
        raise BadRequest("body must be a JSON object")
    _check_text(data)
    return data


def agent_name(data: dict[str, Any], required: bool = False) -> str | None:
    """The body's `agent`: an agent's name as a cell file writes one (the executive checks
    that the cell has it); None when absent and not `required`, else BadRequest."""
    value = data.get("agent")
    if value is None and not required:
        return None
    if value is None:
        raise BadRequest('agent: give the "agent" (a name of the cell file) taking the step')
    if not isinstance(value, str) or not _AGENT.fullmatch(value):
        shown = value[:40] if isinstance(value, str) else str(value)[:40]
        raise BadRequest(
            f"agent must be an agent's name (a letter, then letters, digits, - or _), got {shown!r}"
        )
    return value


def step_index(text: str) -> int:
    """A step number from a path: 1 to 9 digits, else BadRequest."""
    if not _INDEX.fullmatch(text):
        shown = text[:20].encode("ascii", "backslashreplace").decode() + (
            "..." if len(text) > 20 else ""
        )
        raise BadRequest(f"step index must be a whole number, got {shown!r}")
    return int(text)
