"""Read contingent PDDL domains, problems and hidden-state files.

Every error names the file, line and column, and the form that was expected
there (:class:`kbsearch.errors.PddlError`).
"""

import logging
from pathlib import Path

from kbsearch.contingent import pddl
from kbsearch.contingent.sexpr import SList, Symbol, parse
from kbsearch.errors import PddlError

_log = logging.getLogger(__name__)

#: PDDL's requirement flags (PDDL 3.1, and the CLG dialect's, which adds none)
REQUIREMENTS = frozenset(
    {
        ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions",
        ":equality", ":existential-preconditions", ":universal-preconditions",
        ":quantified-preconditions", ":conditional-effects", ":fluents", ":numeric-fluents",
        ":object-fluents", ":adl", ":durative-actions", ":duration-inequalities",
        ":continuous-effects", ":derived-predicates", ":timed-initial-literals",
        ":preferences", ":constraints", ":action-costs", ":non-deterministic",
    }
)  # fmt: skip
_DOMAIN_SECTIONS = (":requirements", ":types", ":constants", ":predicates", ":functions", ":action")
_PROBLEM_SECTIONS = (":domain", ":objects", ":init", ":goal", ":hidden", ":metric", ":requirements")


class _Reader:
    """Turns s-expressions of one file into PDDL values, reporting errors in that file."""

    def __init__(self, source: str):
        self.source = source

    # ---- checks --------------------------------------------------------------

    def fail(self, at, expected: str, found: str | None = None):
        line, column = getattr(at, "line", 0), getattr(at, "column", 0)
        raise PddlError(self.source, line, column, expected, found or _show(at))

    def where(self, item) -> pddl.Where:
        return pddl.Where(self.source, item.line, item.column)

    def symbol(self, item, expected: str) -> Symbol:
        if not isinstance(item, Symbol):
            self.fail(item, expected)
        return item

    def slist(self, item, expected: str) -> SList:
        if not isinstance(item, SList):
            self.fail(item, expected)
        return item

    def header(self, top: SList, kind: str) -> str:
        if len(top) < 2 or top[0] != "define":
            self.fail(top, f"(define ({kind} NAME) ...)")
        head = self.slist(top[1], f"({kind} NAME)")
        if len(head) != 2 or head[0] != kind:
            self.fail(head, f"({kind} NAME)")
        return self.symbol(head[1], f"a {kind} name")

    # ---- typed lists -----------------------------------------------------------

    def typed_list(self, items, what: str) -> tuple[tuple[str, str], ...]:
        """Read ``a b - t c`` into ((a, t), (b, t), (c, object))."""
        result, pending, i = [], [], 0
        while i < len(items):
            item = items[i]
            if item == "-":
                if i + 1 >= len(items):
                    self.fail(item, "a type after '-'")
                kind = items[i + 1]
                if isinstance(kind, SList):  # (either t1 t2)
                    kind = "either-" + "-".join(self.symbol(k, "a type") for k in kind[1:])
                result += [(name, str(kind)) for name in pending]
                pending, i = [], i + 2
                continue
            pending.append(str(self.symbol(item, what)))
            i += 1
        return tuple(result + [(name, "object") for name in pending])

    # ---- formulas ----------------------------------------------------------------

    def atom(self, item, expected: str = "an atom (PREDICATE ARG...)") -> pddl.Atom:
        item = self.slist(item, expected)
        if not item:
            self.fail(item, expected)
        name = self.symbol(item[0], "a predicate name")
        args = [self.symbol(a, "an argument name or ?variable") for a in item[1:]]
        return pddl.Atom(str(name), tuple(map(str, args)), self.where(item))

    def formula(self, item, init: bool = False) -> pddl.Formula:
        item = self.slist(item, "a formula in parentheses")
        if not item:
            return pddl.TRUE
        head = item[0]
        if isinstance(head, SList):
            self.fail(head, "a predicate name or a connective")
        args, at = item[1:], self.where(item)
        if head == "and":
            return pddl.And(tuple(self.formula(a, init) for a in args), at)
        if head == "or":
            return pddl.Or(tuple(self.formula(a, init) for a in args), at)
        if head == "not":
            if len(args) != 1:
                self.fail(item, "(not FORMULA)")
            return pddl.Not(self.formula(args[0], init), at)
        if head == "imply":
            if len(args) != 2:
                self.fail(item, "(imply FORMULA FORMULA)")
            return pddl.Imply(self.formula(args[0]), self.formula(args[1]), at)
        if head in ("exists", "forall"):
            if len(args) != 2:
                self.fail(item, f"({head} (?VAR - TYPE ...) FORMULA)")
            params = self.typed_list(self.slist(args[0], "a parameter list"), "a ?variable")
            kind = pddl.Exists if head == "exists" else pddl.Forall
            return kind(params, self.formula(args[1], init), at)
        if head == "when":
            if len(args) != 2:
                self.fail(item, "(when CONDITION EFFECT)")
            return pddl.When(self.formula(args[0]), self.formula(args[1]), at)
        if head == "increase":
            if len(args) != 2:
                self.fail(item, "(increase (total-cost) AMOUNT)")
            return pddl.Increase(self.atom(args[0]), self.amount(args[1]), at)
        if init and head == "oneof":
            return pddl.OneOf(tuple(self.formula(a, init) for a in args), at)
        if init and head == "unknown":
            if len(args) != 1:
                self.fail(item, "(unknown ATOM)")
            return pddl.Unknown(self.atom(args[0]), at)
        if init and head == "=" and args and isinstance(args[0], SList):
            if len(args) != 2:
                self.fail(item, "(= (FUNCTION ARG...) NUMBER)")
            return pddl.Assign(self.atom(args[0]), self.number(args[1]), at)
        if head in ("oneof", "unknown"):
            self.fail(head, "a formula (oneof and unknown belong in :init)")
        return self.atom(item)

    def number(self, item) -> float:
        try:
            return float(self.symbol(item, "a number"))
        except ValueError:
            self.fail(item, "a number")

    def amount(self, item) -> float | pddl.Atom:
        return (
            self.atom(item, "a number or a function term")
            if isinstance(item, SList)
            else self.number(item)
        )

    # ---- domain --------------------------------------------------------------------

    def domain(self, top: SList) -> pddl.Domain:
        name = self.header(top, "domain")
        requirements, types, constants = set(), {}, {}
        predicates, functions, actions = {}, {}, []
        for section in top[2:]:
            section = self.slist(section, "a domain section in parentheses")
            key = section[0] if section else None
            if key == ":requirements":
                for item in section[1:]:
                    flag = self.symbol(item, "a :requirement")
                    if flag not in REQUIREMENTS:
                        self.fail(item, "a PDDL requirement such as :strips or :typing")
                    requirements.add(str(flag))
            elif key == ":types":
                types.update(self.typed_list(section[1:], "a type name"))
            elif key == ":constants":
                constants.update(self.typed_list(section[1:], "a constant name"))
            elif key == ":predicates":
                for decl in section[1:]:
                    decl = self.slist(decl, "a predicate declaration (NAME ?VAR...)")
                    pname = self.symbol(decl[0] if decl else decl, "a predicate name")
                    predicates[str(pname)] = self.typed_list(decl[1:], "a ?variable")
            elif key == ":functions":
                for decl in section[1:]:
                    if decl == "-" or (isinstance(decl, Symbol)):
                        continue  # "- number" after a declaration
                    fname = self.symbol(decl[0] if decl else decl, "a function name")
                    functions[str(fname)] = self.typed_list(decl[1:], "a ?variable")
            elif key == ":action":
                actions.append(self.action(section))
            else:
                self.fail(
                    key if key is not None else section, "one of " + ", ".join(_DOMAIN_SECTIONS)
                )
        for parent in list(types.values()):
            types.setdefault(parent, "object")
        types.pop("object", None)
        result = pddl.Domain(
            str(name),
            frozenset(requirements),
            types,
            constants,
            predicates,
            functions,
            tuple(actions),
        )
        self.check_domain(result)
        return result

    def action(self, section: SList) -> pddl.Action:
        if len(section) < 2:
            self.fail(section, "(:action NAME :parameters (...) ...)")
        name = self.symbol(section[1], "an action name")
        fields = {":parameters": SList(), ":precondition": None, ":effect": None, ":observe": None}
        rest = section[2:]
        if len(rest) % 2:
            self.fail(rest[-1], "a value after the keyword")
        for key, value in zip(rest[::2], rest[1::2], strict=True):
            if key not in fields:
                self.fail(key, "one of " + ", ".join(fields))
            fields[str(key)] = value
        params = self.typed_list(
            self.slist(fields[":parameters"], "a parameter list"), "a ?variable"
        )
        pre = self.formula(fields[":precondition"]) if fields[":precondition"] else pddl.TRUE
        eff = self.formula(fields[":effect"]) if fields[":effect"] else pddl.TRUE
        observe = self.atom(fields[":observe"]) if fields[":observe"] else None
        return pddl.Action(str(name), params, pre, eff, observe, self.where(section))

    def check_domain(self, domain: pddl.Domain) -> None:
        for action in domain.actions:
            names = {p for p, _ in action.parameters}
            for part in (action.precondition, action.effect, action.observe):
                for atom in pddl.atoms(part):
                    self.check_atom(
                        domain, atom, names | set(domain.constants), f"action {action.name}"
                    )

    def check_atom(self, domain, atom, names, where) -> None:
        if atom.predicate == "=" or atom.predicate in domain.functions:
            return
        if atom.predicate not in domain.predicates:
            raise pddl.error(atom.at, self.source, f"a declared predicate in {where}", str(atom))
        if len(atom.args) != len(domain.predicates[atom.predicate]):
            raise pddl.error(
                atom.at,
                self.source,
                f"{len(domain.predicates[atom.predicate])} arguments of "
                f"{atom.predicate} in {where}",
                str(atom),
            )
        for arg in atom.args:
            if arg not in names and not _is_bound_variable(arg):
                raise pddl.error(
                    atom.at, self.source, f"a parameter, constant or object in {where}", arg
                )

    # ---- problem -------------------------------------------------------------------

    def problem(self, top: SList, domain: pddl.Domain | None) -> pddl.Problem:
        name = self.header(top, "problem")
        domain_name, objects, init, goal, hidden, metric = None, {}, [], pddl.TRUE, [], None
        for section in top[2:]:
            section = self.slist(section, "a problem section in parentheses")
            key = section[0] if section else None
            if key == ":domain":
                domain_name = str(
                    self.symbol(section[1] if len(section) > 1 else section, "a domain name")
                )
            elif key == ":objects":
                objects.update(self.typed_list(section[1:], "an object name"))
            elif key == ":init":
                for item in section[1:]:
                    fact = self.formula(item, init=True)
                    init += fact.args if isinstance(fact, pddl.And) else [fact]
            elif key == ":goal":
                if len(section) > 2:
                    self.fail(section[2], "one goal formula (join them with and)")
                goal = self.formula(section[1]) if len(section) > 1 else pddl.TRUE
            elif key == ":hidden":
                hidden.append(frozenset(self.atom(a) for a in section[1:]))
            elif key == ":metric":
                metric = " ".join(_text(s) for s in section[1:])
            elif key == ":requirements":
                continue
            else:
                self.fail(
                    key if key is not None else section, "one of " + ", ".join(_PROBLEM_SECTIONS)
                )
        if domain is not None:
            if domain_name is not None and domain_name != domain.name:
                # The CLG clog problems name logistics_conf for logistics_cont.
                _log.warning(
                    "%s names domain %s, read with domain %s", self.source, domain_name, domain.name
                )
            names = set(objects) | set(domain.constants)
            for fact in init:
                for atom in pddl.atoms(fact):
                    self.check_atom(domain, atom, names, ":init")
            for atom in pddl.atoms(goal):
                self.check_atom(domain, atom, names, ":goal")
        return pddl.Problem(
            str(name),
            domain_name or "",
            objects,
            tuple(init),
            goal,
            tuple(hidden),
            metric,
            self.where(top),
        )


def _is_bound_variable(arg: str) -> bool:
    return arg.startswith("?")  # quantified variables; their scope is not tracked here


def _text(item) -> str:
    """An s-expression as PDDL text."""
    if isinstance(item, SList):
        return "(" + " ".join(_text(i) for i in item) + ")"
    return str(item)


def _show(item) -> str:
    if isinstance(item, SList):
        return "(" + " ".join(_show(i) for i in item) + ")"
    return repr(str(item)) if item is not None else "nothing"


def _read(path: Path) -> tuple[str, SList]:
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as error:
        raise PddlError(str(path), 0, 0, "a readable file", error.strerror or str(error)) from None
    except UnicodeDecodeError as error:
        before = error.object[: error.start]
        raise PddlError(
            str(path),
            before.count(b"\n") + 1,
            error.start - (before.rfind(b"\n") + 1) + 1,
            "a text file",
            f"a byte {error.object[error.start]:#x} that is not UTF-8",
        ) from None
    return str(path), parse(text, str(path))


def read_domain(path: Path) -> pddl.Domain:
    """Read a contingent PDDL domain file."""
    source, top = _read(path)
    return _Reader(source).domain(top)


def read_problem(
    path: Path, domain: pddl.Domain | None = None, hidden: Path | None = None
) -> pddl.Problem:
    """Read a problem file, checked against ``domain`` when given.

    Args:
        hidden: a separate file of ``(:hidden ...)`` states, as the CLG
            benchmarks ship them; its states follow any in the problem.
    """
    source, top = _read(path)
    problem = _Reader(source).problem(top, domain)
    if hidden is not None:
        states = read_hidden(hidden)
        problem = pddl.Problem(
            problem.name,
            problem.domain,
            problem.objects,
            problem.init,
            problem.goal,
            problem.hidden + states,
            problem.metric,
            problem.at,
        )
    return problem


def read_hidden(path: Path) -> tuple[frozenset[pddl.Atom], ...]:
    """Read the hidden initial states of a ``hidden.pddl`` file."""
    source, top = _read(path)
    return _Reader(source).problem(top, None).hidden
