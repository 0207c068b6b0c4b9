"""The gateway to the SWI-Prolog knowledge base: the only code that imports pyswip.

There is one Prolog per process, so every :class:`KnowledgeBase` in a process
talks to the same store. Goals are written as templates with ``%p``
placeholders, filled by :func:`kbsearch.kb.terms.fill`, and run through
``kb_gateway:gateway_json/2``: Prolog errors arrive as text, and the solutions
as one string of JSON.

pyswip's sharp edges, and what this module does about each:

- An exception inside a callback is swallowed and the goal just fails: each
  callback is wrapped, the exception recorded, and raised after the query
  as :class:`CallbackError`.
- A callback cannot query Prolog: such a call raises :class:`KbError`.
- pyswip converts a term a node at a time, five times slower than Prolog writes
  the same term as JSON (281 ms against 52 ms for a list of 1,000 regions of
  the target's belief): the solutions come back as one string, read by
  ``from_json``.
- Queries from two threads corrupt each other: one lock serialises them.
- pyswip cleans Prolog up at exit while Prolog's own threads (semweb's
  garbage collector) may still run, which can crash the process: they are
  stopped first.
"""

import atexit
import os
import threading
from collections.abc import Callable
from pathlib import Path
from typing import Any

from pyswip import Prolog
from pyswip.prolog import PrologError

from kbsearch import resources
from kbsearch.errors import CallbackError, KbError, ShapeLibraryError, SnapshotError
from kbsearch.files import write_atomically
from kbsearch.kb import callbacks
from kbsearch.kb.terms import fill, from_json, to_prolog


class KnowledgeBase:
    """The kbsearch KB: the ontology, the shape library and the mission's instances."""

    # Prolog is process-wide, so this state is too: whether kbsearch.pl is
    # loaded, the query lock, the thread inside a query, if any, and the
    # geometry of the handle whose query is running (what the callbacks read).
    _loaded = False
    _lock = threading.Lock()
    _querying_thread: int | None = None
    _querying_geometry: callbacks.GeometryContext | None = None
    _callback_errors: list[tuple[str, BaseException]] = []
    #: queries run in this process: what a benchmark counts as round trips to Prolog
    query_count = 0

    def __init__(self, geometry: callbacks.GeometryContext | None = None) -> None:
        """A handle on the process's KB.

        Args:
            geometry: what the geometry callbacks of this handle's queries read (the
                shapes, their solids, the map, the camera); by default none of a
                mission's, and the default robot's camera.
        """
        self.geometry = geometry or callbacks.GeometryContext()
        with KnowledgeBase._lock:
            if not KnowledgeBase._loaded:
                _consult(resources.kb_entry())
                # The store changes only as goals run, so that missions are the same twice.
                list(Prolog.query("kb_gateway:gateway_keep_store_still"))
                # atexit runs this before pyswip's own cleanup, registered at its import.
                atexit.register(_stop_prolog_threads)
                current = KnowledgeBase._current_geometry
                for name, (function, arity) in callbacks.make_callbacks(current).items():
                    self.register(name, arity, function)
                KnowledgeBase._loaded = True

    def with_geometry(self, geometry: callbacks.GeometryContext) -> "KnowledgeBase":
        """Return a handle on the same KB whose queries' callbacks read ``geometry``."""
        return KnowledgeBase(geometry)

    @staticmethod
    def _current_geometry() -> callbacks.GeometryContext:
        return KnowledgeBase._querying_geometry or callbacks.GeometryContext()

    # ---- asking and telling -------------------------------------------------

    def ask(self, template: str, *args: Any) -> list[dict[str, Any]]:
        """Return every solution of a goal as a dict of its named variables.

        Args:
            template: a Prolog goal with ``%p`` where each argument goes.
            args: Python values for the placeholders (str is an atom).

        Raises:
            KbError: the goal raised a Prolog error or is not valid Prolog.
            CallbackError: a Python callback raised during the goal.
        """
        goal = fill(template, args)
        if KnowledgeBase._querying_thread == threading.get_ident():
            raise KbError(goal, "a callback cannot query the KB")
        with KnowledgeBase._lock:
            KnowledgeBase._querying_thread = threading.get_ident()
            KnowledgeBase._querying_geometry = self.geometry
            KnowledgeBase.query_count += 1
            KnowledgeBase._callback_errors = []
            try:
                quoted = to_prolog(f"user:({goal})")
                raw = list(Prolog.query(f"kb_gateway:gateway_json({quoted}, Json)"))
            except PrologError as error:
                raise KbError(goal, _pyswip_message(error)) from None
            finally:
                KnowledgeBase._querying_thread = None
                KnowledgeBase._querying_geometry = None
            if KnowledgeBase._callback_errors:
                name, error = KnowledgeBase._callback_errors[0]
                if isinstance(error, KeyboardInterrupt):
                    raise error  # Ctrl-C during a callback: the user's, not a KB error
                raise CallbackError(name, goal, error)
        names, *rows = from_json(raw[0]["Json"].decode())  # pyswip gives strings as bytes
        solutions = []
        for error, *values in rows:
            if error != "none":
                raise KbError(goal, error)
            solutions.append(dict(zip(names, values, strict=True)))
        return solutions

    def ask_one(self, template: str, *args: Any) -> dict[str, Any] | None:
        """Return the first solution of a goal, or None when it fails."""
        solutions = self.ask(f"once(({template}))", *args)
        return solutions[0] if solutions else None

    def holds(self, template: str, *args: Any) -> bool:
        """Return whether a goal succeeds."""
        return self.ask_one(template, *args) is not None

    def tell(self, template: str, *args: Any) -> dict[str, Any]:
        """Run a goal that must succeed once; return its bindings.

        Raises:
            KbError: the goal failed or raised an error.
        """
        solution = self.ask_one(template, *args)
        if solution is None:
            raise KbError(fill(template, args), "the goal failed")
        return solution

    def consult(self, path: str | os.PathLike) -> None:
        """Load a Prolog file into the KB's process."""
        self.tell("consult(%p)", str(path))

    # ---- shapes, snapshots, export ------------------------------------------

    def load_shapes(self, path: str | os.PathLike) -> None:
        """Add a Turtle shape library, such as a scenario's own shapes.

        Raises:
            ShapeLibraryError: naming the file, the shape and the reason.
        """
        path = Path(path)
        try:
            path.read_bytes().decode("utf-8")
        except FileNotFoundError:
            raise ShapeLibraryError(f"{path}: no such shape library") from None
        except OSError as error:
            raise ShapeLibraryError(f"{path}: cannot read: {error.strerror}") from None
        except UnicodeDecodeError:
            raise ShapeLibraryError(f"{path}: not a Turtle file (not UTF-8 text)") from None
        try:
            self.tell("shapes_load(%p)", str(path.resolve()))
        except CallbackError:
            raise
        except KbError as error:
            raise ShapeLibraryError(error.prolog_message) from None

    def reset(self) -> None:
        """Forget the mission: remove every instance and added shape."""
        self.tell("kb_reset_abox")

    def save_snapshot(self, path: str | os.PathLike) -> None:
        """Write the ABox to a Turtle snapshot, atomically.

        Raises:
            SnapshotError: the file cannot be written.
        """
        try:
            write_atomically(Path(path), lambda tmp: self.tell("snapshot_save(%p)", str(tmp)))
        except OSError as error:
            raise SnapshotError(f"cannot write snapshot {path}: {error.strerror}") from None

    def load_snapshot(self, path: str | os.PathLike) -> None:
        """Add the triples of a Turtle snapshot; no code in it is run.

        Raises:
            SnapshotError: the file is missing or not valid Turtle (with its line).
        """
        path = Path(path)
        if not path.is_file():
            raise SnapshotError(f"no snapshot file {path}")
        try:
            self.tell("snapshot_load(%p)", str(path.resolve()))
        except KbError as error:
            raise SnapshotError(f"cannot load snapshot: {error.prolog_message}") from None

    # ---- the REPL -----------------------------------------------------------

    def toplevel(self) -> None:
        """Run the SWI-Prolog toplevel on stdin/stdout; ``halt.`` ends the process."""
        with KnowledgeBase._lock:
            list(Prolog.query("prolog"))

    # ---- callbacks ----------------------------------------------------------

    @staticmethod
    def register(name: str, arity: int, function: Callable[..., bool]) -> None:
        """Register ``function`` as the foreign predicate ``kb_callbacks:name/arity``."""

        def guarded(*args):
            try:
                return bool(function(*args))
            except (Exception, KeyboardInterrupt) as error:  # noqa: BLE001 - raised after
                # the query; ctypes would swallow it here, and the goal would just fail.
                KnowledgeBase._callback_errors.append((name, error))
                return False

        guarded.__name__ = name
        Prolog.register_foreign(guarded, name=name, arity=arity, module="kb_callbacks")


def _stop_prolog_threads() -> None:
    """Stop Prolog's other threads before pyswip cleans Prolog up (a collector still at
    work then made that cleanup crash; gateway_keep_store_still/0 stops it at start)."""
    with KnowledgeBase._lock:
        try:
            list(Prolog.query("kb_gateway:gateway_stop_threads"))
        except PrologError:
            pass


def _consult(path: Path) -> None:
    try:
        list(Prolog.query(f"consult({fill('%p', (str(path),))})"))
    except PrologError as error:
        raise KbError(f"consult({path})", _pyswip_message(error)) from None


def _pyswip_message(error: PrologError) -> str:
    text = str(error)
    marker = "Returned: "
    return text[text.index(marker) + len(marker) :] if marker in text else text
