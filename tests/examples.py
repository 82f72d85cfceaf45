"""The examples a user copies: every `bwplan ...` line in the sh/console blocks of the README and
of every page `docs/*.md`, and in every command's --help "Examples:" block, in the order they
appear.

An example whose comment says `serves until Ctrl-C` starts a server: it must come up and
keep running (the test stops it), rather than exit 0."""

from __future__ import annotations

import re
import shlex
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHELL_FENCES = {"sh", "console", "shell", "bash", ""}


def user_documents() -> list[Path]:
    """The README and every docs page: what a user reads (a page added later joins in)."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def document_examples(text: str) -> list[str]:
    """The examples of a Markdown text, in order."""
    lines = text.splitlines()
    found, fence = [], None
    for line in lines:
        stripped = line.strip()
        if stripped.startswith("```"):
            fence = stripped[3:].strip() if fence is None else None
            continue
        if fence in SHELL_FENCES:
            command = stripped[2:] if stripped.startswith("$ ") else stripped
            if fence == "" and not stripped.startswith("$ "):
                continue  # plain blocks show output; commands there are marked with $
            if is_command(command):
                found.append(_without_comment(command))
    return found


def is_command(line: str) -> bool:
    """A line that runs bwplan: `bwplan ...`, or bwplan after `|` or `&&`."""
    return line.startswith("bwplan ") or re.search(r"(\||&&)\s*bwplan ", line) is not None


def _without_comment(command: str) -> str:
    """The command without its comment, marked `SERVES` when the comment says it serves."""
    comment = re.search(r"\s+#\s(.*)$", command)
    bare = re.sub(r"\s+#\s.*$", "", command).strip()
    return SERVES + bare if comment and "serves until Ctrl-C" in comment.group(1) else bare


SERVES = "serves: "


def commands(group, prefix: str = "bwplan") -> list[tuple[str, object]]:
    """(full name, command) for the group and every command below it, subcommands included."""
    found = [(prefix, group)]
    for name, command in sorted(getattr(group, "commands", {}).items()):
        found.extend(commands(command, f"{prefix} {name}"))
    return found


def help_examples(group) -> list[tuple[str, str]]:
    """(command name, example) for every example line in every command's help text."""
    found = []
    for name, command in commands(group):
        text = command.help or ""
        block = text.split("Examples:", 1)[1] if "Examples:" in text else ""
        for line in block.splitlines():
            stripped = line.strip()
            if not stripped:
                if found and found[-1][0] == name:
                    break  # the examples block ends at the first blank line
                continue
            if is_command(stripped):
                found.append((name, _without_comment(stripped)))
    return found


# A name a page's examples write and read back in the scratch folder (sas_plan, run.jsonl);
# what the repository holds is under one of its folders (problems/..., cells/...).
SCRATCH_FILE = re.compile(r"[A-Za-z_][\w.-]*")


def _scratch_files(command: str) -> set[str]:
    return {
        word
        for word in shlex.split(command.removeprefix(SERVES))
        if SCRATCH_FILE.fullmatch(word) and ("." in word or "_" in word)
    }


def built_on(examples: list[str], index: int) -> list[int]:
    """The earlier examples of a page that the one at `index` builds on, in page order: for
    each scratch file it names, the nearest earlier example naming that file (it wrote the
    file, or read it from one that did, which is followed back in turn). Run after these
    alone, in a fresh scratch folder, an example sees the files it would see in page order."""
    wanted, found = _scratch_files(examples[index]), set()
    for earlier in range(index - 1, -1, -1):
        shared = wanted & _scratch_files(examples[earlier])
        if shared and not examples[earlier].startswith(SERVES):  # a server writes no file
            found |= {earlier, *built_on(examples, earlier)}
            wanted -= shared
    return sorted(found)
