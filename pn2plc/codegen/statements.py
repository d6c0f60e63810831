"""A small IEC 61131-3 statement tree: what the styles and the scan writer build,
and what a target's printer (:mod:`pn2plc.codegen.printer`) turns into text.

Expressions stay ST text; statements are nodes. A node may carry ``element``:
the net elements it implements, as ``(kind, key)`` tags (``("evaluate", t)``,
``("place", p)`` ...), so the printer can report the line each one lands on
(mapping.json's line numbers). A block's body may be any iterable, a generator
too: the printer consumes it as it prints, so a 100k-transition scan is never
held as a tree all at once."""

from __future__ import annotations


class Node:
    __slots__ = ("element",)


class Assign(Node):
    """``target := value;`` with an optional trailing comment (comment-safe text)."""

    __slots__ = ("target", "value", "comment")

    def __init__(self, target: str, value: str, comment: str | None = None, element=None):
        self.target, self.value, self.comment, self.element = target, value, comment, element


class If(Node):
    """``IF c1 THEN ... ELSIF c2 THEN ... ELSE ... END_IF;``: ``branches`` [(condition, body)]."""

    __slots__ = ("branches", "orelse")

    def __init__(self, branches, orelse=None, element=None):
        self.branches, self.orelse, self.element = branches, orelse, element


def if_(condition: str, body, orelse=None, element=None) -> If:
    return If(((condition, body),), orelse, element)


class For(Node):
    """``FOR var := start TO stop DO ... END_FOR;``"""

    __slots__ = ("var", "start", "stop", "body")

    def __init__(self, var: str, start, stop, body, element=None):
        self.var, self.start, self.stop, self.body, self.element = var, start, stop, body, element


class Call(Node):
    """``callee(pin := value, ...);``: an FB instance or a method (``PN_TRANSITIONS[3].fire``)."""

    __slots__ = ("callee", "args")

    def __init__(self, callee: str, args=(), element=None):
        self.callee, self.args, self.element = callee, args, element


class Case(Node):
    """``CASE selector OF label: statement ... END_CASE;``: ``cases`` [(label, statement)]."""

    __slots__ = ("selector", "cases")

    def __init__(self, selector: str, cases, element=None):
        self.selector, self.cases, self.element = selector, cases, element


class Return(Node):
    __slots__ = ("comment",)

    def __init__(self, comment: str | None = None, element=None):
        self.comment, self.element = comment, element


class Inline(Node):
    """Several short statements on one line (``a := TRUE; b := TRUE;``): bookkeeping that would
    otherwise take a line each. The statements carry no tags of their own."""

    __slots__ = ("statements",)

    def __init__(self, statements, element=None):
        self.statements, self.element = statements, element


class Comment(Node):
    """``(* text *)``; the printer makes the text comment-safe."""

    __slots__ = ("text",)

    def __init__(self, text: str, element=None):
        self.text, self.element = text, element


class Here(Node):
    """Prints nothing: its elements are at the line the next statement takes."""

    __slots__ = ()

    def __init__(self, element):
        self.element = element


__all__ = ["Node", "Assign", "If", "if_", "For", "Call", "Case", "Return", "Inline", "Comment", "Here"]
