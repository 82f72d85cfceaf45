"""OpenCV, imported on first use: the `camera` extra (`pip install 'bwplan[camera]'`)."""

from __future__ import annotations

import os
from types import ModuleType

from ..errors import MissingExtra, UsageError
from .header import MAX_PIXELS


def load() -> ModuleType:
    """The cv2 module; MissingExtra (exit 2, naming the pip install) when it is not installed."""
    # OpenCV's own limit on a decoded image, as a second guard behind observe.header's check
    os.environ.setdefault("OPENCV_IO_MAX_IMAGE_PIXELS", str(MAX_PIXELS))
    try:
        import cv2
    except ImportError as err:
        missing = MissingExtra.of(err, "reading camera frames")
        if missing is not None:
            raise missing from None
        # cv2 is there but cannot load (a library it links is missing): say which
        raise UsageError(
            f"the camera's OpenCV is installed but cannot be imported ({err}): "
            f"{MissingExtra.install('camera')}"
        ) from None
    # bwplan says what went wrong in one line of its own; OpenCV's warnings would add noise
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)
    module: ModuleType = cv2
    return module
