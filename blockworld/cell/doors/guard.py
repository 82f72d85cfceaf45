"""The HTTP door's one guard: an ASGI middleware in front of every route, so no route (the
screen, the API, static files, any page added later) can forget a check or a header.

Five checks, in this order, before the request reaches a route:

1. Host: the `Host` header must name this server: `localhost`, a loopback address, the bound
   address (any IP address when bound to all addresses: an IP literal cannot be re-pointed by
   DNS), or a name given with `--allow-host` (`*.example.com` for every name under one
   domain, as Starlette's TrustedHostMiddleware takes them). Anything else is 400: a page on
   another site that re-points its own name at this machine (DNS rebinding) names itself.
2. Origin: a browser names the page a request comes from. `Origin`, when sent, must be this
   server's own origin (scheme, host and port); `Sec-Fetch-Site`, when sent, `same-origin`
   (or `none` for a read: an address the user opened). Anything else is 403: a page of
   another origin, another port of this machine included (cookies ignore ports, so a page on
   127.0.0.1:OTHER is "same site"), a frame around the screen.
3. OPTIONS is 405 and carries no CORS allowance: no page of another origin may send what needs
   a preflight (an `Authorization` header, a JSON body).
4. Credentials: a read (GET, HEAD) takes the token (`Authorization: Bearer TOKEN`,
   `?token=TOKEN`) or the session cookie set when a page was opened with `?token=` (so the
   page's scripts, styles and event stream load without the token in their address); a write
   (any other method) takes the token in `Authorization` only, which a form or a page of
   another origin cannot send. Anything else is 401. The cookie's value is a random session
   id made for this run (not derived from the token), HttpOnly, SameSite=Strict, Path=/, named
   after the port: another server on this machine receives it (cookies ignore ports) and can
   read the run with it, but not change it.
5. Content type: a write's body is declared `application/json` (415 otherwise), checked
   before any of it is read: a form cannot send that type, and a page cannot without a
   preflight.

Every answer, the refusals too, carries `HEADERS` (a Content-Security-Policy that allows
nothing but this origin and no framing, X-Frame-Options, nosniff, no Referer) and
`Cache-Control: no-store`, but for the static files (`no-cache`: revalidated, never stale).
Refusals are one-line JSON `{"error": ...}`, the same shape as the executive's.
"""

from __future__ import annotations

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
READS = ("GET", "HEAD")
# What the pages need and no more: their own scripts, styles, images, fetches and event
# streams (three.js and iwer are served from here too), no plugin, no <base>, forms posting
# only here, and no page may frame them.
CSP = (
    "default-src 'self'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'; "
    "object-src 'none'"
)
HEADERS = (
    ("content-security-policy", CSP),
    ("x-frame-options", "DENY"),
    ("x-content-type-options", "nosniff"),
    ("referrer-policy", "no-referrer"),  # the page's address holds the token
)
STATIC = ("/static/", "/twin/static/")  # files without a secret: cached, always revalidated
DEFAULT_PORTS = {"http": ":80", "https": ":443"}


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


def cookie_name(scope: Scope) -> str:
    """The session cookie's name: one per port (two servers on one host keep theirs apart)."""
    server = scope.get("server") or ("", 0)
    return f"bwplan-session-{server[1] or 0}"


def _origin(scheme: str, host: str) -> str:
    """scheme://host[:port] as a browser writes it: lower case, no default port."""
    origin = f"{scheme}://{host.strip().lower()}"
    default = DEFAULT_PORTS.get(scheme, "")
    return origin[: -len(default)] if default and origin.endswith(default) else origin


def foreign(scope: Scope, headers: Headers) -> str | None:
    """Why the request comes from a page of another origin (None: it does not, or no browser
    said). `Sec-Fetch-Site: none` is an address the user opened (typed, a bookmark, a link
    from outside the browser): no page made it, so it may read."""
    origin = headers.get("origin")
    if origin is not None:
        own = _origin(scope.get("scheme", "http"), headers.get("host", ""))
        scheme, _, rest = origin.strip().lower().partition("://")
        if _origin(scheme, rest) != own:
            return f"Origin {_shown(origin)} is not this server's ({own})"
    site = headers.get("sec-fetch-site")
    if site is not None and site != "same-origin":
        if not (site == "none" and scope.get("method", "GET") in READS):
            return f"Sec-Fetch-Site {_shown(site)}: the request comes from another origin's page"
    return None


def _shown(text: str) -> str:
    return repr(text[:80].encode("ascii", "backslashreplace").decode())


def media_type(headers: Headers) -> str:
    return headers.get("content-type", "").partition(";")[0].strip().lower()


class AccessGuard:
    """ASGI middleware: Host, origin, OPTIONS, credentials and content type, for every HTTP
    and WebSocket request; the security headers on every answer."""

    def __init__(self, app: App, token: str, hosts: HostPolicy) -> None:
        self.app, self.hosts = app, hosts
        self._token = token.encode()
        self._session = secrets.token_urlsafe(32).encode()  # this run's; nothing to derive

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)  # lifespan: nothing to guard
            return
        send = self._with_headers(scope, send)
        query = QueryParams(scope.get("query_string", b"").decode("latin-1"))
        refusal = self._refusal(scope, Headers(scope=scope), query)
        if refusal is not None:
            await self._refuse(scope, receive, send, *refusal)
        elif "token" in query and scope["type"] == "http":  # a page opened with its token
            await self.app(scope, receive, self._with_cookie(scope, send))
        else:
            await self.app(scope, receive, send)

    def _refusal(
        self, scope: Scope, headers: Headers, query: QueryParams
    ) -> tuple[int, str] | None:
        """The status and reason of a refusal, the checks in the module's order; None: it passes."""
        if not self.hosts.allows(headers.get("host", "")):
            return 400, (
                f"Host {_shown(headers.get('host', ''))} is not this server's name: use the "
                "address it printed, localhost, or start it with --allow-host NAME"
            )
        why = foreign(scope, headers)
        if why is not None:
            return 403, f"{why}: only the cell's own pages may use this server"
        method = scope.get("method", "GET")
        if method == "OPTIONS":
            return 405, "OPTIONS: this server answers no cross-origin request (no CORS)"
        write = scope["type"] == "http" and method not in READS
        authorization = headers.get("authorization", "")
        if authorization[:7].lower() == "bearer ":
            ok = self._is_token(authorization[7:].strip())
        elif write:
            return 401, (
                f"{method} needs the token in Authorization: Bearer TOKEN "
                "(the page's cookie and ?token= only read)"
            )
        elif "token" in query:
            ok = self._is_token(query["token"])
        else:
            ok = self._has_session(scope, headers)
        if not ok:
            return 401, "missing or wrong token: send Authorization: Bearer TOKEN or ?token=TOKEN"
        if write and media_type(headers) != "application/json":
            given = headers.get("content-type")
            shown = _shown(given) if given is not None else "none"
            return 415, f"{method} needs Content-Type: application/json, got {shown}"
        return None

    def _with_headers(self, scope: Scope, send: Send) -> Send:
        cache = "no-cache" if scope.get("path", "").startswith(STATIC) else "no-store"

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                answer = MutableHeaders(scope=message)
                for name, value in HEADERS:
                    answer[name] = value
                answer["cache-control"] = cache
            await send(message)

        return send_with_headers

    def _with_cookie(self, scope: Scope, send: Send) -> Send:
        secure = "; Secure" if scope.get("scheme") == "https" else ""
        cookie = (
            f"{cookie_name(scope)}={self._session.decode()}; Path=/; HttpOnly; "
            f"SameSite=Strict{secure}"
        )

        async def send_with_cookie(message: Message) -> None:
            if message["type"] == "http.response.start":
                MutableHeaders(scope=message).append("set-cookie", cookie)
            await send(message)

        return send_with_cookie

    def _is_token(self, given: str) -> bool:
        return secrets.compare_digest(given.encode("utf-8", "surrogateescape"), self._token)

    def _has_session(self, scope: Scope, headers: Headers) -> bool:
        """This server's session cookie, holding this run's session id."""
        name, found = cookie_name(scope), False
        for part in headers.get("cookie", "").split(";"):
            key, _, value = part.strip().partition("=")
            if key == name:
                found |= secrets.compare_digest(value.encode("latin-1", "replace"), self._session)
        return found

    async def _refuse(
        self, scope: Scope, receive: Receive, send: Send, status: int, error: str
    ) -> None:
        if scope["type"] == "websocket":
            await send({"type": "websocket.close", "code": 1008})
            return
        await JSONResponse({"error": error}, status_code=status)(scope, receive, send)
