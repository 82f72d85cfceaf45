"""The HTTP door's one guard: an ASGI middleware in front of every route, so no route (the
screen, the API, static files, any page added later) can forget a check.

Two checks, in this order, before the request reaches a route:

1. Host: the `Host` header must name this server: `localhost`, a loopback address, the bound
   address (any IP address when bound to all addresses: an IP literal cannot be re-pointed by
   DNS), or a name given with `--allow-host` (`*.example.com` for every name under one
   domain, as Starlette's TrustedHostMiddleware takes them). Anything else is 400: a page on
   another site that re-points its own name at this machine (DNS rebinding) names itself.
2. Token: `Authorization: Bearer TOKEN`, `?token=TOKEN`, or the cookie set when a page was
   opened with `?token=` (so the page's own scripts and styles load without the token in
   their address). Anything else is 401. The cookie holds the token's SHA-256, is HttpOnly and
   SameSite=Strict (another site's page cannot send it), and is named after the port (two
   servers on one machine keep theirs apart).

Both refusals are one-line JSON `{"error": ...}`, the same shape as the executive's.
"""

from __future__ import annotations

import hashlib
import ipaddress
import math
import secrets
import string
from collections.abc import Awaitable, Callable, MutableMapping
from dataclasses import dataclass
from typing import Any

from starlette.datastructures import Headers, MutableHeaders, QueryParams
from starlette.responses import JSONResponse

Scope = MutableMapping[str, Any]
Message = MutableMapping[str, Any]
Receive = Callable[[], Awaitable[Message]]
Send = Callable[[Message], Awaitable[None]]
App = Callable[[Scope, Receive, Send], Awaitable[None]]

MIN_TOKEN_BITS = 128  # off loopback: as many as `secrets.token_urlsafe(16)` gives
WILDCARDS = ("0.0.0.0", "::", "")


def token_bits(token: str) -> float:
    """An upper bound on the token's strength: its length x the bits of the smallest of the
    usual alphabets (hex, base64url, printable ASCII, any Unicode) that holds every character;
    a token of fewer than 8 distinct characters counts only those (`aaaa...` is no secret)."""
    alphabets = (string.hexdigits, string.ascii_letters + string.digits + "-_", string.printable)
    size = next(
        (
            size
            for size, alphabet in zip((16, 64, 95), alphabets, strict=False)
            if all(c in alphabet for c in token)
        ),
        65536,
    )
    length = len(token) if len(set(token)) >= 8 else len(set(token))
    return length * math.log2(size)


def split_host(header: str) -> str:
    """The name or address of a Host header, without its port, lower case: `[::1]:80` -> `::1`."""
    header = header.strip().lower()
    if header.startswith("["):
        return header[1 : header.find("]")] if "]" in header else ""
    if header.count(":") == 1:
        header = header.split(":", 1)[0]
    return header.rstrip(".")


@dataclass(frozen=True)
class HostPolicy:
    """Which Host headers a server bound to `bound` answers."""

    bound: str
    names: tuple[str, ...] = ()  # --allow-host values (a leading `*.`: any name under it)

    def allows(self, header: str) -> bool:
        host = split_host(header)
        if not host:
            return False
        if host == "localhost" or host == self.bound.lower():
            return True
        for name in self.names:
            name = name.lower().rstrip(".")
            if host == name or (name.startswith("*.") and host.endswith(name[1:])):
                return True
        try:
            address = ipaddress.ip_address(host)
        except ValueError:
            return False  # a name nobody allowed
        return address.is_loopback or self.bound in WILDCARDS


def _cookie_name(scope: Scope) -> str:
    server = scope.get("server") or ("", 0)
    return f"bwplan-token-{server[1] or 0}"


class AccessGuard:
    """ASGI middleware: Host check, then token check, for every HTTP and WebSocket request."""

    def __init__(self, app: App, token: str, hosts: HostPolicy) -> None:
        self.app, self.hosts = app, hosts
        self._token = token.encode()
        self._cookie = hashlib.sha256(self._token).hexdigest().encode()

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)  # lifespan: nothing to guard
            return
        headers = Headers(scope=scope)
        if not self.hosts.allows(headers.get("host", "")):
            shown = headers.get("host", "")[:80].encode("ascii", "backslashreplace").decode()
            await self._refuse(
                scope,
                receive,
                send,
                400,
                f"Host {shown!r} is not this server's name: use the address it "
                "printed, localhost, or start it with --allow-host NAME",
            )
            return
        query = QueryParams(scope.get("query_string", b"").decode("latin-1"))
        given = query.get("token")
        header = headers.get("authorization", "")
        if header.lower().startswith("bearer "):
            ok = self._is_token(header[7:].strip())
        elif given is not None:
            ok = self._is_token(given)
        else:
            ok = self._has_cookie(headers)
        if not ok:
            await self._refuse(
                scope,
                receive,
                send,
                401,
                "missing or wrong token: send Authorization: Bearer TOKEN or ?token=TOKEN",
            )
            return
        if given is None or scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        name, secure = _cookie_name(scope), "; Secure" if scope.get("scheme") == "https" else ""

        async def send_with_cookie(message: Message) -> None:
            if message["type"] == "http.response.start":
                MutableHeaders(scope=message).append(
                    "set-cookie",
                    f"{name}={self._cookie.decode()}; Path=/; HttpOnly; SameSite=Strict{secure}",
                )
            await send(message)

        await self.app(scope, receive, send_with_cookie)

    def _is_token(self, given: str) -> bool:
        return secrets.compare_digest(given.encode("utf-8", "surrogateescape"), self._token)

    def _has_cookie(self, headers: Headers) -> bool:
        """Any bwplan cookie holding this token's hash (another server's holds another)."""
        found = False
        for part in headers.get("cookie", "").split(";"):
            key, _, value = part.strip().partition("=")
            if key.startswith("bwplan-token-"):
                found |= secrets.compare_digest(value.encode("latin-1", "replace"), self._cookie)
        return found

    async def _refuse(
        self, scope: Scope, receive: Receive, send: Send, status: int, error: str
    ) -> None:
        if scope["type"] == "websocket":
            await send({"type": "websocket.close", "code": 1008})
            return
        await JSONResponse({"error": error}, status_code=status)(scope, receive, send)
