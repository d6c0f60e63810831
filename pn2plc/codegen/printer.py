"""Statement tree -> ST text, one method per node type (a target overrides where its
dialect differs), into :class:`Lines`; the lines of tagged nodes go to ``record``.

A method writes its node's lines; what it returns is not used."""

from __future__ import annotations

from pn2plc.codegen.names import comment_text
from pn2plc.codegen.statements import Assign, Call, Case, Comment, For, Here, If, Inline, Return


class Lines:
    """ST text with 1-based line numbers, so the mapping can point into the body.

    Lines are joined into chunks as they come rather than kept as millions of
    small strings: a 100k-transition body is 3 million lines, and that many live
    objects cost memory and cache misses that made generation grow faster than
    the net."""

    CHUNK = 4096  # lines per joined chunk

    def __init__(self):
        self._chunks: list[str] = []
        self._pending: list[str] = []
        self._count = 0
        self.depth = 0
        self._indent = ""  # the depth's indentation, made once per change of depth

    def __call__(self, text: str) -> int:
        pending = self._pending
        pending.append(self._indent + text)
        if len(pending) == self.CHUNK:
            self._chunks.append("\n".join(pending))
            self._pending = []
        self._count += 1
        return self._count

    def indent(self) -> None:
        self.depth += 1
        self._indent = "    " * self.depth

    def dedent(self) -> None:
        self.depth -= 1
        self._indent = "    " * self.depth

    @property
    def next_line(self) -> int:
        return self._count + 1

    def text(self) -> str:
        return "\n".join(self._chunks + (["\n".join(self._pending)] if self._pending else []))


class StPrinter:
    """Structured Text as IEC 61131-3 writes it (every target today)."""

    def __init__(self, out: Lines, record=None):
        self.out = out
        self.record = record  # record((kind, key), line) for each tag of a node's element
        self._methods = {Assign: self.assign, If: self.if_, For: self.for_, Call: self.call, Case: self.case,
                         Return: self.return_, Inline: self.inline, Comment: self.comment, Here: self.here}

    def print(self, nodes) -> None:
        """Print ``nodes`` in order; a tagged node's line is the first line it prints, recorded
        before its inner statements (which may carry tags of their own)."""
        methods, out, record = self._methods, self.out, self.record
        for node in nodes:
            element = node.element
            if element is not None:
                line = out._count + 1
                for tag in element:
                    record(tag, line)
            methods[type(node)](node)

    def block(self, nodes) -> None:
        self.out.indent()
        self.print(nodes)
        self.out.dedent()

    # --- one method per node: each writes its text and returns its first line ---------------
    def assign(self, node: Assign) -> int:
        text = f"{node.target} := {node.value};"
        return self.out(f"{text}  (* {comment_text(node.comment)} *)" if node.comment else text)

    def if_(self, node: If) -> int:
        out = self.out
        first = None
        for k, (condition, body) in enumerate(node.branches):
            line = out(f"{'IF' if k == 0 else 'ELSIF'} {condition} THEN")
            first = first or line
            self.block(body)
        if node.orelse is not None:
            out("ELSE")
            self.block(node.orelse)
        out("END_IF;")
        return first

    def for_(self, node: For) -> int:
        line = self.out(f"FOR {node.var} := {node.start} TO {node.stop} DO")
        self.block(node.body)
        self.out("END_FOR;")
        return line

    def call(self, node: Call) -> int:
        return self.out(f"{node.callee}({', '.join(f'{pin} := {value}' for pin, value in node.args)});")

    def case(self, node: Case) -> int:
        line = self.out(f"CASE {node.selector} OF")
        for label, statement in node.cases:
            self.labelled(label, statement)
        self.out("END_CASE;")
        return line

    def labelled(self, label, statement) -> None:
        """``label: statement`` on one line (a one-statement case)."""
        inner = Lines()
        type(self)(inner).print((statement,))
        self.out(f"{label}: {inner.text()}")

    def inline(self, node: Inline) -> int:
        """The statements on one line, each printed as this printer prints it."""
        inner = Lines()
        type(self)(inner).print(node.statements)
        return self.out(" ".join(line.strip() for line in inner.text().split("\n")))

    def return_(self, node: Return) -> int:
        return self.out(f"RETURN;  (* {comment_text(node.comment)} *)" if node.comment else "RETURN;")

    def comment(self, node: Comment) -> int:
        return self.out(f"(* {comment_text(node.text)} *)")

    def here(self, node: Here) -> int:
        return self.out.next_line
