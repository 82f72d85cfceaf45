"""The OPC UA door into the executive: what Visual Components (or any twin) pairs with.

`opc.tcp://HOST:PORT/bwplan/`, namespace `urn:bwplan:cell`, the variables and methods of
`cell.variables` under Objects/Cell, and an object per agent of the cell file under
Objects/Cell/Agents (its variables, and the methods `Refuse` and `Take`). The door holds no
state of its own beyond what a client staged in Observed/B, Observed/P and Observed/Seq before
writing Observed/Commit: every value it serves comes from the executive's snapshot, pushed on
each executive event, and every method call and write a client makes goes to the executive
(the same checks as the HTTP API), answered with Good or a Bad code (`BAD_CODES`, the one
place that maps the executive's refusals) and changing nothing when Bad. A client acts through
the methods, each naming the plan (`Done(Step, PlanVersion)`, `Problem(Step, PlanVersion)`),
the allocation too (an agent's `Refuse(Step, PlanVersion, AllocationVersion)` and `Take(...)`)
or the state (`Observe(B, P, Seq)`) it acts on; a write to Ack/Done or Ack/Problem names no
plan and is refused with BadArgumentsMissing (the variables' descriptions name the method).

Writes are intercepted where asyncua's client writes enter the address space
(`AttributeService.write`), so a refused write never reaches the node: a subscribed client
sees no change, and the writer gets the Bad code as the write's result.

Security: a loopback address serves anonymous clients without security. Any other address
needs a user name and a password of at least 12 characters and serves only Basic256Sha256
with SignAndEncrypt, with a certificate made on first use in the user's config directory
(`certificate_paths`); a client's certificate must be in the trust folder and its failed
activations are limited per address (`doors.opcua_access`).
"""

from __future__ import annotations

import asyncio
import contextlib
import ipaddress
import logging
import os
import socket
from collections.abc import AsyncIterator, Awaitable, Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from asyncua import Server, ua
from asyncua.common.utils import Buffer, ServiceError
from asyncua.crypto.permission_rules import User, UserRole
from asyncua.crypto.security_policies import SecurityPolicyNone
from asyncua.server import binary_server_asyncio
from asyncua.server.address_space import AttributeService
from asyncua.server.uaprocessor import UaProcessor
from asyncua.ua.ua_binary import nodeid_from_binary, struct_from_binary, uatcp_to_binary
from cryptography import x509

from ...errors import UsageError
from ..run.errors import (
    BadRequest,
    CannotReallocate,
    CellError,
    LogUnavailable,
    NotActive,
    NotPhysical,
    Stale,
    UnknownStep,
    Unnamed,
)
from .door import Door
from .opcua_access import PEER, ClientTrust, OneUser, check_password, private_folder
from .variables import (
    AGENTS,
    BOOLEAN,
    DOUBLE,
    INT32,
    NAMESPACE,
    PATH,
    ROOT,
    STRING,
    Method,
    Variable,
    agent_methods,
    methods,
    variables,
)

if TYPE_CHECKING:
    from ..run.executive import Executive
    from ..run.view import Snapshot

# asyncua is not followed by mypy (pyproject.toml: its annotations refuse the plain ints and
# strings its own API takes), so its names are untyped here: the codes are given their type once.
GOOD: int = ua.StatusCodes.Good
BAD_TYPE_MISMATCH: int = ua.StatusCodes.BadTypeMismatch
BAD_INVALID_ARGUMENT: int = ua.StatusCodes.BadInvalidArgument
BAD_OUT_OF_RANGE: int = ua.StatusCodes.BadOutOfRange
BAD_INVALID_STATE: int = ua.StatusCodes.BadInvalidState
BAD_ARGUMENTS_MISSING: int = ua.StatusCodes.BadArgumentsMissing
BAD_TOO_MANY_ARGUMENTS: int = ua.StatusCodes.BadTooManyArguments
BAD_RESOURCE_UNAVAILABLE: int = ua.StatusCodes.BadResourceUnavailable
BAD_REQUEST_NOT_ALLOWED: int = ua.StatusCodes.BadRequestNotAllowed

# The executive's refusals as OPC UA status codes: the only place they are mapped.
BAD_CODES: dict[type[CellError], int] = {
    UnknownStep: BAD_OUT_OF_RANGE,  # no such step in the current plan
    NotActive: BAD_INVALID_ARGUMENT,  # a real step, but not one that takes this now
    BadRequest: BAD_INVALID_ARGUMENT,  # wrong type, length or value
    NotPhysical: BAD_OUT_OF_RANGE,  # a state no table can be in
    Stale: BAD_INVALID_STATE,  # made for another plan, or from a state since changed
    Unnamed: BAD_ARGUMENTS_MISSING,  # names no plan version or seq
    LogUnavailable: BAD_RESOURCE_UNAVAILABLE,  # the log took no write: the run waits
    CannotReallocate: BAD_REQUEST_NOT_ALLOWED,  # the step cannot change agent (the reason logged)
}
VARIANTS = {
    INT32: ua.VariantType.Int32,
    DOUBLE: ua.VariantType.Double,
    STRING: ua.VariantType.String,
    BOOLEAN: ua.VariantType.Boolean,
}
LOOPBACK_NAMES = {"localhost"}
ELAPSED_PERIOD = 0.5  # s between Elapsed updates
_log = logging.getLogger(__name__)
# asyncua logs its own warnings and tracebacks (a busy port, a client's odd request); keep them
# off bwplan's stderr unless the user configures logging (bwplan reports errors in one line).
logging.getLogger("asyncua").addHandler(logging.NullHandler())


def bad_code(error: CellError) -> int:
    for kind, code in BAD_CODES.items():
        if isinstance(error, kind):
            return code
    return BAD_INVALID_ARGUMENT


def is_loopback(host: str) -> bool:
    if host in LOOPBACK_NAMES:
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class Security:
    """What a non-loopback address needs: one user, the folder of the server's certificate,
    and the folder of the client certificates it trusts."""

    user: str
    password: str
    directory: Path | None = None  # default: the user's config directory
    trust: Path | None = None  # default: `trusted/` in `directory`
    first_use: bool = False  # an empty trust folder learns the first client certificate


def config_directory() -> Path:
    base = os.environ.get("XDG_CONFIG_HOME") or os.path.join(os.path.expanduser("~"), ".config")
    return Path(base) / "bwplan" / "opcua"


def certificate_paths(security: Security) -> tuple[Path, Path]:
    directory = security.directory or config_directory()
    return directory / "server-key.pem", directory / "server-cert.der"


def trust_folder(security: Security) -> Path:
    return security.trust or (security.directory or config_directory()) / "trusted"


# AttributeService.write's default user, the same as asyncua's.
_SERVER_USER = User(role=UserRole.Admin)


# The two subclasses ignore [misc]: asyncua's classes are untyped to mypy (see above).
class _GuardedWrites(AttributeService):  # type: ignore[misc]
    """Client writes to the door's writable variables go to `handler` (async, returns a
    status code); every other write takes asyncua's ordinary path."""

    def __init__(
        self,
        aspace: object,
        handled: dict[ua.NodeId, Variable],
        handler: Callable[[Variable, ua.DataValue], Awaitable[int]],
    ) -> None:
        super().__init__(aspace)
        self._handled, self._handler = handled, handler

    async def write(
        self, params: ua.WriteParameters, user: User = _SERVER_USER
    ) -> list[ua.StatusCode]:
        results: list[ua.StatusCode] = []
        for item in params.NodesToWrite:
            variable = self._handled.get(item.NodeId)
            if variable is not None and item.AttributeId == ua.AttributeIds.Value:
                results.append(ua.StatusCode(await self._handler(variable, item.Value)))
            else:
                single = ua.WriteParameters(NodesToWrite=[item])
                results += await super().write(single, user)
        return results


DISCOVERY = (
    ua.NodeId(ua.ObjectIds.GetEndpointsRequest_Encoding_DefaultBinary),
    ua.NodeId(ua.ObjectIds.FindServersRequest_Encoding_DefaultBinary),
)
CREATE_SESSION = ua.NodeId(ua.ObjectIds.CreateSessionRequest_Encoding_DefaultBinary)


class _SecureChannels(UaProcessor):  # type: ignore[misc]
    """asyncua's per-connection processor, with three refusals it lacks (asyncua 2.1):

    - a channel whose policy and mode the server does not offer (Sign when only
      SignAndEncrypt is) is answered at once with an Error message and closed, where
      asyncua raises inside its reader and leaves the client waiting for its timeout;
    - a SecurityPolicy None channel on a server that offers no None endpoint serves
      discovery (GetEndpoints, FindServers: how a client learns the secure endpoint) and
      nothing else, where asyncua would let it create and activate a session, the user
      name token's password in clear;
    - a session on a secure channel whose own certificate the server's validator refuses,
      where asyncua checks only the certificate the CreateSession request names (a client
      can name a trusted one it does not hold).

    It also tells the user manager whose message it is (`PEER`: asyncua passes no address).
    """

    def _offers(self, uri: str, mode: int | None = None) -> bool:
        return any(policy.matches(uri, mode) for policy in self._connection._policies)

    def open_secure_channel(
        self, algohdr: ua.AsymmetricAlgorithmHeader, seqhdr: ua.SequenceHeader, body: Buffer
    ) -> None:
        if not self._connection.is_open():
            request = struct_from_binary(ua.OpenSecureChannelRequest, body.copy())
            uri, mode = algohdr.SecurityPolicyURI, request.Parameters.SecurityMode
            none = uri == SecurityPolicyNone.URI and mode == ua.MessageSecurityMode.None_
            if not none and not self._offers(uri, mode):
                code = (
                    ua.StatusCodes.BadSecurityModeRejected
                    if self._offers(uri)
                    else ua.StatusCodes.BadSecurityPolicyRejected
                )
                error = ua.ErrorMessage(ua.StatusCode(code), f"not offered: {uri} {mode.name}")
                self._transport.write(uatcp_to_binary(ua.MessageType.Error, error))
                self._transport.close()
                return
        super().open_secure_channel(algohdr, seqhdr, body)

    def _refuse(self, seqhdr: ua.SequenceHeader, header: ua.RequestHeader, code: int) -> bool:
        fault = ua.ServiceFault()
        fault.ResponseHeader.ServiceResult = ua.StatusCode(code)
        self.send_response(header.RequestHandle, seqhdr, fault)
        return False  # and close the connection

    async def process_message(self, seqhdr: ua.SequenceHeader, body: Buffer) -> bool:
        PEER.set(str(self.name[0]) if self.name else "")
        policy = self._connection.security_policy
        peek = body.copy()
        typeid = nodeid_from_binary(peek)
        if policy.URI == SecurityPolicyNone.URI and not self._offers(SecurityPolicyNone.URI):
            if typeid not in DISCOVERY:
                header = struct_from_binary(ua.RequestHeader, peek)
                return self._refuse(seqhdr, header, ua.StatusCodes.BadSecurityPolicyRejected)
        validator = self.iserver.certificate_validator
        if typeid == CREATE_SESSION and validator is not None and policy.peer_certificate:
            header = struct_from_binary(ua.RequestHeader, peek)
            params = struct_from_binary(ua.CreateSessionParameters, peek)
            try:
                await validator(
                    x509.load_der_x509_certificate(policy.peer_certificate),
                    params.ClientDescription,
                )
            except ServiceError as err:
                return self._refuse(seqhdr, header, err.code)
        handled: bool = await super().process_message(seqhdr, body)
        return handled


# Installed where asyncua's TCP server makes each connection's processor: a replaced private
# part, hence the pinned asyncua versions (pyproject.toml) that the tests run against.
binary_server_asyncio.UaProcessor = _SecureChannels


def _values(view: Snapshot) -> dict[str, object]:
    """Every read-only variable's value from one snapshot of the executive."""
    steps, blocks = view["steps"], [b["name"] for b in view["blocks"]]
    names = blocks + view["places"]
    supports: dict[str, str] = {}
    for location, number in enumerate(view["B"] + view["P"]):
        if number:
            supports[blocks[number - 1]] = names[location]
    values: dict[str, object] = {
        "Status": view["status"],
        "PlanVersion": view["plan_version"],
        "Seq": view["seq"],
        "StepCount": len(steps),
        "Makespan": float(view["planned"]),
        "Elapsed": float(view["elapsed"]),
        "AllocationVersion": view["allocation_version"],
        "State/B": view["B"],
        "State/P": view["P"],
        "Goal/B": view["goal"]["B"],
        "Goal/P": view["goal"]["P"],
    }
    for block in view["blocks"]:
        values[f"Blocks/{block['name']}/Support"] = supports.get(block["name"], "")
        values[f"Blocks/{block['name']}/Colour"] = block["colour"] or ""
    busy = ("active", "failed")
    # a team's first operator's and first robot's step under way (the only ones in a cell of two)
    human = next((s for s in steps if s["role"] == "human" and s["status"] in busy), None)
    robot = next((s for s in steps if s["role"] == "robot" and s["status"] in busy), None)
    for prefix, step in (("Step", human), ("Robot", robot)):
        values[f"{prefix}/Index"] = step["index"] if step else 0
        values[f"{prefix}/Block"] = step["block"] if step else ""
        values[f"{prefix}/From"] = step["from"] if step else ""
        values[f"{prefix}/To"] = step["to"] if step else ""
    values["Step/Agent"] = human["agent"] if human else ""
    values["Step/Text"] = human["text"] if human else ""
    values["Step/Go"] = bool(human and human["status"] == "active" and view["status"] == "running")
    moving = bool(robot and robot["status"] == "active")
    values["Robot/Go"] = moving and view["status"] == "running"
    values["Robot/Busy"] = moving
    values["Robot/Vacuum"] = moving  # commanded for the whole pick-and-place
    for agent in view["agents"]:
        at, now = f"{AGENTS}/{agent['name']}", agent["now"]
        step = steps[now - 1] if now else None
        values[f"{at}/Role"] = agent["role"]
        values[f"{at}/Step"] = now or 0
        values[f"{at}/Text"] = step["text"] if step else ""
        values[f"{at}/Go"] = bool(
            step and step["status"] == "active" and view["status"] == "running"
        )
        values[f"{at}/Next"] = list(agent["next"])
    return values


def check_address(
    host: str,
    port: int,
    user: str | None,
    password: str | None,
    trust: str | None = None,
    first_use: bool = False,
) -> Security | None:
    """The security an address needs: None on loopback; else a user, a password of at least
    MIN_PASSWORD characters and the trust folder; UsageError otherwise."""
    if user is None and password is None and is_loopback(host):
        if trust is not None or first_use:
            flag = "--opcua-trust" if trust is not None else "--opcua-trust-on-first-use"
            raise UsageError(f"{flag} needs the secure door: give --opcua-user and the password")
        return None
    if not user or not password:
        raise UsageError(
            f"--opcua {host}:{port}: a non-loopback address needs security: give "
            "--opcua-user and --opcua-password (Basic256Sha256, SignAndEncrypt)"
        )
    check_password(password, f"--opcua {host}:{port}")
    return Security(user, password, trust=Path(trust) if trust else None, first_use=first_use)


def door(host: str, port: int, security: Security | None, say: Callable[[str], None]) -> Door:
    """`bwplan execute --opcua HOST:PORT`: a door for `cell.run`: `door(executive, tasks)` is
    an async context manager that listens inside (its work a task of `tasks`) and says where."""

    @contextlib.asynccontextmanager
    async def opened(executive: Executive, tasks: asyncio.TaskGroup) -> AsyncIterator[TwinServer]:
        twin = await TwinServer(executive, host, port, security, say).start(tasks)
        try:
            if twin.certificate is not None:
                say(f"opc ua certificate: {twin.certificate}")
            say(f"opc ua: {twin.endpoint}")
            yield twin
        finally:
            await twin.close()

    return opened


class TwinServer:
    """`async with TwinServer(executive, host, port) as twin:` serves inside (or `await
    start()` ... `await close()`)."""

    def __init__(
        self,
        executive: Executive,
        host: str = "127.0.0.1",
        port: int = 4840,
        security: Security | None = None,
        say: Callable[[str], None] = _log.warning,
    ) -> None:
        """`say`: what the door tells the user (the trust folder, a certificate learnt)."""
        if not is_loopback(host) and security is None:
            raise UsageError(
                f"--opcua {host}:{port}: a non-loopback address needs security: give "
                "--opcua-user and --opcua-password (Basic256Sha256, SignAndEncrypt)"
            )
        self.executive, self.host, self.port, self.security = executive, host, port, security
        self.say = say
        self.agents = tuple(executive.cell.agents)
        self.tree = variables(executive.world.blocks, self.agents)
        self._kinds = {v.path: VARIANTS[v.type] for v in self.tree}
        self.server: Server | None = None
        self.nodes: dict[str, ua.NodeId] = {}
        self.certificate: Path | None = None
        self._served: dict[str, object] = {}
        self._staged: dict[str, object] = {}
        self._tasks: list[asyncio.Task[None]] = []

    @property
    def endpoint(self) -> str:
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"opc.tcp://{host}:{self.port}{PATH}"

    async def __aenter__(self) -> TwinServer:
        return await self.start()

    async def __aexit__(self, *exc: object) -> None:
        await self.close()

    async def start(self, tasks: asyncio.TaskGroup | None = None) -> TwinServer:
        """Listen; the door's background work runs as tasks of `tasks` (default: the loop's)."""
        if self.port == 0:
            try:
                self.port = _free_port(self.host)
            except OSError as err:  # an address not of this machine, a name that does not resolve
                raise UsageError(
                    f"--opcua {self.host}:{self.port}: {err.strerror or err}"
                ) from None
        server = Server()
        await server.init()
        server.set_endpoint(self.endpoint)
        server.set_server_name("bwplan cell")
        await server.set_application_uri("urn:bwplan:server")
        if self.security is None:
            server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
            server.set_identity_tokens([ua.AnonymousIdentityToken])
        else:
            await self._secure(server, self.security)
        namespace = await server.register_namespace(NAMESPACE)
        await self._build(server, namespace)
        handled = {self.nodes[v.path]: v for v in self.tree if v.writable}
        server.iserver.attribute_service = _GuardedWrites(
            server.iserver.aspace, handled, self._write
        )
        self.server = server
        view = self.executive.snapshot()
        self._staged = {}
        await self._publish(view)
        await self._show_observed(view)
        try:
            await server.start()
        except OSError as err:
            raise UsageError(f"--opcua {self.host}:{self.port}: {err.strerror or err}") from None
        spawn = tasks.create_task if tasks is not None else asyncio.create_task
        self._tasks = [spawn(self._follow()), spawn(self._tick())]
        return self

    async def _secure(self, server: Server, security: Security) -> None:
        from asyncua.crypto.cert_gen import setup_self_signed_certificate
        from cryptography.x509.oid import ExtendedKeyUsageOID

        key, cert = certificate_paths(security)
        private_folder(key.parent)
        await setup_self_signed_certificate(
            key,
            cert,
            "urn:bwplan:server",
            socket.gethostname(),
            [ExtendedKeyUsageOID.SERVER_AUTH],
            {"commonName": "bwplan cell"},
        )
        key.chmod(0o600)  # inside a 0700 folder, so never readable by others even before
        await server.load_certificate(str(cert))
        await server.load_private_key(str(key))
        self.certificate = cert
        server.set_security_policy([ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt])
        server.set_identity_tokens([ua.UserNameIdentityToken])
        server.iserver.set_user_manager(OneUser(security.user, security.password))
        trust = ClientTrust(trust_folder(security), security.first_use, self.say)
        server.set_certificate_validator(await trust.load())

    async def _build(self, server: Server, ns: int) -> None:
        folders = {"": await server.nodes.objects.add_object(ua.NodeId(ROOT, ns), f"{ns}:{ROOT}")}
        folders[AGENTS] = await folders[""].add_folder(
            ua.NodeId(f"{ROOT}/{AGENTS}", ns), f"{ns}:{AGENTS}"
        )
        for name in self.agents:  # an object, not a folder: its methods are called on it
            folders[f"{AGENTS}/{name}"] = await folders[AGENTS].add_object(
                ua.NodeId(f"{ROOT}/{AGENTS}/{name}", ns), f"{ns}:{name}"
            )
        for variable in self.tree:
            parts = variable.path.split("/")
            parent = ""
            for depth in range(1, len(parts)):
                path = "/".join(parts[:depth])
                if path not in folders:
                    folders[path] = await folders[parent].add_folder(
                        ua.NodeId(f"{ROOT}/{path}", ns), f"{ns}:{parts[depth - 1]}"
                    )
                parent = path
            kind = VARIANTS[variable.type]
            initial = (
                []
                if variable.array
                else {INT32: 0, DOUBLE: 0.0, STRING: "", BOOLEAN: False}[variable.type]
            )
            node = await folders[parent].add_variable(
                ua.NodeId(variable.node_id, ns),
                f"{ns}:{parts[-1]}",
                ua.Variant(initial, kind),
                varianttype=kind,
            )
            if variable.array:
                await node.write_attribute(
                    ua.AttributeIds.ValueRank, ua.DataValue(ua.Variant(1, ua.VariantType.Int32))
                )
            if variable.meaning:
                await node.write_attribute(
                    ua.AttributeIds.Description,
                    ua.DataValue(
                        ua.Variant(ua.LocalizedText(variable.meaning), ua.VariantType.LocalizedText)
                    ),
                )
            if variable.writable:
                await node.set_writable()
            self.nodes[variable.path] = node.nodeid
        for method in methods() + agent_methods(self.agents):
            parent = folders[f"{AGENTS}/{method.agent}" if method.agent else ""]
            await parent.add_method(
                ua.NodeId(method.node_id, ns),
                f"{ns}:{method.name}",
                self._method(method),
                [_argument(a.name, VARIANTS[a.type].value, a.array) for a in method.arguments],
                [],
            )

    async def _set(self, path: str, value: object) -> None:
        if self.server is None:
            raise RuntimeError("the OPC UA door is not started")
        await self.server.write_attribute_value(
            self.nodes[path], ua.DataValue(ua.Variant(value, self._kinds[path]))
        )

    async def _publish(self, view: Snapshot) -> None:
        """Write every read-only value that changed (unchanged ones notify nobody)."""
        for path, value in _values(view).items():
            if self._served.get(path) != value:
                self._served[path] = value
                await self._set(path, value)

    async def _follow(self) -> None:
        async for item in self.executive.subscribe():
            if item is not None:  # None is a keepalive, never sent without one asked
                await self._publish(item["state"])

    async def _tick(self) -> None:
        """Elapsed goes on between events; any change missed while subscribing shows here."""
        while True:
            await asyncio.sleep(ELAPSED_PERIOD)
            await self._publish(self.executive.snapshot())

    # ------------------------------------------------------------ client calls and writes
    def _method(self, method: Method) -> Callable[..., Awaitable[list[ua.Variant] | ua.StatusCode]]:
        """asyncua's handler of one method: arguments checked, then the executive."""

        async def call(parent: ua.NodeId, *args: ua.Variant) -> list[ua.Variant] | ua.StatusCode:
            wanted = method.arguments
            if len(args) != len(wanted):
                code = BAD_ARGUMENTS_MISSING if len(args) < len(wanted) else BAD_TOO_MANY_ARGUMENTS
                return ua.StatusCode(code)
            values = []
            for argument, variant in zip(wanted, args, strict=True):
                if (
                    not isinstance(variant, ua.Variant)
                    or variant.VariantType != VARIANTS[argument.type]
                    or isinstance(variant.Value, list) != argument.array
                ):
                    return ua.StatusCode(BAD_TYPE_MISMATCH)
                values.append(variant.Value)
            try:
                if method.name == "Done":
                    await self.executive.done(values[0], values[1], by="opcua")
                elif method.name == "Refuse":
                    await self.executive.refuse(values[0], values[1], values[2], method.agent)
                elif method.name == "Take":
                    await self.executive.take(values[0], method.agent, values[1], values[2])
                elif method.name == "Problem":
                    await self.executive.problem(values[0], "reported over OPC UA", values[1])
                else:  # Observe
                    await self.executive.observe(values[0], values[1], values[2])
            except CellError as error:
                _log.info("OPC UA call %s refused: %s", method.name, error)
                return ua.StatusCode(bad_code(error))
            return []

        return call

    async def _write(self, variable: Variable, value: ua.DataValue) -> int:
        """One client write: through the executive, Good or a Bad code; nothing changes on Bad."""
        variant = value.Value
        if (
            variant is None
            or variant.VariantType != VARIANTS[variable.type]
            or isinstance(variant.Value, list) != variable.array
        ):
            return BAD_TYPE_MISMATCH
        data = variant.Value
        try:
            if variable.refused:
                raise Unnamed(variable.refused)
            if variable.path in ("Observed/B", "Observed/P"):
                self._check_vector(variable.path, data)
                self._staged[variable.path] = list(data)
            elif variable.path == "Observed/Seq":
                self._staged[variable.path] = data
            elif variable.path == "Observed/Commit" and data:
                await self._commit_observed()
        except CellError as error:
            _log.info("OPC UA write to %s refused: %s", variable.path, error)
            return bad_code(error)
        if variable.path != "Observed/Commit":  # a trigger reads back false
            await self._set(variable.path, data)
        return GOOD

    async def _commit_observed(self) -> None:
        """Observed/B and Observed/P as written since the last commit, seen from the state at
        Observed/Seq (which must be written: Unnamed otherwise); a vector not written counts
        as the state the cell is in now. Each commit starts the staging afresh."""
        view = self.executive.snapshot()
        staged, self._staged = self._staged, {}
        try:
            await self.executive.observe(
                staged.get("Observed/B", view["B"]),
                staged.get("Observed/P", view["P"]),
                staged.get("Observed/Seq"),
            )
        finally:
            await self._show_observed(self.executive.snapshot())

    async def _show_observed(self, view: Snapshot) -> None:
        """Observed/B, Observed/P, Observed/Seq read back what a commit would start from: the
        state now."""
        for path, value in (
            ("Observed/B", view["B"]),
            ("Observed/P", view["P"]),
            ("Observed/Seq", view["seq"]),
        ):
            await self._set(path, value)

    def _check_vector(self, path: str, data: list[int]) -> None:
        world = self.executive.world
        size, what = (world.n, "block") if path == "Observed/B" else (world.m, "place")
        if len(data) != size:
            raise BadRequest(f"{path} must have {size} entries (one per {what}), got {len(data)}")
        for k, entry in enumerate(data):
            if not 0 <= entry <= world.n:
                raise BadRequest(f"{path}[{k}] must be a block number 0..{world.n}, got {entry}")

    async def close(self) -> None:
        for task in self._tasks:
            task.cancel()
        await asyncio.gather(*self._tasks, return_exceptions=True)
        self._tasks = []
        if self.server is not None:
            await self.server.stop()
            self.server = None


def _argument(name: str, kind: int, array: bool) -> ua.Argument:
    """A method's input argument as OPC UA describes it (scalar, or a one-dimensional array)."""
    argument = ua.Argument()
    argument.Name = name
    argument.DataType = ua.NodeId(kind)
    argument.ValueRank = 1 if array else -1
    argument.ArrayDimensions = [0] if array else []
    return argument


def _free_port(host: str) -> int:
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as probe:
        probe.bind((host, 0))
        port: int = probe.getsockname()[1]
        return port
