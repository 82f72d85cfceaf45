"""Frames that cannot stop a run: a frame's size read from its file's header before it is
decoded (at most 40 megapixels, at least 32 pixels a side; PNG, JPEG, BMP, TIFF, WebP), and a
frame out of bounds, or one OpenCV cannot work with, is no reading with its reason."""

import struct
import zlib

import pytest

from aids.cell import run_bwplan
from blockworld.observe.header import MAX_PIXELS, file_problem, image_size, size_problem


def png(width: int, height: int, data: bytes | None = None) -> bytes:
    """A PNG of width x height (RGB, 8 bits): its image data, or none after the header."""

    def chunk(kind: bytes, body: bytes) -> bytes:
        return (
            struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
        )

    head = b"\x89PNG\r\n\x1a\n" + chunk(
        b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    )
    if data is None:
        return head
    return head + chunk(b"IDAT", zlib.compress(data, 9)) + chunk(b"IEND", b"")


def test_sizes_out_of_bounds_are_refused_from_the_header_alone(tmp_path):
    thin = tmp_path / "thin.png"
    thin.write_bytes(png(200_000, 1, b"\x00" + b"\x00" * 600_000))  # a few hundred bytes
    huge = tmp_path / "huge.png"
    huge.write_bytes(png(30_000, 30_000))  # the header only: 2.7 GB if decoded
    assert thin.stat().st_size < 2_000
    assert file_problem(str(thin)) == "200000 x 1 pixels: less than 32 pixels a side"
    assert file_problem(str(huge)).startswith("30000 x 30000 pixels: more than 40 megapixels")
    assert size_problem(8000, 5000) is None and size_problem(8000, 5001) is not None
    assert 8000 * 5000 == MAX_PIXELS and size_problem(32, 32) is None
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not an image at all")
    assert "not a PNG, JPEG" in file_problem(str(junk))


@pytest.mark.parametrize("suffix", [".png", ".jpg", ".bmp", ".tif", ".webp"])
def test_each_image_format_read_gives_its_size_from_the_header(tmp_path, suffix):
    cv2 = pytest.importorskip("cv2")
    import numpy as np

    path = tmp_path / f"frame{suffix}"
    assert cv2.imwrite(str(path), np.full((48, 64, 3), 128, np.uint8))
    with open(path, "rb") as handle:
        assert image_size(handle) == (64, 48)
    assert file_problem(str(path)) is None


def test_a_folder_frame_out_of_bounds_is_no_reading_with_its_reason(tmp_path):
    pytest.importorskip("cv2")
    from blockworld.observe.sources import Folder

    (tmp_path / "a.png").write_bytes(png(30_000, 30_000))
    frame = Folder(str(tmp_path), 1000.0).next()
    assert frame.image is None and frame.reason.startswith("a.png: 30000 x 30000 pixels")


def test_a_frame_opencv_cannot_work_with_is_no_reading(tmp_path):
    pytest.importorskip("cv2")
    import numpy as np
    from camera_helpers import CELL, PROBLEM

    from blockworld.hrc.report import load_cell
    from blockworld.observe.camera import judge
    from blockworld.observe.reader import Reader
    from blockworld.task.load import load_task

    task = load_task(PROBLEM)
    reader = Reader(task.world, load_cell(str(CELL)))
    wide = np.zeros((32, 100_000, 3), np.uint8)  # within bounds; its shrunk copy has no rows
    sight, reading = judge(reader, wide, task.vectors()[1])
    assert reading.state is None and sight.reason.startswith("the frame could not be read")


def test_observe_refuses_an_image_whose_header_is_out_of_bounds(tmp_path):
    pytest.importorskip("cv2")
    from camera_helpers import CELL, PROBLEM

    (tmp_path / "huge.png").write_bytes(png(30_000, 30_000))
    result = run_bwplan("observe", tmp_path / "huge.png", "--problem", PROBLEM, "--cell", CELL)
    assert result.returncode == 3
    assert result.stderr.strip().splitlines() == [
        f"bwplan: error: {tmp_path / 'huge.png'}: 30000 x 30000 pixels: more than 40 "
        "megapixels (not decoded)"
    ]


def video(path, side: int, frames: int = 3):
    """A Motion-JPEG video of `frames` grey frames, side x side pixels."""
    cv2 = pytest.importorskip("cv2")
    import numpy as np

    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 10, (side, side))
    if not writer.isOpened():
        pytest.skip("this OpenCV writes no Motion-JPEG video")
    for _ in range(frames):
        writer.write(np.full((side, side, 3), 128, np.uint8))
    writer.release()


def test_a_stream_declaring_a_size_out_of_bounds_is_not_read(tmp_path):
    from blockworld.observe.sources import Capture

    video(tmp_path / "small.avi", 16)
    capture = Capture(str(tmp_path / "small.avi"))
    try:
        for _ in range(5):  # never read, so it never ends: no reading, each with the reason
            frame = capture.next()
            assert frame is not None and frame.image is None
            assert (
                frame.reason == "the stream's frames are 16 x 16 pixels: less than 32 pixels a side"
            )
    finally:
        capture.close()
    video(tmp_path / "fine.avi", 64)
    capture = Capture(str(tmp_path / "fine.avi"))
    try:
        shapes = [frame.image.shape for frame in iter(capture.next, None)]
    finally:
        capture.close()
    assert shapes == [(64, 64, 3)] * 3
