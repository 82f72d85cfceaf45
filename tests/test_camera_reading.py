"""The camera's reading, part by part: the least-cost assignment (against brute force), the
labelling of cells with the problem's colour counts, the light fitted with clipped samples,
the calibrated lens and [camera.distortion], the camera's pose from the markers' plane, and a
raised camera whose top faces are neither blocks nor occluders."""

from __future__ import annotations

import itertools
import math
import random

import numpy as np
import pytest
from camera_helpers import CELL, PROBLEM, experiment

import blockworld as bw
from blockworld.errors import InputError
from blockworld.hrc.cellfile import camera_lines, layout_lines, parse_cell_file
from blockworld.observe.assign import INF, assign, runner_up
from blockworld.observe.labelling import FIT, MARGIN, Cell, label

cv2 = pytest.importorskip(
    "cv2", reason="the camera extra (opencv-python-headless) is in the test extra"
)


def _brute(cost, labels=None, unlike=None):
    """The least total over every assignment of rows to distinct columns (with `unlike`: only
    those whose labelling differs from it)."""
    rows, cols = len(cost), len(cost[0]) if cost else 0
    best = INF
    for chosen in itertools.permutations(range(cols), rows):
        if unlike is not None and [labels[j] for j in chosen] == unlike:
            continue
        best = min(best, sum(cost[i][chosen[i]] for i in range(rows)))
    return best


@pytest.mark.parametrize("seed", range(6))
def test_the_assignment_is_least_cost_and_its_runner_up_is_next_against_brute_force(seed):
    rng = random.Random(seed)
    for _ in range(120):
        rows = rng.randint(1, 6)
        cols = rng.randint(rows, 7)
        # ties, fractions and forbidden pairs
        cost = [
            [
                rng.choice([float(rng.randint(0, 4)), rng.random() * 50, INF, 2.0])
                if rng.random() < 0.9
                else INF
                for _ in range(cols)
            ]
            for _ in range(rows)
        ]
        chosen, total = assign(cost)
        assert len(set(chosen)) == rows and all(0 <= j < cols for j in chosen)
        best = _brute(cost)
        if best == INF:
            assert total == INF
            continue
        assert total == pytest.approx(best)
        assert sum(cost[i][chosen[i]] for i in range(rows)) == pytest.approx(total)
        labels = [rng.randint(0, 2) for _ in range(cols)]
        mine = [labels[j] for j in chosen]
        other, cost_other = runner_up(cost, labels, chosen)
        expected = _brute(cost, labels, mine)
        if expected == INF:
            assert cost_other == INF
        else:
            assert cost_other == pytest.approx(expected)
            assert [labels[j] for j in other] != mine


def test_an_empty_assignment_and_too_few_columns():
    assert assign([]) == ([], 0.0)
    with pytest.raises(ValueError, match="2 rows cannot go to 1 columns"):
        assign([[1.0], [2.0]])


def _world():
    return bw.load(PROBLEM).world  # b1 and b4 yellow, one each of the other seven


def _cells(world, towers, costs):
    """Cells of `towers` (colour names per place) with the given per-colour costs."""
    cells = []
    for place, tower in enumerate(towers):
        for level, colour in enumerate(tower):
            cells.append(Cell(place, level, tuple(costs(colour))))
    return cells


TOWERS = [["yellow", "yellow", "orange"], ["blue", "purple"], ["green", "grey"], ["cyan"], ["pink"]]


def test_the_labelling_uses_the_problems_counts():
    """An orange block in bright light looks more yellow than orange; with two yellows
    already seen it can only be the orange one."""
    world, towers = _world(), TOWERS
    names = list(dict.fromkeys(c for c in world.colours if c))

    def costs(colour):
        near = {n: (3.0 if n == colour else 40.0) for n in names}
        if colour == "orange":  # clipped towards yellow
            near.update(orange=17.0, yellow=12.0)
        return [near[n] for n in names]

    cells = _cells(world, towers, costs)
    # each cell's nearest colour alone would count three yellows and no orange
    assert [names[min(range(len(names)), key=c.costs.__getitem__)] for c in cells].count(
        "yellow"
    ) == 3
    found, why = label(world, names, cells, [len(t) for t in towers])
    assert why is None and found == tuple(tuple(t) for t in towers)


def test_a_cell_no_colour_fits_hides_the_towers_and_a_close_runner_up_is_ambiguous():
    world, towers = _world(), TOWERS
    names = list(dict.fromkeys(c for c in world.colours if c))

    def plain(colour):
        return [3.0 if n == colour else 40.0 for n in names]

    heights = [len(t) for t in towers]
    hidden = _cells(world, towers, plain)
    hidden[4] = Cell(1, 1, tuple([FIT + 5] * len(names)))  # a sleeve: far from every colour
    assert label(world, names, hidden, heights) == (
        None,
        "something hides the towers near place p2",
    )
    close = _cells(world, towers, plain)
    swap = {"blue": 3.0, "purple": 3.0 + MARGIN / 4}  # blue and purple all but alike here
    close[3] = Cell(1, 0, tuple(swap.get(n, 40.0) for n in names))
    close[4] = Cell(
        1, 1, tuple({"blue": 3.0 + MARGIN / 4, "purple": 3.0}.get(n, 40.0) for n in names)
    )
    found, why = label(world, names, close, heights)
    assert found is None and why.startswith("colours ambiguous: place p2, level 1: blue or purple")
    short = label(world, names, _cells(world, towers, plain)[:-1], [3, 2, 2, 1, 0])
    assert short == (None, "something hides the towers: 8 of the 9 blocks seen")


def test_the_light_is_fitted_with_clipped_margins_as_bounds():
    """Five margins under a light rising to the right; the two brightest clip at 255. The
    field is still found from the others, and the clipped ones only bound it."""
    from blockworld.observe.light import fit

    width, centre = 1280.0, (640.0, 360.0)
    points = np.array([[200, 600], [1100, 600], [200, 300], [1100, 300], [650, 100]], float)
    truth = np.array([[200.0, 190.0, 180.0], [300.0, 290.0, 280.0], [-40.0, -40.0, -30.0]])

    def field(xy):
        xs, ys = (xy[:, 0] - centre[0]) / width, (xy[:, 1] - centre[1]) / width
        return truth[0] + xs[:, None] * truth[1] + ys[:, None] * truth[2]

    seen = np.minimum(field(points), 255.0)
    assert (seen >= 250).any(axis=1).sum() == 2  # the two right-hand margins clip
    light = fit(points, seen, width, centre, collinear=False)
    assert light.clipped
    grid = np.array([[x, y] for x in (0, 640, 1280) for y in (0, 360, 720)], float)
    got = light.at(grid[:, 0], grid[:, 1])
    assert np.abs(got - field(grid)).max() < 1.0
    # taking the clipped levels as the light (as if 255 were the paper's level) is far off
    design = np.column_stack([np.ones(5), (points - centre) / width])
    naive = design @ np.linalg.lstsq(design, seen, rcond=None)[0]
    assert np.abs(naive - field(points)).max() > 20
    # every margin clipped: the lowest light that clips them all, and no less
    flat = fit(points, np.full((5, 3), 255.0), width, centre, collinear=False)
    assert np.allclose(flat.at(points[:, 0], points[:, 1]), 255.0, atol=1e-6)


def test_the_lens_distorts_and_undistorts_alike():
    from blockworld.observe.lens import Lens

    lens = Lens((1280.0, 720.0), (900.0, 905.0), (650.0, 350.0), (-0.1, 0.01, 0.001, -0.002, 0.0))
    xs, ys = np.meshgrid(np.linspace(0, 1280, 9), np.linspace(0, 720, 5))
    ideal = np.column_stack([xs.ravel(), ys.ravel()])
    bent = np.column_stack(lens.distort(ideal[:, 0], ideal[:, 1]))
    assert np.abs(bent - ideal).max() > 20  # it bends the corners
    assert np.abs(lens.undistort(bent) - ideal).max() < 0.05
    # OpenCV's forward model gives the same points
    k = lens.matrix()
    rays = np.column_stack(
        [(ideal[:, 0] - 650) / 900, (ideal[:, 1] - 350) / 905, np.ones(len(ideal))]
    )
    projected, _ = cv2.projectPoints(rays, np.zeros(3), np.zeros(3), k, np.array(lens.coefficients))
    assert np.abs(projected.reshape(-1, 2) - bent).max() < 1e-6
    assert lens.scaled(640, 360).focal == (450.0, 452.5) and lens.scaled(640, 480) is None


DISTORTION = """
[camera.distortion]
size = [1280, 720]
focal = 1000.0
coefficients = [-0.1, 0.02]
"""


def test_camera_distortion_is_checked_normalised_and_written_back():
    text = CELL.read_text() + DISTORTION
    cell = parse_cell_file(text, "cam.toml")
    assert cell.camera["distortion"] == {
        "size": [1280.0, 720.0],
        "focal": [1000.0, 1000.0],
        "centre": [640.0, 360.0],
        "coefficients": [-0.1, 0.02, 0.0, 0.0, 0.0],
    }
    again = parse_cell_file(
        "[human]\nplace = 1\nstack = 1\n[robot]\nplace = 1\nstack = 1\n"
        + "\n".join(layout_lines(cell.layout) + camera_lines(cell.camera)),
        "again.toml",
    )
    assert again.camera == cell.camera
    assert parse_cell_file(CELL.read_text(), "cam.toml").camera["distortion"] == {}


@pytest.mark.parametrize(
    "change, message",
    [
        (("focal = 1000.0\n", ""), "cam.toml: camera.distortion.focal: missing"),
        (("[1280, 720]", "[1280]"), "cam.toml: camera.distortion.size: must be a list of 2"),
        (("[1280, 720]", "[1280.5, 720]"), "cam.toml: camera.distortion.size: must be whole"),
        (
            ("focal = 1000.0", "focal = -3"),
            "cam.toml: camera.distortion.focal: must be a number > 0",
        ),
        (
            ("[-0.1, 0.02]", "[-0.1, 0, 0, 0, 0, 0]"),
            "cam.toml: camera.distortion.coefficients: must be a list of 1 to 5 numbers",
        ),
        (
            ("focal = 1000.0", "focal = 1000.0\nk1 = 3"),
            "cam.toml: camera.distortion.k1: unknown key",
        ),
        (
            ("focal = 1000.0", "focal = 1000.0\ncentre = [2000, 10]"),
            "cam.toml: camera.distortion.centre: must lie within the size",
        ),
    ],
)
def test_a_bad_camera_distortion_names_the_key(change, message):
    old, new = change
    text = CELL.read_text() + DISTORTION
    assert old in DISTORTION
    with pytest.raises(InputError) as err:
        parse_cell_file(text.replace(old, new), "cam.toml")
    assert str(err.value).startswith(message), str(err.value)


def test_the_pose_from_the_markers_plane_is_the_generators_camera():
    """From the markers alone (the focal length too, for a lens not calibrated), the camera
    projects points off the plane where the generator's camera does."""
    from blockworld.observe.frames import random_state, random_view
    from blockworld.observe.reader import Reader

    task, cell, painter = experiment()
    reader = Reader(task.world, cell)
    for seed in range(60_000, 60_010):
        rng = np.random.default_rng(seed)
        truth = random_state(task.world, rng)
        view = random_view(rng)
        image = painter.render(truth, view, rng)
        matrix, _, why = reader.homography(image)
        assert why is None
        p, real = reader.camera(matrix, image, None), painter.projection(view)
        # a front face's corner and a top face's back corner at the top of a full tower
        points = np.array([[0.0, 0.05, 0.025, 1], [0.16, 0.45, -0.025, 1]])
        ours, theirs = points @ p.T, points @ real.T
        error = np.abs(ours[:, :2] / ours[:, 2:] - theirs[:, :2] / theirs[:, 2:]).max()
        block = painter.focal(view) * 0.05 / view.distance  # a block's height in pixels
        assert error < 0.1 * block, (seed, error, block)


def test_a_raised_camera_sees_top_faces_that_are_neither_blocks_nor_occluders():
    """The camera 30 degrees up, every top face lit half as much again as the front faces (so
    a grey top face is nearly as light as the backdrop), every side face shaded: each tower
    is read by its front faces alone."""
    import dataclasses

    from blockworld.observe.camera import judge
    from blockworld.observe.frames import ELEVATION, random_state, random_view
    from blockworld.observe.reader import Reader

    task, cell, painter = experiment()
    reader = Reader(task.world, cell)
    for seed in range(61_000, 61_012):
        rng = np.random.default_rng(seed)
        truth = random_state(task.world, rng)
        view = dataclasses.replace(
            random_view(rng), pitch=ELEVATION, top=1.45, side=0.45, yaw=0.3 * (seed % 3 - 1)
        )
        image = painter.render(truth, view, rng)
        assert judge(reader, image, truth)[1].state == truth, seed


def test_the_focal_length_of_a_square_on_view_falls_back():
    from blockworld.observe.pose import FALLBACK_FOCAL, focal_length

    flat = np.array([[1000.0, 0, 640], [0, -1000.0, 360], [0, 0, 1]])
    assert focal_length(flat, (640, 360), 1280) == FALLBACK_FOCAL * 1280
    tilt = math.radians(25)  # the plane turned 25 degrees about the vertical, f = 900
    k = np.array([[900.0, 0, 640], [0, 900.0, 360], [0, 0, 1]])
    r = np.array(
        [[math.cos(tilt), 0, math.sin(tilt)], [0, -1, 0], [-math.sin(tilt), 0, math.cos(tilt)]]
    )
    h = k @ np.column_stack([r[:, 0], r[:, 1], [0.1, 0.2, 1.5]])
    assert focal_length(h, (640, 360), 1280) == pytest.approx(900.0)
