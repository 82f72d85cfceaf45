"""The doors in process, for the guard tests and the property-based fuzz of both doors.

Used by tests/test_cell_guard.py, tests/test_fuzz_doors.py, the measurement `http-latency`
and, with many more cases, by scripts/fuzz_doors.py. The HTTP app is called as uvicorn calls
it (one ASGI request, the executive on the same loop); the OPC UA door is driven by a real
asyncua client.

The property of every refused request (status >= 400, or a Bad code): no 5xx, no exception
out of the app, a one-line error, and the executive's state and the log's bytes unchanged.
Stale requests too: well-formed Dones, problem reports, observations, placements, refusals
and takes naming a plan, a state (`seq`) and an allocation drawn around the run's own as it
goes (deviations make new plans, refusals and takes new allocations), where one made for an
older plan or allocation is always 409 and one naming nothing always 428.
"""

from __future__ import annotations

import asyncio
import json
from pathlib import Path

from hypothesis import strategies as st

from blockworld.cell.robots.base import RobotOptions
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import EventLog
from blockworld.cell.run.planning import schedule_for
from blockworld.hrc.cellfile import default_cell_file
from blockworld.registry.entries import ROBOTS
from blockworld.task.load import load_task

EXPERIMENT = str(Path(__file__).resolve().parents[2] / "problems" / "experiment.pddl")
TOKEN = "t0k3n-for-the-tests-only-0123456789"


class StillRobot:
    """A robot that never finishes a move: the state changes only by the doors' requests."""

    async def start(self) -> None:
        pass

    async def perform(self, move):
        await asyncio.Event().wait()

    async def stop(self) -> None:
        pass


def make_executive(
    log: Path, operator: str = "screen", speed: float = 1000.0, robot=None
) -> Executive:
    task = load_task(EXPERIMENT)
    cell = default_cell_file()
    settings = Settings(EXPERIMENT, sha256_of(EXPERIMENT), operator=operator, speed=speed)
    robot = robot or ROBOTS.get("sim").create(RobotOptions(speed=speed))
    executive = Executive(task, cell, settings, robot, EventLog(log))
    executive.begin(schedule_for(task, "astar", "paper", "trial1", cell, 1))
    return executive


async def asgi(
    app,
    method: str,
    path: str,
    headers: dict[str, str] | None = None,
    body: bytes = b"",
    query: bytes = b"",
    server=("127.0.0.1", 8080),
    receive=None,
) -> tuple[int, dict[str, str], bytes]:
    """One request through the app as uvicorn makes it: (status, headers, body); `receive`
    replaces the client's side (the body, then nothing until the answer)."""
    headers = {"host": "127.0.0.1:8080", **(headers or {})}
    scope = {
        "type": "http",
        "asgi": {"version": "3.0"},
        "http_version": "1.1",
        "method": method,
        "scheme": "http",
        "path": path,
        "raw_path": path.encode("utf-8", "surrogateescape"),
        "root_path": "",
        "query_string": query,
        "server": server,
        "client": ("127.0.0.1", 50000),
        "headers": [(k.lower().encode("latin-1"), v.encode("latin-1")) for k, v in headers.items()],
    }
    pending = [{"type": "http.request", "body": body, "more_body": False}]

    async def client():
        if pending:
            return pending.pop(0)
        await asyncio.Event().wait()  # the client stays connected until the answer is sent

    sent = []

    async def send(message):
        sent.append(message)

    await app(scope, receive or client, send)
    start = sent[0]
    answer = b"".join(m.get("body", b"") for m in sent[1:])
    return start["status"], {k.decode(): v.decode() for k, v in start["headers"]}, answer


def stable(view: dict) -> dict:
    return {k: v for k, v in view.items() if k != "elapsed"}


# ---------------------------------------------------------------- HTTP requests
def _deep(depth: int) -> bytes:
    return b'{"B": ' + b"[" * depth + b"]" * depth + b', "P": []}'


_json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=8),
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=4), inner, max_size=4)
    ),
    max_leaves=12,
)
_bodies = st.one_of(
    st.binary(max_size=64),
    _json_values.map(lambda v: json.dumps(v).encode()),
    st.fixed_dictionaries({"B": _json_values, "P": _json_values}).map(
        lambda v: json.dumps(v).encode()
    ),
    st.fixed_dictionaries(
        {
            "B": st.lists(st.integers(-2, 12), max_size=10),
            "P": st.lists(st.integers(-2, 12), max_size=6),
        }
    ).map(lambda v: json.dumps(v).encode()),
    st.fixed_dictionaries({"reason": _json_values}).map(lambda v: json.dumps(v).encode()),
    st.sampled_from(
        [
            b'{"reason": "\\ud800"}',
            b'{"reason": "\\udfff x"}',
            b'{"B": NaN, "P": []}',
            b'{"B": [1e999], "P": []}',
            b'{"B": [' + b"9" * 5000 + b'], "P": []}',
            _deep(1000),
            _deep(60),
            b'{"reason": ' + b"[" * 500 + b"]" * 500 + b"}",
        ]
    ),
)
_indexes = st.one_of(
    st.integers(-3, 12).map(str),
    st.text(max_size=6),
    st.just("9" * 5000),
    st.just("1e3"),
    st.just("%00"),
    st.just(" 1"),
)
_tokens = st.one_of(
    st.just(TOKEN), st.just(TOKEN), st.just(None), st.text(max_size=40), st.just(TOKEN + "x")
)
_hosts = st.one_of(
    st.just("127.0.0.1:8080"),
    st.just("localhost"),  # most cases pass the Host check
    st.sampled_from(
        [
            "127.0.0.1:8080",
            "localhost",
            "[::1]:1",
            "evil.example",
            "127.0.0.1.nip.io",
            "",
            "localhost.",
            "LOCALHOST:80",
        ]
    ),
    st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=126), max_size=20),
)


# Physical states of the experiment (B, P): the initial one, after plan 1's step 1, b6 on p5
# (a deviation from the initial state), b9 moved to p5 as well
_STATES = [
    ([4, 5, 6, 7, 8, 0, 9, 0, 0], [1, 2, 3, 0, 0]),
    ([4, 5, 0, 7, 8, 0, 9, 0, 0], [1, 2, 3, 6, 0]),
    ([4, 5, 0, 7, 8, 0, 9, 0, 0], [1, 2, 3, 0, 6]),
    ([4, 5, 0, 7, 8, 9, 0, 0, 0], [1, 2, 3, 0, 6]),
]
_AUTH = {
    "host": "127.0.0.1:8080",
    "authorization": f"Bearer {TOKEN}",
    "content-type": "application/json",
}


@st.composite
def named_requests(draw) -> dict:
    """A well-formed request naming a plan and a state relative to the run's when it is sent
    (`named`: offsets, resolved by `check_http`): the current ones, older, ahead, or none."""
    kind = draw(st.sampled_from(["done", "problem", "observed", "placed", "refuse", "take"]))
    index = draw(st.integers(1, 5))
    path = {
        "done": f"/api/steps/{index}/done",
        "problem": f"/api/steps/{index}/problem",
        "observed": "/api/observed",
        "placed": "/api/placed",
        "refuse": f"/api/steps/{index}/refuse",
        "take": f"/api/steps/{index}/take",
    }[kind]
    named = {
        "kind": kind,
        "plan": draw(st.sampled_from([0, 0, -1, -2, 1, None, "1"])),
        "seq": draw(st.sampled_from([0, 0, -1, -2, -5, -1000, 1, None])),
        "allocation": draw(st.sampled_from([0, 0, -1, 1, None, "1"])),
        "agent": draw(st.sampled_from(["human", "robot", "nobody", None])),
        "state": draw(st.sampled_from(_STATES)),
    }
    return {"method": "POST", "path": path, "headers": dict(_AUTH), "named": named}


def _named_body(request: dict, executive: Executive) -> tuple[bytes, dict]:
    """The body of a `named_requests` request, from the executive's plan and seq now; and
    what it names (plan_version, seq: None when it names none)."""
    named, fields = request["named"], {}
    plan, seq = named["plan"], named["seq"]
    if plan is not None:
        fields["plan_version"] = (
            plan if isinstance(plan, str) else max(1, executive.schedule.version + plan)
        )
    if seq is not None:
        fields["seq"] = max(0, executive.seq + seq)
    kind = named["kind"]
    body: dict = {}
    if kind == "problem":
        body["reason"] = "stuck"
    if kind in ("observed", "placed"):
        body["B"], body["P"] = named["state"]
    if kind in ("done", "problem", "placed", "refuse", "take"):
        body.update({k: v for k, v in fields.items() if k == "plan_version"})
    allocation = named["allocation"]
    if kind in ("refuse", "take") and allocation is not None:
        body["allocation_version"] = (
            allocation
            if isinstance(allocation, str)
            else max(1, executive.allocation_version + allocation)
        )
    if kind == "take" or kind == "refuse" and named["agent"] is not None:
        body["agent"] = named["agent"] or "human"  # a take names its agent (else 400)
    if kind in ("observed", "placed"):
        body.update({k: v for k, v in fields.items() if k == "seq"})
    return json.dumps(body).encode(), body


@st.composite
def http_requests(draw) -> dict:
    """A request of the API's shape, mostly malformed in one or more ways."""
    kind = draw(
        st.sampled_from(["done", "problem", "observed", "state", "page", "static", "other"])
    )
    index = draw(_indexes)
    path = {
        "done": f"/api/steps/{index}/done",
        "problem": f"/api/steps/{index}/problem",
        "observed": "/api/observed",
        "state": "/api/state",
        "page": "/",
        "static": draw(
            st.sampled_from(["/static/screen.js", "/static/../http.py", "/static/nosuch"])
        ),
        "other": draw(st.sampled_from(["/twin", "/twin/static/x.js", "/api", "/api/events/x"])),
    }[kind]
    method = draw(st.sampled_from(["POST", "POST", "GET", "PUT", "DELETE", "OPTIONS"]))
    token = draw(_tokens)
    headers = {"host": draw(_hosts)}
    if token is not None:
        headers["authorization"] = f"Bearer {token}".encode("utf-8", "replace").decode("latin-1")
    for name, values in (
        ("content-type", _content_types),
        ("origin", _origins),
        ("sec-fetch-site", _sites),
        ("cookie", _cookies),
    ):
        value = draw(values)
        if value is not None:
            headers[name] = value
    query = draw(st.sampled_from([b"", b"", f"token={TOKEN}".encode(), b"token=wrong"]))
    return {
        "method": method,
        "path": path,
        "headers": headers,
        "body": draw(_bodies),
        "query": query,
    }


# A page of another origin, this machine's other ports included, as a browser names it (own:
# the one the default Host names); most cases name none, as a tool's request does.
OWN_ORIGIN = "http://127.0.0.1:8080"
_origins = st.one_of(
    st.none(),
    st.none(),
    st.sampled_from(
        [
            OWN_ORIGIN,
            "http://127.0.0.1:8081",
            "http://localhost:8080",
            "https://127.0.0.1:8080",
            "null",
            "http://evil.example",
        ]
    ),
    st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=126), max_size=20),
)
_sites = st.one_of(
    st.none(),
    st.none(),
    st.sampled_from(["same-origin", "same-site", "cross-site", "none", "SAME-ORIGIN", ""]),
)
# what a form or a no-cors fetch can send (text/plain, a form), JSON, none, anything
_content_types = st.one_of(
    st.none(),
    st.just("application/json"),
    st.just("application/json"),
    st.sampled_from(
        [
            "text/plain",
            "text/plain;charset=UTF-8",
            "application/x-www-form-urlencoded",
            "multipart/form-data; boundary=x",
            "application/json; charset=utf-8",
            "application/jsonp",
        ]
    ),
    st.text(alphabet=st.characters(min_codepoint=32, max_codepoint=126), max_size=30),
)
SESSION = "<the session cookie>"  # replaced by the run's own cookie when sent
_cookies = st.one_of(
    st.none(),
    st.just(SESSION),
    st.just(SESSION),
    st.sampled_from(["bwplan-session-8081=abc", "bwplan-session-8080=", "x=1; " + SESSION]),
)


def _refused(request: dict) -> str | None:
    """Why the guard must refuse `request` whatever else it holds (None: it may pass)."""
    headers, method = request["headers"], request["method"]
    origin, site = headers.get("origin"), headers.get("sec-fetch-site")
    if origin is not None and origin.lower() != f"http://{headers['host'].lower()}":
        return "a page of another origin"
    if site is not None and site not in ("same-origin", "none"):
        return "Sec-Fetch-Site of another origin"
    if method == "OPTIONS":
        return "a preflight"
    if method not in ("GET", "HEAD"):
        if headers.get("authorization") != f"Bearer {TOKEN}":
            return "a write without the token in Authorization"
        kind = headers.get("content-type", "").partition(";")[0].strip().lower()
        if kind != "application/json":
            return "a write that is not JSON"
        if site == "none":
            return "a write no page of this server made"
    return None


async def check_http(app, executive: Executive, log: Path, request: dict, session: str) -> int:
    """Send one request; assert the refusal property, that a cross-origin request, a write
    without the token in its header or not declared JSON, is refused, and for a named one,
    the staleness rules; the status."""
    from blockworld.cell.doors.guard import HEADERS

    before, log_before = stable(executive.snapshot()), log.read_bytes()
    named = request.get("named")
    if named is not None:
        raw, sent = _named_body(request, executive)
        version, changed_at, state = executive.schedule.version, executive.changed_at, before
        allocation = executive.allocation_version
    else:
        raw = request["body"]
    headers = dict(request["headers"])
    if "cookie" in headers:
        headers["cookie"] = headers["cookie"].replace(SESSION, session)
    status, headers, body = await asgi(
        app, request["method"], request["path"], headers, raw, request.get("query", b"")
    )
    assert status < 500, (status, request, body[:200])
    for name, value in HEADERS:
        assert headers.get(name) == value, (name, request)
    assert not [k for k in headers if k.startswith("access-control-")], request
    why = _refused(request)
    assert why is None or status >= 400, (why, status, request)
    if status >= 400:
        if headers.get("content-type", "").startswith("application/json"):
            error = json.loads(body)["error"]
            assert isinstance(error, str) and "\n" not in error and "Traceback" not in error
        assert stable(executive.snapshot()) == before, request
        assert log.read_bytes() == log_before, request
    if named is not None:
        plans = named["kind"] != "observed"  # what names a plan
        if plans and "plan_version" not in sent or not plans and "seq" not in sent:
            assert status == 428, (status, sent, body)
        elif plans and isinstance(sent["plan_version"], int) and sent["plan_version"] < version:
            assert status == 409 and b"stale: made for plan" in body, (status, sent, body)
        elif (
            named["kind"] == "observed"
            and sent["seq"] < changed_at
            and [sent["B"], sent["P"]] != [state["B"], state["P"]]
        ):
            assert status == 409, (status, sent, body)  # stale, or the run is not running
        elif named["kind"] in ("refuse", "take") and type(sent["plan_version"]) is int:
            if sent["plan_version"] != version:
                pass  # ahead of the run: 400
            elif "allocation_version" not in sent:
                assert status == 428, (status, sent, body)
            elif (
                type(sent["allocation_version"]) is int and sent["allocation_version"] < allocation
            ):
                assert status == 409 and b"stale: made for allocation" in body, (status, sent)
    return status


# ---------------------------------------------------------------- OPC UA writes
WRITABLE = (
    "Ack/Done",
    "Ack/Problem",
    "Observed/B",
    "Observed/P",
    "Observed/Seq",
    "Observed/Commit",
)


@st.composite
def opcua_writes(draw) -> tuple[str, object, str]:
    """(variable, value, variant type name): right and wrong types, odd values."""
    path = draw(st.sampled_from(WRITABLE + ("Status", "State/B", "Step/Go")))
    kind = draw(st.sampled_from(["Int32", "Int32", "Boolean", "String", "Double", "Int64"]))
    if kind in ("Int32", "Int64"):
        bound = 2**31 - 1 if kind == "Int32" else 2**63 - 1
        scalar = st.integers(-bound - 1, bound) | st.integers(-2, 12)
        value = draw(st.lists(st.integers(-2, 12) | scalar, max_size=12) | scalar)
    elif kind == "Boolean":
        value = draw(st.booleans() | st.lists(st.booleans(), max_size=3))
    elif kind == "Double":
        value = draw(st.floats(allow_nan=True) | st.lists(st.floats(), max_size=3))
    else:
        value = draw(st.text(max_size=20) | st.lists(st.text(max_size=3), max_size=3))
    return path, value, kind


async def check_opcua_write(
    twin, executive: Executive, log: Path, write: tuple[str, object, str]
) -> str:
    """One client write; assert the refusal property on a Bad code; the code's name."""
    from asyncua import ua

    path, value, kind = write
    before, log_before = stable(executive.snapshot()), log.read_bytes()
    node = twin.get_node(ua.NodeId(f"Cell/{path}", twin.bwplan_ns))
    try:
        variant = ua.Variant(value, getattr(ua.VariantType, kind))
        data = ua.DataValue(variant)
        results = await twin.uaclient.write_attributes([node.nodeid], [data], ua.AttributeIds.Value)
    except (
        ua.UaError,
        OverflowError,
        ValueError,
        TypeError,
    ) as err:  # the client refuses to encode it
        return f"client: {type(err).__name__}"
    code = results[0]
    if not code.is_good():
        assert stable(executive.snapshot()) == before, (write, code)
        assert log.read_bytes() == log_before, (write, code)
    return code.name


@st.composite
def opcua_calls(draw) -> tuple[str, list]:
    """(method, arguments): each argument ("plan", offset), ("seq", offset) resolved against
    the run when sent, or (value, variant type name); sometimes too few or of a wrong type."""
    method = draw(st.sampled_from(["Done", "Problem", "Observe"]))
    if method == "Observe":
        b, p = draw(st.sampled_from(_STATES))
        args = [(b, "Int32"), (p, "Int32"), ("seq", draw(st.sampled_from([0, -1, -5, 1])))]
    else:
        index = draw(st.integers(-1, 6))
        args = [(index, "Int32"), ("plan", draw(st.sampled_from([0, 0, -1, 1])))]
    mangle = draw(st.sampled_from(["none", "none", "none", "drop", "string"]))
    if mangle == "drop":
        args = args[:-1]
    elif mangle == "string":
        args[0] = ("1", "String")
    return method, args


async def check_opcua_call(twin, executive: Executive, log: Path, call: tuple[str, list]) -> str:
    """One method call; assert the refusal property, and that one naming an older plan is
    BadInvalidState; the code's name."""
    from asyncua import ua

    method, spec = call
    before, log_before = stable(executive.snapshot()), log.read_bytes()
    version, arguments = executive.schedule.version, []
    for value, kind in spec:
        if value == "plan":
            value, kind = max(1, version + kind), "Int32"
        elif value == "seq":
            value, kind = max(0, executive.seq + kind), "Int32"
        arguments.append(ua.Variant(value, getattr(ua.VariantType, kind)))
    request = ua.CallMethodRequest()
    request.ObjectId = ua.NodeId("Cell", twin.bwplan_ns)
    request.MethodId = ua.NodeId(f"Cell/{method}", twin.bwplan_ns)
    request.InputArguments = arguments
    code = (await twin.uaclient.call([request]))[0].StatusCode
    if not code.is_good():
        assert stable(executive.snapshot()) == before, (call, code)
        assert log.read_bytes() == log_before, (call, code)
    older = len(arguments) == 2 and spec[1][0] == "plan" and arguments[1].Value < version
    if older and method != "Observe" and spec[0][1] == "Int32":
        assert code.name == "BadInvalidState", (call, code)
    return code.name


def run_on(loop: asyncio.AbstractEventLoop, coroutine, timeout: float = 60):
    return loop.run_until_complete(asyncio.wait_for(coroutine, timeout))


def fuzz_http(folder: Path, examples: int, seed_value: int = 0) -> dict[int, int]:
    """`examples` requests through the guard and the routes; statuses counted. Raises on the
    first request that breaks the property (hypothesis shrinks it first)."""
    from collections import Counter

    from hypothesis import HealthCheck, given, seed, settings

    from blockworld.cell.doors.http import make_app

    loop = asyncio.new_event_loop()
    log = folder / "fuzz-http.jsonl"
    executive = make_executive(log, robot=StillRobot())
    app = make_app(executive, TOKEN)
    statuses: Counter = Counter()
    opened = run_on(loop, asgi(app, "GET", "/", query=f"token={TOKEN}".encode()))
    session = opened[1]["set-cookie"].split(";")[0]  # the page's cookie, as a browser holds it

    @seed(seed_value)
    @settings(
        max_examples=examples, deadline=None, database=None, suppress_health_check=list(HealthCheck)
    )
    @given(http_requests() | named_requests())
    def one(request):
        statuses[run_on(loop, check_http(app, executive, log, request, session))] += 1

    try:
        one()
    finally:
        loop.run_until_complete(executive.close())
        loop.close()
    return dict(statuses)


def fuzz_opcua(folder: Path, examples: int, seed_value: int = 0) -> dict[str, int]:
    """`examples` client writes and method calls to a served TwinServer; result codes counted.
    asyncua's own processing must never fail (BadInternalError, or an exception it logs)."""
    import logging
    from collections import Counter

    from asyncua import Client
    from hypothesis import HealthCheck, given, seed, settings

    from blockworld.cell.doors.opcua import TwinServer

    class Failures(logging.Handler):
        def __init__(self):
            super().__init__(logging.ERROR)
            self.seen: list[str] = []

        def emit(self, record):
            if record.exc_info:  # an exception escaped a handler
                self.seen.append(record.getMessage())

    loop = asyncio.new_event_loop()
    log = folder / "fuzz-opcua.jsonl"
    executive = make_executive(log, robot=StillRobot())
    failures = Failures()
    logging.getLogger("asyncua").addHandler(failures)
    codes: Counter = Counter()

    async def open_door():
        door = await TwinServer(executive, "127.0.0.1", 0).start()
        client = Client(door.endpoint, timeout=20)
        await client.connect()
        client.bwplan_ns = await client.get_namespace_index("urn:bwplan:cell")
        return door, client

    door, client = run_on(loop, open_door())

    @seed(seed_value)
    @settings(
        max_examples=examples, deadline=None, database=None, suppress_health_check=list(HealthCheck)
    )
    @given(opcua_writes() | opcua_calls())
    def one(action):  # a write (path, value, kind) or a call (method, arguments)
        check = check_opcua_write if len(action) == 3 else check_opcua_call
        code = run_on(loop, check(client, executive, log, action))
        assert code != "BadInternalError" and not failures.seen, (action, code, failures.seen)
        codes[code] += 1

    try:
        one()
    finally:

        async def close():
            await client.disconnect()
            await door.close()
            await executive.close()

        run_on(loop, close())
        loop.close()
        logging.getLogger("asyncua").removeHandler(failures)
    return dict(codes)
