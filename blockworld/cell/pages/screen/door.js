// How the cell's pages speak to its doors (the operator screen and the twin load this first).
// The token comes in the page's address: it moves to the tab's sessionStorage and out of the
// address bar and history before anything else; every API call sends it as Authorization
// (the page's cookie only reads: the files, the events).
"use strict";
window.bwplanDoor = (function () {
  const token = (function () {
    const url = new URL(location.href);
    const given = url.searchParams.get("token");
    if (given !== null) {
      sessionStorage.setItem("bwplan-token", given);
      url.searchParams.delete("token");
      history.replaceState(history.state, "", url.pathname + url.search + url.hash);
    }
    return sessionStorage.getItem("bwplan-token") || "";
  })();

  // GET without a body, POST with a JSON one; answers {ok, status, data}
  function api(path, body) {
    const headers = { "Authorization": "Bearer " + token };
    if (body !== undefined) headers["Content-Type"] = "application/json";
    return fetch(path, {
      method: body === undefined ? "GET" : "POST",
      headers,
      body: body === undefined ? undefined : JSON.stringify(body),
      credentials: "omit",   // the token is the credential; the cookie is for what cannot send it
      cache: "no-store",
    }).then((r) => r.json().then((data) => ({ ok: r.ok, status: r.status, data })));
  }

  return { api };
})();
