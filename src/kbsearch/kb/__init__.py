"""The knowledge base: the gateway to SWI-Prolog and the callbacks Prolog calls."""

from kbsearch.kb.gateway import KnowledgeBase
from kbsearch.kb.terms import Compound, PlString

__all__ = ["Compound", "KnowledgeBase", "PlString"]
