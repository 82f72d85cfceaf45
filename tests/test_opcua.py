"""The OPC UA door, driven by a real asyncua client as a twin would drive it."""

import asyncio
import contextlib
import json
import logging
import stat
import time

import pytest
from asyncua import Client, ua
from conftest import PROBLEMS

from blockworld.cell.doors.opcua import Security, TwinServer
from blockworld.cell.robots.base import RobotOptions
from blockworld.cell.run.executive import Executive, Settings, sha256_of
from blockworld.cell.run.log import EventLog
from blockworld.cell.run.planning import schedule_for
from blockworld.errors import UsageError
from blockworld.hrc.cellfile import default_cell_file
from blockworld.registry.entries import ROBOTS
from blockworld.task.load import load_task

EXPERIMENT = str(PROBLEMS / "experiment.pddl")
TIMEOUT = 60
I32 = ua.VariantType.Int32


def run(coroutine, timeout=TIMEOUT):
    return asyncio.run(asyncio.wait_for(coroutine, timeout))


def make_executive(tmp_path, policy="trial1", speed=100.0, problem=EXPERIMENT, robot=None):
    task = load_task(problem)
    cell = default_cell_file()
    settings = Settings(problem, sha256_of(problem), policy=policy, speed=speed)
    robot = robot or ROBOTS.get("sim").create(RobotOptions(speed=speed))
    executive = Executive(task, cell, settings, robot, EventLog(tmp_path / "run.jsonl"))
    executive.begin(schedule_for(task, "astar", "paper", policy, cell, 1))
    return executive


class Twin:
    """An asyncua client as a twin: reads and writes variables by their browse paths."""

    def __init__(self, endpoint):
        self.client = Client(endpoint, timeout=10)
        self.nodes = {}

    async def __aenter__(self):
        await self.client.connect()
        self.ns = await self.client.get_namespace_index("urn:bwplan:cell")
        return self

    async def __aexit__(self, *exc):
        await self.client.disconnect()

    def node(self, path):
        if path not in self.nodes:
            self.nodes[path] = self.client.get_node(ua.NodeId(f"Cell/{path}", self.ns))
        return self.nodes[path]

    async def read(self, path):
        return await self.node(path).read_value()

    async def write(self, path, value, kind):
        """The write's status code (Good or Bad), as the server answered it."""
        data = ua.DataValue(ua.Variant(value, kind))
        results = await self.client.uaclient.write_attributes(
            [self.node(path).nodeid], [data], ua.AttributeIds.Value
        )
        return results[0]

    async def call(self, method, *arguments):
        """Call a method of Objects/Cell with (value, variant type) arguments: its status code."""
        request = ua.CallMethodRequest()
        request.ObjectId = ua.NodeId("Cell", self.ns)
        request.MethodId = ua.NodeId(f"Cell/{method}", self.ns)
        request.InputArguments = [ua.Variant(value, kind) for value, kind in arguments]
        return (await self.client.uaclient.call([request]))[0].StatusCode

    async def done(self, index, version=None):
        """Done(Step, PlanVersion) for the current plan (or `version`)."""
        version = await self.read("PlanVersion") if version is None else version
        return await self.call("Done", (index, I32), (version, I32))


class Changes:
    """asyncua subscription handler: every data change, with the time it arrived."""

    def __init__(self):
        self.seen = []  # (monotonic time, path, value)
        self.arrived = asyncio.Event()
        self.paths = {}

    def datachange_notification(self, node, value, data):
        self.seen.append((time.monotonic(), self.paths[node.nodeid], value))
        self.arrived.set()


async def subscribe(twin, paths, handler):
    subscription = await twin.client.create_subscription(10, handler)
    nodes = [twin.node(p) for p in paths]
    for path, node in zip(paths, nodes, strict=False):
        handler.paths[node.nodeid] = path
    await subscription.subscribe_data_change(nodes)
    return subscription


async def serve(executive, **kwargs):
    door = await TwinServer(executive, "127.0.0.1", 0, **kwargs).start()
    running = asyncio.create_task(executive.run())
    return door, running


async def stop(executive, door, running):
    await executive.close()
    await door.close()
    running.cancel()
    await asyncio.gather(running, return_exceptions=True)


@contextlib.asynccontextmanager
async def step_one_active(tmp_path):
    """A served run, a twin connected, the operator's step 1 dispatched; all stopped after."""
    executive = make_executive(tmp_path)
    door, running = await serve(executive)
    try:
        async with Twin(door.endpoint) as twin:
            while await twin.read("Step/Index") != 1:
                await asyncio.sleep(0.02)
            yield executive, door, twin
    finally:
        await stop(executive, door, running)


async def drive_by_opcua(endpoint):
    """Press Done on every operator step the way a twin does: Step/Go true -> call Done with
    Step/Index and PlanVersion."""
    async with Twin(endpoint) as twin:
        changes = Changes()
        await subscribe(twin, ["Step/Go", "Step/Index", "Status"], changes)
        done = set()
        while await twin.read("Status") != "completed":
            changes.arrived.clear()
            if await twin.read("Step/Go"):
                index = await twin.read("Step/Index")
                if index not in done:
                    status = await twin.done(index)
                    assert status.is_good(), status
                    done.add(index)
                    continue
            await asyncio.wait_for(changes.arrived.wait(), 20)
        return twin_state(await twin.read("State/B"), await twin.read("State/P")), done


def twin_state(b, p):
    return list(b), list(p)


def test_whole_experiment_run_driven_only_by_an_opcua_client(tmp_path):
    async def main():
        executive = make_executive(tmp_path)
        door, running = await serve(executive)
        try:
            state, done = await drive_by_opcua(door.endpoint)
            async with Twin(door.endpoint) as twin:
                goal = twin_state(await twin.read("Goal/B"), await twin.read("Goal/P"))
                status = await twin.read("Status")
                support = await twin.read("Blocks/b9/Support")
                colour = await twin.read("Blocks/b9/Colour")
            return state, goal, done, status, support, colour, executive.status
        finally:
            await stop(executive, door, running)

    state, goal, done, status, support, colour, final = run(main())
    assert status == "completed" and final == "completed"
    assert state == goal == ([4, 5, 0, 0, 7, 9, 0, 0, 0], [1, 2, 3, 6, 8])
    assert done == {1, 3}  # trial1: the operator places, the robot stacks
    assert (support, colour) == ("b6", "pink")
    events = [json.loads(line) for line in (tmp_path / "run.jsonl").read_text().splitlines()]
    assert [(e["index"], e["by"]) for e in events if e["event"] == "done"] == [
        (1, "opcua"),
        (2, "robot"),
        (3, "opcua"),
        (4, "robot"),
    ]


def test_variable_tree_and_types(tmp_path):
    async def main():
        executive = make_executive(tmp_path)
        door = await TwinServer(executive, "127.0.0.1", 0).start()
        try:
            async with Twin(door.endpoint) as twin:
                cell = await twin.client.nodes.objects.get_child([f"{twin.ns}:Cell"])
                found, methods = [], {}

                async def walk(node, prefix):
                    for child in await node.get_children():
                        name = (await child.read_browse_name()).Name
                        kind = await child.read_node_class()
                        if kind == ua.NodeClass.Variable:
                            found.append(
                                (prefix + name, (await child.read_data_type_as_variant_type()).name)
                            )
                        elif kind == ua.NodeClass.Method:
                            inputs = await child.get_child(["0:InputArguments"])
                            methods[prefix + name] = [
                                (a.Name, a.ValueRank) for a in await inputs.read_value()
                            ]
                        else:
                            await walk(child, prefix + name + "/")

                await walk(cell, "")
                step_go = await twin.client.nodes.objects.get_child(
                    [f"{twin.ns}:Cell", f"{twin.ns}:Step", f"{twin.ns}:Go"]
                )
                return (
                    dict(found),
                    methods,
                    await step_go.read_value(),
                    await twin.read("Step/Text"),
                )
        finally:
            await door.close()
            await executive.close()

    tree, methods, go, text = run(main())
    # 49 of the cell and 5 per agent: the legacy cell's human and robot
    assert len(tree) == 59 and tree["AllocationVersion"] == "Int32"
    for agent in ("human", "robot"):
        assert {k: v for k, v in tree.items() if k.startswith(f"Agents/{agent}/")} == {
            f"Agents/{agent}/Role": "String",
            f"Agents/{agent}/Step": "Int32",
            f"Agents/{agent}/Text": "String",
            f"Agents/{agent}/Go": "Boolean",
            f"Agents/{agent}/Next": "Int32",
        }
    allocation = [("Step", -1), ("PlanVersion", -1), ("AllocationVersion", -1)]
    assert methods == {
        "Done": [("Step", -1), ("PlanVersion", -1)],
        "Problem": [("Step", -1), ("PlanVersion", -1)],
        "Observe": [("B", 1), ("P", 1), ("Seq", -1)],
        "Agents/human/Refuse": allocation,
        "Agents/human/Take": allocation,
        "Agents/robot/Refuse": allocation,
        "Agents/robot/Take": allocation,
    }
    assert tree["Seq"] == "Int32" and tree["Observed/Seq"] == "Int32"
    assert (
        tree["Status"] == "String" and tree["StepCount"] == "Int32" and tree["Elapsed"] == "Double"
    )
    assert (
        tree["State/B"] == "Int32"
        and tree["Step/Go"] == "Boolean"
        and tree["Robot/Vacuum"] == "Boolean"
    )
    assert tree["Blocks/b1/Support"] == "String" and tree["Observed/Commit"] == "Boolean"
    assert go is False and text == ""  # nothing dispatched before the run starts


def test_non_loopback_address_without_security_is_refused(tmp_path):
    executive = make_executive(tmp_path)
    with pytest.raises(UsageError, match="non-loopback address needs security"):
        TwinServer(executive, "0.0.0.0", 4840)
    with pytest.raises(UsageError, match="non-loopback"):
        TwinServer(executive, "192.168.1.20", 4840)
    TwinServer(executive, "::1", 0)  # loopback in any spelling is fine
    TwinServer(executive, "localhost", 0)
    executive.log.close()


STR = ua.VariantType.String
# (method, arguments, the code): with step 1 of plan 1 active
BAD_CALLS = [
    ("Done", [(99, I32), (1, I32)], "BadOutOfRange"),  # no such step
    ("Done", [(0, I32), (1, I32)], "BadOutOfRange"),
    ("Done", [(2, I32), (1, I32)], "BadInvalidArgument"),  # a real step, still waiting
    ("Done", [(1, I32), (0, I32)], "BadInvalidArgument"),  # no plan 0 ever was
    ("Done", [(1, I32), (2, I32)], "BadInvalidArgument"),  # a plan that is not yet
    ("Done", [(1, I32)], "BadArgumentsMissing"),  # names no plan
    ("Done", [(1, I32), (1, I32), (1, I32)], "BadTooManyArguments"),
    ("Done", [("1", STR), (1, I32)], "BadTypeMismatch"),
    ("Problem", [(7, I32), (1, I32)], "BadOutOfRange"),
    ("Problem", [(2, I32), (1, I32)], "BadInvalidArgument"),
    ("Observe", [([0] * 9, I32), ([0] * 5, I32), (0, I32)], "BadOutOfRange"),  # no table
    (
        "Observe",
        [([4, 5, 6, 7, 8, 0, 9, 0, 0], I32), ([1, 2, 3, 0, 0], I32)],
        "BadArgumentsMissing",
    ),
    (
        "Observe",
        [([4, 5, 6, 7, 8, 0, 9, 0, 0], I32), ([1, 2, 3, 0, 0], I32), (99, I32)],
        "BadInvalidArgument",
    ),  # seq ahead
]


def _frozen(view):
    return {k: v for k, v in view.items() if k not in ("elapsed",)}


def test_every_bad_write_is_refused_with_a_bad_code_and_changes_nothing(tmp_path):
    STR, BOOL = ua.VariantType.String, ua.VariantType.Boolean
    bad = [
        ("Ack/Done", 1, I32, "BadArgumentsMissing"),  # names no plan: the method does
        ("Ack/Done", "1", STR, "BadTypeMismatch"),
        ("Ack/Problem", 1, I32, "BadArgumentsMissing"),
        ("Observed/B", [0, 0, 0], I32, "BadInvalidArgument"),  # wrong length
        ("Observed/B", [4, 5, 6, 7, 8, 0, 9, 0, 99], I32, "BadInvalidArgument"),  # no block 99
        ("Observed/P", [1, 2], I32, "BadInvalidArgument"),
        ("Step/Go", True, BOOL, "BadUserAccessDenied"),  # read-only
        ("State/B", [0] * 9, I32, "BadUserAccessDenied"),
    ]

    async def main():
        executive = make_executive(tmp_path)
        door, running = await serve(executive)
        try:
            async with Twin(door.endpoint) as twin:
                while await twin.read("Step/Index") != 1:  # step 1 active
                    await asyncio.sleep(0.02)
                before, log_before = (
                    _frozen(executive.snapshot()),
                    (tmp_path / "run.jsonl").read_text(),
                )
                reads_before = {
                    p: await twin.read(p)
                    for p in ("Ack/Done", "Observed/B", "Observed/P", "Step/Go")
                }
                codes = [
                    (path, (await twin.write(path, value, kind)).name)
                    for path, value, kind, _ in bad
                ]
                calls = [
                    (name, (await twin.call(name, *arguments)).name)
                    for name, arguments, _ in BAD_CALLS
                ]
                # staged, then committed: b1 and b2 both on place 1 is no table at all
                codes.append(
                    (
                        "Observed/B",
                        (await twin.write("Observed/B", [4, 5, 6, 7, 8, 0, 9, 0, 0], I32)).name,
                    )
                )
                codes.append(
                    ("Observed/P", (await twin.write("Observed/P", [1, 1, 3, 0, 0], I32)).name)
                )
                codes.append(  # names no seq
                    ("Observed/Commit", (await twin.write("Observed/Commit", True, BOOL)).name)
                )
                for path, value in (
                    ("Observed/B", [4, 5, 6, 7, 8, 0, 9, 0, 0]),
                    ("Observed/P", [1, 1, 3, 0, 0]),
                    ("Observed/Seq", executive.seq),
                ):
                    codes.append((path, (await twin.write(path, value, I32)).name))
                codes.append(
                    ("Observed/Commit", (await twin.write("Observed/Commit", True, BOOL)).name)
                )
                after, log_after = (
                    _frozen(executive.snapshot()),
                    (tmp_path / "run.jsonl").read_text(),
                )
                reads_after = {
                    p: await twin.read(p) for p in ("Ack/Done", "Step/Go", "Observed/Commit")
                }
                return (
                    codes,
                    calls,
                    before,
                    after,
                    log_before,
                    log_after,
                    reads_before,
                    reads_after,
                )
        finally:
            await stop(executive, door, running)

    codes, calls, before, after, log_before, log_after, reads_before, reads_after = run(main())
    assert codes[: len(bad)] == [(path, code) for path, _, _, code in bad]
    assert calls == [(name, code) for name, _, code in BAD_CALLS]
    assert codes[len(bad) :] == [
        ("Observed/B", "Good"),
        ("Observed/P", "Good"),
        ("Observed/Commit", "BadArgumentsMissing"),
        ("Observed/B", "Good"),
        ("Observed/P", "Good"),
        ("Observed/Seq", "Good"),
        ("Observed/Commit", "BadOutOfRange"),
    ]
    assert after == before and log_after == log_before  # the executive changed nothing
    assert reads_after["Ack/Done"] == reads_before["Ack/Done"] == 0
    assert reads_after["Step/Go"] is True and reads_after["Observed/Commit"] is False


def test_a_deviation_written_over_opcua_replans(tmp_path):
    """The operator puts b6 on p5 instead of p4; the twin writes what it sees and commits."""

    async def main():
        async with step_one_active(tmp_path) as (executive, door, twin):
            codes = [
                (await twin.write("Observed/B", [4, 5, 0, 7, 8, 0, 9, 0, 0], I32)).name,
                (await twin.write("Observed/P", [1, 2, 3, 0, 6], I32)).name,
                (await twin.write("Observed/Seq", await twin.read("Seq"), I32)).name,
                (await twin.write("Observed/Commit", True, ua.VariantType.Boolean)).name,
            ]
            version = await twin.read("PlanVersion")
            # the Done the twin made for plan 1's step 1 arrives now: stale, nothing changes
            log = (tmp_path / "run.jsonl").read_bytes()
            stale = (await twin.done(1, version=1)).name
            assert (tmp_path / "run.jsonl").read_bytes() == log
            state, done = await drive_by_opcua(door.endpoint)
            return codes, version, stale, state

    codes, version, stale, state = run(main())
    assert codes == ["Good", "Good", "Good", "Good"] and version == 2
    assert stale == "BadInvalidState"
    assert state == ([4, 5, 0, 0, 7, 9, 0, 0, 0], [1, 2, 3, 6, 8])


def test_both_doors_at_once_done_over_http_shows_on_opcua(tmp_path):
    import urllib.request

    from blockworld.cell.doors.http import address, bind, make_server

    async def main():
        executive = make_executive(tmp_path)
        door = await TwinServer(executive, "127.0.0.1", 0).start()
        sock = bind("127.0.0.1", 0)
        http = make_server(executive, "secret", sock)
        serving = asyncio.create_task(http.serve(sockets=[sock]))
        running = asyncio.create_task(executive.run())
        base = f"http://{address(sock)}"

        def press(index):
            request = urllib.request.Request(
                f"{base}/api/steps/{index}/done",
                data=json.dumps({"plan_version": 1}).encode(),
                method="POST",
                headers={"Authorization": "Bearer secret", "Content-Type": "application/json"},
            )
            with urllib.request.urlopen(request, timeout=10) as answer:
                return answer.status

        def read_state():
            with urllib.request.urlopen(f"{base}/api/state?token=secret", timeout=10) as answer:
                return json.loads(answer.read())

        try:
            async with Twin(door.endpoint) as twin:
                changes = Changes()
                await subscribe(twin, ["Step/Index"], changes)
                while await twin.read("Step/Index") != 1:
                    await asyncio.sleep(0.02)
                status = await asyncio.to_thread(press, 1)  # Done over HTTP
                await asyncio.wait_for(_until(changes, "Step/Index", 0), 10)  # step 1 gone
                await asyncio.wait_for(
                    _until(changes, "Step/Index", 3), 10
                )  # after the robot, step 3
                ack = await twin.done(3)  # Done over OPC UA
                await asyncio.wait_for(executive.finished.wait(), 20)
                state = await asyncio.to_thread(read_state)
                return status, ack.name, [v for _, p, v in changes.seen], state
        finally:
            await executive.close()
            http.should_exit = True
            await asyncio.wait_for(serving, 5)
            sock.close()
            await door.close()
            running.cancel()
            await asyncio.gather(running, return_exceptions=True)

    status, ack, indices, state = run(main())
    assert status == 200 and ack == "Good"
    assert indices[:1] == [1] and 3 in indices and indices[-1] == 0
    assert state["status"] == "completed"
    assert [s["status"] for s in state["steps"]] == ["done"] * 4


async def _until(changes, path, value):
    while not any(p == path and v == value for _, p, v in changes.seen):
        changes.arrived.clear()
        await changes.arrived.wait()


PASSWORD = "correct-horse-battery"  # at least 12 characters, as the secure door needs


async def secure_client(
    endpoint,
    folder,
    name="twin",
    user=None,
    password=None,
    secure=True,
    mode=ua.MessageSecurityMode.SignAndEncrypt,
    server_certificate=None,
):
    """An asyncua client with a certificate of its own (`folder`/`name`-cert.der, made once)."""
    from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256

    client = Client(endpoint, timeout=30)  # a refusal must come at once, not as a timeout
    client.application_uri = f"urn:bwplan:test-{name}"
    if secure:
        key, cert = await client_certificate(folder, name)
        await client.set_security(
            SecurityPolicyBasic256Sha256,
            str(cert),
            str(key),
            mode=mode,
            server_certificate=server_certificate,
        )
    if user:
        client.set_user(user)
        client.set_password(password)
    return client


async def attempt(endpoint, folder, **kwargs):
    """Connect and read Status: its value, or the name of the error the connection met."""
    client = await secure_client(endpoint, folder, **kwargs)
    try:
        await client.connect()
    except Exception as err:  # asyncua raises its own or the OS's errors
        return type(err).__name__
    try:
        ns = await client.get_namespace_index("urn:bwplan:cell")
        return await client.get_node(ua.NodeId("Cell/Status", ns)).read_value()
    finally:
        await client.disconnect()


async def client_certificate(folder, name):
    """`name`'s key and certificate files, made once, for its application URI."""
    from asyncua.crypto.cert_gen import setup_self_signed_certificate
    from cryptography.x509.oid import ExtendedKeyUsageOID

    key, cert = folder / f"{name}-key.pem", folder / f"{name}-cert.der"
    await setup_self_signed_certificate(
        key,
        cert,
        f"urn:bwplan:test-{name}",
        "localhost",
        [ExtendedKeyUsageOID.CLIENT_AUTH],
        {"commonName": name},
    )
    return key, cert


async def trusted_client_certificate(folder, trust, name="twin"):
    """Make `name`'s certificate and put a copy in the trust folder, as a user would."""
    import shutil

    await client_certificate(folder, name)
    trust.mkdir(mode=0o700, parents=True, exist_ok=True)
    shutil.copy(folder / f"{name}-cert.der", trust / f"{name}.der")


def test_security_off_loopback_needs_basic256sha256_and_a_user(tmp_path):
    """Secure mode, as a non-loopback address gets it, tried on loopback (tests bind nothing
    else)."""
    from blockworld.cell.doors.opcua import certificate_paths

    async def main():
        executive = make_executive(tmp_path)
        security = Security("twin", PASSWORD, tmp_path / "config")
        await trusted_client_certificate(tmp_path, tmp_path / "config" / "trusted")
        door = await TwinServer(executive, "127.0.0.1", 0, security).start()
        try:
            endpoints = await Client(door.endpoint, timeout=5).connect_and_get_server_endpoints()
            offered = {
                (
                    e.SecurityPolicyUri.rsplit("#", 1)[-1],
                    e.SecurityMode.name,
                    tuple(t.TokenType.name for t in e.UserIdentityTokens),
                )
                for e in endpoints
            }
            results = {
                "no security": await attempt(door.endpoint, tmp_path, secure=False),
                "anonymous": await attempt(door.endpoint, tmp_path),
                "wrong password": await attempt(
                    door.endpoint, tmp_path, user="twin", password="guess-guess-guess"
                ),
                "right": await attempt(door.endpoint, tmp_path, user="twin", password=PASSWORD),
                # the password would travel in clear: a None channel serves discovery only
                "none channel, right user": await attempt(
                    door.endpoint, tmp_path, secure=False, user="twin", password=PASSWORD
                ),
                # a client that knows the server's certificate asks for Sign without looking
                "sign only": await attempt(
                    door.endpoint,
                    tmp_path,
                    user="twin",
                    password=PASSWORD,
                    mode=ua.MessageSecurityMode.Sign,
                    server_certificate=str(door.certificate),
                ),
            }
            key = certificate_paths(security)[0]
            modes = (stat.S_IMODE(key.stat().st_mode), stat.S_IMODE(key.parent.stat().st_mode))
            return offered, results, door.certificate, modes
        finally:
            await door.close()
            await executive.close()

    offered, results, certificate, modes = run(main())
    assert offered == {("Basic256Sha256", "SignAndEncrypt", ("UserName",))}
    assert results["right"] == "running"
    assert results["anonymous"] == "BadIdentityTokenRejected"
    assert results["wrong password"] == "BadUserAccessDenied"
    assert results["no security"] != "running"  # no endpoint without security at all
    assert results["none channel, right user"] == "BadSecurityPolicyRejected"
    assert results["sign only"] == "BadSecurityModeRejected"
    assert modes == (0o600, 0o700)
    assert certificate == tmp_path / "config" / "server-cert.der" and certificate.is_file()


def test_a_password_shorter_than_12_characters_is_refused():
    from blockworld.cell.doors.opcua import check_address

    with pytest.raises(UsageError, match="too short .5 characters, at least 12"):
        check_address("0.0.0.0", 4840, "twin", "s3cre")
    with pytest.raises(UsageError, match="too short"):
        check_address("127.0.0.1", 4840, "twin", "eleven-char")  # secure on loopback too
    assert check_address("0.0.0.0", 4840, "twin", "twelve-chars").password == "twelve-chars"
    with pytest.raises(UsageError, match="--opcua-trust needs the secure door"):
        check_address("127.0.0.1", 4840, None, None, trust="trusted")
    assert check_address("127.0.0.1", 4840, None, None) is None  # anonymous on loopback


@pytest.mark.slow  # several secure sessions: over 2 s
def test_an_unknown_client_certificate_is_refused_and_the_first_one_can_be_learnt(tmp_path):
    """Trust on first use stores the first client's certificate and says so; later unknown
    ones are BadCertificateUntrusted, with the password right, in every later run too; and a
    client cannot name a trusted certificate it does not hold."""
    trust = tmp_path / "trusted"
    said = []

    async def serve_with(first_use, name):
        run_folder = tmp_path / name
        run_folder.mkdir()
        executive = make_executive(run_folder)
        security = Security("twin", PASSWORD, tmp_path / "config", trust, first_use)
        door = await TwinServer(executive, "127.0.0.1", 0, security, said.append).start()
        return executive, door

    async def posing_as(endpoint, victim):
        """A client whose channel has its own certificate and whose CreateSession names the
        trusted `victim` certificate (public: anyone may copy it)."""
        client = await secure_client(endpoint, tmp_path, "mallory", "twin", PASSWORD)
        real = client.uaclient.create_session

        async def create_session(params):
            params.ClientCertificate = victim
            return await real(params)

        client.uaclient.create_session = create_session
        try:
            await client.connect()
        except Exception as err:
            return type(err).__name__
        await client.disconnect()
        return "running"

    async def main():
        results = {}
        executive, door = await serve_with(True, "first run")
        try:
            for who in ("first", "other", "first again"):
                name = "other" if who == "other" else "first"
                results[who] = await attempt(
                    door.endpoint, tmp_path, name=name, user="twin", password=PASSWORD
                )
        finally:
            await door.close()
            await executive.close()
        # a later run, the same folder: it learns no other, even when asked to
        executive, door = await serve_with(True, "later run")
        try:
            results["first, later"] = await attempt(
                door.endpoint, tmp_path, name="first", user="twin", password=PASSWORD
            )
            results["other, later"] = await attempt(
                door.endpoint, tmp_path, name="other", user="twin", password=PASSWORD
            )
            first = (tmp_path / "first-cert.der").read_bytes()
            results["posing"] = await posing_as(door.endpoint, first)
        finally:
            await door.close()
            await executive.close()
        return results

    results = run(main())
    assert results == {
        "first": "running",
        "other": "BadCertificateUntrusted",
        "first again": "running",
        "first, later": "running",
        "other, later": "BadCertificateUntrusted",
        "posing": "BadCertificateUntrusted",
    }
    stored = list(trust.iterdir())
    assert len(stored) == 1 and stored[0].read_bytes() == (tmp_path / "first-cert.der").read_bytes()
    assert stat.S_IMODE(trust.stat().st_mode) == 0o700
    learnt = [line for line in said if "trusted on first use" in line]
    assert len(learnt) == 1 and "test-first" in learnt[0] and str(stored[0]) in learnt[0]
    assert any(
        "trusts 1 client certificate(s): --opcua-trust-on-first-use learns no other" in line
        for line in said
    )


@pytest.mark.slow  # several secure sessions: over 2 s
def test_failed_activations_are_limited_to_5_a_minute_per_address(tmp_path, caplog):
    async def main():
        executive = make_executive(tmp_path)
        security = Security("twin", PASSWORD, tmp_path / "config")
        await trusted_client_certificate(tmp_path, tmp_path / "config" / "trusted")
        door = await TwinServer(executive, "127.0.0.1", 0, security).start()
        try:
            wrong = [
                await attempt(door.endpoint, tmp_path, user="twin", password=f"guess-{k:07d}")
                for k in range(5)
            ]
            # the sixth within the minute: refused unchecked, the right password too
            locked = await attempt(door.endpoint, tmp_path, user="twin", password=PASSWORD)
            return wrong, locked
        finally:
            await door.close()
            await executive.close()

    with caplog.at_level(logging.WARNING, logger="blockworld.cell.doors.opcua_access"):
        wrong, locked = run(main())
    assert wrong == ["BadUserAccessDenied"] * 5
    assert locked == "BadUserAccessDenied"
    lines = [r.getMessage() for r in caplog.records if r.name.endswith("opcua_access")]
    assert len(lines) == 5 and all("\n" not in line and "127.0.0.1" in line for line in lines)
    assert lines[:4] == ["OPC UA: failed activation for user 'twin' from 127.0.0.1"] * 4
    assert "5 failed activations from 127.0.0.1 within 60 s" in lines[4]


def test_attempts_forget_failures_older_than_the_window():
    from blockworld.cell.doors.opcua_access import Attempts

    now = [1000.0]
    attempts = Attempts(limit=5, window=60.0, clock=lambda: now[0])
    for _ in range(4):  # at 1000, 1010, 1020, 1030
        assert attempts.locked("10.0.0.7") == 0.0
        attempts.failed("10.0.0.7")
        now[0] += 10.0
    assert attempts.failed("10.0.0.7") == 5  # at 1040
    assert attempts.locked("10.0.0.7") == 20.0 and attempts.locked("10.0.0.8") == 0.0
    now[0] = 1059.0
    assert attempts.locked("10.0.0.7") == pytest.approx(1.0)
    now[0] = 1060.0  # the first failure leaves the window: one more try
    assert attempts.locked("10.0.0.7") == 0.0
    assert attempts.failed("10.0.0.7") == 5 and attempts.locked("10.0.0.7") == 10.0


@pytest.mark.slow
def test_bwplan_execute_opcua_is_driven_by_a_twin(tmp_path):
    """The command line: `bwplan execute --opcua 127.0.0.1:0` prints its endpoint; a twin runs
    it."""
    from aids.cell import Cell

    # no --exit-when-done: the server stays up after the run, so the twin reads "completed"
    cell = Cell(
        EXPERIMENT,
        "--opcua",
        "127.0.0.1:0",
        "--heuristic",
        "paper",
        "--speed",
        "100",
        "--log",
        tmp_path / "run.jsonl",
    )
    try:
        endpoint = cell.wait_for_line("opc ua: ").split(": ", 1)[1]
        assert endpoint.startswith("opc.tcp://127.0.0.1:") and endpoint.endswith("/bwplan/")
        state, done = run(drive_by_opcua(endpoint))
        cell.wait_for_line("run completed")
    finally:
        cell.stop()  # Ctrl-C
    assert cell.proc.returncode == 0  # the goal holds
    assert state == ([4, 5, 0, 0, 7, 9, 0, 0, 0], [1, 2, 3, 6, 8]) and done == {1, 3}


@pytest.mark.slow
def test_bwplan_execute_opcua_on_a_busy_port_is_one_line(tmp_path):
    import socket
    import subprocess
    import sys

    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        out = subprocess.run(
            [
                sys.executable,
                "-m",
                "blockworld",
                "execute",
                EXPERIMENT,
                "--opcua",
                f"127.0.0.1:{port}",
                "--http",
                "127.0.0.1:0",
                "--exit-when-done",
                "--log",
                str(tmp_path / "run.jsonl"),
            ],
            capture_output=True,
            text=True,
            timeout=60,
        )
    assert out.returncode == 2
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"bwplan: error: --opcua 127.0.0.1:{port}: ")
    assert "address already in use" in lines[0]


@pytest.mark.slow
@pytest.mark.parametrize("host", ["192.0.2.1", "no-such-host.invalid"])
def test_bwplan_execute_opcua_on_an_address_not_of_this_machine_is_one_line(tmp_path, host):
    # 192.0.2.1 is TEST-NET-1 (never a local address); .invalid never resolves
    import subprocess
    import sys

    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "blockworld",
            "execute",
            EXPERIMENT,
            "--opcua",
            f"{host}:0",
            "--opcua-user",
            "u",
            "--opcua-password",
            "a-password-of-24-letters",
            "--http",
            "127.0.0.1:0",
            "--exit-when-done",
            "--log",
            str(tmp_path / "run.jsonl"),
        ],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 2, out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"bwplan: error: --opcua {host}:0: ")


def test_a_second_done_for_the_same_step_is_refused(tmp_path):
    async def main():
        executive = make_executive(tmp_path, speed=1.0)  # the robot's step then takes 3 s
        door, running = await serve(executive)
        try:
            async with Twin(door.endpoint) as twin:
                while await twin.read("Step/Index") != 1:
                    await asyncio.sleep(0.02)
                first = (await twin.done(1)).name
                log = (tmp_path / "run.jsonl").read_text()
                second = (await twin.done(1)).name
                unchanged = (tmp_path / "run.jsonl").read_text() == log
                return (
                    first,
                    second,
                    unchanged,
                    await twin.read("Robot/Index"),
                    await twin.read("Robot/Busy"),
                )
        finally:
            await stop(executive, door, running)

    first, second, unchanged, robot_index, busy = run(main())
    assert (first, second, unchanged) == ("Good", "BadInvalidArgument", True)
    assert (robot_index, busy) == (2, True)  # the robot took over step 2


def test_problem_hands_the_operator_step_to_the_robot(tmp_path):
    async def main():
        executive = make_executive(tmp_path, speed=1.0)
        door, running = await serve(executive)
        try:
            async with Twin(door.endpoint) as twin:
                while await twin.read("Step/Index") != 1:
                    await asyncio.sleep(0.02)
                code = (await twin.call("Problem", (1, I32), (1, I32))).name
                for _ in range(100):
                    if await twin.read("Robot/Index") == 1:
                        break
                    await asyncio.sleep(0.02)
                return (
                    code,
                    await twin.read("Robot/Index"),
                    await twin.read("Step/Index"),
                    await twin.read("Step/Go"),
                    executive.snapshot()["steps"][0]["agent"],
                )
        finally:
            await stop(executive, door, running)

    assert run(main()) == ("Good", 1, 0, False, "robot")


def test_every_read_only_variable_gets_its_value_from_the_snapshot(tmp_path):
    from blockworld.cell.doors.opcua import _values
    from blockworld.cell.doors.variables import variables

    executive = make_executive(tmp_path)
    try:
        served = _values(executive.snapshot())
        tree = variables(executive.world.blocks, tuple(executive.cell.agents))
        assert set(served) == {v.path for v in tree if not v.writable}
        assert served["Blocks/b9/Support"] == "b7" and served["State/P"] == [1, 2, 3, 0, 0]
    finally:
        executive.log.close()


def test_an_observed_vector_not_written_is_the_current_state(tmp_path):
    """Write only Observed/B (equal to the cell) and Commit: it matches, nothing to replan;
    then only Observed/P with b6 on p5: a deviation from the current B, a new plan."""
    BOOL = ua.VariantType.Boolean

    async def main():
        async with step_one_active(tmp_path) as (executive, door, twin):
            view = executive.snapshot()
            codes = [
                (await twin.write("Observed/B", view["B"], I32)).name,
                (await twin.write("Observed/Seq", view["seq"], I32)).name,
                (await twin.write("Observed/Commit", True, BOOL)).name,
            ]
            version = executive.snapshot()["plan_version"]
            # the operator put b6 on p5; the twin sees only P change (B: b3 is free now)
            codes.append((await twin.write("Observed/B", [4, 5, 0, 7, 8, 0, 9, 0, 0], I32)).name)
            codes.append((await twin.write("Observed/Seq", view["seq"], I32)).name)
            codes.append((await twin.write("Observed/Commit", True, BOOL)).name)  # P not written
            after_half = executive.snapshot()["plan_version"]
            codes.append((await twin.write("Observed/P", [1, 2, 3, 0, 6], I32)).name)
            codes.append((await twin.write("Observed/B", [4, 5, 0, 7, 8, 0, 9, 0, 0], I32)).name)
            codes.append((await twin.write("Observed/Seq", view["seq"], I32)).name)
            codes.append((await twin.write("Observed/Commit", True, BOOL)).name)
            return (
                codes,
                version,
                after_half,
                executive.snapshot()["plan_version"],
                await twin.read("Observed/P"),
            )

    codes, version, after_half, final, shown = run(main())
    # B alone with b3 free and b6 nowhere is no table: refused, and the staging starts afresh
    assert codes == ["Good"] * 5 + ["BadOutOfRange"] + ["Good"] * 4
    assert version == 1 and after_half == 1 and final == 2
    assert list(shown) == [1, 2, 3, 0, 6]  # read back: what the next commit starts from
