"""S-expressions with source positions, the syntax under PDDL.

A :class:`Symbol` is a ``str`` that remembers its line and column; a list is
a :class:`SList`, a ``list`` that remembers where its parenthesis opened.
Comments run from ``;`` to the end of the line. Symbols are lower-cased, as
PDDL is case-insensitive.
"""

import re
from bisect import bisect_right

from kbsearch.errors import PddlError

MAX_DEPTH = 100  # lists nested deeper than this are refused (the CLG benchmarks reach 7)
_TOKEN = re.compile(r"\s*(?:(;[^\n]*)|(\()|(\))|([^\s();]+))")


class Symbol(str):
    """A name, number or keyword, with where it stands in its file."""

    line: int
    column: int

    def __new__(cls, text: str, line: int, column: int) -> "Symbol":
        symbol = super().__new__(cls, text)
        symbol.line, symbol.column = line, column
        return symbol


class SList(list):
    """A parenthesised list, with the position of its opening parenthesis."""

    def __init__(self, items=(), line: int = 0, column: int = 0):
        super().__init__(items)
        self.line, self.column = line, column


def parse(text: str, source: str) -> SList:
    """Parse one top-level s-expression.

    Raises:
        PddlError: unbalanced parentheses or text after the expression, with
            the file, line and column. A list left open is reported where it
            opens: the first list that a later line, indented as far or less,
            opened a form beside (where its author meant it to end), else the
            innermost one still open.
    """
    line_starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def where(offset: int) -> tuple[int, int]:
        line = bisect_right(line_starts, offset)
        return line, offset - line_starts[line - 1] + 1

    stack: list[SList] = []
    indents: list[int] = []  # of each open list, the column its line starts at
    suspect: SList | None = None  # the first list a line indented like it opened beside
    top: SList | None = None
    pos, line_indent, last_line = 0, 0, 0
    for match in _TOKEN.finditer(text):
        if match.start() != pos:
            break
        pos = match.end()
        comment, opening, closing, atom = match.groups()
        if comment is not None:
            continue
        start = match.start(2) if opening else match.start(3) if closing else match.start(4)
        line, column = where(start)
        first_on_line = line != last_line
        if first_on_line:
            line_indent, last_line = column, line
        if top is not None and not stack:
            raise PddlError(source, line, column, "end of file", text[start : start + 20])
        if opening:
            if len(stack) >= MAX_DEPTH:
                raise PddlError(
                    source, line, column, f"lists nested at most {MAX_DEPTH} deep", "'('"
                )
            if first_on_line and suspect is None:
                for open_list, indent in zip(stack[:0:-1], indents[:0:-1], strict=True):
                    if open_list.line < line and indent >= column:
                        suspect = open_list
                        break
            stack.append(SList(line=line, column=column))
            indents.append(line_indent)
        elif closing:
            if not stack:
                raise PddlError(source, line, column, "an expression", "')'")
            done = stack.pop()
            indents.pop()
            if stack:
                stack[-1].append(done)
            else:
                top = done
        else:
            if not stack:
                raise PddlError(source, line, column, "'('", repr(atom))
            stack[-1].append(Symbol(atom.lower(), line, column))
    if stack:
        unclosed = suspect or stack[-1]
        raise PddlError(
            source,
            unclosed.line,
            unclosed.column,
            "')' to close this list",
            "end of file",
        )
    if top is None:
        line, column = where(len(text))
        raise PddlError(source, line, column, "'('", "end of file")
    return top
