"""Errors that a user can cause, each with a message that says what to fix.

The CLI prints any KbsearchError as one line on stderr and exits with status 2.
"""


class KbsearchError(Exception):
    """Base class of every error kbsearch reports to a user."""


class KbError(KbsearchError):
    """A goal raised an error in the knowledge base, or could not be run."""

    def __init__(self, goal: str, message: str):
        super().__init__(f"KB goal {goal!r} failed: {message}")
        self.goal = goal
        self.prolog_message = message


class CallbackError(KbError):
    """A Python callback that Prolog called raised an exception."""

    def __init__(self, callback: str, goal: str, error: BaseException):
        KbsearchError.__init__(
            self, f"callback {callback} raised {type(error).__name__}: {error} (in goal {goal!r})"
        )
        self.goal = goal
        self.callback = callback
        self.prolog_message = str(error)
        self.__cause__ = error


class ShapeLibraryError(KbsearchError):
    """A shape library file is malformed."""


class SnapshotError(KbsearchError):
    """A KB snapshot cannot be read or written."""


class ExportError(KbsearchError):
    """The ontology cannot be exported."""


class PddlError(KbsearchError):
    """A PDDL file does not parse: where, what was expected and what was found.

    ``line`` 0 means the fault has no place in the file (it cannot be read,
    or the form was built by a program), and the message names the source alone.
    """

    def __init__(self, source: str, line: int, column: int, expected: str, found: str):
        place = f"{source}:{line}:{column}" if line else source
        super().__init__(f"{place}: expected {expected}, found {found}")
        self.source, self.line, self.column = source, line, column
        self.expected, self.found = expected, found


class PlannerError(KbsearchError):
    """A classical planner could not give a plan."""


class PlannerMissing(PlannerError):
    """The planner's program is not installed."""


class PlannerUnsolvable(PlannerError):
    """The planner proved the task unsolvable."""


class PlannerTimeout(PlannerError):
    """The planner ran out of time."""


class PlannerOutOfMemory(PlannerError):
    """The planner ran out of memory."""


class PlannerCrashed(PlannerError):
    """The planner failed in some other way (its exit status and last output say how)."""


class ScenarioError(KbsearchError):
    """A scenario file is malformed or describes an impossible world."""
