"""Table I of the paper: the root and its children with B, P, parent, g, h, f, in four formats."""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

from ..errors import UsageError

if TYPE_CHECKING:
    from .record import SearchTree

TABLE_FORMATS = ("text", "markdown", "csv", "latex")
TABLE_HEADER = ("Rule", "Node Name", "B", "P", "Parent Node", "g", "h", "f")
DUPLICATE_NOTE = "* re-generated duplicate: its state was already reached with an equal or lower g"


def _number(value: float) -> str:
    return f"{value:g}"


def table_rows(tree: SearchTree, depth: int = 1) -> list[tuple[str, ...]]:
    """Table I's rows for the nodes up to `depth` levels below the root, in generation order."""
    from .record import node_order, vector_text  # here: the CLI imports TABLE_FORMATS at start-up

    rows: list[tuple[str, ...]] = []
    for name, data in sorted(tree.nodes(data=True), key=lambda item: node_order(item[0])):
        if data["g"] > depth:
            continue
        is_root = not data["parent"]
        rows.append(
            (
                "Parent Node" if is_root else data["rule"],
                name + ("*" if data["duplicate"] else ""),
                vector_text(data["B"]),
                vector_text(data["P"]),
                "0" if is_root else data["parent"],
                str(data["g"]),
                _number(data["h"]),
                _number(data["f"]),
            )
        )
    return rows


def _latex_escape(text: str) -> str:
    for char in "\\&%$#_{}":
        text = text.replace(char, "\\" + char)
    return text


def format_table(rows: list[tuple[str, ...]], fmt: str = "text") -> str:
    """Table I as text (aligned columns), markdown, csv or latex."""
    has_duplicates = any(row[1].endswith("*") for row in rows)
    if fmt == "csv":
        out = io.StringIO()
        import csv

        csv.writer(out, lineterminator="\n").writerows([TABLE_HEADER, *rows])
        return out.getvalue()
    if fmt == "markdown":
        lines = [
            "| " + " | ".join(TABLE_HEADER) + " |",
            "|" + "|".join("---" for _ in TABLE_HEADER) + "|",
        ]
        lines += ["| " + " | ".join(row) + " |" for row in rows]
    elif fmt == "latex":
        lines = [
            r"\begin{tabular}{lllllrrr}",
            r"\hline",
            " & ".join(TABLE_HEADER[:2])
            + r" & $B_s$ & $P_s$ & "
            + " & ".join(TABLE_HEADER[4:])
            + r" \\",
            r"\hline",
        ]
        lines += [" & ".join(_latex_escape(cell) for cell in row) + r" \\" for row in rows]
        lines += [r"\hline", r"\end{tabular}"]
    elif fmt == "text":
        widths = [
            max(len(row[i]) for row in [TABLE_HEADER, *rows]) for i in range(len(TABLE_HEADER))
        ]
        lines = [
            "  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=False)).rstrip()
            for row in [TABLE_HEADER, *rows]
        ]
        lines.insert(1, "  ".join("-" * w for w in widths))
    else:
        raise UsageError(f"unknown table format '{fmt}' (choose from {', '.join(TABLE_FORMATS)})")
    if has_duplicates:
        lines += ["", _latex_escape(DUPLICATE_NOTE) if fmt == "latex" else DUPLICATE_NOTE]
    return "\n".join(lines) + "\n"
