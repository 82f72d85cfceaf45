"""One error hierarchy for the library; the CLI maps it to exit codes in one place."""

from __future__ import annotations


class ExitCode:
    """Process exit codes of `bwplan` (documented in the README and `bwplan --help`)."""

    SOLVED = 0  # solved, or the plan is valid
    INTERNAL = 1  # a bug in bwplan: please report it
    USAGE = 2  # bad command line (click's own code for usage errors)
    INPUT = 3  # syntax, semantic or physical-state error in an input file
    UNSOLVABLE = 10  # proven unsolvable, or the plan is invalid
    LIMIT = 11  # search stopped by --timeout, --max-expansions or --max-memory
    INTERRUPTED = 130  # Ctrl-C
    PIPE_CLOSED = 141  # standard output closed by its reader (`| head`), as 128 + SIGPIPE


class BwplanError(Exception):
    """Base class of every error bwplan reports to the user."""

    exit_code = ExitCode.INTERNAL


class UsageError(BwplanError):
    """A request the library cannot honour as asked (unknown planner, unsupported problem)."""

    exit_code = ExitCode.USAGE


class OutputError(UsageError):
    """A file the user asked for cannot be written (no such folder, no permission, a full
    disk); nothing of it is left behind."""


class InputError(BwplanError):
    """Something wrong in an input file, with its position where there is one."""

    exit_code = ExitCode.INPUT

    def __init__(
        self, message: str, source: str = "", line: int = 0, column: int = 0, context: str = ""
    ) -> None:
        super().__init__(message)
        self.message = message
        self.source = source
        self.line = line
        self.column = column
        self.context = context  # the offending source line and a caret, when known

    @property
    def location(self) -> str:
        if self.line and self.column:
            return f"{self.source}:{self.line}:{self.column}"
        if self.line:  # a whole line is wrong (an event log's line)
            return f"{self.source}:{self.line}"
        return self.source

    def __str__(self) -> str:
        # One readable line even when the message quotes a name millions of characters long.
        message = self.message if len(self.message) <= 400 else self.message[:397] + "..."
        where = self.location
        return f"{where}: {message}" if where else message


class ParseError(InputError):
    """The text is not well-formed PDDL (or plan file) syntax."""


class SemanticError(InputError):
    """Well-formed, but names, types, arities or requirements do not fit."""


class StateError(InputError):
    """The initial state is not a physical configuration, or the goal cannot be one."""


class DomainShapeError(UsageError):
    """A vector planner was given a domain that is not the blockworld shape."""


# The heavy packages behind extras: top-level module -> the extra of `bwplan[...]` that brings it.
EXTRAS = {
    "ortools": "hrc",
    "matplotlib": "plot",
    "starlette": "cell",
    "uvicorn": "cell",
    "asyncua": "cell",
    "cv2": "camera",
    "dask": "bench",
    "distributed": "bench",
}


class MissingExtra(UsageError):
    """A command or call needs a package of an extra that is not installed."""

    def __init__(self, extra: str, what: str = "this") -> None:
        super().__init__(f"{what} needs the {extra} extra: {self.install(extra)}")
        self.extra = extra

    @staticmethod
    def install(extra: str) -> str:
        """The command that brings an extra."""
        return f"pip install 'bwplan[{extra}]'"

    @classmethod
    def of(cls, error: ImportError, what: str = "this") -> MissingExtra | None:
        """The MissingExtra an ImportError of an extra's package stands for; None when the
        missing module belongs to no extra (then it is a bug, not a missing extra)."""
        name = (getattr(error, "name", None) or "").split(".")[0]
        extra = EXTRAS.get(name)
        return None if extra is None else cls(extra, what)
