"""Property-based fuzz of both doors (a few hundred cases each, for CI time; see
scripts/fuzz_doors.py for a longer run): no 5xx, no exception, one-line errors, and the
state and the log's bytes unchanged on every refusal; over HTTP, every cross-origin request
and every write without the token in its header or not declared JSON refused, the security
headers on every answer, stale requests (an older plan, a state since changed) refused,
requests naming nothing 428."""

import pytest

from aids.doors import fuzz_http, fuzz_opcua

HTTP_CASES, OPCUA_CASES = 300, 150


def test_fuzz_the_http_api(tmp_path):
    statuses = fuzz_http(tmp_path, HTTP_CASES)
    assert sum(statuses.values()) == HTTP_CASES
    # the cases reach every check of the guard (cross-origin 403, not JSON 415), the body's,
    # and the staleness rules (stale 409, unnamed 428)
    assert {400, 401, 403, 409, 415, 428}.issubset(statuses)
    assert all(status < 500 for status in statuses)


@pytest.mark.slow
def test_fuzz_opcua_writes(tmp_path):
    codes = fuzz_opcua(tmp_path, OPCUA_CASES)
    assert sum(codes.values()) == OPCUA_CASES
    assert {"BadTypeMismatch", "BadInvalidArgument", "BadInvalidState"}.issubset(codes)
    assert "BadRequestNotAllowed" in codes  # an agent's Refuse or Take of a step it cannot move
