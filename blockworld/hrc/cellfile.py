"""The assembly cell: its team of agents, how long each action takes them, and what they cannot do.

A cell file is TOML (format: `cells/default.toml`, `cells/constrained.toml`,
`cells/two-robots.toml`). The team is one `[agents.NAME]` table per agent, in the order of the
file: `kind = "human"` (an operator) or `"robot"`; a robot also names its `driver` (a
`bwplan.robots` entry: `sim`, `ur`), optionally its `host` and its `base = [x, y, z, yaw]` (metres
and radians, in the frame of `[layout.places]`; default the origin: that frame is its base
frame). The older form, a `[human]` and a `[robot]` table, is the team of two agents named
`human` (kind human) and `robot` (kind robot, its driver `--robot`); those two come first, in
that order, when a file mixes both forms. Names are letters, digits, `-` and `_`; they must
differ in more than case.

Durations are seconds per action kind — `place` (onto an empty place) or `stack` (onto a
block) — with optional overrides for moving a given block or placing onto a given place (a
block override wins over a place override, which wins over the kind's time). Drops and
mistakes: each attempt of an action fails with probability `drop_probability` (costing
`drop_penalty` seconds before the retry) or `mistake_probability` (`mistake_penalty`); attempts
repeat until one succeeds, so the expected time is (d + pd*Pd + pm*Pm) / (1 - pd - pm).

The built-in default (`blockworld/data/default-cell.toml`, a copy of `cells/default.toml`) holds
Table II's means: operator place 10.5 s, stack 16.3 s; robot place 3.2 s, stack 3.0 s.

An optional `[layout]` table gives a real robot its poses (`cells/ur3e.toml`): the position
of each place in the robot's base frame, the block height and width, the approach height, the tool
output that drives the suction cup, speeds and accelerations. It is validated here and handed
to robot drivers as a plain dict (`CellFile.layout`, empty when the file has none).
`block_width` (default: the block height) is the width a camera sees of a block's face.

An optional `[camera]` table (`cells/camera.toml`) is the contract a camera reads the cell by:
ArUco markers of `dictionary`, `marker_size` metres wide, whose centres (`markers`: id ->
[x, y, z] in the frame of `[layout.places]`) lie in the vertical plane through the places'
centres; `[camera.colours]` maps a `has-colour` name to RGB or an OpenCV HSV range; `backdrop`
is the colour behind the towers; `[camera.distortion]` (optional) is a calibrated lens's
focal length, centre and distortion coefficients (OpenCV's), for the frames' size. It needs
`[layout]`, is validated here (the plane too) and is handed to observers as a plain dict
(`CellFile.camera`, empty when the file has none).

Bounds: a cell file is read up to `MAX_CELL_BYTES` (1 MB; real ones are a few KB), as UTF-8
(a leading byte-order mark is accepted), and every duration — the action times, their
overrides, the penalties, `suction_seconds`, `step_timeout` — is at most `MAX_SECONDS`
(86,400 s, one day): a longer one is a typo or the wrong unit (and 1e308 s would overflow
the schedule's integer milliseconds).

Checks beyond each value: a robot in `[agents.NAME]` names a registered driver; two robots'
bases are at least `MIN_BASE_GAP` apart (one spot cannot hold two arms); the team has an
operator when `min_operator_share` asks for one; and, once the problem is known
(`check_names`), in a file with `[agents.NAME]` tables, every block some agent can handle and
every place some agent can reach.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, TypedDict

from ..errors import InputError
from ..storage.files import decode_utf8, read_bounded
from ..task.world import World

HUMAN, ROBOT = "human", "robot"
AGENT_KINDS = (HUMAN, ROBOT)  # what an agent is: an operator or a robot
LEGACY = {HUMAN: HUMAN, ROBOT: ROBOT}  # the older tables [human] and [robot]: name -> kind
ACTION_KINDS = ("place", "stack")
LABELS = {HUMAN: "Operator", ROBOT: "Robot"}  # how instructions name the two legacy agents
NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]{0,31}")
MIN_BASE_GAP = 0.01  # m: two robots' bases closer than this are one spot
_ROBOT_KEYS = {"driver", "host", "base"}
_AGENT_KEYS = {
    "place",
    "stack",
    "blocks",
    "places",
    "cannot_handle",
    "cannot_reach",
    "drop_probability",
    "drop_penalty",
    "mistake_probability",
    "mistake_penalty",
}
_CONSTRAINT_KEYS = {"one_agent_per_tower", "min_operator_share"}
# [layout] keys with their defaults (None: required). Lengths in metres, speeds in m/s,
# accelerations in m/s^2, the tool orientation as a rotation vector in radians.
LAYOUT_DEFAULTS = {
    "places": None,
    "block_height": None,
    "block_width": None,  # optional: 0.75 x the nearest two places' distance (0.05 alone)
    "approach_height": 0.10,
    "tool_orientation": [0.0, 3.1416, 0.0],
    "suction_output": 0,
    "suction_output_type": "standard",
    "suction_seconds": 0.3,
    "operator_input": 0,
    "speed": 0.25,
    "acceleration": 1.2,
    "approach_speed": 0.05,
    "approach_acceleration": 0.5,
    "step_timeout": 60.0,
}
OUTPUT_TYPES = {"standard": 8, "configurable": 8, "tool": 2}  # type -> number of outputs
MAX_CELL_BYTES = 2**20  # the largest cell file read
MAX_SECONDS = 86_400.0  # the longest duration a cell file may give: one day


@dataclass(frozen=True)
class Agent:
    name: str  # as the file names it: "human" and "robot" for the legacy tables
    kind: str  # "human" (an operator) or "robot"
    durations: dict[str, float]  # action kind -> seconds
    block_durations: dict[str, dict[str, float]] = field(default_factory=dict)  # block -> kind -> s
    place_durations: dict[str, float] = field(default_factory=dict)  # place -> s (place kind)
    cannot_handle: frozenset[str] = frozenset()  # blocks
    cannot_reach: frozenset[str] = frozenset()  # places (and every tower standing on them)
    drop_probability: float = 0.0
    drop_penalty: float = 0.0
    mistake_probability: float = 0.0
    mistake_penalty: float = 0.0
    driver: str | None = None  # a robot's bwplan.robots entry; None: --robot (legacy [robot])
    host: str | None = None  # a robot's address, for its driver
    base: tuple[float, float, float, float] | None = None  # a robot's x, y, z, yaw; None: origin

    @property
    def label(self) -> str:
        return label(self.name)

    @property
    def subject(self) -> str:
        """How a sentence names the agent: "the operator", "the robot", else its label."""
        return f"the {LABELS[self.name].lower()}" if self.name in LABELS else self.label

    def duration(self, kind: str, block: str, target: str) -> float:
        """Nominal seconds to move `block` onto `target` (a place when kind is place)."""
        by_block = self.block_durations.get(block, {})
        if kind in by_block:
            return by_block[kind]
        if kind == "place" and target in self.place_durations:
            return self.place_durations[target]
        return self.durations[kind]

    def expected(self, seconds: float) -> float:
        """Expected seconds with drops and mistakes (geometric number of attempts)."""
        fail = self.drop_probability + self.mistake_probability
        penalty = (
            self.drop_probability * self.drop_penalty
            + self.mistake_probability * self.mistake_penalty
        )
        return (seconds + penalty) / (1.0 - fail)


def label(name: str) -> str:
    """How instructions and charts name an agent: "Operator" and "Robot" for the legacy two,
    else its name with a capital first letter ("anna" -> "Anna")."""
    return LABELS.get(name, name[:1].upper() + name[1:])


def is_operator(agent: Agent) -> bool:
    """An operator: what `min_operator_share` counts and the paper's H_i marks."""
    return agent.kind == HUMAN


def team_text(agents: list[Agent]) -> str:
    """ "1 operator and 2 robots" """
    humans = sum(is_operator(a) for a in agents)
    robots = len(agents) - humans
    return f"{humans} operator{'s' * (humans != 1)} and {robots} robot{'s' * (robots != 1)}"


@dataclass(frozen=True)
class CellFile:
    source: str
    agents: dict[str, Agent]
    one_agent_per_tower: bool = True
    min_operator_share: float = 0.0
    layout: dict[str, Any] = field(
        default_factory=dict, compare=False
    )  # [layout], normalised; {} if none
    camera: dict[str, Any] = field(
        default_factory=dict, compare=False
    )  # [camera], normalised; {} if none
    keys: dict[str, str] = field(
        default_factory=dict, compare=False
    )  # agent name -> its table's key ("human", "robot", "agents.NAME") for error messages

    @property
    def has_failures(self) -> bool:
        return any(a.drop_probability or a.mistake_probability for a in self.agents.values())

    @property
    def humans(self) -> tuple[str, ...]:
        """The operators' names, in the order of the file."""
        return tuple(name for name, a in self.agents.items() if is_operator(a))

    @property
    def robots(self) -> tuple[str, ...]:
        """The robots' names, in the order of the file."""
        return tuple(name for name, a in self.agents.items() if not is_operator(a))

    @property
    def team(self) -> str:
        """ "1 operator and 2 robots" """
        return team_text(list(self.agents.values()))

    @property
    def is_team(self) -> bool:
        """Whether the file has [agents.NAME] tables (not only [human] and [robot])."""
        return any(key.startswith("agents.") for key in self.keys.values())

    def key(self, name: str) -> str:
        """The table an agent's keys are under: `human`, `robot` or `agents.NAME`."""
        return self.keys.get(name, f"agents.{name}")

    def check_names(self, world: World) -> None:
        """Every block and place the cell names must exist in the problem; in a team file
        (one with [agents.NAME] tables) every block must be one some agent can handle and
        every place one some agent can reach. The older form leaves that to the policies,
        whose error names the first step no agent can do, as it always has."""
        for agent in self.agents.values():
            table = self.key(agent.name)
            named = [("blocks", b, world.blocks) for b in agent.block_durations]
            named += [("places", p, world.places) for p in agent.place_durations]
            named += [("cannot_handle", b, world.blocks) for b in sorted(agent.cannot_handle)]
            named += [("cannot_reach", p, world.places) for p in sorted(agent.cannot_reach)]
            for key, name, known in named:
                if name not in known:
                    what = "block" if known is world.blocks else "place"
                    raise InputError(
                        f"{table}.{key}: the problem has no {what} '{name}'", self.source
                    )
        if not self.is_team:
            return
        team = list(self.agents.values())
        for what, names, key in (
            ("handle", world.blocks, "cannot_handle"),
            ("reach", world.places, "cannot_reach"),
        ):
            for name in names:
                if all(name in getattr(a, key) for a in team):
                    raise InputError(
                        f"{self.key(team[-1].name)}.{key}: no agent can {what} {name} "
                        f"(every agent's {key} names it)",
                        self.source,
                    )


def _fail(source: str, key: str, message: str) -> InputError:
    return InputError(f"{key}: {message}", source)


# The checks below take a value as TOML gave it (`object`: any TOML type, or a table of them)
# and return it checked, or raise naming the key.


def _seconds(source: str, key: str, value: object, allow_zero: bool = False) -> float:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or not math.isfinite(value)
        or value < 0
        or (value == 0 and not allow_zero)
    ):
        bound = ">= 0" if allow_zero else "> 0"
        raise _fail(source, key, f"must be a number of seconds {bound}, got {value!r}")
    if value > MAX_SECONDS:
        raise _fail(
            source, key, f"must be at most {MAX_SECONDS:.0f} seconds (one day), got {value!r}"
        )
    return float(value)


def _probability(source: str, key: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value < 1:
        raise _fail(source, key, f"must be a probability in [0, 1), got {value!r}")
    return float(value)


def _names(source: str, key: str, value: object) -> frozenset[str]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _fail(source, key, f"must be a list of names, got {value!r}")
    return frozenset(value)


def _table(source: str, key: str, value: object, allowed: set[str] | None = None) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise _fail(source, key, f"must be a table, got {value!r}")
    if allowed is not None:
        for name in value:
            if name not in allowed:
                raise _fail(
                    source,
                    f"{key}.{name}",
                    "unknown key (known: " + ", ".join(sorted(allowed)) + ")",
                )
    return value


def _agent(source: str, key: str, name: str, raw: object, legacy: bool) -> Agent:
    """One agent's table, under `key` (`human`, `robot` or `agents.NAME`)."""
    data = _table(source, key, raw)
    kind = LEGACY.get(name, "")
    if legacy:
        _table(source, key, data, _AGENT_KEYS)
    else:
        given = data.get("kind")
        if given is None:
            raise _fail(source, f"{key}.kind", 'missing ("human" or "robot")')
        if given not in AGENT_KINDS:
            raise _fail(source, f"{key}.kind", f'must be "human" or "robot", got {given!r}')
        if kind and given != kind:  # "human" and "robot" mean what the older tables meant
            raise _fail(source, f"{key}.kind", f'an agent named {name!r} is of kind "{kind}"')
        kind = str(given)
        extra = sorted(_ROBOT_KEYS & set(data)) if kind == HUMAN else []
        if extra:
            raise _fail(source, f"{key}.{extra[0]}", f"an operator has no {extra[0]} (a robot has)")
        _table(
            source, key, data, _AGENT_KEYS | {"kind"} | (_ROBOT_KEYS if kind == ROBOT else set())
        )
    for action in ACTION_KINDS:
        if action not in data:
            raise _fail(source, f"{key}.{action}", "missing (seconds for this action kind)")
    durations = {a: _seconds(source, f"{key}.{a}", data[a]) for a in ACTION_KINDS}
    blocks = {}
    for block, value in _table(source, f"{key}.blocks", data.get("blocks", {})).items():
        at = f"{key}.blocks.{block}"
        if isinstance(value, dict):
            _table(source, at, value, set(ACTION_KINDS))
            blocks[block] = {k: _seconds(source, f"{at}.{k}", v) for k, v in value.items()}
        else:
            seconds = _seconds(source, at, value)
            blocks[block] = {a: seconds for a in ACTION_KINDS}
    places = {
        place: _seconds(source, f"{key}.places.{place}", value)
        for place, value in _table(source, f"{key}.places", data.get("places", {})).items()
    }
    numbers = {}
    for failure in ("drop", "mistake"):
        p_key, t_key = f"{failure}_probability", f"{failure}_penalty"
        numbers[p_key] = _probability(source, f"{key}.{p_key}", data.get(p_key, 0.0))
        numbers[t_key] = _seconds(source, f"{key}.{t_key}", data.get(t_key, 0.0), allow_zero=True)
    if numbers["drop_probability"] + numbers["mistake_probability"] >= 1:
        raise _fail(
            source,
            f"{key}.mistake_probability",
            "drop_probability + mistake_probability must be below 1",
        )
    robot: dict[str, Any] = {}
    if kind == ROBOT and not legacy:
        robot = _robot(source, key, data)
    return Agent(
        name,
        kind,
        durations,
        blocks,
        places,
        _names(source, f"{key}.cannot_handle", data.get("cannot_handle", [])),
        _names(source, f"{key}.cannot_reach", data.get("cannot_reach", [])),
        numbers["drop_probability"],
        numbers["drop_penalty"],
        numbers["mistake_probability"],
        numbers["mistake_penalty"],
        **robot,
    )


def _robot(source: str, key: str, data: dict[str, Any]) -> dict[str, Any]:
    """A robot's driver (registered in `bwplan.robots`), host and base pose."""
    from ..registry.entries import ROBOTS

    driver = data.get("driver")
    known = ", ".join(ROBOTS.entries) or "none installed"
    if driver is None:
        raise _fail(source, f"{key}.driver", f"missing (a robot names its driver: {known})")
    if not isinstance(driver, str) or driver not in ROBOTS.entries:
        raise _fail(source, f"{key}.driver", f"unknown robot driver {driver!r} (known: {known})")
    host = data.get("host")
    if host is not None and (not isinstance(host, str) or not host.strip()):
        raise _fail(source, f"{key}.host", f"must be a host name or address, got {host!r}")
    base = data.get("base")
    if base is not None:
        if not isinstance(base, list) or len(base) != 4:
            raise _fail(
                source,
                f"{key}.base",
                f"must be [x, y, z, yaw] (metres, radians), got {base!r}",
            )
        base = tuple(_length(source, f"{key}.base", v, positive=False) for v in base)
    return {"driver": driver, "host": host, "base": base}


def _length(source: str, key: str, value: object, positive: bool = True) -> float:
    if (
        isinstance(value, bool)
        or not isinstance(value, (int, float))
        or not math.isfinite(value)
        or (positive and value <= 0)
    ):
        raise _fail(source, key, f"must be a number{' > 0' if positive else ''}, got {value!r}")
    return float(value)


def _vector(source: str, key: str, value: object) -> list[float]:
    if not isinstance(value, list) or len(value) != 3:
        raise _fail(source, key, f"must be a list of 3 numbers [x, y, z], got {value!r}")
    return [_length(source, key, v, positive=False) for v in value]


def _index(source: str, key: str, value: object, count: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < count:
        raise _fail(source, key, f"must be an integer from 0 to {count - 1}, got {value!r}")
    return value


def _layout(source: str, raw: object) -> dict[str, Any]:
    """The [layout] table with every key present and checked (see LAYOUT_DEFAULTS)."""
    data = _table(source, "layout", raw, set(LAYOUT_DEFAULTS) | {"block_width"})
    for key, default in LAYOUT_DEFAULTS.items():
        if default is None and key not in data and key != "block_width":
            raise _fail(source, f"layout.{key}", "missing")
    places = _table(source, "layout.places", data["places"])
    if not places:
        raise _fail(source, "layout.places", "must give the position of at least one place")
    layout: dict[str, Any] = {
        "places": {
            name: _vector(source, f"layout.places.{name}", value) for name, value in places.items()
        }
    }

    def value(key: str) -> object:
        return data.get(key, LAYOUT_DEFAULTS[key])

    layout["block_height"] = _length(source, "layout.block_height", value("block_height"))
    layout["block_width"] = (
        _length(source, "layout.block_width", data["block_width"])
        if "block_width" in data
        else block_width(layout["places"])
    )
    layout["tool_orientation"] = _vector(
        source, "layout.tool_orientation", value("tool_orientation")
    )
    kind = value("suction_output_type")
    if not isinstance(kind, str) or kind not in OUTPUT_TYPES:
        raise _fail(
            source,
            "layout.suction_output_type",
            f"must be one of {', '.join(sorted(OUTPUT_TYPES))}, got {kind!r}",
        )
    layout["suction_output_type"] = kind
    layout["suction_output"] = _index(
        source, "layout.suction_output", value("suction_output"), OUTPUT_TYPES[kind]
    )
    layout["operator_input"] = _index(source, "layout.operator_input", value("operator_input"), 8)
    layout["suction_seconds"] = _seconds(
        source, "layout.suction_seconds", value("suction_seconds"), allow_zero=True
    )
    layout["step_timeout"] = _seconds(source, "layout.step_timeout", value("step_timeout"))
    for key in (
        "approach_height",
        "speed",
        "acceleration",
        "approach_speed",
        "approach_acceleration",
    ):
        layout[key] = _length(source, f"layout.{key}", value(key))
    return layout


# OpenCV's predefined ArUco dictionaries and their sizes (the ids they hold)
DICTIONARIES = {
    f"DICT_{bits}X{bits}_{size}": size for bits in (4, 5, 6, 7) for size in (50, 100, 250, 1000)
}
DICTIONARIES.update(
    {
        "DICT_ARUCO_ORIGINAL": 1024,
        "DICT_APRILTAG_16h5": 30,
        "DICT_APRILTAG_25h9": 35,
        "DICT_APRILTAG_36h10": 2320,
        "DICT_APRILTAG_36h11": 587,
    }
)
CAMERA_DEFAULTS: dict[str, Any] = {
    "dictionary": "DICT_4X4_50",
    "marker_size": None,
    "markers": None,
    "colours": {},
    "backdrop": "white",
    "steady_frames": 3,
    "fps": 10.0,
    "distortion": {},
}
DISTORTION_KEYS = ("size", "focal", "centre", "coefficients")
MAX_COEFFICIENTS = 5  # k1, k2, p1, p2, k3: OpenCV's order
PLANE_TOLERANCE = 0.01  # m: how far a marker or a place may lie off the camera's plane


def camera_plane(points: list[list[float]]) -> tuple[list[float], list[float]]:
    """The vertical plane through `points` ([x, y, z]): (origin [x, y], unit axis [dx, dy]).

    The axis is the principal direction of the points' horizontal positions (the closed form
    of a 2x2 eigenvector), pointing from the first point towards the others' mean when the
    first is not the mean; in-plane coordinates are then u = (p - origin) . axis, v = z."""
    n = len(points)
    mx = sum(p[0] for p in points) / n
    my = sum(p[1] for p in points) / n
    sxx = sum((p[0] - mx) ** 2 for p in points)
    syy = sum((p[1] - my) ** 2 for p in points)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in points)
    angle = 0.5 * math.atan2(2 * sxy, sxx - syy)
    axis = [math.cos(angle), math.sin(angle)]
    if (points[0][0] - mx) * axis[0] + (points[0][1] - my) * axis[1] > 0:
        axis = [-axis[0], -axis[1]]
    return [mx, my], axis


def plane_offset(origin: list[float], axis: list[float], point: list[float]) -> tuple[float, float]:
    """(u, off): a point's position along the plane, and its distance off it."""
    dx, dy = point[0] - origin[0], point[1] - origin[1]
    return dx * axis[0] + dy * axis[1], -dx * axis[1] + dy * axis[0]


class ColourSpec(TypedDict, total=False):
    """A [camera.colours] entry, checked: one of the two keys."""

    rgb: list[int]  # [r, g, b], 0-255
    hsv: list[list[int]]  # [[h, s, v] low, [h, s, v] high], OpenCV's ranges


def _colour_spec(source: str, key: str, value: object) -> ColourSpec:
    """RGB [r, g, b] (0-255), or {hsv = [[h, s, v], [h, s, v]]} (OpenCV's H 0-179, S, V 0-255;
    a low hue above the high one wraps through red)."""

    def triple(v: object, top: tuple[int, int, int]) -> bool:
        return (
            isinstance(v, list)
            and len(v) == 3
            and all(
                isinstance(c, int) and not isinstance(c, bool) and 0 <= c <= t
                for c, t in zip(v, top, strict=False)
            )
        )

    if isinstance(value, list):
        if not triple(value, (255, 255, 255)):
            raise _fail(source, key, f"must be [r, g, b] with integers 0-255, got {value!r}")
        return {"rgb": list(value)}
    if isinstance(value, dict):
        _table(source, key, value, {"hsv"})
        hsv = value.get("hsv")
        if not (
            isinstance(hsv, list) and len(hsv) == 2 and all(triple(v, (179, 255, 255)) for v in hsv)
        ):
            raise _fail(
                source,
                f"{key}.hsv",
                f"must be [[h, s, v], [h, s, v]] (low, high; H 0-179, S and V 0-255), got {hsv!r}",
            )
        if any(lo > hi for lo, hi in zip(hsv[0][1:], hsv[1][1:], strict=False)):
            raise _fail(source, f"{key}.hsv", "the low S and V must not be above the high ones")
        return {"hsv": [list(hsv[0]), list(hsv[1])]}
    raise _fail(
        source, key, f"must be [r, g, b] or {{hsv = [[h, s, v], [h, s, v]]}}, got {value!r}"
    )


def _camera(source: str, raw: object, layout: dict[str, Any]) -> dict[str, Any]:
    """The [camera] table with every key present and checked (see CAMERA_DEFAULTS), the plane
    of the markers and places too."""
    data = _table(source, "camera", raw, set(CAMERA_DEFAULTS))
    for key, default in CAMERA_DEFAULTS.items():
        if default is None and key not in data:
            raise _fail(source, f"camera.{key}", "missing")
    camera: dict[str, Any] = {}
    dictionary = data.get("dictionary", CAMERA_DEFAULTS["dictionary"])
    if not isinstance(dictionary, str) or dictionary not in DICTIONARIES:
        raise _fail(
            source,
            "camera.dictionary",
            f"unknown ArUco dictionary {dictionary!r} "
            "(known: DICT_4X4_50 ... DICT_7X7_1000, DICT_ARUCO_ORIGINAL, DICT_APRILTAG_*)",
        )
    camera["dictionary"] = dictionary
    camera["marker_size"] = _length(source, "camera.marker_size", data["marker_size"])
    markers = {}
    for name, xyz in _table(source, "camera.markers", data["markers"]).items():
        key = f"camera.markers.{name}"
        if not name.isdigit() or int(name) >= DICTIONARIES[dictionary]:
            raise _fail(
                source,
                key,
                f"a marker id must be an integer 0-{DICTIONARIES[dictionary] - 1} "
                f"of {dictionary}, got {name!r}",
            )
        markers[int(name)] = _vector(source, key, xyz)
    if len(markers) < 4:
        raise _fail(source, "camera.markers", f"needs at least 4 markers, got {len(markers)}")
    camera["markers"] = markers
    places = layout["places"]
    origin, axis = camera_plane(list(places.values()) + list(markers.values()))
    for what, named in (("places", places), ("markers", markers)):
        for named_as, xyz in named.items():
            off = plane_offset(origin, axis, xyz)[1]
            if abs(off) > PLANE_TOLERANCE:
                raise _fail(
                    source,
                    f"{'layout' if what == 'places' else 'camera'}.{what}.{named_as}",
                    f"lies {abs(off) * 1000:.0f} mm off the vertical plane through the "
                    f"places and markers (at most {PLANE_TOLERANCE * 1000:.0f} mm)",
                )
    # at least one marker off the line through two others: else no homography of the plane
    flat = [(plane_offset(origin, axis, xyz)[0], xyz[2]) for xyz in markers.values()]
    (u0, v0), spread = flat[0], 0.0
    far = max(flat, key=lambda p: (p[0] - u0) ** 2 + (p[1] - v0) ** 2)
    length = math.hypot(far[0] - u0, far[1] - v0)
    if length > 0:
        spread = max(
            abs((p[0] - u0) * (far[1] - v0) - (p[1] - v0) * (far[0] - u0)) / length for p in flat
        )
    if spread < camera["marker_size"]:
        raise _fail(
            source,
            "camera.markers",
            "the markers lie on one line: put at least one "
            "above or below the others (a plane needs four markers not on a line)",
        )
    colours = _table(source, "camera.colours", data.get("colours", {}))
    camera["colours"] = {
        name: _colour_spec(source, f"camera.colours.{name}", value)
        for name, value in colours.items()
    }
    backdrop = data.get("backdrop", CAMERA_DEFAULTS["backdrop"])
    camera["backdrop"] = (
        backdrop if isinstance(backdrop, str) else _colour_spec(source, "camera.backdrop", backdrop)
    )
    frames = data.get("steady_frames", CAMERA_DEFAULTS["steady_frames"])
    if isinstance(frames, bool) or not isinstance(frames, int) or not 1 <= frames <= 100:
        raise _fail(source, "camera.steady_frames", f"must be an integer 1-100, got {frames!r}")
    camera["steady_frames"] = frames
    camera["fps"] = _length(source, "camera.fps", data.get("fps", CAMERA_DEFAULTS["fps"]))
    camera["distortion"] = _distortion(source, data["distortion"]) if "distortion" in data else {}
    return camera


def _distortion(source: str, raw: object) -> dict[str, list[float]]:
    """[camera.distortion], normalised: size [w, h] (px), focal [fx, fy] (px), centre [cx, cy]
    (px; default the middle of `size`), coefficients [k1, k2, p1, p2, k3] (zeros after the
    ones given)."""
    data = _table(source, "camera.distortion", raw, set(DISTORTION_KEYS))
    for key in ("size", "focal", "coefficients"):
        if key not in data:
            raise _fail(source, f"camera.distortion.{key}", "missing")

    def numbers(key: str, value: object, low: int, high: int, positive: bool) -> list[float]:
        one = isinstance(value, (int, float)) and not isinstance(value, bool)
        values = [value] if one and low == 1 else value
        if not isinstance(values, list) or not low <= len(values) <= high:
            count = f"{low}" if low == high else f"{low} to {high}"
            raise _fail(
                source,
                f"camera.distortion.{key}",
                f"must be a list of {count} numbers, got {value!r}",
            )
        return [_length(source, f"camera.distortion.{key}", v, positive) for v in values]

    size = numbers("size", data["size"], 2, 2, True)
    focal = numbers("focal", data["focal"], 1, 2, True)
    centre = numbers("centre", data.get("centre", [size[0] / 2, size[1] / 2]), 2, 2, False)
    coefficients = numbers("coefficients", data["coefficients"], 1, MAX_COEFFICIENTS, False)
    if any(v != int(v) for v in size):
        raise _fail(source, "camera.distortion.size", f"must be whole pixels, got {data['size']!r}")
    if not all(0 <= c <= s for c, s in zip(centre, size, strict=True)):
        raise _fail(source, "camera.distortion.centre", f"must lie within the size {size!r}")
    return {
        "size": size,
        "focal": focal * 2 if len(focal) == 1 else focal,
        "centre": centre,
        "coefficients": coefficients + [0.0] * (MAX_COEFFICIENTS - len(coefficients)),
    }


def block_width(places: dict[str, list[float]]) -> float:
    """The default block width: 0.75 x the horizontal distance of the nearest two places, so
    neighbouring towers keep a gap; 0.05 m for a single place."""
    xy = [v[:2] for v in places.values()]
    gaps = [math.dist(a, b) for i, a in enumerate(xy) for b in xy[i + 1 :]]
    return round(0.75 * min(gaps), 4) if gaps and min(gaps) > 0 else 0.05


def _toml_value(value: object) -> str:
    if isinstance(value, str):
        return '"' + value + '"'
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return repr(value)


def layout_lines(layout: dict[str, Any]) -> list[str]:
    """The [layout] table as TOML lines (none when empty), for files bwplan writes."""
    if not layout:
        return []
    lines = ["", "[layout]"]
    lines += [f"{key} = {_toml_value(value)}" for key, value in layout.items() if key != "places"]
    lines += ["", "[layout.places]"]
    lines += [f"{name} = {_toml_value(xyz)}" for name, xyz in layout["places"].items()]
    return lines


def _spec_value(spec: str | ColourSpec) -> str:
    return (
        _toml_value(spec)
        if isinstance(spec, str)
        else _toml_value(spec["rgb"])
        if "rgb" in spec
        else f"{{ hsv = {_toml_value(spec['hsv'])} }}"
    )


def camera_lines(camera: dict[str, Any]) -> list[str]:
    """The [camera] table as TOML lines (none when empty), for files bwplan writes."""
    if not camera:
        return []
    lines = ["", "[camera]"]
    lines += [
        f"{key} = {_toml_value(value)}"
        for key, value in camera.items()
        if key not in ("markers", "colours", "backdrop", "distortion")
    ]
    lines.append(f"backdrop = {_spec_value(camera['backdrop'])}")
    if camera.get("distortion"):
        lines += ["", "[camera.distortion]"]
        lines += [f"{key} = {_toml_value(camera['distortion'][key])}" for key in DISTORTION_KEYS]
    lines += ["", "[camera.markers]"]
    lines += [f"{name} = {_toml_value(xyz)}" for name, xyz in camera["markers"].items()]
    if camera["colours"]:
        lines += ["", "[camera.colours]"]
        lines += [f"{name} = {_spec_value(spec)}" for name, spec in camera["colours"].items()]
    return lines


def _team(source: str, data: dict[str, Any]) -> tuple[dict[str, Agent], dict[str, str]]:
    """The agents (the legacy two first, then [agents.NAME] in file order) and their keys."""
    named = _table(source, "agents", data.get("agents", {}))
    agents: dict[str, Agent] = {}
    keys: dict[str, str] = {}
    # without [agents.NAME] tables, the older form: both [human] and [robot], as ever
    tables = [(name, name, True) for name in LEGACY if name in data or not named]
    tables += [(name, f"agents.{name}", False) for name in named]
    for name, key, legacy in tables:
        if legacy and name not in data:
            raise _fail(source, name, f"missing table (durations of the {LABELS[name].lower()})")
        if not NAME.fullmatch(name):
            raise _fail(
                source,
                key,
                "an agent's name is a letter, then letters, digits, '-' or '_' "
                f"(at most 32), got {name!r}",
            )
        twin = next((k for n, k in keys.items() if n.lower() == name.lower()), None)
        if twin is not None:
            raise _fail(source, key, f"the name {name!r} is used twice (also {twin})")
        raw = data[name] if legacy else named[name]
        agents[name], keys[name] = _agent(source, key, name, raw, legacy), key
    robots = [a for a in agents.values() if a.kind == ROBOT]
    for k, robot in enumerate(robots):
        for other in robots[:k]:
            here, there = robot.base or (0.0,) * 4, other.base or (0.0,) * 4
            if math.dist(here[:3], there[:3]) < MIN_BASE_GAP:
                raise _fail(
                    source,
                    f"{keys[robot.name]}.base",
                    f"{list(here[:3])} is where {keys[other.name]} stands"
                    f"{'' if other.base else ' (no base: the origin)'}: two robots' bases "
                    f"must be at least {MIN_BASE_GAP * 100:.0f} cm apart",
                )
    return agents, keys


def parse_cell_file(text: str, source: str) -> CellFile:
    """A CellFile from TOML text; any error names the source and the key at fault."""
    try:
        data = tomllib.loads(text.removeprefix("\ufeff"))  # a byte-order mark is no statement
    except tomllib.TOMLDecodeError as err:
        message = str(err)
        at = re.search(r"\(at line (\d+), column (\d+)\)", message)
        if at:
            message = message[: at.start()].strip()
            raise InputError(
                f"TOML syntax: {message}", source, int(at.group(1)), int(at.group(2))
            ) from None
        raise InputError(f"TOML syntax: {message}", source) from None
    _table(source, "the file", data, {*LEGACY, "agents", "constraints", "layout", "camera"})
    agents, keys = _team(source, data)
    constraints = _table(source, "constraints", data.get("constraints", {}), _CONSTRAINT_KEYS)
    exclusive = constraints.get("one_agent_per_tower", True)
    if not isinstance(exclusive, bool):
        raise _fail(
            source, "constraints.one_agent_per_tower", f"must be true or false, got {exclusive!r}"
        )
    share = constraints.get("min_operator_share", 0.0)
    if isinstance(share, bool) or not isinstance(share, (int, float)) or not 0 <= share <= 1:
        raise _fail(
            source, "constraints.min_operator_share", f"must be a fraction in [0, 1], got {share!r}"
        )
    if share and not any(is_operator(a) for a in agents.values()):
        raise _fail(
            source,
            "constraints.min_operator_share",
            f"asks for an operator's share ({share:g}), but the team has no operator",
        )
    layout = _layout(source, data["layout"]) if "layout" in data else {}
    camera = {}
    if "camera" in data:
        if not layout:
            raise _fail(
                source, "camera", "needs a [layout] table (the places' positions and block_height)"
            )
        camera = _camera(source, data["camera"], layout)
    return CellFile(source, agents, exclusive, float(share), layout, camera, keys)


def read_cell_file(path: str | Path) -> CellFile:
    try:
        data = read_bounded(path, MAX_CELL_BYTES, "cell file")
    except OSError as err:
        raise InputError(f"cannot read cell file: {err.strerror or err}", str(path)) from None
    return parse_cell_file(decode_utf8(data, str(path)), str(path))


def default_cell_file() -> CellFile:
    text = (
        resources.files("blockworld").joinpath("data/default-cell.toml").read_text(encoding="utf-8")
    )
    return parse_cell_file(text, "<default cell>")
