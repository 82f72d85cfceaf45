"""The camera: the [camera] contract in the cell file, reading frames of known truth, identity
by continuity, the K-frames rule, and `bwplan observe`.

Frames come from the frame generator (blockworld.observe.frames) at 640 x 360 to keep CI time
modest; the measurement `camera` (scripts/measure.py) reads 1280 x 720 frames too. Held-out
seeds: 10000-10029 (the quick test), 40000-40599 and 50000-50299 (the slow ones); tuning never
used them."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from camera_helpers import CELL, PROBLEM, ROOT, experiment, read_held_out

from blockworld.errors import InputError
from blockworld.hrc.cellfile import parse_cell_file
from blockworld.observe.camera import judge
from blockworld.observe.frames import sequence
from blockworld.observe.identity import resolve
from blockworld.observe.reader import Reader
from blockworld.observe.steady import Steady

cv2 = pytest.importorskip(
    "cv2", reason="the camera extra (opencv-python-headless) is in the test extra"
)

CAMERA_TABLES = CELL.read_text()


def _cell(text: str):
    return parse_cell_file(text, "cam.toml")


@pytest.mark.parametrize(
    "change, key",
    [
        (("marker_size = 0.07", ""), "camera.marker_size: missing"),
        (
            ('dictionary = "DICT_4X4_50"', 'dictionary = "DICT_9X9_5"'),
            "camera.dictionary: unknown ArUco dictionary",
        ),
        (
            ('dictionary = "DICT_4X4_50"', 'dictionary = ["DICT_4X4_50"]'),
            "camera.dictionary: unknown ArUco dictionary",
        ),
        (
            ("4 = [0.30, 0.00, 0.53]", "4 = [0.36, 0.00, 0.53]"),
            "camera.markers.4: lies 54 mm off the vertical plane",
        ),
        (
            ("4 = [0.30, 0.00, 0.53]", "77 = [0.30, 0.00, 0.53]"),
            "camera.markers.77: a marker id must be an integer 0-49",
        ),
        (
            ("grey = [125, 125, 125]", "grey = [300, 0, 0]"),
            "camera.colours.grey: must be [r, g, b]",
        ),
        (
            ("grey = [125, 125, 125]", "grey = { hsv = [[0, 0], [1, 2, 3]] }"),
            "camera.colours.grey.hsv: must be",
        ),
        (
            ("steady_frames = 3", "steady_frames = 0"),
            "camera.steady_frames: must be an integer 1-100",
        ),
        (("block_width = 0.05", "block_width = -1"), "layout.block_width: must be a number > 0"),
    ],
)
def test_a_bad_camera_table_names_the_file_and_key(change, key):
    old, new = change
    assert old in CAMERA_TABLES
    with pytest.raises(InputError) as err:
        _cell(CAMERA_TABLES.replace(old, new))
    assert str(err.value).startswith("cam.toml: " + key), str(err.value)


def test_markers_on_one_line_cannot_fix_the_plane():
    text = CAMERA_TABLES
    for old, new in (
        ("0.30]\n3", "0.05]\n3"),
        ("0.27, 0.30]", "0.27, 0.05]"),
        ("0.00, 0.53]", "0.00, 0.05]"),
    ):
        text = text.replace(old, new)
    with pytest.raises(InputError, match="camera.markers: the markers lie on one line"):
        _cell(text)


def test_a_camera_needs_the_layout_and_the_table_round_trips():
    start = CAMERA_TABLES.index("[layout]")
    with pytest.raises(InputError, match="camera: needs a \\[layout\\] table"):
        _cell(CAMERA_TABLES[:start] + CAMERA_TABLES[CAMERA_TABLES.index("[camera]") :])
    from blockworld.hrc.cellfile import camera_lines, layout_lines

    cell = _cell(CAMERA_TABLES)
    again = _cell(
        "[human]\nplace = 1\nstack = 1\n[robot]\nplace = 1\nstack = 1\n"
        + "\n".join(layout_lines(cell.layout) + camera_lines(cell.camera))
    )
    assert again.camera == cell.camera and again.layout == cell.layout


def test_colours_the_camera_cannot_tell_apart_are_refused():
    task, cell, _ = experiment()
    alike = CAMERA_TABLES.replace(
        "grey = [125, 125, 125]", "grey = [120, 120, 128]\npink = [122, 122, 122]"
    )
    with pytest.raises(InputError, match="'grey' and 'pink' look alike"):
        Reader(task.world, _cell(alike))


def test_frames_of_held_out_seeds_are_read_exactly_or_not_at_all():
    """30 random states, each from its own random camera pose, light, glare and lens (every
    third in the harshest setting: a +-40 % gradient, highlights that clip, the camera 30
    degrees up): none read as a wrong state (an unsure frame says so and gives no state),
    nearly all read exactly. The slow tests below hold larger sets to the targets."""
    exact, unsure, wrong = read_held_out(range(10_000, 10_030), harsh=lambda s: s % 3 == 0)
    print(f"held-out frames: {exact} of 30 read exactly, {len(unsure)} unsure, {len(wrong)} wrong")
    assert wrong == []
    assert exact >= 29, unsure


@pytest.mark.slow
def test_the_whole_range_of_the_generator_meets_its_targets():
    """600 frames of held-out seeds over the generator's whole range: at least 99.5 % read
    exactly, none wrong."""
    exact, unsure, wrong = read_held_out(range(40_000, 40_600))
    print(f"whole range: {exact} of 600 read exactly, {len(unsure)} unsure, {len(wrong)} wrong")
    assert wrong == []
    assert exact >= 597, unsure


@pytest.mark.slow
def test_the_harshest_setting_meets_its_target():
    """300 frames of held-out seeds with a +-40 % gradient, highlights that clip and the
    camera 30 degrees up (top faces above every tower): at least 98 % read exactly, none
    wrong."""
    exact, unsure, wrong = read_held_out(range(50_000, 50_300), harsh=lambda s: True)
    print(f"harshest: {exact} of 300 read exactly, {len(unsure)} unsure, {len(wrong)} wrong")
    assert wrong == []
    assert exact >= 294, unsure


@pytest.mark.slow
def test_a_whole_run_with_a_hand_posts_no_wrong_state_and_sees_every_move_within_3_frames():
    """1,000 frames: the experiment's moves and then random legal ones, each done by a hand
    that comes down, lifts the block, carries it over the towers and leaves."""
    import blockworld as bw

    task, cell, painter = experiment()
    reader, world = Reader(task.world, cell), task.world
    rng = np.random.default_rng(2222)
    plan = bw.solve(task).plan
    states = [task.initial]
    for step in plan.steps:
        states.append(world.apply(states[-1], tuple(world.index(a) for a in step.args)))
    while len(states) < 40:
        moves = list(world.successors(states[-1]))
        states.append(moves[int(rng.integers(len(moves)))][1])
    steady, posted, wrong = Steady(3), task.initial, []
    first_clear: dict[int, int] = {}  # move number -> first frame its result shows, hand gone
    seen_at: dict[int, int] = {}  # move number -> frame it was posted
    move, frames = 0, 0
    for index, shot in enumerate(sequence(painter, states, rng)):
        if index == 1000:
            break
        frames += 1
        if shot.state is not None and move + 1 < len(states) and shot.state == states[move + 1]:
            move += 1
        if not shot.hand and move not in first_clear:
            first_clear[move] = index
        reading = judge(reader, shot.image, posted)[1]
        hit = steady.push(reading.state, index)
        if hit and hit[0] != posted:
            if hit[0] != shot.state:
                wrong.append(index)
            posted = hit[0]
            seen_at[move] = index
    assert frames == 1000 and move >= 25
    assert wrong == []
    late = {
        m: seen_at.get(m, None)
        for m in range(1, move + 1)
        if m in first_clear and seen_at.get(m, 10**9) > first_clear[m] + 2
    }
    # the last move may have its result shown fewer than 3 frames before the sequence ends
    late.pop(move, None) if first_clear.get(move, 0) > 997 else None
    assert late == {}


def test_look_alike_blocks_are_told_apart_by_continuity_or_not_at_all():
    from camera_helpers import moved

    task, _, _ = experiment()
    world = task.world  # b1 and b4 are both yellow

    def colours(state):
        return tuple(tuple(world.colours[world.index(b)] for b in t) for t in world.towers(state))

    assert resolve(world, colours(task.initial), task.initial).state == task.initial
    state = task.initial  # b1 alone on p1, b4 on top of p5's tower, both free
    for block, onto in (("b9", "p4"), ("b7", "p5"), ("b4", "b7")):
        state = moved(world, state, block, onto)
    assert world.towers(state)[0] == ["b1"] and world.towers(state)[4] == ["b7", "b4"]
    # one yellow onto p2's tower: b4 from p5 is one move; b1 there and b4 on p1 would be two
    one = moved(world, state, "b4", "b8")
    reading = resolve(world, colours(one), state)
    assert (reading.state, reading.moves) == (one, 1)
    # both yellows onto p2's and p3's towers: either way round is two moves: not posted
    both = moved(world, moved(world, state, "b1", "b8"), "b4", "b6")
    reading = resolve(world, colours(both), state)
    assert reading.state is None and reading.ambiguous and "2 ways round" in reading.reason
    assert (
        "1 yellow (the problem has 2)"
        in resolve(world, (("yellow",),) + colours(task.initial)[1:], task.initial).reason
    )


def test_the_k_frames_rule_needs_k_equal_frames_in_a_row():
    steady = Steady(3)
    assert [
        steady.push(s, t) for t, s in enumerate([b"a", b"a", None, b"a", b"a", b"a", b"a"])
    ] == [None, None, None, None, None, (b"a", 3), None]


def _observe(*args):
    return subprocess.run(
        [sys.executable, "-m", "blockworld", "observe", *map(str, args)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )


@pytest.mark.slow
def test_bwplan_observe_reads_the_sample_frames_as_their_truth(tmp_path):
    frames = ROOT / "docs" / "frames"
    truth = json.loads((frames / "truth.json").read_text())
    stills = sorted(name for name in truth if "B" in truth[name])
    done = _observe(
        *(frames / n for n in stills),
        "--problem",
        PROBLEM,
        "--cell",
        CELL,
        "--json",
        "--annotate",
        tmp_path / "seen.png",
    )
    assert done.returncode == 0, done.stderr
    rows = json.loads(done.stdout)["images"]
    assert [{"B": r["B"], "P": r["P"]} for r in rows] == [truth[n] for n in stills]
    seen = sorted(tmp_path.glob("seen-*.png"))
    assert len(seen) == len(stills)
    assert all(
        cv2.imread(str(path)).shape == cv2.imread(str(frames / n)).shape
        for path, n in zip(seen, stills, strict=False)
    )
    hidden = _observe(frames / "hand.jpg", "--problem", PROBLEM, "--cell", CELL)
    assert hidden.returncode == 10 and "cannot read: something hides the towers" in hidden.stdout


@pytest.mark.slow
@pytest.mark.parametrize(
    "name, reason",
    [
        ("no-such-folder/seen.png", "No such file or directory"),
        ("seen.txt", "OpenCV writes no image of that name's extension"),
        ("seen", "OpenCV writes no image of that name's extension"),
    ],
)
def test_an_annotation_that_cannot_be_written_is_refused_before_any_image_is_read(
    tmp_path, name, reason
):
    done = _observe(
        ROOT / "docs" / "frames" / "initial.jpg",
        "--problem",
        PROBLEM,
        "--cell",
        CELL,
        "--annotate",
        tmp_path / name,
    )
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr == f"bwplan: error: cannot write '{tmp_path / name}': {reason}" + (
        " (give .png)\n" if "OpenCV" in reason else "\n"
    )
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_bwplan_observe_without_opencv_says_how_to_install_it():
    code = (
        "import sys; sys.modules['cv2'] = None;"
        " sys.argv = ['bwplan', 'observe', 'docs/frames/initial.jpg',"
        " '--problem', 'problems/experiment.pddl', '--cell', 'cells/camera.toml'];"
        " from blockworld.cli import main; main()"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 2 and "pip install 'bwplan[camera]'" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr


@pytest.mark.slow
def test_bwplan_observe_names_a_cell_without_a_camera():
    done = _observe(
        ROOT / "docs" / "frames" / "initial.jpg",
        "--problem",
        PROBLEM,
        "--cell",
        ROOT / "cells" / "ur3e.toml",
    )
    assert done.returncode == 3 and "has no [camera] table" in done.stderr
