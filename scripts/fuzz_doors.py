"""A longer fuzz run of both cell doors than the test suite's (not run in CI): random HTTP
requests (Host, token, path, method, body; and stale ones, naming older plans and states)
through the guard and the API, and random OPC UA client writes and method calls (variable or
method, variant types, values) to a served twin door. Each must be answered below 500 /
without an internal error, and every refusal must leave the executive's state and the log's
bytes as they were. Prints the answers counted by status or code.

    python scripts/fuzz_doors.py                         # 5,000 HTTP requests, 2,000 OPC UA cases
    python scripts/fuzz_doors.py --http 20000 --opcua 5000 --seed 7
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from aids.doors import fuzz_http, fuzz_opcua


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--http", type=int, default=5000, help="HTTP requests to try")
    parser.add_argument("--opcua", type=int, default=2000, help="OPC UA writes and calls to try")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        for name, run, count in (("http", fuzz_http, args.http), ("opcua", fuzz_opcua, args.opcua)):
            if not count:
                continue
            started = time.monotonic()
            answers = run(Path(folder), count, args.seed)
            shown = ", ".join(
                f"{k}: {v}" for k, v in sorted(answers.items(), key=lambda kv: -kv[1])
            )
            print(
                f"{name}: {sum(answers.values())} cases in {time.monotonic() - started:.0f} s, "
                f"no failure; answers {shown}"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
