"""IEC declarations read by ``pn2plc.st``'s parser, converted to the IEC model (:mod:`pn2plc.iec`).

The runtime's syntax tree upper-cases names and keeps neither comments nor
layout; the model keeps what the emitters print again: names as written,
initial values, bodies and comments as text. So the parser decides the
structure and where each piece ends, and the text is then cut from the source
at the positions of its tokens. What the model cannot express (enumerations,
properties, SFC bodies, REF_TO, ...) is a located error, never dropped.
"""

from __future__ import annotations

from pathlib import Path

from pn2plc import iec
from pn2plc.st import ast as A
from pn2plc.st.errors import StError
from pn2plc.st.lexer import Token, tokenize
from pn2plc.st.parser import ACCESS, VAR_SECTIONS, Parser, parse_text
from pn2plc.st.parser import parse_type_spec as _parse_type_spec


class Source:
    """One ST text: its tokens, and the text at and between them."""

    def __init__(self, text: str, file: str | None = None):
        self.text, self.file = text, file
        self.toks = tokenize(text, file=file)
        self.line_starts = [0]
        for i, ch in enumerate(text):
            if ch == "\n":
                self.line_starts.append(i + 1)
        self.index = {(t.line, t.col): i for i, t in enumerate(self.toks)}

    def offset(self, line: int, col: int) -> int:
        return self.line_starts[line - 1] + col - 1

    def start(self, i: int) -> int:
        t = self.toks[i]
        return len(self.text) if t.kind == "EOF" else self.offset(t.line, t.col)

    def end(self, i: int) -> int:
        t: Token = self.toks[i]
        if t.kind not in ("IDENT", "KW", "OP"):
            raise StError("internal: the end of a literal token is not known", file=self.file, line=t.line)
        return self.offset(t.line, t.col) + len(t.value)

    def spelled(self, name: str, pos) -> str:
        """``name`` (upper-cased by the parser) as written at ``pos``."""
        at = self.offset(*pos)
        written = self.text[at:at + len(name)]
        if written.upper() != name:
            raise self.error(f"write the name '{name}' without spaces or comments inside it", pos)
        return written

    def error(self, message: str, pos, pou: str | None = None) -> StError:
        return StError(message, file=self.file, line=pos[0], column=pos[1], pou=pou)

    def comments(self, lo: int, hi: int) -> list[tuple[int, str]]:
        """(offset, inner text) of the comments in text[lo:hi], which holds nothing but
        blanks, comments and pragmas (the lexer has skipped it)."""
        out, i, text = [], lo, self.text
        while i < hi:
            if text.startswith("(*", i) or text.startswith("/*", i):
                opener, closer = text[i:i + 2], ("*)" if text[i] == "(" else "*/")
                depth, j = 1, i + 2
                while depth:
                    if text.startswith(closer, j):
                        depth, j = depth - 1, j + 2
                    elif text.startswith(opener, j):
                        depth, j = depth + 1, j + 2
                    else:
                        j += 1
                out.append((i, text[i + 2:j - 2].strip()))
                i = j
            elif text.startswith("//", i):
                j = text.find("\n", i)
                j = hi if j < 0 or j > hi else j
                out.append((i, text[i + 2:j].strip()))
                i = j
            elif text[i] == "{":
                i = text.index("}", i) + 1
            else:
                i += 1
        return out

    def between(self, lo: int, hi: int) -> str:
        """The text between two offsets as whole lines: a blank rest of the line at ``lo`` and
        a blank start of the line at ``hi`` are not part of it (a body between declarations)."""
        eol = self.text.find("\n", lo, hi)
        if eol >= 0 and not self.text[lo:eol].strip(" \t\r"):
            lo = eol + 1
        bol = self.text.rfind("\n", lo, hi) + 1
        if bol > lo and not self.text[bol:hi].strip(" \t\r"):
            hi = bol
        return self.text[lo:hi].strip("\n")


# ------------------------------------------------------------------------------ types
def _bound(expr, src: Source) -> int:
    if isinstance(expr, A.Lit) and expr.kind == "int":
        return expr.value
    if isinstance(expr, A.Unary) and expr.op == "-" and isinstance(expr.operand, A.Lit) \
            and expr.operand.kind == "int":
        return -expr.operand.value
    raise src.error("array bounds must be integer literals", expr.pos)


def model_type(spec, src: Source) -> iec.Type:
    """A type of the syntax tree -> the model's type (elementary, named, POINTER TO, ARRAY[a..b] OF)."""
    if isinstance(spec, A.TypeRef):
        if spec.length is not None or spec.subrange is not None:
            raise src.error(f"type {spec.name} with a length or subrange is not supported", spec.pos)
        return iec.Elementary(spec.name) if spec.name in iec.ELEMENTARY else iec.Derived(src.spelled(spec.name, spec.pos))
    if isinstance(spec, A.PointerSpec) and not spec.reference:
        return iec.Pointer(model_type(spec.base, src))
    if isinstance(spec, A.ArraySpec):
        if any(d is None for d in spec.dims):
            raise src.error("ARRAY[*] is not supported", spec.pos)
        return iec.Array(tuple((_bound(lo, src), _bound(hi, src)) for lo, hi in spec.dims),
                         model_type(spec.elem, src))
    what = {A.PointerSpec: "REF_TO", A.ReferenceSpec: "REFERENCE TO", A.EnumSpec: "an enumeration",
            A.StructSpec: "an anonymous STRUCT"}.get(type(spec), type(spec).__name__)
    raise src.error(f"{what} is not supported (supported: elementary types, FB/type names, POINTER TO, "
                    "ARRAY[a..b] OF)", spec.pos)


def type_from_text(text: str) -> iec.Type:
    """IEC type text (``POINTER TO PN_ARC``, ``ARRAY[1..3] OF INT``) -> model type; a
    :class:`StError` located in ``text`` when it is not a type the model holds."""
    return model_type(_parse_type_spec(text), Source(text))


# ------------------------------------------------------------------------------ declarations
class _Reader:
    """Walks one file's units with the parser as cursor: each ``parse_*`` call says where a
    piece ends; the model takes the piece's text from the source."""

    def __init__(self, src: Source):
        self.src = src
        self.cursor = Parser(src.toks, file=src.file)

    @property
    def tok(self) -> Token:
        return self.cursor.tok

    def error(self, message: str, i: int | None = None) -> StError:
        t = self.src.toks[self.cursor.i if i is None else i]
        return self.src.error(message, (t.line, t.col), self.cursor.pou)

    def unit_comment(self, first: int) -> str | None:
        """The comments between the previous unit and token ``first``, joined."""
        lo = self.src.end(first - 1) if first else 0
        texts = [text for _, text in self.src.comments(lo, self.src.start(first))]
        return "\n".join(texts) if texts else None

    def trailing_comment(self, semicolon: int) -> str | None:
        """The comment that starts on the line of a declaration's ``;``."""
        lo = self.src.end(semicolon)
        found = self.src.comments(lo, self.src.start(semicolon + 1))
        if found and "\n" not in self.src.text[lo:found[0][0]]:
            return found[0][1]
        return None

    def variable(self, decl: A.VarDecl) -> iec.Variable:
        i = self.src.index[decl.pos]
        depth, assign = 0, None
        while True:
            t = self.src.toks[i]
            if t.kind == "OP":
                if t.value in ("(", "["):
                    depth += 1
                elif t.value in (")", "]"):
                    depth -= 1
                elif depth == 0 and t.value == ":=" and assign is None:
                    assign = i
                elif depth == 0 and t.value == ";":
                    break
            i += 1
        if decl.init is not None and assign is None:
            raise self.src.error(f"write the initial values of {decl.name} as ':= (...)'", decl.pos)
        initial = self.src.text[self.src.end(assign):self.src.start(i)].strip() if assign is not None else None
        return iec.Variable(self.src.spelled(decl.name, decl.pos), model_type(decl.type, self.src), initial,
                            self.trailing_comment(i))

    def var_lists(self) -> tuple[iec.VarList, ...]:
        lists = []
        while self.cursor.at_kw(*VAR_SECTIONS):
            kind = self.tok.value
            if kind not in iec.VAR_KINDS:
                raise self.error(f"{kind} is not supported here")
            qualifiers, j = set(), self.cursor.i + 1
            while self.src.toks[j].kind == "KW" and self.src.toks[j].value in ("CONSTANT", "RETAIN", "PERSISTENT",
                                                                                 "NON_RETAIN"):
                qualifiers.add(self.src.toks[j].value)
                j += 1
            if qualifiers & {"RETAIN", "PERSISTENT"}:
                raise self.error("RETAIN and PERSISTENT variables are not supported here")
            decls = self.cursor.parse_var_block()
            constant = "CONSTANT" in qualifiers
            lists.append(iec.VarList(kind, tuple(self.variable(d) for d in decls), constant))
        return tuple(lists)

    def body(self, end: str) -> iec.StBody:
        before = self.cursor.i - 1
        stmts, chart = self.cursor.parse_body_until(end)
        if chart is not None:
            raise self.error("an SFC body is not supported here", before + 1)
        return iec.StBody(self.src.between(self.src.end(before), self.src.start(self.cursor.i)))

    def qualified(self) -> str:
        t = self.tok
        return self.src.spelled(self.cursor.qualified_name(), (t.line, t.col))

    def modifiers(self) -> str | None:
        access = None
        while self.cursor.at_kw("ABSTRACT", "FINAL", *ACCESS):
            if self.tok.value in ("ABSTRACT", "FINAL"):
                raise self.error(f"{self.tok.value} is not supported here")
            access = self.tok.value
            self.cursor.i += 1
        return None if access in (None, "PUBLIC") else access

    def method(self) -> iec.Method:
        self.cursor.expect("METHOD")
        access = self.modifiers()
        t = self.tok
        name = self.src.spelled(self.cursor.ident("a method name"), (t.line, t.col))
        ret = model_type(self.cursor.parse_type_spec(), self.src) if self.cursor.accept(":") else None
        self.cursor.accept(";")
        lists = self.var_lists()
        body = self.body("END_METHOD")
        self.cursor.expect("END_METHOD")
        self.cursor.accept(";")
        return iec.Method(name, lists, body, ret, access)

    def function_block(self, comment: str | None) -> iec.Pou:
        self.cursor.expect("FUNCTION_BLOCK")
        self.modifiers()
        t = self.tok
        name = self.src.spelled(self.cursor.ident("a POU name"), (t.line, t.col))
        self.cursor.pou = name.upper()
        extends, implements = None, []
        while True:
            if self.cursor.accept("EXTENDS"):
                extends = self.qualified()
            elif self.cursor.accept("IMPLEMENTS"):
                implements.append(self.qualified())
                while self.cursor.accept(","):
                    implements.append(self.qualified())
            else:
                break
        lists = self.var_lists()
        # CODESYS writes the methods after the body, IEC 61131-3 ed. 3 before it: either is read
        body, methods = self.body("END_FUNCTION_BLOCK"), []
        while self.cursor.at_kw("METHOD"):
            methods.append(self.method())
        after = self.body("END_FUNCTION_BLOCK")
        if after.text:
            if body.text:
                raise self.error("the body is split around the methods: write it in one place")
            body = after
        if not self.cursor.at_kw("END_FUNCTION_BLOCK"):
            raise self.error(f"{self.cursor.describe()} is not supported here (a function block holds "
                             "variables, a body and methods)")
        self.cursor.expect("END_FUNCTION_BLOCK")
        self.cursor.accept(";")
        return iec.Pou(name, "functionBlock", lists, body, extends=extends, implements=tuple(implements),
                       methods=tuple(methods), comment=comment)

    def type_block(self, comment: str | None) -> list:
        first = self.cursor.i
        out = []
        for decl in self.cursor.parse_type_block():
            name = self.src.spelled(decl.name, decl.pos)
            if len(out) or self.src.index[decl.pos] != first + 1:
                comment = self.unit_comment(self.src.index[decl.pos])
            spec = decl.spec
            if isinstance(spec, A.StructSpec) and not spec.union and spec.base is None:
                out.append(iec.StructType(name, tuple(self.variable(f) for f in spec.fields), comment))
            elif isinstance(spec, (A.StructSpec, A.EnumSpec)) or decl.init is not None:
                raise self.src.error(f"type {decl.name}: only STRUCT types without EXTENDS and aliases "
                                     "without an initial value are supported here", decl.pos, decl.name)
            else:
                out.append(iec.AliasType(name, model_type(spec, self.src), comment))
        return out

    def units(self) -> list:
        out = []
        while self.tok.kind != "EOF":
            comment = self.unit_comment(self.cursor.i)
            if self.cursor.at_kw("TYPE"):
                out += self.type_block(comment)
            elif self.cursor.at_kw("FUNCTION_BLOCK"):
                out.append(self.function_block(comment))
            else:
                raise self.error(f"expected TYPE or FUNCTION_BLOCK, found {self.cursor.describe()}")
        return out


def read_declarations(text: str, file: str | None = None) -> list:
    """The data types (struct, alias) and function blocks declared in an ST text, in the
    model, in file order. The whole text must first be valid ST for the runtime's parser."""
    parse_text(text, file=file)
    return _Reader(Source(text, file)).units()


def read_declarations_file(path: Path) -> list:
    return read_declarations(path.read_text(encoding="utf-8"), str(path))
