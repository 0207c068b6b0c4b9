"""Export the ontology, TBox and ABox, as OWL in RDF/XML or Turtle: the only rdflib import."""

from pathlib import Path

import rdflib

from kbsearch.errors import ExportError
from kbsearch.files import write_text_atomically
from kbsearch.kb import Compound, KnowledgeBase

FORMATS = {"xml": "xml", "turtle": "turtle"}

PREFIXES = {
    "kbs": "http://kbsearch.org/ontology#",
    "shape": "http://kbsearch.org/shapes#",
    "kbi": "http://kbsearch.org/abox#",
}


def ontology_graph(kb: KnowledgeBase) -> rdflib.Graph:
    """Return every triple of the KB (TBox, shapes and instances) as an rdflib graph, each
    literal made by rdflib with its datatype checked.

    Raises:
        ExportError: a literal's text is not of its datatype (the KB would say one thing
            and the file another).
    """
    graph = rdflib.Graph()
    blank: dict[str, rdflib.BNode] = {}  # SWI's blank node names are no NCNames: new ones
    for row in kb.ask("rdf_db:rdf(S, P, O)"):
        subject, predicate = _resource(row["S"], blank), _resource(row["P"], blank)
        graph.add((subject, predicate, _object(row["O"], row, blank)))
    for prefix, iri in PREFIXES.items():
        graph.bind(prefix, rdflib.Namespace(iri))
    return graph


class _Exact(rdflib.Literal):
    """A literal that Turtle gets in full: rdflib's shorthand for an xsd:double keeps
    seven digits (``9.887711e-01`` for 0.9887710779360422), which is not the KB."""

    def _literal_n3(self, use_plain=False, qname_callback=None):
        return super()._literal_n3(False, qname_callback)


def _resource(name: str, blank: dict):
    if name.startswith("_:"):
        return blank.setdefault(name, rdflib.BNode())
    return rdflib.URIRef(name)


def _object(value, row: dict, blank: dict):
    if isinstance(value, str):
        return _resource(value, blank)
    (inner,) = value.args  # literal(Text), literal(type(Datatype, Lexical)), literal(lang(L, Text))
    if not isinstance(inner, Compound):
        return rdflib.Literal(str(inner))
    if inner.name == "lang":
        language, text = inner.args
        return rdflib.Literal(str(text), lang=str(language))
    datatype, lexical = inner.args
    literal = _Exact(str(lexical), datatype=rdflib.URIRef(datatype))
    if literal.ill_typed:
        raise ExportError(
            f"{row['S']} {row['P']}: {str(lexical)[:60]!r} is not an {datatype.split('#')[-1]}"
        )
    return literal


def export_owl(kb: KnowledgeBase, fmt: str = "xml", out: Path | None = None) -> str:
    """Serialise the KB as OWL; write it atomically to ``out`` when given.

    Returns:
        The serialised document.

    Raises:
        ExportError: an unknown format, or ``out`` cannot be written.
    """
    if fmt not in FORMATS:
        raise ExportError(f"unknown format {fmt!r}; use one of {', '.join(FORMATS)}")
    text = ontology_graph(kb).serialize(format=FORMATS[fmt])
    if out is not None:
        try:
            write_text_atomically(Path(out), text)
        except OSError as error:
            raise ExportError(f"cannot write {out}: {error.strerror}") from None
    return text
