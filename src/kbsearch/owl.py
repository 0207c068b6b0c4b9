"""Export the ontology, TBox and ABox, as OWL in RDF/XML or Turtle: the only rdflib import."""

import tempfile
from pathlib import Path

import rdflib

from kbsearch.errors import ExportError
from kbsearch.files import write_text_atomically
from kbsearch.kb import KnowledgeBase

FORMATS = {"xml": "xml", "turtle": "turtle"}

PREFIXES = {
    "kbs": "http://kbsearch.org/ontology#",
    "shape": "http://kbsearch.org/shapes#",
    "kbi": "http://kbsearch.org/abox#",
}


def ontology_graph(kb: KnowledgeBase) -> rdflib.Graph:
    """Return every triple of the KB (TBox, shapes and instances) as an rdflib graph."""
    with tempfile.TemporaryDirectory(prefix="kbsearch-export-") as tmp:
        dump = Path(tmp) / "kb.ttl"
        kb.save_turtle(dump)
        graph = rdflib.Graph()
        graph.parse(dump, format="turtle")
    for prefix, iri in PREFIXES.items():
        graph.bind(prefix, rdflib.Namespace(iri))
    return graph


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
