"""Every example in the README, in every page of docs/ and in every --help runs as written
(exit code 0) in a fresh scratch copy of the repository's problem, cell and domain folders and
sample frames, after the earlier examples of its page that it builds on (a plan file, a log:
examples.built_on), so each example stands alone and they run in any order. An example of
`bwplan execute` that names no --http listens on a free port instead of the default 8080,
which another test or program may hold. The user documents name no path outside the
repository and no internal issue number, and their links resolve."""

import os
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner
from examples import (
    ROOT,
    SERVES,
    built_on,
    commands,
    document_examples,
    help_examples,
    user_documents,
)
from plugin_helpers import EXAMPLE, environment, install

from blockworld.cli import main

DOCUMENTS = {str(path.relative_to(ROOT)): path for path in user_documents()}
PAGES = {source: document_examples(path.read_text()) for source, path in DOCUMENTS.items()}
PAGES["--help"] = [command for _, command in help_examples(main)]
EXAMPLES = [(source, command) for source, page in PAGES.items() for command in page]
# An example shown on several pages (or twice on one) after the same examples runs once.
RUNS: dict[tuple[str, ...], list[str]] = {}
for source, page in PAGES.items():
    for index, command in enumerate(page):
        chain = tuple(page[earlier] for earlier in built_on(page, index)) + (command,)
        RUNS.setdefault(chain, []).append(source)
HELP = {
    name: CliRunner().invoke(main, [*name.split()[1:], "--help"]).output
    for name, _ in commands(main)
}


# Pages whose examples use a plugin distribution of the repository: it is installed, as the page
# says, into a folder of its own that is on PYTHONPATH for that page's examples only.
PLUGINS = {"docs/plugins.md": EXAMPLE}


@pytest.fixture(scope="module")
def plugin_sites(tmp_path_factory):
    """The folder each page's plugin distribution is installed in, installed on first use."""
    made = {}

    def site(source: str) -> Path:
        if source not in made:
            made[source] = install(PLUGINS[source], tmp_path_factory.mktemp("plugin"))
        return made[source]

    return site


def test_there_are_examples():
    sources = {source for source, _ in EXAMPLES}
    assert {"README.md", "--help"} <= sources and len(EXAMPLES) > 30
    assert sum(name.startswith("docs/") for name in DOCUMENTS) >= 9
    assert any(
        c.startswith("bwplan export vc") for s, c in EXAMPLES if s == "--help"
    )  # subcommands too


@pytest.mark.slow
@pytest.mark.parametrize(
    "chain, sources", RUNS.items(), ids=[f"{s[0]}: {c[-1]}" for c, s in RUNS.items()]
)
def test_example_runs(tmp_path, plugin_sites, chain, sources):
    scratch = tmp_path / "repo"
    for folder in ("problems", "cells", "domain", "docs/frames"):  # docs/frames: observe's
        shutil.copytree(ROOT / folder, scratch / folder)
    env = dict(os.environ, PATH=str(Path(sys.executable).parent) + os.pathsep + os.environ["PATH"])
    for source in set(sources) & PLUGINS.keys():
        env = environment(plugin_sites(source), env)
    where = " and ".join(sorted(set(sources)))
    *before, command = chain
    for earlier in before:
        _runs(scratch, env, f"{where}, before `{command}`", earlier)
    if command.startswith(SERVES):
        _serves(scratch, env, where, command[len(SERVES) :])
    else:
        _runs(scratch, env, where, command)


# `bwplan execute` with no --http before the end of its command (a pipe, &&, ;)
DEFAULT_PORT = re.compile(r"\bbwplan execute (?![^|&;]*--http)")


def _own_port(command: str) -> str:
    return DEFAULT_PORT.sub("bwplan execute --http 127.0.0.1:0 ", command)


def _runs(scratch, env, where, command):
    done = subprocess.run(
        ["bash", "-o", "pipefail", "-c", _own_port(command)],
        cwd=scratch,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
        stdin=subprocess.DEVNULL,
    )
    assert done.returncode == 0, (
        f"{where}: `{command}` exited {done.returncode}:\n{done.stderr[-2000:]}"
    )


def _serves(scratch, env, source, command):
    """A server example: still running after 8 s (it came up and did not fail), then stopped."""
    server = subprocess.Popen(
        ["bash", "-c", "exec " + _own_port(command)],
        cwd=scratch,
        env=env,
        text=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        start_new_session=True,
    )
    try:
        server.wait(timeout=8)
    except subprocess.TimeoutExpired:
        return  # serving, as the example says
    finally:
        if server.poll() is None:
            os.killpg(server.pid, signal.SIGINT)
            try:
                server.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(server.pid, signal.SIGKILL)
                server.wait(timeout=10)
    out, err = server.communicate(timeout=10)
    pytest.fail(
        f"{source}: `{command}` should keep serving but exited {server.returncode}:\n{err[-2000:]}"
    )


# "issue 14", "issues 3 and 4", "#14", "GH-14": how an internal tracker number is written.
ISSUE_NUMBER = re.compile(r"\bissues?\s+#?\d+|(?<![\w&#/])#\d+\b|\bGH-\d+", re.IGNORECASE)
OUTSIDE = re.compile(r"\.\./shared|/work/|(?<![\w.])\.\./(?!README\.md|docs/)")


def _user_texts() -> dict[str, str]:
    return {
        **{name: path.read_text() for name, path in DOCUMENTS.items()},
        **{f"{name} --help": text for name, text in HELP.items()},
    }


def test_the_issue_number_pattern_finds_what_it_should():
    for text in ("see issue 14", "Issue #3", "(#14)", "GH-7", "issues 12"):
        assert ISSUE_NUMBER.search(text), text
    for text in (
        "`#k` marks the k-th expansion",
        "## Search",
        "# serves until Ctrl-C",
        "n9*",
        "&#8722;",
        "colour #1f77b4",
    ):
        assert not ISSUE_NUMBER.search(text), text


@pytest.mark.parametrize("name", sorted(_user_texts()))
def test_no_user_document_names_an_internal_issue_or_a_path_outside_the_clone(name):
    text = _user_texts()[name]
    assert not ISSUE_NUMBER.search(text), f"{name}: {ISSUE_NUMBER.search(text).group(0)!r}"
    assert not OUTSIDE.search(text), f"{name}: {OUTSIDE.search(text).group(0)!r}"


def test_the_readme_is_a_front_door():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 300, len(lines)


LINK = re.compile(r"\]\(([^)\s]+)\)")


@pytest.mark.parametrize("name", sorted(DOCUMENTS))
def test_links_between_the_documents_resolve(name):
    path = DOCUMENTS[name]
    for target in LINK.findall(path.read_text()):
        if re.match(r"[a-z]+:", target) or target.startswith("#"):
            continue  # a web address or an anchor on the same page
        assert (path.parent / target.split("#")[0]).exists(), f"{name}: link to {target}"


def test_the_readme_lists_the_exit_codes_of_the_one_table():
    from blockworld.errors import ExitCode

    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Exit codes") : text.index("\n## ", text.index("## Exit codes"))]
    listed = {int(code) for code in re.findall(r"^\| (\d+) \|", section, re.MULTILINE)}
    assert listed == {value for name, value in vars(ExitCode).items() if name.isupper()}
