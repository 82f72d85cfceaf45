"""`bwplan`: the command line. Thin: options in, one library call, print.

Nothing imports cli; it may import the whole library (heavy parts lazily, inside commands).
Each module holds one family of commands and registers them on the group in `group`.
"""

from . import assembly, evaluation, execute, export, files, observe, planning  # noqa: F401  (they register their commands)
from .group import main

__all__ = ["main"]
