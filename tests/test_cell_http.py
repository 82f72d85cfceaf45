"""`bwplan execute` as users run it: a real process, its HTTP API and SSE on a free loopback
port, kill -9 and --resume, the headless experiment, the makespan policy in parallel."""

import itertools
import json
import os
import signal
import subprocess
import time
import urllib.request

import pytest

from aids.cell import EXPERIMENT, Cell, events, run_bwplan
from blockworld.cell.run.log import read_events
from blockworld.cell.run.report import analyse

GOAL_B, GOAL_P = [4, 5, 0, 0, 7, 9, 0, 0, 0], [1, 2, 3, 6, 8]


def stable(state):
    return {k: v for k, v in state.items() if k != "elapsed"}


@pytest.fixture
def screen_cell(tmp_path):
    cell = Cell(EXPERIMENT, "--speed", "1000", "--log", tmp_path / "run.jsonl", cwd=tmp_path)
    cell.wait_state(lambda s: s["active"] == [1])
    yield cell
    cell.stop()


@pytest.mark.slow
def test_every_route_needs_the_token_and_refusals_change_nothing(screen_cell, tmp_path):
    cell = screen_cell
    before = stable(cell.state())
    log_before = (tmp_path / "run.jsonl").read_bytes()
    v, seq = {"plan_version": before["plan_version"]}, before["seq"]
    refused = [
        (401, cell.request("GET", "/api/state", token=None)),
        (401, cell.request("GET", "/api/state", token="wrong")),
        (401, cell.request("POST", "/api/steps/1/done", {}, token=None)),
        (401, cell.request("POST", "/api/observed", {"B": GOAL_B, "P": GOAL_P}, token="wrong")),
        (404, cell.request("POST", "/api/steps/9/done", v)),
        (409, cell.request("POST", "/api/steps/2/done", v)),
        (400, cell.request("POST", "/api/steps/1/done", {"plan_version": 0})),  # never a plan
        (400, cell.request("POST", "/api/steps/1/done", {"plan_version": 2})),  # none yet
        (400, cell.request("POST", "/api/steps/1/done", {"plan_version": "1"})),
        (428, cell.request("POST", "/api/steps/1/done", {})),  # names no plan
        (428, cell.request("POST", "/api/steps/1/done", raw=b"")),
        (428, cell.request("POST", "/api/steps/1/problem", {"reason": "stuck"})),
        (428, cell.request("POST", "/api/observed", {"B": GOAL_B, "P": GOAL_P})),  # no seq
        (400, cell.request("POST", "/api/observed", {"B": GOAL_B, "P": GOAL_P, "seq": seq + 1})),
        (400, cell.request("POST", "/api/observed", raw=b"{not json")),
        (400, cell.request("POST", "/api/observed", raw=b"[1, 2]")),
        (400, cell.request("POST", "/api/observed", {"B": "4,5", "P": [], "seq": seq})),
        (400, cell.request("POST", "/api/observed", {"B": [0] * 8, "P": [0] * 5, "seq": seq})),
        (
            400,
            cell.request(
                "POST",
                "/api/observed",
                {"B": [4, 5, 6, 7, 8, 0, 9, 0, 0.5], "P": [1, 2, 3, 0, 0], "seq": seq},
            ),
        ),
        (
            400,
            cell.request(
                "POST",
                "/api/observed",
                {"B": [4, 5, 6, 7, 8, 0, 9, 0, 10], "P": [1, 2, 3, 0, 0], "seq": seq},
            ),
        ),
        (
            422,
            cell.request(
                "POST",
                "/api/observed",
                {"B": [4, 5, 6, 7, 8, 0, 9, 0, 0], "P": [1, 2, 3, 6, 0], "seq": seq},
            ),
        ),
        (400, cell.request("POST", "/api/steps/1/problem", {"reason": 5, **v})),
        (400, cell.request("POST", "/api/steps/1/problem", raw=b"")),
        (
            400,
            cell.request(
                "POST", "/api/observed", raw=b'{"B": [' + b"0, " * 40000 + b'0], "P": []}'
            ),
        ),
    ]
    for expected, (status, body) in refused:
        assert status == expected, body
        assert isinstance(body["error"], str) and "\n" not in body["error"]
    assert stable(cell.state()) == before
    assert (tmp_path / "run.jsonl").read_bytes() == log_before


@pytest.mark.slow
def test_refused_page_and_unchanged_state(screen_cell, tmp_path):
    cell = screen_cell
    before = stable(cell.state())
    log_before = (tmp_path / "run.jsonl").read_bytes()
    for _ in range(2):
        cell.request("POST", "/api/steps/3/done", {"plan_version": 1})
        cell.request(
            "POST",
            "/api/observed",
            {"B": [1, 1, 1, 1, 1, 1, 1, 1, 1], "P": [1, 2, 3, 0, 0], "seq": before["seq"]},
        )
        cell.request("GET", "/api/state", token=None)
    assert stable(cell.state()) == before
    assert (tmp_path / "run.jsonl").read_bytes() == log_before
    request = urllib.request.Request(cell.base + "/")
    with pytest.raises(urllib.error.HTTPError) as refused:
        urllib.request.urlopen(request, timeout=10)
    assert refused.value.code == 401
    with urllib.request.urlopen(cell.url, timeout=10) as page:
        assert b"Done" in page.read()
        cookie = page.headers["Set-Cookie"].split(";")[0]
    with pytest.raises(urllib.error.HTTPError) as refused:  # static files need the token too
        urllib.request.urlopen(cell.base + "/static/screen.js", timeout=10)
    assert refused.value.code == 401
    # ... which the page's own <script> and <link> send as the cookie the page set
    request = urllib.request.Request(cell.base + "/static/screen.js", headers={"Cookie": cookie})
    with urllib.request.urlopen(request, timeout=10) as script:
        assert b"EventSource" in script.read()
    evil = urllib.request.Request(cell.url, headers={"Host": "evil.example"})
    with pytest.raises(urllib.error.HTTPError) as refused:  # DNS rebinding: another name
        urllib.request.urlopen(evil, timeout=10)
    assert refused.value.code == 400


@pytest.mark.slow
def test_done_twice_then_sse_reports_the_change(screen_cell):
    cell = screen_cell
    stream = urllib.request.urlopen(
        urllib.request.Request(cell.base + f"/api/events?token={cell.token}"), timeout=10
    )
    first = [stream.readline().decode().strip() for _ in range(3)]
    assert first[0] == "event: state" and first[1].startswith("data: ")
    assert json.loads(first[1][6:])["active"] == [1]
    status, body = cell.request("POST", "/api/steps/1/done", {"plan_version": 1})
    assert status == 200 and body["steps"][0]["status"] == "done"
    status, again = cell.request("POST", "/api/steps/1/done", {"plan_version": 1})
    assert status == 409
    kinds = []
    deadline = time.monotonic() + 10
    while "done" not in kinds and time.monotonic() < deadline:
        line = stream.readline().decode().strip()
        if line.startswith("event: "):
            kinds.append(line[7:])
    stream.close()
    assert "done" in kinds
    assert [s["status"] for s in cell.state()["steps"]][0] == "done"


@pytest.mark.slow
def test_speed_is_a_finite_positive_number(tmp_path):
    # --speed nan (or inf) ran the whole job and logged "t": NaN
    for value in ("nan", "inf", "0"):
        result = run_bwplan(
            "execute",
            EXPERIMENT,
            "--operator",
            "sim",
            "--speed",
            value,
            "--exit-when-done",
            "--log",
            tmp_path / "run.jsonl",
            "--http",
            "127.0.0.1:0",
            timeout=60,
        )
        assert result.returncode == 2 and result.stdout == "", result.stderr
        assert "Invalid value for '--speed'" in result.stderr
    assert list(tmp_path.iterdir()) == []


def test_headless_experiment_exits_0_with_the_timeline(bwplan, tmp_path):
    log = tmp_path / "run.jsonl"
    result = bwplan(
        "execute",
        EXPERIMENT,
        "--operator",
        "sim",
        "--speed",
        "20",
        "--exit-when-done",
        "--log",
        log,
        "--http",
        "127.0.0.1:0",
    )
    assert result.returncode == 0, result.stderr
    assert "measured timeline (cell seconds):" in result.stdout
    assert "completed: measured" in result.stdout
    assert any(
        line.startswith("operator screen: http://127.0.0.1:") and "?token=" in line
        for line in result.stdout.splitlines()
    )
    kinds = [e["event"] for e in events(log)]
    assert kinds[0] == "started" and kinds[-1] == "completed" and kinds.count("done") == 4
    report = bwplan("report", log, "--fit-cell", tmp_path / "fitted.toml")
    assert report.returncode == 0, report.stderr
    assert "total: planned 27.0 s, measured" in report.stdout
    fitted = (tmp_path / "fitted.toml").read_text()
    from blockworld.hrc.cellfile import parse_cell_file

    cell = parse_cell_file(fitted, "fitted.toml")
    # measured in cell seconds: never under the plan, over it by the machine's overhead times
    # --speed (seconds on a busy machine), and nowhere near a unit error (20x off)
    assert 10.5 <= cell.agents["human"].durations["place"] < 10 * 10.5
    assert cell.agents["human"].durations["stack"] == 16.3  # never measured: kept
    again = bwplan("run", EXPERIMENT, "--assign", "trial1", "--cell", tmp_path / "fitted.toml")
    assert again.returncode == 0, again.stderr


@pytest.mark.slow
@pytest.mark.parametrize(
    "args, code, message",
    [
        (["--http", "0.0.0.0:0"], 2, "needs --token"),
        (["--http", "0.0.0.0:0", "--token", "a"], 2, "too weak off loopback"),
        (["--http", "0.0.0.0:0", "--token", "x" * 64], 2, "too weak off loopback"),
        (["--token", ""], 2, "--token: empty"),
        (["--token", "   "], 2, "--token: empty"),
        (["--token-file", "nosuch.txt"], 3, "cannot read the token"),
        (["--tls-cert", "nosuch.pem"], 2, "go together"),
        (["--tls-cert", "nosuch.pem", "--tls-key", "nosuch.key"], 2, "--tls-cert nosuch.pem"),
        (["--resume"], 2, "--resume needs --log"),
        (["--policy", "nosuch"], 2, "unknown assigner"),
        (["--robot", "nosuch"], 2, "unknown robot"),
    ],
)
def test_bad_options(args, code, message, tmp_path):
    result = run_bwplan("execute", EXPERIMENT, "--exit-when-done", *args, cwd=tmp_path)
    assert result.returncode == code and message in result.stderr, result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.slow
def test_bad_input_exits_3_and_writes_no_log(tmp_path, write):
    bad = write(
        "bad.pddl",
        "(define (problem x) (:domain blockworld) (:objects b1 - block p1 - place)"
        " (:init (above p1 b1) (above p1 b1)) (:goal (and (above p1 b1))))",
    )
    result = run_bwplan(
        "execute", bad, "--exit-when-done", "--log", tmp_path / "x.jsonl", cwd=tmp_path
    )
    assert (
        result.returncode == 3 and "bad.pddl:" in result.stderr and "Traceback" not in result.stderr
    )
    assert not (tmp_path / "x.jsonl").exists()
    (tmp_path / "old.jsonl").write_text("not mine\n")
    result = run_bwplan("execute", EXPERIMENT, "--exit-when-done", "--log", tmp_path / "old.jsonl")
    assert result.returncode == 3 and "exists" in result.stderr
    assert (tmp_path / "old.jsonl").read_text() == "not mine\n"


@pytest.mark.slow
def test_kill_9_then_resume_does_every_step_exactly_once(tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(EXPERIMENT, "--operator", "sim", "--speed", "5", "--log", log, cwd=tmp_path)
    try:
        deadline = time.monotonic() + 30
        while sum(e["event"] == "done" for e in events(log)) < 2:
            assert time.monotonic() < deadline, "the run made no progress"
            time.sleep(0.02)
        os.kill(cell.proc.pid, signal.SIGKILL)
        cell.proc.wait(10)
    finally:
        cell.stop()
    before = [(e["plan_version"], e["index"]) for e in events(log) if e["event"] == "done"]
    assert 2 <= len(before) < 4 and events(log)[-1]["event"] != "stopped"
    resumed = Cell(
        EXPERIMENT, "--operator", "sim", "--log", log, "--resume", "--exit-when-done", cwd=tmp_path
    )
    assert resumed.wait(60) == 0
    out = "\n".join(resumed.rest())
    assert "resumed" in out
    done = [(e["plan_version"], e["index"]) for e in events(log) if e["event"] == "done"]
    assert sorted(done) == [(1, 1), (1, 2), (1, 3), (1, 4)]  # each once: none lost, none twice
    assert done[: len(before)] == before
    assert events(log)[-1]["event"] == "completed"
    assert "resumed" in [e["event"] for e in events(log)]


@pytest.mark.slow
def test_interrupt_closes_the_log_exit_130_and_resume_completes(tmp_path):
    log = tmp_path / "run.jsonl"
    cell = Cell(EXPERIMENT, "--speed", "1000", "--log", log, cwd=tmp_path)
    cell.wait_state(lambda s: s["active"] == [1])
    cell.proc.send_signal(signal.SIGINT)
    assert cell.wait(20) == 130
    assert events(log)[-1]["event"] == "stopped"
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--operator",
        "sim",
        "--speed",
        "1000",
        "--log",
        log,
        "--resume",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
    )
    assert result.returncode == 0, result.stderr
    other = tmp_path / "other.pddl"
    other.write_text(EXPERIMENT.read_text().replace("(problem experiment)", "(problem other)"))
    result = run_bwplan(
        "execute", other, "--log", log, "--resume", "--exit-when-done", "--http", "127.0.0.1:0"
    )
    assert result.returncode == 3 and "another problem" in result.stderr


@pytest.mark.slow
def test_deviation_over_http_replans_and_completes(tmp_path):
    cell = Cell(EXPERIMENT, "--speed", "1000", "--log", tmp_path / "run.jsonl", cwd=tmp_path)
    try:
        seq = cell.wait_state(lambda s: s["active"] == [1])["seq"]
        status, state = cell.request(
            "POST",
            "/api/observed",
            {"B": [4, 5, 0, 7, 8, 0, 9, 0, 0], "P": [1, 2, 3, 0, 6], "seq": seq},
        )
        assert status == 200 and state["plan_version"] == 2 and state["status"] == "running"
        deadline = time.monotonic() + 30
        while state["status"] != "completed":
            assert time.monotonic() < deadline
            for index in state["active"]:
                if state["steps"][index - 1]["agent"] == "human":
                    cell.request(
                        "POST", f"/api/steps/{index}/done", {"plan_version": state["plan_version"]}
                    )
            time.sleep(0.02)
            state = cell.state()
        assert state["B"] == GOAL_B and state["P"] == GOAL_P
    finally:
        cell.stop()


@pytest.mark.slow
def test_goal_unreachable_after_a_deviation_exits_10(tmp_path, write):
    problem = write(
        "two.pddl",
        """(define (problem two) (:domain blockworld)
      (:objects b1 b2 - block p1 p2 - place)
      (:init (above p1 b1) (above p2 b2))
      (:goal (and (above p1 b1) (above b1 b2))))""",
    )
    cell = Cell(
        problem,
        "--policy",
        "human",
        "--exit-when-done",
        "--log",
        tmp_path / "two.jsonl",
        cwd=tmp_path,
    )
    seq = cell.wait_state(lambda s: s["active"] == [1])["seq"]
    status, state = cell.request("POST", "/api/observed", {"B": [0, 0], "P": [2, 1], "seq": seq})
    assert status == 200 and state["status"] == "failed"
    assert cell.wait(20) == 10


# Table II's operator and a slower robot, so that the makespan policy gives both work
PARALLEL_CELL = """
[human]
place = 10.5
stack = 16.3
[robot]
place = 9.0
stack = 9.0
"""


@pytest.mark.slow
def test_makespan_runs_operator_and_robot_steps_in_parallel(tmp_path):
    (tmp_path / "cell.toml").write_text(PARALLEL_CELL)
    log = tmp_path / "run.jsonl"
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--policy",
        "makespan",
        "--cell",
        tmp_path / "cell.toml",
        "--operator",
        "sim",
        "--speed",
        "50",
        "--exit-when-done",
        "--log",
        log,
        "--http",
        "127.0.0.1:0",
    )
    assert result.returncode == 0, result.stderr
    report = analyse(read_events(log)[0])
    # the schedule overlaps the two agents: its end comes before the sum of its steps
    assert report.planned < sum(m.planned for m in report.steps)
    spans = [(m.start, m.end, m.agent) for m in report.steps]
    overlapping = [
        (a, b)
        for a in spans
        for b in spans
        if a[2] == "human" and b[2] == "robot" and a[0] < b[1] and b[0] < a[1]
    ]
    assert overlapping, f"no operator step ran while a robot step did: {spans}"
    for agent in ("human", "robot"):  # each agent does one step at a time
        own = sorted(span for span in spans if span[2] == agent)
        assert all(a[1] <= b[0] for a, b in itertools.pairwise(own)), own
    # a busy machine can only make the run slower than planned, never faster
    assert report.measured >= 0.9 * report.planned, (report.measured, report.planned)


@pytest.mark.slow
def test_the_token_from_the_environment_or_a_file_and_not_on_the_command_line(tmp_path):
    import sys

    env = {**os.environ, "BWPLAN_TOKEN": "from-the-environment-0123456789"}
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "blockworld",
            "execute",
            EXPERIMENT,
            "--operator",
            "sim",
            "--speed",
            "1000",
            "--exit-when-done",
            "--http",
            "127.0.0.1:0",
            "--log",
            tmp_path / "a.jsonl",
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    assert "?token=from-the-environment-0123456789" in proc.stdout and "warning" not in proc.stderr
    secret = tmp_path / "token.txt"
    secret.write_text("from-a-file-0123456789abcdef\n")
    secret.chmod(0o600)
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--operator",
        "sim",
        "--speed",
        "1000",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        "--token-file",
        secret,
        "--log",
        tmp_path / "b.jsonl",
    )
    assert result.returncode == 0 and "?token=from-a-file-0123456789abcdef" in result.stdout, (
        result.stderr
    )
    assert "warning" not in result.stderr
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--operator",
        "sim",
        "--speed",
        "1000",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        "--token",
        "on-the-command-line",
        "--log",
        tmp_path / "c.jsonl",
    )
    assert result.returncode == 0 and "visible to every local user" in result.stderr


@pytest.mark.slow
def test_a_token_file_is_utf8_with_or_without_a_byte_order_mark_and_at_most_64_kb(tmp_path):
    secret = tmp_path / "token.txt"
    secret.write_bytes(
        b"\xef\xbb\xbffrom-notepad-0123456789abcdef\r\n"
    )  # as Windows Notepad saves it
    secret.chmod(0o600)
    result = run_bwplan(
        "execute",
        EXPERIMENT,
        "--operator",
        "sim",
        "--speed",
        "1000",
        "--exit-when-done",
        "--http",
        "127.0.0.1:0",
        "--token-file",
        secret,
        "--log",
        tmp_path / "a.jsonl",
    )
    assert result.returncode == 0 and "?token=from-notepad-0123456789abcdef\n" in result.stdout, (
        result.stderr
    )
    for name, data, error in [
        ("latin1.txt", b"caf\xe9-0123456789abcdef\n", "latin1.txt:1:4: invalid UTF-8 byte 0xe9"),
        (
            "huge.txt",
            b"x" * 2**16 + b"\n",
            "huge.txt: token file is larger than 64 KB, the most "
            "bwplan reads (is it the right file?)",
        ),
    ]:
        (tmp_path / name).write_bytes(data)
        (tmp_path / name).chmod(0o600)
        log = tmp_path / f"{name}.jsonl"
        result = run_bwplan(
            "execute",
            EXPERIMENT,
            "--operator",
            "sim",
            "--speed",
            "1000",
            "--exit-when-done",
            "--http",
            "127.0.0.1:0",
            "--token-file",
            name,
            "--log",
            log,
            cwd=tmp_path,
        )
        assert result.returncode == 3 and "Traceback" not in result.stderr, result.stderr
        assert result.stderr.strip() == f"bwplan: error: {error}" and not log.exists()


def test_a_wildcard_address_is_printed_as_one_that_reaches_this_machine():
    import socket

    from blockworld.cell.doors.http import reachable_host

    for wildcard, family in (("0.0.0.0", socket.AF_INET),):
        shown = reachable_host(wildcard)
        assert shown not in ("0.0.0.0", "::", "")
        with socket.socket(family, socket.SOCK_DGRAM) as probe:
            probe.bind((shown, 0))  # an address of this machine
    assert reachable_host("127.0.0.1") == "127.0.0.1"


def _self_signed(folder):
    """A certificate for 127.0.0.1 and localhost, made here (cryptography comes with asyncua)."""
    import datetime
    import ipaddress

    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    key = ec.generate_private_key(ec.SECP256R1())
    name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "bwplan test")])
    now = datetime.datetime.now(datetime.UTC)
    cert = (
        x509.CertificateBuilder()
        .subject_name(name)
        .issuer_name(name)
        .public_key(key.public_key())
        .serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(days=1))
        .not_valid_after(now + datetime.timedelta(days=1))
        .add_extension(
            x509.SubjectAlternativeName(
                [x509.DNSName("localhost"), x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]
            ),
            critical=False,
        )
        .sign(key, hashes.SHA256())
    )
    (folder / "cert.pem").write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    (folder / "key.pem").write_bytes(
        key.private_bytes(
            serialization.Encoding.PEM,
            serialization.PrivateFormat.PKCS8,
            serialization.NoEncryption(),
        )
    )
    return folder / "cert.pem", folder / "key.pem"


@pytest.mark.slow
def test_tls_serves_https_with_the_given_certificate(tmp_path):
    import http.client
    import ssl

    cert, key = _self_signed(tmp_path)
    cell = Cell(
        EXPERIMENT,
        "--speed",
        "1000",
        "--log",
        tmp_path / "run.jsonl",
        "--tls-cert",
        cert,
        "--tls-key",
        key,
        cwd=tmp_path,
    )
    try:
        assert cell.url.startswith("https://127.0.0.1:")
        host, port = cell.base.removeprefix("https://").rsplit(":", 1)
        context = ssl.create_default_context(cafile=str(cert))
        connection = http.client.HTTPSConnection(host, int(port), context=context, timeout=10)
        connection.request("GET", "/api/state", headers={"Authorization": f"Bearer {cell.token}"})
        answer = connection.getresponse()
        assert answer.status == 200 and json.loads(answer.read())["problem"] == "experiment"
        connection.request("GET", f"/?token={cell.token}")
        page = connection.getresponse()
        page.read()
        assert "; Secure" in page.headers["Set-Cookie"]
        connection.close()
        plain = http.client.HTTPConnection(host, int(port), timeout=10)  # no TLS: no answer
        with pytest.raises((http.client.HTTPException, ConnectionError, OSError)):
            plain.request("GET", "/api/state")
            plain.getresponse()
        plain.close()
    finally:
        cell.stop()
