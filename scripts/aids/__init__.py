"""Aids the tests and the measurements share: a running `bwplan execute` (`cell`), the doors
in process and their fuzz strategies (`doors`), PDDL fuzz strategies (`pddl_fuzz`), a
headless Chromium (`browser`).

They read the repository's files (problems/, cells/), so they live beside it, not in the
package: `blockworld` never imports them. The tests find them through pytest's `pythonpath`
(pyproject.toml); a script in scripts/ has its own folder on sys.path.
"""
