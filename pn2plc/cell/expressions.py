"""Logical expressions of conditions (AssignLogicalExpression) and their normal form.

An expression is built from

- event names (``go_to_pos``): a service request, a service completion or an
  internal event of the block;
- state and phase tests ``Block.state`` (``Watcher.constant_speed``,
  ``Drilling.ready``): true while the block's instance is in that state;
- comparisons of continuous states and data (``Watcher.x1 >= HomePos``): carried
  with the model for the continuous simulation, not decided by the discrete net;

joined with ``and``, ``or`` and parentheses. Names defined in the block's
condition table stand for their definition. ``not`` is refused: an ordinary
net cannot test that a place is empty.

The net needs the disjunctive normal form: every disjunct (a :class:`Conjunct`)
becomes its own transition, its event is what the transition synchronises on
and its tests become read arcs (a self-loop) on the tested places.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass

_TOKEN = re.compile(r"\s*(?:(?P<cmp><=|>=|!=|=|<|>)|(?P<paren>[()])|(?P<num>-?\d+(?:\.\d+)?)"
                    r"|(?P<name>[A-Za-z][A-Za-z0-9_]*(?:\.[A-Za-z][A-Za-z0-9_]*)?)|(?P<bad>\S))")
MAX_DISJUNCTS = 64


class ExpressionError(ValueError):
    def __init__(self, message: str, offset: int):
        super().__init__(message)
        self.offset = offset


@dataclass(frozen=True)
class Conjunct:
    """One disjunct of the normal form."""

    events: tuple[str, ...] = ()
    tests: tuple[tuple[str, str], ...] = ()  # (block, state or phase)
    comparisons: tuple[str, ...] = ()

    def text(self) -> str:
        parts = list(self.events) + [f"{b}.{s}" for b, s in self.tests] + list(self.comparisons)
        return " and ".join(parts) if parts else "true"


# AST: ("or", [..]) | ("and", [..]) | ("name", text, offset) | ("cmp", text, offset)
def parse_expression(text: str):
    tokens = []
    position = 0
    while position < len(text):
        match = _TOKEN.match(text, position)
        if match is None or match.end() == position:
            break
        position = match.end()
        kind = match.lastgroup
        value = match.group(kind)
        start = match.start(kind)
        if kind == "bad":
            raise ExpressionError(f"unexpected character {value!r}", start)
        if kind == "name" and value in ("and", "or", "not"):
            if value == "not":
                raise ExpressionError("'not' is not supported (a net cannot test that a state is left)", start)
            kind = value
        tokens.append((kind, value, start))
    if not tokens:
        raise ExpressionError("empty expression", 0)
    parser = _Parser(tokens, text)
    tree = parser.disjunction()
    if parser.at < len(tokens):
        raise ExpressionError(f"unexpected {tokens[parser.at][1]!r}", tokens[parser.at][2])
    return tree


class _Parser:
    def __init__(self, tokens, text):
        self.tokens = tokens
        self.text = text
        self.at = 0

    def peek(self):
        return self.tokens[self.at] if self.at < len(self.tokens) else (None, None, len(self.text))

    def take(self):
        token = self.peek()
        self.at += 1
        return token

    def disjunction(self):
        parts = [self.conjunction()]
        while self.peek()[0] == "or":
            self.take()
            parts.append(self.conjunction())
        return parts[0] if len(parts) == 1 else ("or", parts)

    def conjunction(self):
        parts = [self.atom()]
        while self.peek()[0] == "and":
            self.take()
            parts.append(self.atom())
        return parts[0] if len(parts) == 1 else ("and", parts)

    def operand(self):
        kind, value, offset = self.take()
        if kind not in ("name", "num"):
            raise ExpressionError("expected a name or a number" if kind else "the expression ends too early",
                                  offset)
        return value, offset

    def atom(self):
        kind, value, offset = self.peek()
        if kind == "paren" and value == "(":
            self.take()
            inner = self.disjunction()
            kind, value, where = self.take()
            if value != ")":
                raise ExpressionError("missing ')'", where)
            return inner
        left, start = self.operand()
        if self.peek()[0] == "cmp":
            _, op, _ = self.take()
            right, _ = self.operand()
            return ("cmp", f"{left} {op} {right}", start)
        if kind == "num":
            raise ExpressionError("a number alone is not a condition", start)
        return ("name", left, start)


def normal_form(tree, classify) -> tuple[Conjunct, ...]:
    """The disjunctive normal form of ``tree``.

    ``classify(name, offset)`` says what a name is: ``("event", name)``,
    ``("test", (block, state))`` or ``("expand", subtree)`` for a name of the
    condition table (expanded in place); it raises ExpressionError otherwise.
    """
    def walk(node, depth):
        if depth > 32:
            raise ExpressionError("conditions refer to each other in a cycle", 0)
        kind = node[0]
        if kind == "cmp":
            return [Conjunct(comparisons=(node[1],))]
        if kind == "name":
            what, value = classify(node[1], node[2])
            if what == "event":
                return [Conjunct(events=(value,))]
            if what == "test":
                return [Conjunct(tests=(value,))]
            # a condition of continuous states or data becoming true is itself an event, named after it
            return [c if c.events or not c.comparisons else Conjunct(events=(node[1],), tests=c.tests,
                                                                      comparisons=c.comparisons)
                    for c in walk(value, depth + 1)]
        if kind == "or":
            out = [c for part in node[1] for c in walk(part, depth)]
        else:  # and: the product of the parts' disjuncts
            out = []
            for combo in itertools.product(*(walk(part, depth) for part in node[1])):
                out.append(Conjunct(events=_union(c.events for c in combo), tests=_union(c.tests for c in combo),
                                    comparisons=_union(c.comparisons for c in combo)))
        if len(out) > MAX_DISJUNCTS:
            raise ExpressionError(f"the condition has more than {MAX_DISJUNCTS} alternatives", 0)
        return out

    seen = []
    for conjunct in walk(tree, 0):
        if conjunct not in seen:
            seen.append(conjunct)
    return tuple(seen)


def _union(groups) -> tuple:
    out = []
    for group in groups:
        for item in group:
            if item not in out:
                out.append(item)
    return tuple(out)
