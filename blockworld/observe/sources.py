"""Where frames come from: a camera device (its number), a video URL or file (as OpenCV's
VideoCapture opens them), or a folder of frames read in name order at the cell's `fps` (a
replay: frame i is shown i / fps seconds after the first, and a frame whose time has passed
while the previous one was read is skipped). A frame whose size is out of bounds
(`observe.header`: a file's header is read before it is decoded) is a frame without an
image, with the reason."""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from typing import Any

from ..errors import UsageError
from .header import file_problem, size_problem
from .opencv import load

REFUSED_PAUSE = 0.1  # seconds between refused frames of a stream (no busy loop)
IMAGES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp")


@dataclass(frozen=True)
class Frame:
    index: int  # 0, 1, 2, ... in the order the source gave them
    image: Any  # BGR uint8, or None when the frame could not be decoded
    time: float  # time.monotonic() when it was captured (a folder: when it is due)
    name: str = ""  # a folder's file name
    reason: str | None = None  # why there is no image (None: it could not be decoded)


class Folder:
    def __init__(self, folder: str, fps: float):
        self.paths = sorted(
            os.path.join(folder, f) for f in os.listdir(folder) if f.lower().endswith(IMAGES)
        )
        if not self.paths:
            raise UsageError(f"camera source {folder}: no image files ({', '.join(IMAGES)})")
        self.fps, self.index = fps, 0
        self.start: float | None = None

    def next(self) -> Frame | None:
        """The frame due now (a reader slower than `fps` skips the frames it missed, as it
        would miss them from a live camera); it waits for the next when early."""
        now = time.monotonic()
        start = self.start = now if self.start is None else self.start
        self.index = max(self.index, int((now - start) * self.fps))
        if self.index >= len(self.paths):
            return None
        due = start + self.index / self.fps
        time.sleep(max(0.0, due - time.monotonic()))
        path, name = self.paths[self.index], os.path.basename(self.paths[self.index])
        problem = file_problem(path)
        if problem is not None:
            frame = Frame(self.index, None, due, name, f"{name}: {problem}")
        else:
            frame = Frame(self.index, load().imread(path, load().IMREAD_COLOR), due, name)
        self.index += 1
        return frame

    def close(self) -> None:
        pass


class Capture:
    def __init__(self, source: str):
        cv2 = load()
        self.capture = cv2.VideoCapture(int(source) if source.isdigit() else source)
        if not self.capture.isOpened():
            raise UsageError(
                f"camera source {source}: OpenCV cannot open it (a device number, "
                "a video URL or file, or a folder of frames)"
            )
        self.index = 0

    def next(self) -> Frame | None:
        declared = self._declared()
        if declared is not None:  # not read at all: the decoder would believe the size
            time.sleep(REFUSED_PAUSE)
            return Frame(self.index, None, time.monotonic(), reason=declared)
        ok, image = self.capture.read()
        if not ok:
            return None
        shape: tuple[int, ...] = tuple(getattr(image, "shape", ()))
        problem = size_problem(shape[1], shape[0]) if len(shape) >= 2 else "not an image"
        if problem is not None:
            frame = Frame(
                self.index, None, time.monotonic(), reason=f"frame {self.index}: {problem}"
            )
        else:
            frame = Frame(self.index, image, time.monotonic())
        self.index += 1
        return frame

    def _declared(self) -> str | None:
        """Why the stream's frames are not read, from the size its header declares (0 when
        it declares none: then the decoded frame is checked)."""
        cv2 = load()
        width = int(self.capture.get(cv2.CAP_PROP_FRAME_WIDTH))
        height = int(self.capture.get(cv2.CAP_PROP_FRAME_HEIGHT))
        if width <= 0 or height <= 0:
            return None
        problem = size_problem(width, height)
        return None if problem is None else f"the stream's frames are {problem}"

    def close(self) -> None:
        self.capture.release()


def open_source(source: str, fps: float) -> Folder | Capture:
    """A folder of frames, else what OpenCV's VideoCapture opens (device number, URL, file)."""
    if os.path.isdir(source):
        return Folder(source, fps)
    return Capture(source)
