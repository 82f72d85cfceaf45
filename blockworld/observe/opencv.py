"""OpenCV, imported on first use: the `camera` extra (`pip install 'bwplan[camera]'`)."""

from __future__ import annotations

from types import ModuleType

from ..errors import MissingExtra, UsageError


def load() -> ModuleType:
    """The cv2 module; MissingExtra (exit 2, naming the pip install) when it is not installed."""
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
