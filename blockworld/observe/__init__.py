"""Observers: the cell's physical state S(x) read from outside, as the executive's eyes.

`camera` (built in, entry-point group `bwplan.observers`) reads a frame with OpenCV: ArUco
markers give the homography of the places' plane, colours the blocks in each column, and
continuity (the fewest moves from the last known state) the identity of blocks that share a
colour. `frames` draws frames of known truth for tests and benchmarks.

May import the task model (`task/`), the cell file (`hrc.cellfile`), `registry` and `errors`;
never `cell/` nor `cli/`: an observer hands states to whoever asks and holds none of its own.
OpenCV is imported lazily (`opencv.load`), behind the `camera` extra.
"""
