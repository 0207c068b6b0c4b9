"""Write contingent PDDL: the reader's other half.

``read_problem(write_problem(p))`` gives ``p`` back, and the same holds for
domains, so a problem built in memory can be kept as a file for people (and
for other planners) without being read back by its own process.
"""

from kbsearch.contingent import pddl


def _number(value: float) -> str:
    return f"{value:g}" if float(value).is_integer() else repr(float(value))


def _typed(pairs) -> str:
    """``a b - t1 c - t2``: names grouped by type, in their order."""
    out, run, kind = [], [], None
    for name, type_ in pairs:
        if type_ != kind and run:
            out.append(" ".join(run) + f" - {kind}")
            run = []
        run.append(name)
        kind = type_
    if run:
        out.append(" ".join(run) + f" - {kind}")
    return " ".join(out)


def write_formula(formula: pddl.Formula) -> str:
    """Return a formula as an s-expression."""
    f = formula
    if isinstance(f, pddl.Atom):
        return str(f)
    if isinstance(f, pddl.Not):
        return f"(not {write_formula(f.arg)})"
    if isinstance(f, pddl.And | pddl.Or | pddl.OneOf):
        head = {pddl.And: "and", pddl.Or: "or", pddl.OneOf: "oneof"}[type(f)]
        return f"({' '.join([head, *map(write_formula, f.args)])})"
    if isinstance(f, pddl.Imply):
        return f"(imply {write_formula(f.antecedent)} {write_formula(f.consequent)})"
    if isinstance(f, pddl.Exists | pddl.Forall):
        head = "exists" if isinstance(f, pddl.Exists) else "forall"
        return f"({head} ({_typed(f.parameters)}) {write_formula(f.body)})"
    if isinstance(f, pddl.When):
        return f"(when {write_formula(f.condition)} {write_formula(f.effect)})"
    if isinstance(f, pddl.Increase):
        amount = f.amount if isinstance(f.amount, pddl.Atom) else _number(f.amount)
        return f"(increase {f.fluent} {amount})"
    if isinstance(f, pddl.Unknown):
        return f"(unknown {f.atom})"
    if isinstance(f, pddl.Assign):
        return f"(= {f.fluent} {_number(f.value)})"
    raise TypeError(f"not a PDDL formula: {f!r}")


def write_problem(problem: pddl.Problem, comments: tuple[str, ...] = ()) -> str:
    """Return a problem as contingent PDDL, one :init fact a line."""
    lines = [f"; {c}" for c in comments]
    lines += [f"(define (problem {problem.name})", f"  (:domain {problem.domain})"]
    if problem.objects:
        lines.append(f"  (:objects {_typed(problem.objects.items())})")
    lines.append("  (:init")
    lines += [f"    {write_formula(fact)}" for fact in problem.init]
    lines[-1] += ")"
    lines.append(f"  (:goal {write_formula(problem.goal)})")
    for state in problem.hidden:
        lines.append("  (:hidden " + " ".join(sorted(map(str, state))) + ")")
    if problem.metric:
        lines.append(f"  (:metric {problem.metric})")
    lines[-1] += ")"
    return "\n".join(lines) + "\n"


def write_domain(domain: pddl.Domain) -> str:
    """Return a domain as contingent PDDL."""
    lines = [f"(define (domain {domain.name})"]
    if domain.requirements:
        lines.append(f"  (:requirements {' '.join(sorted(domain.requirements))})")
    types = [(t, parent) for t, parent in domain.types.items() if t != "object"]
    if types:
        lines.append(f"  (:types {_typed(types)})")
    if domain.constants:
        lines.append(f"  (:constants {_typed(domain.constants.items())})")
    for section, table in ((":predicates", domain.predicates), (":functions", domain.functions)):
        if table:
            body = " ".join(
                f"({' '.join([name, _typed(params)]).strip()})" for name, params in table.items()
            )
            lines.append(f"  ({section} {body})")
    for a in domain.actions:
        lines += [f"  (:action {a.name}", f"    :parameters ({_typed(a.parameters)})"]
        if a.precondition != pddl.TRUE:
            lines.append(f"    :precondition {write_formula(a.precondition)}")
        if a.effect != pddl.TRUE:
            lines.append(f"    :effect {write_formula(a.effect)}")
        if a.observe is not None:
            lines.append(f"    :observe {a.observe}")
        lines[-1] += ")"
    lines.append(")")
    return "\n".join(lines) + "\n"
