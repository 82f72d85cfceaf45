"""The secure OPC UA door on an address that is not loopback, as the shop floor gets it: a real
`bwplan execute --opcua 10.77.0.1:0` and real asyncua clients, all inside a network namespace
of their own (`unshare -n -r`, 10.77.0.1/8 added to its lo), so nothing is bound on this
machine's own network."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
ADDRESS = "10.77.0.1"


def _namespaces_work() -> bool:
    if shutil.which("unshare") is None or shutil.which("ip") is None:
        return False
    probe = subprocess.run(
        ["unshare", "-n", "-r", "sh", "-c", f"ip link set lo up && ip addr add {ADDRESS}/8 dev lo"],
        capture_output=True,
        timeout=30,
    )
    return probe.returncode == 0


pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not _namespaces_work(), reason="needs unshare -n -r and ip"),
]

# Runs inside the namespace: starts the door, tries it with clients, prints one JSON line.
CHILD = r"""
import asyncio, json, os, subprocess, sys
from pathlib import Path

sys.path[:0] = [sys.argv[1], str(Path(sys.argv[1]).parent / "scripts")]
folder = Path(sys.argv[2])
os.environ["XDG_CONFIG_HOME"] = str(folder / "config")  # the server's certificate goes here
from aids.cell import EXPERIMENT, Cell
from test_opcua import attempt

PASSWORD = "correct-horse-battery"
trust = folder / "trusted"


def execute(*args):
    return Cell(EXPERIMENT, "--opcua", "ADDRESS:0", "--opcua-user", "twin", "--log",
                folder / "run.jsonl", *args, cwd=folder)


async def clients(endpoint):
    results = {"first": await attempt(endpoint, folder, name="twin", user="twin",
                                      password=PASSWORD)}
    results["unknown"] = await attempt(endpoint, folder, name="other", user="twin",
                                       password=PASSWORD)
    results["wrong"] = [await attempt(endpoint, folder, name="twin", user="twin",
                                      password=f"guess-{k:07d}") for k in range(5)]
    results["right, locked"] = await attempt(endpoint, folder, name="twin", user="twin",
                                             password=PASSWORD)
    return results


short = subprocess.run(
    [sys.executable, "-m", "blockworld", "execute", str(EXPERIMENT), "--opcua", "ADDRESS:0",
     "--opcua-user", "twin", "--opcua-password", "s3cret", "--http", "127.0.0.1:0", "--log",
     str(folder / "short.jsonl")], capture_output=True, text=True, timeout=60)
results = {"short": [short.returncode, short.stderr.strip().splitlines()]}
cell = execute("--opcua-password", PASSWORD, "--opcua-trust", trust,
               "--opcua-trust-on-first-use")
try:
    endpoint = cell.wait_for_line("opc ua: opc.tcp://").split(": ", 1)[1]
    results["endpoint"] = endpoint
    results.update(asyncio.run(asyncio.wait_for(clients(endpoint), 240)))
finally:
    cell.stop()
results["stdout"], results["stderr"] = cell.rest(), cell.stderr.splitlines()
results["trusted"] = sorted(p.name for p in trust.iterdir())
print(json.dumps(results))
""".replace("ADDRESS", ADDRESS)


def test_the_secure_door_off_loopback(tmp_path):
    script = tmp_path / "child.py"
    script.write_text(CHILD)
    inside = (
        f"ip link set lo up && ip addr add {ADDRESS}/8 dev lo && "
        f'exec "{sys.executable}" "{script}" "{HERE}" "{tmp_path}"'
    )
    done = subprocess.run(
        ["unshare", "-n", "-r", "sh", "-c", inside], capture_output=True, text=True, timeout=400
    )
    assert done.returncode == 0, done.stderr[-3000:]
    results = json.loads(done.stdout.strip().splitlines()[-1])

    code, lines = results["short"]  # a password under 12 characters: refused before serving
    assert code == 2 and len(lines) == 1 and "too short (6 characters, at least 12)" in lines[0]

    assert results["endpoint"].startswith(f"opc.tcp://{ADDRESS}:")
    assert results["first"] == "running"  # trusted on first use, the right password
    assert results["unknown"] == "BadCertificateUntrusted"  # the right password does not help
    assert results["wrong"] == ["BadUserAccessDenied"] * 5
    assert results["right, locked"] == "BadUserAccessDenied"  # 5 failures within the minute

    (stored,) = results["trusted"]
    assert "test-twin-" in stored and stored.endswith(".der")  # its common name, a hash
    said = [line for line in results["stdout"] if line.startswith("opc ua: trusted on first use")]
    assert len(said) == 1 and "test-twin" in said[0] and stored in said[0]
    stderr = results["stderr"]
    assert not [line for line in stderr if "Traceback" in line], stderr
    refused = [
        line for line in stderr if "refused client certificate CN=urn:bwplan:test-other" in line
    ]
    assert len(refused) == 1 and f"from {ADDRESS}" in refused[0]
    failed = [
        line for line in stderr if f"failed activation for user 'twin' from {ADDRESS}" in line
    ]
    assert len(failed) == 4, stderr
    assert any(f"5 failed activations from {ADDRESS} within 60 s" in line for line in stderr)
