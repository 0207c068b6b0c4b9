"""The contingent PDDL language as data: formulas, actions, domains and problems.

The dialect is that of the CLG and K-replanner benchmarks: classical PDDL
with typing, constants, negative preconditions, ``when``, ``forall``,
``exists`` and action costs, plus ``:observe`` in actions, ``oneof``, ``or``
and ``unknown`` in ``:init``, and ``:hidden`` initial states.
"""

from dataclasses import dataclass, field
from typing import Union

from kbsearch.errors import PddlError


@dataclass(frozen=True)
class Where:
    """Where a form stands in its file: for error messages, never for equality."""

    source: str
    line: int
    column: int


def _at():
    return field(default=None, compare=False, repr=False)


def error(at: "Where | None", fallback: str, expected: str, found: str) -> PddlError:
    """A PddlError at ``at``, or naming only ``fallback`` when the form has no place
    (it was built by a program, not read from a file)."""
    if at is None:
        return PddlError(fallback, 0, 0, expected, found)
    return PddlError(at.source, at.line, at.column, expected, found)


@dataclass(frozen=True)
class Atom:
    """A predicate applied to names or ``?variables``; ``=`` is equality."""

    predicate: str
    args: tuple[str, ...] = ()
    at: Where | None = _at()

    def __post_init__(self):
        # Atoms are hashed far more often than made (sets of them are the planner's states).
        object.__setattr__(self, "_hash", hash((self.predicate, self.args)))

    def __hash__(self) -> int:
        return self._hash

    def __reduce__(self):
        return Atom, (self.predicate, self.args, self.at)  # the hash is made anew where read

    def __str__(self) -> str:
        return f"({' '.join((self.predicate, *self.args))})"


@dataclass(frozen=True)
class Not:
    arg: "Formula"
    at: Where | None = _at()


@dataclass(frozen=True)
class And:
    args: tuple["Formula", ...]
    at: Where | None = _at()


@dataclass(frozen=True)
class Or:
    args: tuple["Formula", ...]
    at: Where | None = _at()


@dataclass(frozen=True)
class Imply:
    antecedent: "Formula"
    consequent: "Formula"
    at: Where | None = _at()


@dataclass(frozen=True)
class Exists:
    parameters: tuple[tuple[str, str], ...]  # (?variable, type)
    body: "Formula"
    at: Where | None = _at()


@dataclass(frozen=True)
class Forall:
    parameters: tuple[tuple[str, str], ...]
    body: "Formula"
    at: Where | None = _at()


@dataclass(frozen=True)
class When:
    """A conditional effect."""

    condition: "Formula"
    effect: "Formula"
    at: Where | None = _at()


@dataclass(frozen=True)
class Increase:
    """``(increase (total-cost) amount)``: amount is a number or a function term."""

    fluent: Atom
    amount: float | Atom
    at: Where | None = _at()


@dataclass(frozen=True)
class OneOf:
    """Exactly one of the formulas holds initially."""

    args: tuple["Formula", ...]
    at: Where | None = _at()


@dataclass(frozen=True)
class Unknown:
    """Nothing is known of the atom initially."""

    atom: Atom
    at: Where | None = _at()


@dataclass(frozen=True)
class Assign:
    """``(= (f args) value)`` in ``:init``: a numeric fluent's initial value."""

    fluent: Atom
    value: float
    at: Where | None = _at()


Formula = Union[Atom, Not, And, Or, Imply, Exists, Forall, When, Increase, OneOf, Unknown, Assign]  # noqa: UP007
TRUE = And(())


@dataclass(frozen=True)
class Action:
    """An action schema; a sensing action has ``observe`` and usually no effect."""

    name: str
    parameters: tuple[tuple[str, str], ...]
    precondition: Formula = TRUE
    effect: Formula = TRUE
    observe: Atom | None = None
    at: Where | None = _at()


@dataclass(frozen=True)
class Domain:
    name: str
    requirements: frozenset[str]
    types: dict[str, str]  # type -> parent type ("object" at the root)
    constants: dict[str, str]  # name -> type
    predicates: dict[str, tuple[tuple[str, str], ...]]  # name -> typed parameters
    functions: dict[str, tuple[tuple[str, str], ...]]
    actions: tuple[Action, ...]

    def is_a(self, kind: str, wanted: str) -> bool:
        """Whether objects of type ``kind`` are of type ``wanted`` (``either-a-b`` is a or b)."""
        if wanted.startswith("either-"):
            return any(self.is_a(kind, k) for k in wanted[7:].split("-"))
        seen = set()
        while kind not in seen:
            if kind == wanted or wanted == "object":
                return True
            seen.add(kind)
            kind = self.types.get(kind, "object")
        return False


@dataclass(frozen=True)
class Problem:
    name: str
    domain: str
    objects: dict[str, str]
    init: tuple[Formula, ...]  # atoms, Not, OneOf, Or, Unknown and Assign
    goal: Formula
    hidden: tuple[frozenset[Atom], ...] = field(default=())  # true atoms of each hidden state
    metric: str | None = None  # "minimize (total-cost)" when given
    at: Where | None = _at()  # the problem's (define ...)


def atoms(formula) -> list[Atom]:
    """Return every atom in a formula (not those inside Increase amounts)."""
    if formula is None:
        return []
    if isinstance(formula, Atom):
        return [formula]
    if isinstance(formula, Not):
        return atoms(formula.arg)
    if isinstance(formula, And | Or | OneOf):
        return [a for f in formula.args for a in atoms(f)]
    if isinstance(formula, Imply):
        return atoms(formula.antecedent) + atoms(formula.consequent)
    if isinstance(formula, Exists | Forall):
        return atoms(formula.body)
    if isinstance(formula, When):
        return atoms(formula.condition) + atoms(formula.effect)
    if isinstance(formula, Unknown):
        return [formula.atom]
    return []


def effect_atoms(formula) -> list[Atom]:
    """Return the atoms an effect sets or clears."""
    if isinstance(formula, Atom):
        return [formula]
    if isinstance(formula, Not):
        return effect_atoms(formula.arg)
    if isinstance(formula, And):
        return [a for f in formula.args for a in effect_atoms(f)]
    if isinstance(formula, Forall):
        return effect_atoms(formula.body)
    if isinstance(formula, When):
        return effect_atoms(formula.effect)
    return []
