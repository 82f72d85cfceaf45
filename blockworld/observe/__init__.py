"""Observers: the cell's physical state S(x) read from outside, as the executive's eyes.

`camera` (built in, entry-point group `bwplan.observers`) reads a frame with OpenCV
(`reader`): ArUco markers give the homography of the places' plane and from it the camera's
pose (`pose`, through a calibrated `lens`), the light is fitted to the markers' white
(`light`), the blocks' front faces give colours (`classify`), taken together with the
problem's counts (`labelling`, by `assign`), and continuity (`identity`: the fewest moves
from the last known state) the identity of blocks that share a colour. `frames` draws frames
of known truth for tests and benchmarks.

May import the task model (`task/`), the cell file (`hrc.cellfile`), `registry` and `errors`;
never `cell/` nor `cli/`: an observer hands states to whoever asks and holds none of its own.
OpenCV is imported lazily (`opencv.load`), behind the `camera` extra.
"""
