"""Contingent planning problems of kbsearch's own, in nine families, at any size.

The families are those of the CLG benchmarks, written anew, and one of our
own that is all sensing:

- ``doors``: cross a grid whose wall columns each have one door at an
  unknown row; feel the cell ahead before stepping into it.
- ``localize``: a robot that does not know where it stands in a grid, with
  moves whose effect depends on that; it looks at the walls around it
  (effects on hidden atoms: one copy per world).
- ``colorballs``: balls at unknown cells and of unknown colours, to be found,
  picked up, looked at and put in the bin of their colour.
- ``wumpus``: a corridor two cells wide, one of the two cells of every second
  column holding a wumpus; a stench, tied to the wumpuses by clauses of the
  initial belief, tells which.
- ``clog``: a truck that finds packages, each at one of two depots, and
  brings them home.
- ``diagnosis``: one of n illnesses, n tests each telling whether it is
  that one, and n treatments each safe only for its own (after the
  medical-diagnosis domains; sensing only, and a deep tree).
- ``medical``: the same illnesses and tests, but as in PKS's medicate
  domain (the CLG set's medpks) a treatment may be given blind: it cures its
  own illness and kills the patient otherwise (effects on hidden atoms: one
  copy per world, and the family whose compiled size grows with n).

Two more hold every disjunctive form of the dialect, so that each is planned
and validated:

- ``gates``: a corridor of cells, some of them gates with two locks of which
  one is open; a gate is passed when either lock is. Disjunctions, ``imply``,
  ``exists`` and a negated conjunction in preconditions, a ``when`` whose
  condition is a disjunction of known fluents, and a disjunctive goal.
- ``vault``: one of the keys fits the vault, or one of them is a master key;
  turning a key opens the vault under a disjunctive condition on hidden atoms
  (one copy per world).

Each instance is a folder of ``d.pddl``, ``p.pddl`` and ``hidden.pddl`` (every
hidden state, or the first ``max_hidden``), as the CLG benchmarks are laid
out, so ``kbsearch plan`` and the planner benchmark read both alike.
"""

import itertools
from collections.abc import Iterable
from pathlib import Path

from kbsearch.files import write_text_atomically

DOORS = """(define (domain kb-doors)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (adj ?a ?b - cell) (passable ?c - cell))
  (:action step
    :parameters (?from ?to - cell)
    :precondition (and (at ?from) (adj ?from ?to) (passable ?to))
    :effect (and (not (at ?from)) (at ?to)))
  (:action feel
    :parameters (?from ?to - cell)
    :precondition (and (at ?from) (adj ?from ?to))
    :observe (passable ?to)))
"""

COLORBALLS = """(define (domain kb-colorballs)
  (:requirements :strips :typing)
  (:types cell ball colour)
  (:predicates (at ?c - cell) (adj ?a ?b - cell) (ball-at ?b - ball ?c - cell)
    (colour ?b - ball ?k - colour) (bin ?k - colour ?c - cell)
    (holding ?b - ball) (empty) (delivered ?b - ball))
  (:action go
    :parameters (?from ?to - cell)
    :precondition (and (at ?from) (adj ?from ?to))
    :effect (and (not (at ?from)) (at ?to)))
  (:action look
    :parameters (?b - ball ?c - cell)
    :precondition (at ?c)
    :observe (ball-at ?b ?c))
  (:action grab
    :parameters (?b - ball ?c - cell)
    :precondition (and (at ?c) (ball-at ?b ?c) (empty))
    :effect (and (holding ?b) (not (empty)) (not (ball-at ?b ?c))))
  (:action inspect
    :parameters (?b - ball ?k - colour)
    :precondition (holding ?b)
    :observe (colour ?b ?k))
  (:action put
    :parameters (?b - ball ?k - colour ?c - cell)
    :precondition (and (holding ?b) (at ?c) (bin ?k ?c) (colour ?b ?k))
    :effect (and (not (holding ?b)) (empty) (delivered ?b))))
"""

WUMPUS = """(define (domain kb-wumpus)
  (:requirements :strips :typing :negative-preconditions)
  (:types cell)
  (:predicates (at ?c - cell) (adj ?a ?b - cell) (wumpus-at ?c - cell) (stench ?c - cell))
  (:action walk
    :parameters (?from ?to - cell)
    :precondition (and (at ?from) (adj ?from ?to) (not (wumpus-at ?to)))
    :effect (and (not (at ?from)) (at ?to)))
  (:action sniff
    :parameters (?c - cell)
    :precondition (at ?c)
    :observe (stench ?c)))
"""

CLOG = """(define (domain kb-clog)
  (:requirements :strips :typing)
  (:types place package)
  (:predicates (truck-at ?l - place) (road ?a ?b - place) (parcel-at ?p - package ?l - place)
    (loaded ?p - package))
  (:action drive
    :parameters (?from ?to - place)
    :precondition (and (truck-at ?from) (road ?from ?to))
    :effect (and (not (truck-at ?from)) (truck-at ?to)))
  (:action check
    :parameters (?p - package ?l - place)
    :precondition (truck-at ?l)
    :observe (parcel-at ?p ?l))
  (:action load
    :parameters (?p - package ?l - place)
    :precondition (and (truck-at ?l) (parcel-at ?p ?l))
    :effect (and (loaded ?p) (not (parcel-at ?p ?l))))
  (:action unload
    :parameters (?p - package ?l - place)
    :precondition (and (truck-at ?l) (loaded ?p))
    :effect (and (parcel-at ?p ?l) (not (loaded ?p)))))
"""

DIAGNOSIS = """(define (domain kb-diagnosis)
  (:requirements :strips :typing)
  (:types illness)
  (:predicates (ill ?i - illness) (healthy))
  (:action test
    :parameters (?i - illness)
    :observe (ill ?i))
  (:action treat
    :parameters (?i - illness)
    :precondition (ill ?i)
    :effect (and (healthy) (forall (?j - illness) (not (ill ?j))))))
"""

MEDICAL = """(define (domain kb-medical)
  (:requirements :strips :typing :negative-preconditions :conditional-effects)
  (:types illness)
  (:predicates (ill ?i - illness) (dead))
  (:action test
    :parameters (?i - illness)
    :observe (ill ?i))
  (:action treat
    :parameters (?i - illness)
    :effect (and (when (ill ?i) (not (ill ?i))) (when (not (ill ?i)) (dead)))))
"""

GATES = """(define (domain kb-gates)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :existential-preconditions :conditional-effects)
  (:types cell)
  (:predicates (at ?c - cell) (next ?a ?b - cell) (gate ?c - cell) (left-open ?c - cell)
               (right-open ?c - cell) (marked ?c - cell) (tired))
  (:action move
    :parameters (?a - cell ?b - cell)
    :precondition (and (at ?a) (or (next ?a ?b) (next ?b ?a))
                       (imply (gate ?b) (or (left-open ?b) (right-open ?b))))
    :effect (and (not (at ?a)) (at ?b) (when (or (marked ?a) (gate ?a)) (marked ?b))))
  (:action look-left
    :parameters (?g - cell)
    :precondition (and (gate ?g)
                       (exists (?c - cell) (and (at ?c) (or (next ?c ?g) (next ?g ?c)))))
    :observe (left-open ?g))
  (:action look-right
    :parameters (?g - cell)
    :precondition (and (gate ?g) (not (and (tired) (at ?g)))
                       (exists (?c - cell) (and (at ?c) (next ?c ?g))))
    :observe (right-open ?g)))
"""

VAULT = """(define (domain kb-vault)
  (:requirements :strips :typing :disjunctive-preconditions :conditional-effects)
  (:types key)
  (:predicates (fits ?k - key) (master ?k - key) (held ?k - key) (open))
  (:action take
    :parameters (?k - key)
    :effect (held ?k))
  (:action turn
    :parameters (?k - key)
    :precondition (held ?k)
    :effect (when (or (fits ?k) (master ?k)) (open)))
  (:action try
    :parameters (?k - key)
    :precondition (held ?k)
    :observe (fits ?k)))
"""


def _problem(name, domain, objects: dict[str, list[str]], init, goal) -> str:
    lines = [f"(define (problem {name}) (:domain {domain})"]
    lines.append(
        "  (:objects " + " ".join(" ".join(names) + f" - {t}" for t, names in objects.items()) + ")"
    )
    lines.append("  (:init")
    lines += [f"    {fact}" for fact in init]
    lines[-1] += ")"
    lines.append(f"  (:goal {goal}))")
    return "\n".join(lines) + "\n"


def _hidden(name: str, states: Iterable[Iterable[str]], most: int | None) -> str:
    lines = [f"(define (problem {name})"]
    lines += [
        "  (:hidden " + " ".join(sorted(state)) + ")" for state in itertools.islice(states, most)
    ]
    lines[-1] += ")"
    return "\n".join(lines) + "\n"


def _grid_adjacency(cells: dict[tuple[int, int], str]) -> list[str]:
    facts = []
    for (x, y), name in cells.items():
        for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            other = cells.get((x + dx, y + dy))
            if other:
                facts.append(f"(adj {name} {other})")
    return facts


def doors(n: int) -> tuple[str, str, list[frozenset[str]]]:
    """An n x n grid (n odd, from 3): each even column is a wall with one door."""
    if n < 3 or n % 2 == 0:
        raise ValueError("doors: n is odd and at least 3")
    cells = {(x, y): f"p{x}-{y}" for x in range(1, n + 1) for y in range(1, n + 1)}
    walls = list(range(2, n, 2))
    init = ["(at p1-1)", *_grid_adjacency(cells)]
    init += [f"(passable {c})" for (x, _), c in cells.items() if x not in walls]
    init += [
        "(oneof " + " ".join(f"(passable p{x}-{y})" for y in range(1, n + 1)) + ")" for x in walls
    ]
    states = [
        frozenset(f"(passable p{x}-{y})" for x, y in zip(walls, rows, strict=True))
        for rows in itertools.product(range(1, n + 1), repeat=len(walls))
    ]
    problem = _problem(
        f"doors-{n}", "kb-doors", {"cell": list(cells.values())}, init, f"(at p{n}-1)"
    )
    return DOORS, problem, states


def localize(n: int) -> tuple[str, str, list[frozenset[str]]]:
    """An n x n grid (from 2); the robot stands anywhere but the goal, the far corner."""
    if n < 2:
        raise ValueError("localize: n is at least 2")
    cells = {(x, y): f"c{x}-{y}" for x in range(1, n + 1) for y in range(1, n + 1)}
    moves = {"east": (1, 0), "west": (-1, 0), "north": (0, 1), "south": (0, -1)}
    actions = []
    for way, (dx, dy) in moves.items():
        effects = " ".join(
            f"(when (at {c}) (and (not (at {c})) (at {cells[x + dx, y + dy]})))"
            for (x, y), c in cells.items()
            if (x + dx, y + dy) in cells
        )
        actions.append(
            f"  (:action move-{way}\n    :precondition (and (checked) (not (wall-{way})))\n"
            f"    :effect (and (not (checked)) {effects}))"
        )
        actions.append(
            f"  (:action sense-{way}\n    :precondition (checked)\n    :observe (wall-{way}))"
        )
    looks = []
    for (x, y), c in cells.items():
        for way, (dx, dy) in moves.items():
            wall = (x + dx, y + dy) not in cells
            looks.append(f"(when (at {c}) {f'(wall-{way})' if wall else f'(not (wall-{way}))'})")
    actions.append(f"  (:action check\n    :effect (and (checked) {' '.join(looks)}))")
    walls = " ".join(f"(wall-{way})" for way in moves)
    domain = (
        "(define (domain kb-localize)\n  (:requirements :strips :negative-preconditions "
        ":conditional-effects)\n"
        f"  (:constants {' '.join(cells.values())})\n"
        f"  (:predicates (at ?c) (checked) {walls})\n" + "\n".join(actions) + ")\n"
    )
    goal = cells[n, n]
    start = [c for c in cells.values() if c != goal]
    init = ["(oneof " + " ".join(f"(at {c})" for c in start) + ")"]
    problem = f"(define (problem localize-{n}) (:domain kb-localize)\n  (:init {init[0]})\n"
    problem += f"  (:goal (at {goal})))\n"
    return domain, problem, [frozenset({f"(at {c})"}) for c in start]


def colorballs(n: int, balls: int) -> tuple[str, str, list[frozenset[str]]]:
    """A corridor of n cells (from 2), ``balls`` balls; the red bin at one end, the blue at
    the other."""
    if n < 2 or balls < 1:
        raise ValueError("colorballs: n is at least 2 and there is a ball")
    cells = [f"c{i}" for i in range(1, n + 1)]
    names = [f"b{i}" for i in range(1, balls + 1)]
    init = ["(at c1)", "(empty)", "(bin red c1)", f"(bin blue c{n})"]
    init += [f"(adj {a} {b})" for a, b in itertools.pairwise(cells)]
    init += [f"(adj {b} {a})" for a, b in itertools.pairwise(cells)]
    for b in names:
        init.append("(oneof " + " ".join(f"(ball-at {b} {c})" for c in cells) + ")")
        init.append(f"(oneof (colour {b} red) (colour {b} blue))")
    goal = "(and " + " ".join(f"(delivered {b})" for b in names) + ")"
    objects = {"cell": cells, "ball": names, "colour": ["red", "blue"]}
    problem = _problem(f"colorballs-{n}-{balls}", "kb-colorballs", objects, init, goal)
    choices = [
        [(f"(ball-at {b} {c})", f"(colour {b} {k})") for c in cells for k in ("red", "blue")]
        for b in names
    ]
    states = (frozenset(a for pair in pick for a in pair) for pick in itertools.product(*choices))
    return COLORBALLS, problem, list(states)


def wumpus(n: int) -> tuple[str, str, list[frozenset[str]]]:
    """A corridor of n columns (odd, from 3) and two rows, from (1, 1) to (n, 1); one cell of
    each even column holds a wumpus. A cell stinks when a wumpus is next to it."""
    if n < 3 or n % 2 == 0:
        raise ValueError("wumpus: n is odd and at least 3")
    cells = {(x, y): f"w{x}-{y}" for x in range(1, n + 1) for y in (1, 2)}
    lairs = list(range(2, n, 2))
    init = ["(at w1-1)", *_grid_adjacency(cells)]
    init += [f"(oneof (wumpus-at w{x}-1) (wumpus-at w{x}-2))" for x in lairs]
    near = {}
    for (x, y), c in cells.items():
        near[c] = [
            cells[x + dx, y + dy]
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if (x + dx, y + dy) in cells and x + dx in lairs
        ]
    for c, lairs_near in near.items():
        if not lairs_near:
            continue
        init.append(f"(unknown (stench {c}))")
        init += [f"(or (not (wumpus-at {w})) (stench {c}))" for w in lairs_near]
        init.append(
            "(or " + " ".join(f"(wumpus-at {w})" for w in lairs_near) + f" (not (stench {c})))"
        )
    states = []
    for rows in itertools.product((1, 2), repeat=len(lairs)):
        held = {f"w{x}-{y}" for x, y in zip(lairs, rows, strict=True)}
        state = {f"(wumpus-at {w})" for w in held}
        state |= {f"(stench {c})" for c, ws in near.items() if held & set(ws)}
        states.append(frozenset(state))
    problem = _problem(
        f"wumpus-{n}", "kb-wumpus", {"cell": list(cells.values())}, init, f"(at w{n}-1)"
    )
    return WUMPUS, problem, states


def clog(packages: int) -> tuple[str, str, list[frozenset[str]]]:
    """A road of 2 * packages + 1 places from the home depot; package i is at one of the
    places 2i and 2i + 1 (from 1 package)."""
    if packages < 1:
        raise ValueError("clog: at least one package")
    places = [f"l{i}" for i in range(1, 2 * packages + 2)]
    parcels = [f"k{i}" for i in range(1, packages + 1)]
    init = ["(truck-at l1)"]
    init += [f"(road {a} {b})" for a, b in itertools.pairwise(places)]
    init += [f"(road {b} {a})" for a, b in itertools.pairwise(places)]
    sites = {p: (f"l{2 * i}", f"l{2 * i + 1}") for i, p in enumerate(parcels, start=1)}
    init += [f"(oneof (parcel-at {p} {a}) (parcel-at {p} {b}))" for p, (a, b) in sites.items()]
    goal = "(and " + " ".join(f"(parcel-at {p} l1)" for p in parcels) + ")"
    problem = _problem(
        f"clog-{packages}", "kb-clog", {"place": places, "package": parcels}, init, goal
    )
    states = [
        frozenset(f"(parcel-at {p} {site})" for p, site in zip(parcels, pick, strict=True))
        for pick in itertools.product(*sites.values())
    ]
    return CLOG, problem, states


def diagnosis(n: int) -> tuple[str, str, list[frozenset[str]]]:
    """One of n illnesses (from 2)."""
    if n < 2:
        raise ValueError("diagnosis: at least two illnesses")
    ills = [f"i{k}" for k in range(1, n + 1)]
    init = ["(oneof " + " ".join(f"(ill {i})" for i in ills) + ")"]
    problem = _problem(f"diagnosis-{n}", "kb-diagnosis", {"illness": ills}, init, "(healthy)")
    return DIAGNOSIS, problem, [frozenset({f"(ill {i})"}) for i in ills]


def medical(n: int) -> tuple[str, str, list[frozenset[str]]]:
    """One of n illnesses (from 2); the goal is no illness and a live patient."""
    if n < 2:
        raise ValueError("medical: at least two illnesses")
    ills = [f"i{k}" for k in range(1, n + 1)]
    init = ["(oneof " + " ".join(f"(ill {i})" for i in ills) + ")"]
    goal = "(and (not (dead)) " + " ".join(f"(not (ill {i}))" for i in ills) + ")"
    problem = _problem(f"medical-{n}", "kb-medical", {"illness": ills}, init, goal)
    return MEDICAL, problem, [frozenset({f"(ill {i})"}) for i in ills]


def gates(n: int) -> tuple[str, str, list[frozenset[str]]]:
    """A corridor of n cells (from 3) with a gate at every third from the second; the
    goal is the far end, or the cell before it once marked (it is, from any gate on)."""
    if n < 3:
        raise ValueError("gates: at least three cells")
    cells = [f"c{i}" for i in range(1, n + 1)]
    gate_cells = cells[1:-1:3]
    init = ["(at c1)", *(f"(next {a} {b})" for a, b in itertools.pairwise(cells))]
    init += [f"(gate {g})" for g in gate_cells]
    init += [f"(oneof (left-open {g}) (right-open {g}))" for g in gate_cells]
    goal = f"(or (at {cells[-1]}) (and (at {cells[-2]}) (marked {cells[-2]})))"
    problem = _problem(f"gates-{n}", "kb-gates", {"cell": cells}, init, goal)
    states = [
        frozenset(f"({side}-open {g})" for g, side in zip(gate_cells, sides, strict=True))
        for sides in itertools.product(("left", "right"), repeat=len(gate_cells))
    ]
    return GATES, problem, states


def vault(keys: int) -> tuple[str, str, list[frozenset[str]]]:
    """``keys`` keys (from 2): the last is a master key or not, and exactly one of the
    others fits."""
    if keys < 2:
        raise ValueError("vault: at least two keys")
    names = [f"k{i}" for i in range(1, keys + 1)]
    init = ["(oneof " + " ".join(f"(fits {k})" for k in names[:-1]) + ")"]
    init.append(f"(unknown (master {names[-1]}))")
    problem = _problem(f"vault-{keys}", "kb-vault", {"key": names}, init, "(open)")
    states = [
        frozenset({f"(fits {k})", *master})
        for k in names[:-1]
        for master in ((), (f"(master {names[-1]})",))
    ]
    return VAULT, problem, states


FAMILIES = {
    "doors": doors,
    "localize": localize,
    "colorballs": colorballs,
    "wumpus": wumpus,
    "clog": clog,
    "diagnosis": diagnosis,
    "medical": medical,
    "gates": gates,
    "vault": vault,
}

#: The instances the tests and the planner benchmark make: small enough for the suite,
#: big enough to branch.
SMALL = (
    ("doors", 3),
    ("doors", 5),
    ("localize", 2),
    ("localize", 3),
    ("colorballs", 2, 1),
    ("colorballs", 3, 2),
    ("wumpus", 5),
    ("wumpus", 7),
    ("clog", 2),
    ("clog", 3),
    ("diagnosis", 4),
    ("diagnosis", 8),
    ("medical", 4),
    ("medical", 8),
    ("gates", 5),
    ("gates", 9),
    ("vault", 3),
    ("vault", 5),
)


def instance_path(family: str, *size: int) -> str:
    """Where an instance is written under the root: ``family/family-size...``."""
    return f"{family}/" + "-".join([family, *map(str, size)])


def write_instance(root: Path, family: str, *size: int, max_hidden: int | None = None) -> Path:
    """Write one instance as ``root/family/name/{d,p,hidden}.pddl``; return its folder."""
    domain, problem, states = FAMILIES[family](*size)
    folder = Path(root) / instance_path(family, *size)
    name = folder.name
    folder.mkdir(parents=True, exist_ok=True)
    write_text_atomically(folder / "d.pddl", domain)
    write_text_atomically(folder / "p.pddl", problem)
    write_text_atomically(folder / "hidden.pddl", _hidden(name, states, max_hidden))
    return folder


def write_small(root: Path) -> list[Path]:
    """Write the small instances of every family under ``root``; return their folders."""
    return [write_instance(root, *spec) for spec in SMALL]
