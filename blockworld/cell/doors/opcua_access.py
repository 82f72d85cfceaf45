"""Who may open a session on the secure OPC UA door: a client whose certificate is trusted,
with the password, and not guessing.

- **Trusted certificates.** The client certificates in a trust folder (`--opcua-trust DIR`,
  DER or PEM; self-signed, or issued by a CA certificate there), checked with asyncua's own
  `CertificateValidator` and `TrustStore` (asyncua.crypto): within its validity, naming the
  client's application URI, trusted. Anything else is refused with BadCertificateUntrusted
  (or the validator's other Bad code) before a session exists, so an unknown client never
  gets to try a password. With `--opcua-trust-on-first-use` and an empty folder, the first
  certificate a client presents is stored there, said, and trusted; later unknown ones are
  refused.
- **Few guesses.** `Attempts` allows at most `MAX_FAILURES` failed activations per client
  address within `WINDOW` seconds; beyond, every activation from that address is refused
  unchecked (the right password too, so a guess learns nothing) until the oldest failure
  leaves the window. Each failure is logged, the lock once.
"""

from __future__ import annotations

import asyncio
import contextvars
import hashlib
import logging
import os
import re
import secrets
import time
from collections import OrderedDict, deque
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ...errors import UsageError

MIN_PASSWORD = 12  # characters
MAX_FAILURES = 5  # failed activations per address ...
WINDOW = 60.0  # ... within this many seconds
MAX_ADDRESSES = 10_000  # addresses remembered at once (the oldest forgotten first)
_log = logging.getLogger(__name__)
# asyncua's TrustStore logs every untrusted certificate with a traceback (logger
# "asyncuagds.validate"); the refusal is logged here in one line instead.
logging.getLogger("asyncuagds").addHandler(logging.NullHandler())
# The address of the client whose message the OPC UA door is processing: set per message by
# the door's connection processor, read by the user manager (asyncua passes it no address).
PEER: contextvars.ContextVar[str] = contextvars.ContextVar("bwplan_opcua_peer", default="")


def check_password(password: str, where: str) -> None:
    if len(password) < MIN_PASSWORD:
        raise UsageError(
            f"{where}: the OPC UA password is too short ({len(password)} characters, at "
            f"least {MIN_PASSWORD}): make one with "
            "`python3 -c 'import secrets; print(secrets.token_urlsafe(16))'`"
        )


class Attempts:
    """Failed activations per client address, at most `limit` within `window` seconds."""

    def __init__(
        self,
        limit: int = MAX_FAILURES,
        window: float = WINDOW,
        clock: Callable[[], float] = time.monotonic,
    ) -> None:
        self.limit, self.window, self.clock = limit, window, clock
        self._failures: OrderedDict[str, deque[float]] = OrderedDict()

    def _recent(self, address: str) -> deque[float]:
        now = self.clock()
        for known in list(self._failures):  # forget what left the window (oldest first)
            times = self._failures[known]
            while times and now - times[0] >= self.window:
                times.popleft()
            if not times:
                del self._failures[known]
        return self._failures.get(address, deque())

    def locked(self, address: str) -> float:
        """Seconds until `address` may try again (0: now)."""
        times = self._recent(address)
        if len(times) < self.limit:
            return 0.0
        return max(0.0, self.window - (self.clock() - times[0]))

    def failed(self, address: str) -> int:
        """Count one failure of `address`; its failures within the window."""
        times = self._recent(address)
        times.append(self.clock())
        self._failures[address] = times
        self._failures.move_to_end(address)
        while len(self._failures) > MAX_ADDRESSES:
            self._failures.popitem(last=False)
        return len(times)


class OneUser:
    """asyncua user manager: the one configured user, nobody else (no anonymous access), and
    no more than `Attempts` allows from one address."""

    def __init__(self, user: str, password: str, attempts: Attempts | None = None) -> None:
        from asyncua.crypto.permission_rules import User, UserRole

        self._user, self._password = user.encode(), password.encode()
        self._granted = User(role=UserRole.User, name=user)
        self.attempts = attempts or Attempts()

    def get_user(
        self,
        iserver: object,
        username: str | None = None,
        password: str | None = None,
        certificate: object = None,
    ) -> Any:
        address = PEER.get() or "an unknown address"
        if self.attempts.locked(address):
            return None  # refused unchecked: the lock was logged when it began
        right = secrets.compare_digest((username or "").encode(), self._user)
        right &= secrets.compare_digest((password or "").encode(), self._password)
        if right:
            return self._granted
        count = self.attempts.failed(address)
        shown = (username or "")[:40].encode("ascii", "backslashreplace").decode()
        if count >= self.attempts.limit:
            _log.warning(
                "OPC UA: %d failed activations from %s within %g s: its activations are "
                "refused for %g s",
                count,
                address,
                self.attempts.window,
                self.attempts.locked(address),
            )
        else:
            _log.warning("OPC UA: failed activation for user %r from %s", shown, address)
        return None


def fingerprint(der: bytes) -> str:
    return hashlib.sha256(der).hexdigest()


def common_name(certificate: Any) -> str:
    from cryptography import x509

    names = certificate.subject.get_attributes_for_oid(x509.NameOID.COMMON_NAME)
    return str(names[0].value) if names else "(no common name)"


class ClientTrust:
    """The client certificates the secure door accepts: a certificate validator for asyncua
    (`await trust(certificate, application_description)`, a ServiceError when refused)."""

    def __init__(self, folder: Path, first_use: bool, say: Callable[[str], None]) -> None:
        self.folder, self.first_use, self.say = folder, first_use, say
        self._lock = asyncio.Lock()
        self._validator: Any = None
        self._store: Any = None
        self.count = 0  # certificates in the folder

    def _files(self) -> list[Path]:
        return sorted(
            p for p in self.folder.iterdir() if p.is_file() and p.suffix.lower() in (".der", ".pem")
        )

    async def load(self) -> ClientTrust:
        """Read the folder (made 0700 when missing); say what it trusts."""
        from asyncua.crypto.truststore import TrustStore
        from asyncua.crypto.validator import CertificateValidator, CertificateValidatorOptions

        private_folder(self.folder)
        self._store = TrustStore([self.folder], [])
        self.count = len(self._files())
        if self.count:  # an empty store trusts nothing (cryptography's Store needs one)
            try:
                await self._store.load()
            except (OSError, ValueError) as err:
                raise UsageError(f"--opcua-trust {self.folder}: {err}") from None
        options = CertificateValidatorOptions
        self._validator = CertificateValidator(
            options.TIME_RANGE | options.URI | options.TRUSTED | options.PEER_CLIENT,
            self._store,
        )
        if self.first_use and self.count:
            self.say(
                f"opc ua: {self.folder} trusts {self.count} client certificate(s): "
                "--opcua-trust-on-first-use learns no other"
            )
            self.first_use = False
        elif self.first_use:
            self.say(
                f"opc ua: the first client certificate will be trusted and stored in {self.folder}"
            )
        elif not self.count:
            self.say(
                f"opc ua: no client certificate is trusted yet: put the twin's (DER or PEM) in "
                f"{self.folder}, or start with --opcua-trust-on-first-use"
            )
        return self

    async def __call__(self, certificate: Any, description: Any) -> None:
        from asyncua import ua
        from asyncua.common.utils import ServiceError
        from cryptography.hazmat.primitives.serialization import Encoding

        der = certificate.public_bytes(Encoding.DER)
        async with self._lock:  # two first clients at once: only one is learnt
            try:
                await self._validator.validate(certificate, description)
                return
            except ServiceError as err:
                untrusted = err.code == ua.StatusCodes.BadCertificateUntrusted
                if not (untrusted and self.first_use):
                    _log.warning(
                        "OPC UA: refused client certificate CN=%s (SHA-256 %s) from %s: %s",
                        common_name(certificate),
                        fingerprint(der),
                        PEER.get() or "an unknown address",
                        _code_name(err.code),
                    )
                    raise
            path = self.folder / f"{_safe(common_name(certificate))}-{fingerprint(der)[:16]}.der"
            path.write_bytes(der)
            path.chmod(0o600)
            await self._store.load()
            self.first_use, self.count = False, self.count + 1
            self.say(
                f"opc ua: trusted on first use: client certificate CN={common_name(certificate)} "
                f"(SHA-256 {fingerprint(der)}), stored as {path}"
            )


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name)[:40] or "client"


def _code_name(code: int) -> str:
    from asyncua import ua

    return next(
        (k for k, v in vars(ua.StatusCodes).items() if v == code and not k.startswith("_")),
        hex(code),
    )


def private_folder(folder: Path) -> None:
    """Make `folder` (and its parents) with mode 0700, or tighten it to 0700 when it is the
    user's; UsageError when another user owns it."""
    folder.mkdir(mode=0o700, parents=True, exist_ok=True)
    if folder.stat().st_uid != os.getuid():
        raise UsageError(f"{folder}: the OPC UA folder belongs to another user")
    folder.chmod(0o700)
