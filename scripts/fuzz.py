"""A longer fuzz run of the reader than the test suite's (not run in CI): random token
streams and random edits of the files in problems/, each parsed as PDDL and as a plan file,
checked and grounded. Every input must read cleanly or fail with an InputError; anything
else is a bug, printed (shrunk by hypothesis to a small input) with its traceback.

    python scripts/fuzz.py                      # 20,000 examples of each kind
    python scripts/fuzz.py --examples 100000 --seed 7
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
import traceback

from hypothesis import HealthCheck, given, seed, settings

from aids.pddl_fuzz import mutated_files, read_clean, tokens


def run(
    name: str, strategy, examples: int, seed_value: int
) -> tuple[int, collections.Counter, str]:
    outcomes: collections.Counter = collections.Counter()

    @seed(seed_value)
    @settings(
        max_examples=examples, deadline=None, database=None, suppress_health_check=list(HealthCheck)
    )
    @given(strategy)
    def fuzz(text):
        outcomes[read_clean(text)] += 1

    try:
        fuzz()
        failure = ""
    except Exception:  # the shrunk failing input: report it, go on with the next kind
        failure = traceback.format_exc()
    return sum(outcomes.values()), outcomes, failure


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--examples", type=int, default=20_000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    found = 0
    for name, strategy in (("token streams", tokens), ("edited problem files", mutated_files())):
        start = time.perf_counter()
        tried, outcomes, failure = run(name, strategy, args.examples, args.seed)
        print(f"{name}: {tried} inputs in {time.perf_counter() - start:.0f} s")
        for outcome, count in outcomes.most_common():
            print(f"  {count:>7}  {outcome}")
        if failure:
            found += 1
            print(f"  FAILED:\n{failure}")
    print("no failures" if not found else f"{found} kind(s) of input failed")
    sys.exit(1 if found else 0)


if __name__ == "__main__":
    main()
