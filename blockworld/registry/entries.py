"""Planners, heuristics and assigners, found through Python entry points.

Groups: `bwplan.planners`, `bwplan.heuristics`, `bwplan.assigners`, `bwplan.robots`,
`bwplan.observers`. The built-ins register
through the same mechanism as outside plugins (see pyproject.toml). Loading is lazy; a
plugin that fails to import is reported with its error and does not break the others.

A planner entry point may be a *family*: an object with `members() -> list[str]` and
`resolve(member) -> planner`; it answers names `FAMILY:MEMBER` (such as `up:fast-downward`).
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import json
import os
import sys
from dataclasses import dataclass
from typing import Any

from ..errors import BwplanError, UsageError

# The fastest optimal search is the default; the paper's eq. 7 is `--heuristic paper`
# (docs/paper.md).
DEFAULT_PLANNER = "astar"
DEFAULT_HEURISTIC = "deadlocks"

GROUPS = {
    "planner": "bwplan.planners",
    "heuristic": "bwplan.heuristics",
    "assigner": "bwplan.assigners",
    "robot": "bwplan.robots",
    "observer": "bwplan.observers",
}


class PluginLoadError(UsageError):
    """A registered plugin could not be imported."""


@dataclass
class Entry:
    name: str
    distribution: str
    target: str  # module:attribute
    loaded: Any = None  # what the entry point names: duck-typed (planner, heuristic, ...)
    error: str | None = None


class Registry:
    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, Entry] | None = None

    @property
    def entries(self) -> dict[str, Entry]:
        if self._entries is None:
            found: dict[str, Entry] = {}
            for name, dist, value in installed_entry_points().get(GROUPS[self.kind], []):
                found.setdefault(name, Entry(name, dist, value))
            self._entries = dict(sorted(found.items()))
        return self._entries

    def _load(self, entry: Entry) -> Any:
        if entry.loaded is None and entry.error is None:
            try:
                entry.loaded = _load_target(entry.target)
            except Exception as err:  # any import failure of a plugin is reported, not raised
                entry.error = f"{type(err).__name__}: {err}"
        return entry.loaded

    def load_all(self) -> list[Entry]:
        for entry in self.entries.values():
            self._load(entry)
        return list(self.entries.values())

    def members(self, entry: Entry) -> list[str]:
        """A family's member names; a family that cannot list them keeps that as its error."""
        try:
            return list(entry.loaded.members())
        except Exception as err:  # a broken plugin is reported, not raised
            entry.error = f"{type(err).__name__}: {err}"
            return []

    def names(self) -> list[str]:
        """Every name this registry answers, family members included (loads families);
        plugins that fail to load answer none."""
        result: list[str] = []
        for entry in self.entries.values():
            loaded = self._load(entry)
            if entry.error:
                continue
            if is_family(loaded):
                result.extend(f"{entry.name}:{member}" for member in self.members(entry))
            else:
                result.append(entry.name)
        return result

    def get(self, name: str) -> Any:
        family, _, member = name.partition(":")
        entry = self.entries.get(family if member else name)
        if entry is None:
            known = ", ".join(self.names()) or "none installed"
            raise UsageError(f"unknown {self.kind} '{name}' (known: {known})")
        loaded = self._load(entry)
        members = self.members(entry) if entry.error is None and is_family(loaded) else None
        if entry.error:
            raise PluginLoadError(
                f"{self.kind} '{entry.name}' from {entry.distribution} "
                f"failed to load: {entry.error}"
            )
        if member:
            if members is None:
                raise UsageError(f"{self.kind} '{family}' takes no ':{member}' suffix")
            if member not in members:
                known = ", ".join(f"{family}:{m}" for m in members)
                hint = getattr(loaded, "install_hint", "none installed")
                raise UsageError(f"unknown {self.kind} '{name}' (known: {known or hint})")
            return loaded.resolve(member)
        if members is not None:
            raise UsageError(
                f"{self.kind} '{name}' needs a member: one of "
                + ", ".join(f"{name}:{m}" for m in members)
            )
        return loaded


def _path_key() -> list[list[Any]]:
    """What the installed distributions depend on: every folder on sys.path and its mtime
    (installing, upgrading or removing a distribution rewrites its site-packages folder)."""
    key = []
    for folder in sys.path:
        try:
            key.append([folder, os.stat(folder or ".").st_mtime_ns])
        except OSError:
            key.append([folder, None])
    return key


def _load_target(target: str) -> object:
    """The object an entry point's value `module:attribute.path` names (what
    `EntryPoint.load` does, without importing importlib.metadata: its imports are about a
    sixth of a short run, and with the scan cached nothing else needs it)."""
    module, _, attributes = target.split("[")[0].partition(":")  # extras name no object
    obj = importlib.import_module(module.strip())
    for name in filter(None, attributes.strip().split(".")):
        obj = getattr(obj, name)
    return obj


def _scan() -> dict[str, list[list[str]]]:
    """One pass over the installed distributions' entry points (`select` works on what
    `metadata.entry_points()` returns on every Python bwplan runs on)."""
    from importlib import metadata  # only on a cache miss: see `_load_target`

    everything = metadata.entry_points()
    return {
        group: [
            [ep.name, ep.dist.name if ep.dist is not None else "?", ep.value]
            for ep in everything.select(group=group)
        ]
        for group in GROUPS.values()
    }


PATH_SETS_KEPT = 8  # sys.path layouts remembered per environment (one per script folder seen)


def _cache_file(folder: str) -> str:
    """One file per environment (interpreter and prefix), whatever script folder starts it:
    the file holds a bounded few path sets, so the cache never grows with the number of
    folders bwplan was started from."""
    environment = json.dumps([sys.executable, sys.prefix])
    return os.path.join(
        folder, f"entry-points-{hashlib.sha256(environment.encode()).hexdigest()[:16]}.json"
    )


def _cached_rows(path: str) -> list[dict[str, Any]]:
    try:
        with open(path) as handle:
            rows = json.load(handle)["layouts"]
        return [row for row in rows if isinstance(row, dict) and "key" in row and "groups" in row]
    except (OSError, ValueError, KeyError, TypeError):
        return []  # no cache yet, or a stale or damaged one: scan again


@functools.cache
def installed_entry_points() -> dict[str, list[list[str]]]:
    """bwplan's entry-point groups as [name, distribution, module:attribute] rows.

    Scanning every installed distribution's metadata is a large part of a short run's time, so
    the scan is kept in the user's private cache, keyed by the sys.path folders and their
    mtimes, and made again whenever one of them changes. Only names are cached: loading a
    plugin still imports it from where it is installed. One cache file per environment holds
    the PATH_SETS_KEPT most recently used sys.path layouts (a script's own folder comes first
    on sys.path, so runs of different scripts differ there).
    """
    from ..storage.cache import private_folder, write_private

    folder = private_folder()
    key = _path_key()
    path = _cache_file(folder) if folder else None
    rows = _cached_rows(path) if path else []
    for row in rows:
        if (
            row["key"] == key
            and isinstance(row["groups"], dict)
            and set(row["groups"]) == set(GROUPS.values())
        ):
            return row["groups"]
    groups = _scan()
    if path:
        folders = [entry[0] for entry in key]
        others = [row for row in rows if [entry[0] for entry in row["key"]] != folders]
        kept = [{"key": key, "groups": groups}] + others[: PATH_SETS_KEPT - 1]
        write_private(path, json.dumps({"layouts": kept}))
    return groups


def is_family(obj: object) -> bool:
    return hasattr(obj, "members") and hasattr(obj, "resolve")


def planners_for(task: object) -> list[str]:
    """The installed planners that can take the task (plugins that fail to load are left out)."""
    able = []
    for name in PLANNERS.names():
        try:
            if PLANNERS.get(name).supports(task) is None:
                able.append(name)
        except BwplanError:
            continue
    return able


PLANNERS = Registry("planner")
HEURISTICS = Registry("heuristic")
ASSIGNERS = Registry("assigner")
ROBOTS = Registry("robot")
OBSERVERS = Registry("observer")
