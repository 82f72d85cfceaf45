"""The search tree: recorded by a search observer (record), exported and read back (formats),
drawn like Fig. 3 (render), tabulated like Table I (table), explored in a browser (page).

May import world, colours, errors, output and networkx/matplotlib (lazily); the search never
imports it. The names below load their module on first use, so that `bwplan run` without
`--tree` or `--table` does not import the exporters.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .formats import FORMATS, check_path, export, read_tree
    from .record import ROOT, TreeRecorder
    from .table import TABLE_FORMATS, format_table, table_rows

_HOME = {
    "FORMATS": "formats",
    "check_path": "formats",
    "export": "formats",
    "read_tree": "formats",
    "ROOT": "record",
    "TreeRecorder": "record",
    "TABLE_FORMATS": "table",
    "format_table": "table",
    "table_rows": "table",
}

__all__ = [
    "FORMATS",
    "ROOT",
    "TABLE_FORMATS",
    "TreeRecorder",
    "check_path",
    "export",
    "format_table",
    "read_tree",
    "table_rows",
]


def __getattr__(name: str) -> object:
    if name not in _HOME:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f".{_HOME[name]}", __name__), name)
