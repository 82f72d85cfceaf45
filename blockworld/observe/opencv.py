"""OpenCV, imported on first use: the `camera` extra (`pip install 'bwplan[camera]'`)."""
from __future__ import annotations

from types import ModuleType

from ..errors import UsageError

INSTALL = "pip install 'bwplan[camera]'"


def load() -> ModuleType:
    """The cv2 module, or a UsageError (exit 2) that says how to install it."""
    try:
        import cv2
    except ImportError as err:
        raise UsageError(f"the camera needs OpenCV, which is not installed ({err}): "
                         f"{INSTALL}") from None
    # bwplan says what went wrong in one line of its own; OpenCV's warnings would add noise
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)
    module: ModuleType = cv2
    return module
