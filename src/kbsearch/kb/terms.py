"""Python values to Prolog text, and Prolog terms back to Python values.

pyswip's own ``%p`` formatting does not escape quotes in atoms or strings,
so the gateway writes arguments with :func:`to_prolog`, which does. Atoms
(including IRIs) are Python ``str``; Prolog strings, when wanted, are
:class:`PlString`. Solutions come back as JSON (:func:`from_json`).
"""

import json
import math
import re
from typing import Any, NamedTuple

import numpy as np

_PLACEHOLDER = re.compile(r"%p")


class PlString(str):
    """A Python string to be passed as a Prolog string, not an atom."""


class Compound(NamedTuple):
    """A Prolog compound term, such as ``pose([1,2,0],[1,0,0,0])``."""

    name: str
    args: tuple


def _quote(text: str, quote: str) -> str:
    escaped = (
        text.replace("\\", "\\\\")
        .replace(quote, "\\" + quote)
        .replace("\n", "\\n")
        .replace("\t", "\\t")
    )
    return f"{quote}{escaped}{quote}"


def to_prolog(value: Any) -> str:
    """Write ``value`` as Prolog text that reads back as the same term."""
    if isinstance(value, bool | np.bool_):
        return "true" if value else "false"
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        v = float(value)
        if not math.isfinite(v):
            raise ValueError(f"cannot pass the non-finite number {v} to Prolog")
        text = repr(v)
        if "e" in text and "." not in text:
            text = text.replace("e", ".0e")
        return text if ("." in text or "e" in text) else text + ".0"
    if isinstance(value, PlString):
        return _quote(value, '"')
    if isinstance(value, str):
        return _quote(value, "'")
    if isinstance(value, Compound):
        return f"{_quote(value.name, chr(39))}({','.join(to_prolog(a) for a in value.args)})"
    if isinstance(value, np.ndarray):
        return to_prolog(value.tolist())
    if isinstance(value, list | tuple):
        return "[" + ",".join(to_prolog(v) for v in value) + "]"
    raise TypeError(f"cannot pass {type(value).__name__} to Prolog")


def fill(template: str, args: tuple) -> str:
    """Put each argument, written by :func:`to_prolog`, in place of one ``%p``."""
    parts = _PLACEHOLDER.split(template)
    if len(parts) != len(args) + 1:
        raise ValueError(
            f"{template!r} has {len(parts) - 1} placeholders for {len(args)} arguments"
        )
    out = [parts[0]]
    for arg, part in zip(args, parts[1:], strict=True):
        out += [to_prolog(arg), part]
    return "".join(out)


def from_json(text: str) -> Any:
    """Read a term as ``kb_gateway:gateway_json/2`` writes it in JSON.

    Atoms and strings become ``str``, lists ``list``, compounds :class:`Compound` and
    unbound variables ``None``.
    """
    return json.loads(text, object_hook=_compound)


def _compound(member: dict) -> Compound:
    ((name, args),) = member.items()
    return Compound(name, tuple(args))
