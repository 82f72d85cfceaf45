"""Bounds on what the reader accepts, so that no input can hang bwplan or exhaust its memory.

- Input files are read up to `MAX_INPUT_BYTES`: the parser holds about 40 bytes of memory
  and takes tens of microseconds per byte of input, so a larger file is refused up front
  (it is almost always the wrong file: a log, an archive, a device).
- Brackets may nest at most `MAX_NESTING` deep. The LALR parser itself needs no recursion,
  but the model's formulas are nested dataclasses, and their equality, hash and repr, the
  checker and the validator all recurse once or twice per level; real PDDL nests about ten
  deep. Refusing deeper text here keeps every later stage safe from RecursionError.
- Messages quote at most `MAX_SHOWN` characters of the input, and never a control character.
"""

from __future__ import annotations

import re

from ..errors import ParseError

MAX_INPUT_BYTES = 8 * 2**20
MAX_NESTING = 200
MAX_SHOWN = 100

_BRACKETS_OR_COMMENT = re.compile(r"[()]|;[^\n]*")


def check_nesting(text: str, source: str) -> None:
    """Raise ParseError at the first '(' that opens a level deeper than MAX_NESTING."""
    if text.count("(") <= MAX_NESTING:
        return  # cannot nest deeper than the number of brackets
    depth = 0
    for match in _BRACKETS_OR_COMMENT.finditer(text):
        char = match.group()
        if char == "(":
            depth += 1
            if depth > MAX_NESTING:
                start = match.start()
                line = text.count("\n", 0, start) + 1
                column = start - (text.rfind("\n", 0, start) + 1) + 1
                raise ParseError(
                    f"brackets nested more than {MAX_NESTING} deep",
                    source,
                    line,
                    column,
                    context_line(text, line, column),
                )
        elif char == ")":
            depth -= 1


def shown(text: str, limit: int = MAX_SHOWN) -> str:
    """`text` safe to print in one line: control characters as '?', long text cut short."""
    text = "".join(c if c.isprintable() else "?" for c in text[: limit + 1])
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _lines(text: str) -> list[str]:
    # Lines as lark counts them (by "\n" only), without a final empty one.
    lines = text.split("\n")
    if len(lines) > 1 and not lines[-1]:
        lines.pop()
    return [line.removesuffix("\r") for line in lines]


def end_position(text: str) -> tuple[int, int]:
    """LINE, COL just after the last character of the last line."""
    lines = _lines(text)
    return len(lines), len(lines[-1]) + 1


def context_line(text: str, line: int, column: int) -> str:
    """The source line (a window of it around `column`, when long) and a caret under it."""
    lines = _lines(text)
    if not 1 <= line <= len(lines):
        return ""
    full = lines[line - 1].expandtabs(1)
    start = max(0, min(column - 1 - MAX_SHOWN // 2, len(full) - MAX_SHOWN))
    window = "".join(c if c.isprintable() else "?" for c in full[start : start + MAX_SHOWN])
    prefix = "..." if start else ""
    suffix = "..." if start + MAX_SHOWN < len(full) else ""
    return f"{prefix}{window}{suffix}\n{' ' * (len(prefix) + column - 1 - start)}^"
