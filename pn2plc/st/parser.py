"""Recursive-descent parser for Structured Text: declarations, statements, expressions, textual SFC.

``parse_text`` reads a whole ``.st`` file into a :class:`~pn2plc.st.ast.Project`;
``parse_statements`` / ``parse_expression`` / ``parse_var_blocks`` / ``parse_type_spec`` are
used by the PLCopen loader for bodies and declarations found in XML.
"""

from __future__ import annotations

import re

from pn2plc.st import ast as A
from pn2plc.st.errors import StError
from pn2plc.st.lexer import Token, tokenize

VAR_SECTIONS = ("VAR", "VAR_INPUT", "VAR_OUTPUT", "VAR_IN_OUT", "VAR_TEMP", "VAR_INST", "VAR_STAT",
                "VAR_GLOBAL", "VAR_EXTERNAL", "VAR_CONFIG")
ACCESS = ("PUBLIC", "PRIVATE", "PROTECTED", "INTERNAL")
# Words that end a statement list.
_STMT_END = frozenset({"END_IF", "ELSIF", "ELSE", "END_CASE", "END_FOR", "END_WHILE", "UNTIL", "END_REPEAT",
                       "END_PROGRAM", "END_FUNCTION", "END_FUNCTION_BLOCK", "END_METHOD", "END_GET", "END_SET",
                       "END_ACTION", "METHOD", "PROPERTY", "ACTION", "END_PROPERTY", "STEP", "INITIAL_STEP",
                       "TRANSITION", "END_TRANSITION", "END_STEP"})


class Parser:
    statement_ends = _STMT_END  # a dialect's parser adds its own block ends

    def __init__(self, tokens: list[Token], *, file=None, pou=None):
        self.toks = tokens
        self.attributes = getattr(tokens, "attributes", {})   # token index -> attribute pragmas before it
        self.i = 0
        self.file = file
        self.pou = pou

    # ------------------------------------------------------------------ helpers
    @property
    def tok(self) -> Token:
        return self.toks[self.i]

    def peek(self, k=1) -> Token:
        return self.toks[min(self.i + k, len(self.toks) - 1)]

    def error(self, msg, tok=None):
        tok = tok or self.tok
        return StError(msg, file=self.file, line=tok.line, column=tok.col, pou=self.pou)

    def at(self, *values) -> bool:
        t = self.tok
        return t.kind in ("KW", "OP") and t.value in values

    def at_kw(self, *values) -> bool:
        t = self.tok
        return t.kind == "KW" and t.value in values

    def accept(self, *values):
        if self.at(*values):
            t = self.tok
            self.i += 1
            return t
        return None

    def expect(self, value, what=None):
        if self.at(value):
            t = self.tok
            self.i += 1
            return t
        raise self.error(f"expected {what or repr(value)}, found {self.describe()}")

    def describe(self, tok=None):
        t = tok or self.tok
        if t.kind == "EOF":
            return "end of text"
        if t.kind == "LIT":
            return repr(t.value.text)
        return f"'{t.value}'"

    def ident(self, what="a name") -> str:
        t = self.tok
        # Many CODESYS keywords double as identifiers (GET, SET, STEP, ON, FROM, TASK...)
        if t.kind == "IDENT" or (t.kind == "KW" and t.value in _SOFT_KEYWORDS):
            self.i += 1
            return t.value
        raise self.error(f"expected {what}, found {self.describe()}")

    def qualified_name(self) -> str:
        name = self.ident("a type name")
        while self.at(".") and (self.peek().kind == "IDENT"):
            self.i += 1
            name += "." + self.ident()
        return name

    def pos(self, tok=None):
        t = tok or self.tok
        return (t.line, t.col)

    # ------------------------------------------------------------------ file level
    def parse_file(self) -> A.Project:
        project = A.Project()
        while self.tok.kind != "EOF":
            t = self.tok
            if self.at_kw("PROGRAM", "FUNCTION_BLOCK", "FUNCTION"):
                pou = self.parse_pou()
                self._add(project.pous, pou, project)
            elif self.at_kw("INTERFACE"):
                itf = self.parse_interface()
                self._add(project.interfaces, itf, project)
            elif self.at_kw("TYPE"):
                for td in self.parse_type_block():
                    self._add(project.types, td, project)
            elif self.at_kw("VAR_GLOBAL"):
                decls = self.parse_var_block()
                project.globals.append(A.GlobalVars(None, decls, self.pos(t), self.file))
            elif self.at_kw("CONFIGURATION"):
                self.parse_configuration(project)
            elif self.at_kw("ACTION"):
                raise self.error("ACTION outside a PROGRAM or FUNCTION_BLOCK")
            else:
                raise self.error(f"expected PROGRAM, FUNCTION_BLOCK, FUNCTION, INTERFACE, TYPE or VAR_GLOBAL,"
                                 f" found {self.describe()}")
        return project

    def _add(self, table, item, project):
        key = item.name
        if key in project.pous or key in project.interfaces or key in project.types:
            raise StError(f"duplicate declaration of '{key}'", file=self.file, line=item.pos[0],
                          column=item.pos[1], pou=key)
        item.file = self.file
        table[key] = item

    def parse_configuration(self, project):
        """CONFIGURATION c RESOURCE r ON cpu TASK t(INTERVAL := T#10ms, PRIORITY := 1);
        PROGRAM inst WITH t : PROG; END_RESOURCE END_CONFIGURATION."""
        self.expect("CONFIGURATION")
        self.ident()
        tasks = {}
        while not self.at_kw("END_CONFIGURATION"):
            if self.tok.kind == "EOF":
                raise self.error("missing END_CONFIGURATION")
            if self.accept("RESOURCE"):
                self.ident()
                if self.accept("ON"):
                    self.ident()
            elif self.at_kw("VAR_GLOBAL"):
                project.globals.append(A.GlobalVars(None, self.parse_var_block(), self.pos(), self.file))
            elif self.accept("TASK"):
                name = self.ident()
                interval, prio = None, 0
                if self.accept("("):
                    while not self.accept(")"):
                        key = self.ident()
                        self.expect(":=")
                        value = self.parse_expression()
                        if key == "INTERVAL" and isinstance(value, A.Lit):
                            interval = value.value
                        elif key == "PRIORITY" and isinstance(value, A.Lit):
                            prio = value.value
                        self.accept(",")
                self.accept(";")
                tasks[name] = A.Task(name, [], interval, prio)
                project.tasks.append(tasks[name])
            elif self.accept("PROGRAM"):
                inst = self.ident()
                task = None
                if self.accept("WITH"):
                    task = self.ident()
                self.expect(":")
                ptype = self.qualified_name()
                if self.accept("("):
                    depth = 1
                    while depth:
                        if self.accept("("):
                            depth += 1
                        elif self.accept(")"):
                            depth -= 1
                        else:
                            self.i += 1
                self.accept(";")
                if task in tasks:
                    tasks[task].programs.append((inst, ptype))
                else:
                    t = A.Task(task or inst, [(inst, ptype)])
                    project.tasks.append(t)
            elif self.accept("END_RESOURCE") or self.accept(";"):
                pass
            else:
                raise self.error(f"unexpected {self.describe()} in CONFIGURATION")
        self.expect("END_CONFIGURATION")

    # ------------------------------------------------------------------ POUs
    def parse_pou(self) -> A.Pou:
        start = self.tok
        kind = self.tok.value
        self.i += 1
        abstract = final = False
        while self.at_kw("ABSTRACT", "FINAL", *ACCESS):
            w = self.tok.value
            abstract |= w == "ABSTRACT"
            final |= w == "FINAL"
            self.i += 1
        name = self.ident("a POU name")
        self.pou = name
        ret = None
        extends, implements = None, []
        if kind == "FUNCTION" and self.accept(":"):
            ret = self.parse_type_spec()
        while True:
            if self.accept("EXTENDS"):
                extends = self.qualified_name()
            elif self.accept("IMPLEMENTS"):
                implements.append(self.qualified_name())
                while self.accept(","):
                    implements.append(self.qualified_name())
            else:
                break
        if kind == "FUNCTION" and ret is None and self.accept(":"):
            ret = self.parse_type_spec()
        pou_vars = self.parse_var_blocks()
        end = "END_" + kind
        # IEC 61131-3 ed. 3 declares methods and properties before the body; CODESYS'
        # textual exports put them after it: both are read
        methods, properties = [], []
        while self.at_kw("METHOD", "PROPERTY"):
            if self.at_kw("METHOD"):
                methods.append(self.parse_method())
            else:
                properties.append(self.parse_property())
        stmts, chart = self.parse_body_until(end)
        pou = A.Pou(kind, name, pou_vars, A.Body("SFC" if chart else "ST", stmts, chart),
                    return_type=ret, extends=extends, implements=implements,
                    pos=self.pos(start), file=self.file, abstract=abstract, final=final)
        pou.methods.extend(methods)
        pou.properties.extend(properties)
        while not self.at_kw(end):
            if self.at_kw("METHOD"):
                pou.methods.append(self.parse_method())
            elif self.at_kw("PROPERTY"):
                pou.properties.append(self.parse_property())
            elif self.at_kw("ACTION"):
                pou.actions.append(self.parse_action())
            else:
                raise self.error(f"expected {end}, found {self.describe()}")
        self.expect(end)
        self.accept(";")
        if chart:
            for act in pou.actions:
                chart.actions.setdefault(act.name, act.body)
        return pou

    def parse_body_until(self, end):
        """Statements, or a textual SFC chart (STEP / TRANSITION / ACTION elements)."""
        if self.at_kw("INITIAL_STEP", "STEP"):
            return [], self.parse_sfc(end)
        stmts = self.parse_statements()
        if self.at_kw("INITIAL_STEP", "STEP") and not stmts:
            return [], self.parse_sfc(end)
        return stmts, None

    def parse_method(self, interface=False) -> A.Method:
        start = self.expect("METHOD")
        access, abstract, final = "PUBLIC", False, False
        while self.at_kw("ABSTRACT", "FINAL", *ACCESS):
            w = self.tok.value
            if w in ACCESS:
                access = w
            abstract |= w == "ABSTRACT"
            final |= w == "FINAL"
            self.i += 1
        name = self.ident("a method name")
        ret = None
        if self.accept(":"):
            ret = self.parse_type_spec()
        self.accept(";")  # TwinCAT writes METHOD M : BOOL;
        mvars = self.parse_var_blocks()
        body = None
        if not interface:
            stmts = self.parse_statements()
            body = A.Body("ST", stmts)
        self.expect("END_METHOD")
        self.accept(";")
        return A.Method(name, ret, mvars, body, self.pos(start), access, abstract or interface, final)

    def parse_property(self, interface=False) -> A.Property:
        start = self.expect("PROPERTY")
        access = "PUBLIC"
        while self.at_kw("ABSTRACT", "FINAL", *ACCESS):
            if self.tok.value in ACCESS:
                access = self.tok.value
            self.i += 1
        name = self.ident("a property name")
        self.expect(":")
        ptype = self.parse_type_spec()
        getter = setter = None
        self.parse_var_blocks()
        while self.at_kw("GET", "SET") or (self.tok.kind == "IDENT" and self.tok.value in ("GET", "SET")):
            which = self.tok.value
            t = self.tok
            self.i += 1
            gvars = self.parse_var_blocks()
            stmts = [] if interface else self.parse_statements()
            self.expect("END_" + which)
            self.accept(";")
            m = A.Method(name, ptype, gvars, None if interface else A.Body("ST", stmts), self.pos(t), access)
            if which == "GET":
                getter = m
            else:
                setter = m
        self.expect("END_PROPERTY")
        self.accept(";")
        return A.Property(name, ptype, getter, setter, self.pos(start), access)

    def parse_action(self) -> A.Action:
        start = self.expect("ACTION")
        name = self.ident("an action name")
        self.accept(":")
        stmts = self.parse_statements()
        self.expect("END_ACTION")
        self.accept(";")
        return A.Action(name, A.Body("ST", stmts), self.pos(start))

    def parse_interface(self) -> A.Interface:
        start = self.expect("INTERFACE")
        name = self.ident("an interface name")
        self.pou = name
        extends = []
        if self.accept("EXTENDS"):
            extends.append(self.qualified_name())
            while self.accept(","):
                extends.append(self.qualified_name())
        methods, props = [], []
        while not self.at_kw("END_INTERFACE"):
            if self.at_kw("METHOD"):
                methods.append(self.parse_method(interface=True))
            elif self.at_kw("PROPERTY"):
                props.append(self.parse_property(interface=True))
            else:
                raise self.error(f"expected METHOD, PROPERTY or END_INTERFACE, found {self.describe()}")
        self.expect("END_INTERFACE")
        self.accept(";")
        return A.Interface(name, extends, methods, props, self.pos(start), self.file)

    # ------------------------------------------------------------------ types
    def parse_type_block(self) -> list:
        self.expect("TYPE")
        out = []
        while not self.at_kw("END_TYPE"):
            start = self.tok
            name = self.ident("a type name")
            self.pou = name
            extends = None
            if self.accept("EXTENDS"):
                extends = self.qualified_name()
            self.expect(":")
            init = None
            if self.accept("STRUCT") or (self.at_kw("UNION") and self.accept("UNION")):
                union = self.toks[self.i - 1].value == "UNION"
                fields = []
                endkw = "END_UNION" if union else "END_STRUCT"
                while not self.at_kw(endkw):
                    fields += self.parse_decl_line("VAR")
                self.expect(endkw)
                spec = A.StructSpec(fields, extends, self.pos(start), union)
            elif self.at("("):
                spec = self.parse_enum_spec()
                if self.accept(":="):
                    init = self.parse_expression()
            else:
                spec = self.parse_type_spec()
                if self.accept(":="):
                    init = self.parse_initializer()
            self.accept(";")
            out.append(A.TypeDecl(name, spec, init, self.pos(start), self.file))
        self.expect("END_TYPE")
        self.accept(";")
        return out

    def parse_enum_spec(self) -> A.EnumSpec:
        start = self.expect("(")
        values = []
        while True:
            name = self.ident("an enumeration value")
            val = None
            if self.accept(":="):
                val = self.parse_expression()
            values.append((name, val))
            if not self.accept(","):
                break
        self.expect(")")
        base = None
        if self.tok.kind == "IDENT":
            base = A.TypeRef(self.ident(), self.pos())
        return A.EnumSpec(values, base, self.pos(start))

    def parse_type_spec(self):
        start = self.tok
        if self.accept("ARRAY"):
            self.expect("[")
            dims = []
            while True:
                if self.accept("*"):
                    dims.append(None)
                else:
                    lo = self.parse_expression()
                    self.expect("..")
                    hi = self.parse_expression()
                    dims.append((lo, hi))
                if not self.accept(","):
                    break
            self.expect("]")
            self.expect("OF")
            return A.ArraySpec(dims, self.parse_type_spec(), self.pos(start))
        if self.accept("POINTER"):
            self.expect("TO")
            return A.PointerSpec(self.parse_type_spec(), self.pos(start))
        if self.accept("REF_TO"):
            return A.PointerSpec(self.parse_type_spec(), self.pos(start), reference=True)
        if self.accept("REFERENCE"):
            self.expect("TO")
            return A.ReferenceSpec(self.parse_type_spec(), self.pos(start))
        if self.at("("):
            return self.parse_enum_spec()
        if self.at_kw("STRUCT", "UNION"):           # an anonymous structure: x : STRUCT ... END_STRUCT
            union = self.tok.value == "UNION"
            self.i += 1
            endkw = "END_UNION" if union else "END_STRUCT"
            fields = []
            while not self.at_kw(endkw):
                if self.tok.kind == "EOF":
                    raise self.error(f"missing {endkw}")
                fields += self.parse_decl_line("VAR")
            self.expect(endkw)
            return A.StructSpec(fields, None, self.pos(start), union)
        name = self.qualified_name()
        ref = A.TypeRef(name, self.pos(start))
        if name in ("STRING", "WSTRING") and (self.at("(") or self.at("[")):
            close = ")" if self.tok.value == "(" else "]"
            self.i += 1
            ref.length = self.parse_expression()
            self.expect(close)
        elif self.at("(") and name in _INT_NAMES:
            self.i += 1
            lo = self.parse_expression()
            self.expect("..")
            hi = self.parse_expression()
            self.expect(")")
            ref.subrange = (lo, hi)
        return ref

    # ------------------------------------------------------------------ variables
    def parse_var_blocks(self) -> list:
        out = []
        while self.at_kw(*VAR_SECTIONS):
            out += self.parse_var_block()
        return out

    def parse_var_block(self) -> list:
        section = self.tok.value
        self.i += 1
        qualifiers = set()
        while self.at_kw("CONSTANT", "RETAIN", "PERSISTENT", "NON_RETAIN"):
            kept = self.tok.value in ("RETAIN", "PERSISTENT")
            if (kept and "NON_RETAIN" in qualifiers) or (self.tok.value == "NON_RETAIN"
                                                         and qualifiers & {"RETAIN", "PERSISTENT"}):
                raise self.error(f"{section} is declared both retained and NON_RETAIN")
            qualifiers.add(self.tok.value)
            self.i += 1
        constant = "CONSTANT" in qualifiers
        persistent = "PERSISTENT" in qualifiers
        retain = persistent or "RETAIN" in qualifiers      # PERSISTENT alone is RETAIN PERSISTENT (CODESYS)
        out = []
        while not self.at_kw("END_VAR"):
            if self.tok.kind == "EOF":
                raise self.error("missing END_VAR")
            out += self.parse_decl_line(section, constant, retain, persistent)
        self.expect("END_VAR")
        self.accept(";")
        return out

    def parse_decl_line(self, section, constant=False, retain=False, persistent=False) -> list:
        # TwinCAT's pragmas above a declaration: TcRetain is RETAIN, TcPersistent PERSISTENT, and
        # TcInitOnReset a PERSISTENT variable that a cold reset re-initialises all the same
        attributes = self.attributes.get(self.i, ())
        if "tcpersistent" in attributes:
            retain = persistent = True
        retain = retain or "tcretain" in attributes
        persistent = persistent and "tcinitonreset" not in attributes
        names = []
        while True:
            t = self.tok
            names.append((self.ident("a variable name"), self.pos(t)))
            if not self.accept(","):
                break
        if self.accept("AT"):
            # a located variable (%IX0.0): the address is irrelevant to the simulation
            if self.tok.kind != "ADDR":
                raise self.error(f"expected a direct address such as %IX0.0 after AT, found {self.describe()}")
            self.i += 1
        self.expect(":", "':' and a type")
        tspec = self.parse_type_spec()
        init = None
        if self.at("(") and isinstance(tspec, A.TypeRef):
            if not self._looks_like_struct_init():
                raise self.error("FB_init arguments (an instance declared as fb : FB(value)) are not "
                                 "supported here: set the instance's inputs by name, fb : FB(a := value)")
            init = self.parse_struct_init()       # fb : FB(a := 1)
        if self.accept(":="):
            init = self.parse_initializer()
        self.expect(";")
        return [A.VarDecl(n, tspec, init, p, section, constant, retain, persistent) for n, p in names]

    def parse_initializer(self):
        if self.at("["):
            return self.parse_array_init()
        if self.at("(") and self._looks_like_struct_init():
            return self.parse_struct_init()
        return self.parse_expression()

    def _looks_like_struct_init(self):
        nxt, after = self.peek(1), self.peek(2)
        return nxt.kind == "IDENT" and after.kind == "OP" and after.value == ":=" or \
            (nxt.kind == "OP" and nxt.value == ")")

    def parse_array_init(self) -> A.ArrayInit:
        start = self.expect("[")
        items = []
        if self.accept("]"):
            return A.ArrayInit(items, self.pos(start))
        while True:
            # n(value) repetition, n() for default
            if self.tok.kind == "LIT" and self.tok.value.kind == "int" and self.peek().kind == "OP" \
                    and self.peek().value == "(":
                count = A.Lit(self.tok.value.value, None, "int", self.pos())
                self.i += 2
                value = None if self.at(")") else self.parse_initializer()
                self.expect(")")
                items.append((count, value))
            else:
                items.append((None, self.parse_initializer()))
            if not self.accept(","):
                break
        self.expect("]")
        return A.ArrayInit(items, self.pos(start))

    def parse_struct_init(self) -> A.StructInit:
        start = self.expect("(")
        fields = []
        while not self.at(")"):
            name = self.ident("a member name")
            self.expect(":=")
            fields.append((name, self.parse_initializer()))
            if not self.accept(","):
                break
        self.expect(")")
        return A.StructInit(fields, self.pos(start))

    # ------------------------------------------------------------------ statements
    def parse_statements(self) -> list:
        out = []
        while True:
            t = self.tok
            if t.kind == "EOF" or (t.kind == "KW" and t.value in self.statement_ends) or self.at_kw(*VAR_SECTIONS):
                return out
            if t.kind == "IDENT" and t.value in ("GET", "SET", "END_GET", "END_SET") and \
                    not (self.peek().kind == "OP" and self.peek().value in (":=", "(", ".", "[", "^", "S=", "R=")):
                return out
            stmt = self.parse_statement()
            if stmt is not None:
                out.append(stmt)

    def parse_statement(self):
        t = self.tok
        p = self.pos(t)
        if t.kind == "OP" and t.value == ";":
            self.i += 1
            return None
        if t.kind == "KW":
            kw = t.value
            if kw == "IF":
                return self.parse_if()
            if kw == "CASE":
                return self.parse_case()
            if kw == "FOR":
                return self.parse_for()
            if kw == "WHILE":
                self.i += 1
                cond = self.parse_expression()
                self.expect("DO")
                body = self.parse_statements()
                self.expect("END_WHILE")
                self.accept(";")
                return A.While(cond, body, p)
            if kw == "REPEAT":
                self.i += 1
                body = self.parse_statements()
                self.expect("UNTIL")
                cond = self.parse_expression()
                self.expect("END_REPEAT")
                self.accept(";")
                return A.Repeat(body, cond, p)
            if kw in ("EXIT", "CONTINUE", "RETURN"):
                self.i += 1
                self.end_statement()
                return {"EXIT": A.Exit, "CONTINUE": A.Continue, "RETURN": A.Return}[kw](p)
            if kw == "JMP":
                self.i += 1
                label = self.ident("a label")
                self.end_statement()
                return A.Jmp(label, p)
            if kw not in _SOFT_KEYWORDS:
                raise self.error(f"unexpected {self.describe()}")
        if t.kind == "IDENT" and self.peek().kind == "OP" and self.peek().value == ":":
            self.i += 2                                 # a label: "loop: x := x + 1;"
            return A.Label(t.value, p)
        target = self.parse_postfix()
        if self.at(":=", "S=", "R=", "REF="):
            op = self.tok.value
            self.i += 1
            value = self.parse_expression()
            self.end_statement()
            return A.Assign(target, value, p, op)
        if isinstance(target, A.Call):
            self.end_statement()
            return A.CallStmt(target, p)
        if isinstance(target, (A.Name, A.Member)) and self.at(";"):
            # CODESYS accepts a call without parentheses for actions: "Act1;"
            self.end_statement()
            return A.CallStmt(A.Call(target, [], p), p)
        raise self.error(f"expected ':=' or a call, found {self.describe()}")

    def end_statement(self):
        if not self.accept(";"):
            t = self.tok
            if t.kind == "EOF" or (t.kind == "KW" and t.value in self.statement_ends):
                return
            raise self.error(f"expected ';', found {self.describe()}")

    def parse_if(self):
        p = self.pos()
        self.expect("IF")
        branches = []
        cond = self.parse_expression()
        self.expect("THEN")
        branches.append((cond, self.parse_statements()))
        orelse = []
        while True:
            if self.accept("ELSIF"):
                cond = self.parse_expression()
                self.expect("THEN")
                branches.append((cond, self.parse_statements()))
            elif self.accept("ELSE"):
                orelse = self.parse_statements()
            else:
                break
        self.expect("END_IF")
        self.accept(";")
        return A.If(branches, orelse, p)

    def parse_case(self):
        p = self.pos()
        self.expect("CASE")
        sel = self.parse_expression()
        self.expect("OF")
        branches, orelse = [], []
        while not self.at_kw("END_CASE"):
            if self.accept("ELSE"):
                orelse = self.parse_statements()
                continue
            labels = []
            while True:
                lo = self.parse_expression()
                if self.accept(".."):
                    labels.append((lo, self.parse_expression()))
                else:
                    labels.append(lo)
                if not self.accept(","):
                    break
            self.expect(":", "':' after the CASE labels")
            branches.append((labels, self.parse_case_statements()))
        self.expect("END_CASE")
        self.accept(";")
        return A.Case(sel, branches, orelse, p)

    def parse_case_statements(self):
        out = []
        while True:
            if self.at_kw("END_CASE", "ELSE") or self.tok.kind == "EOF":
                return out
            if self._at_case_label():
                return out
            t = self.tok
            if t.kind == "KW" and t.value in _STMT_END:
                return out
            stmt = self.parse_statement()
            if stmt is not None:
                out.append(stmt)

    def _at_case_label(self):
        """A new CASE label starts: literal/name/range/list followed by ':' (not ':=')."""
        j = self.i
        depth = 0
        while j < len(self.toks):
            t = self.toks[j]
            if t.kind == "OP":
                if t.value == ":" and depth == 0:
                    return j > self.i
                if t.value in ("(", "["):
                    depth += 1
                elif t.value in (")", "]"):
                    depth -= 1
                elif t.value in (",", "..", "-", "+", ".", "#"):
                    pass
                else:
                    return False
            elif t.kind in ("LIT", "IDENT"):
                pass
            else:
                return False
            j += 1
        return False

    def parse_for(self):
        p = self.pos()
        self.expect("FOR")
        var = A.Name(self.ident("the loop variable"), p)
        self.expect(":=")
        start = self.parse_expression()
        self.expect("TO")
        stop = self.parse_expression()
        step = None
        if self.accept("BY"):
            step = self.parse_expression()
        self.expect("DO")
        body = self.parse_statements()
        self.expect("END_FOR")
        self.accept(";")
        return A.For(var, start, stop, step, body, p)

    # ------------------------------------------------------------------ expressions
    def parse_expression(self):
        return self.parse_binary(1)

    def parse_binary(self, min_prec):
        """Precedence climbing over the IEC binary operators (all left-associative)."""
        left = self.parse_unary()
        toks = self.toks
        while True:
            t = toks[self.i]
            info = _BINOPS.get(t.value) if t.kind in ("KW", "OP") else None
            if info is None or info[0] < min_prec:
                return left
            self.i += 1
            right = self.parse_binary(info[0] + 1)
            left = A.Binary(info[1], left, right, (t.line, t.col))

    def parse_unary(self):
        t = self.tok
        if self.at("-", "+"):
            self.i += 1
            operand = self.parse_unary()
            # -5 is one literal; -INT#5 negates the typed literal INT#5 (so -INT#32768 is out of range)
            if t.value == "-" and isinstance(operand, A.Lit) and operand.kind in ("int", "real", "time") \
                    and not (operand.kind == "int" and operand.type):
                return A.Lit(-operand.value, operand.type, operand.kind, self.pos(t))
            return A.Unary(t.value, operand, self.pos(t)) if t.value == "-" else operand
        if self.at("NOT"):
            self.i += 1
            return A.Unary("NOT", self.parse_unary(), self.pos(t))
        return self.parse_power()

    def parse_power(self):
        left = self.parse_postfix()
        while self.at("**"):
            t = self.tok
            self.i += 1
            left = A.Binary("**", left, self.parse_unary(), self.pos(t))
        return left

    def parse_postfix(self):
        node = self.parse_primary()
        while True:
            t = self.tok
            if self.at("."):
                self.i += 1
                nt = self.tok
                if nt.kind == "LIT" and nt.value.kind == "int":   # bit access x.3
                    self.i += 1
                    node = A.Member(node, str(nt.value.value), self.pos(t))
                    continue
                node = A.Member(node, self.ident("a member name"), self.pos(t))
            elif self.at("["):
                self.i += 1
                idx = [self.parse_expression()]
                while self.accept(","):
                    idx.append(self.parse_expression())
                self.expect("]")
                node = A.Index(node, idx, self.pos(t))
            elif self.at("^"):
                self.i += 1
                node = A.Deref(node, self.pos(t))
            elif self.at("("):
                self.i += 1
                node = A.Call(node, self.parse_args(), node.pos)
            else:
                return node

    def parse_args(self):
        args = []
        while not self.at(")"):
            t = self.tok
            negate = False
            if self.at("NOT") and self.peek().kind == "IDENT" and self.peek(2).kind == "OP" \
                    and self.peek(2).value == "=>":
                negate = True
                self.i += 1
            if (self.tok.kind == "IDENT" or (self.tok.kind == "KW" and self.tok.value in _SOFT_KEYWORDS)) \
                    and self.peek().kind == "OP" and self.peek().value in (":=", "=>"):
                name = self.tok.value
                op = self.peek().value
                self.i += 2
                if op == "=>" and (self.at(",") or self.at(")")):
                    value = None
                else:
                    value = self.parse_expression()
                args.append(A.Arg(name, value, op == "=>", negate, self.pos(t)))
            else:
                args.append(A.Arg(None, self.parse_expression(), pos=self.pos(t)))
            if not self.accept(","):
                break
        self.expect(")")
        return args

    def parse_primary(self):
        t = self.tok
        p = self.pos(t)
        if t.kind == "LIT":
            self.i += 1
            lit = t.value
            return A.Lit(lit.value, lit.type, lit.kind, p)
        if t.kind == "OP" and t.value == "(":
            self.i += 1
            e = self.parse_expression()
            self.expect(")")
            return e
        if t.kind == "OP" and t.value == "[":
            return self.parse_array_init()
        if t.kind == "IDENT" or (t.kind == "KW" and t.value in _SOFT_KEYWORDS):
            self.i += 1
            if t.value == "THIS" and self.at("^"):
                self.i += 1
                return A.This(p)
            if t.value == "SUPER" and self.at("^"):
                self.i += 1
                return A.Super(p)
            return A.Name(t.value, p)
        raise self.error(f"expected an expression, found {self.describe()}")

    # ------------------------------------------------------------------ textual SFC
    def parse_sfc(self, end) -> A.SfcChart:
        steps, transitions, actions = [], [], {}
        order = 0
        while not self.at_kw(end, "METHOD", "PROPERTY"):
            t = self.tok
            if self.at_kw("INITIAL_STEP", "STEP"):
                initial = self.tok.value == "INITIAL_STEP"
                self.i += 1
                name = self.ident("a step name")
                self.expect(":")
                assocs = []
                while not self.at_kw("END_STEP"):
                    at = self.tok
                    aname = self.qualified_name()
                    qual, dur, ind = "N", None, None
                    if self.accept("("):
                        qual = self.ident("an action qualifier")
                        if self.accept(","):
                            dur = self.parse_expression()
                        self.expect(")")
                    self.expect(";")
                    assocs.append(A.SfcActionAssoc(qual, aname, dur, ind, self.pos(at)))
                self.expect("END_STEP")
                steps.append(A.SfcStep(name, initial, assocs, self.pos(t)))
            elif self.accept("TRANSITION"):
                name = None
                prio = order
                if self.tok.kind == "IDENT":
                    name = self.ident()
                if self.accept("("):
                    key = self.ident()
                    self.expect(":=")
                    val = self.parse_expression()
                    if key != "PRIORITY" or not isinstance(val, A.Lit):
                        raise self.error("expected (PRIORITY := n)")
                    prio = val.value
                    self.expect(")")
                self.expect("FROM")
                sources = self._step_list()
                self.expect("TO")
                targets = self._step_list()
                if self.accept(":="):
                    cond = self.parse_expression()
                    self.accept(";")
                else:
                    self.expect(":")
                    cond = self.parse_expression()
                    self.accept(";")
                self.expect("END_TRANSITION")
                transitions.append(A.SfcTransition(sources, targets, cond, prio, name, self.pos(t)))
                order += 1
            elif self.accept("ACTION"):
                name = self.ident("an action name")
                self.accept(":")
                stmts = self.parse_statements()
                self.expect("END_ACTION")
                actions[name] = A.Body("ST", stmts)
            else:
                raise self.error(f"expected STEP, TRANSITION or ACTION, found {self.describe()}")
        return A.SfcChart(steps, transitions, actions)

    def _step_list(self):
        if self.accept("("):
            names = [self.ident("a step name")]
            while self.accept(","):
                names.append(self.ident("a step name"))
            self.expect(")")
            return names
        return [self.ident("a step name")]


# operator -> (precedence, AST name); higher binds tighter. Unary -, NOT and ** bind tighter still.
_BINOPS = {"OR": (1, "OR"), "OR_ELSE": (1, "OR_ELSE"), "XOR": (2, "XOR"), "AND": (3, "AND"), "&": (3, "AND"),
           "AND_THEN": (3, "AND_THEN"), "=": (4, "="), "<>": (4, "<>"), "<": (5, "<"), ">": (5, ">"),
           "<=": (5, "<="), ">=": (5, ">="), "+": (6, "+"), "-": (6, "-"), "*": (7, "*"), "/": (7, "/"),
           "MOD": (7, "MOD")}
_INT_NAMES = frozenset("SINT INT DINT LINT USINT UINT UDINT ULINT BYTE WORD DWORD LWORD".split())
# Keywords that are also ordinary identifiers in CODESYS code.
_SOFT_KEYWORDS = frozenset({"GET", "SET", "ON", "FROM", "TASK", "WITH", "STEP", "RESOURCE", "AT",
                            "INTERNAL", "PUBLIC", "PRIVATE", "PROTECTED", "FINAL", "ABSTRACT"})


# ---------------------------------------------------------------------- entry points
_POU_HEAD = re.compile(r"\b(?:PROGRAM|FUNCTION_BLOCK|FUNCTION|INTERFACE|TYPE)\s+(?:(?:ABSTRACT|FINAL|PUBLIC|"
                       r"INTERNAL)\s+)*([A-Za-z_][A-Za-z0-9_]*)", re.IGNORECASE)


def parse_text(text: str, *, file: str | None = None) -> A.Project:
    try:
        toks = tokenize(text, file=file)
    except StError as e:
        # name the POU around a lexical error (the lexer runs before POUs are known)
        if e.pou is None and e.line is not None:
            before = "\n".join(text.split("\n")[:e.line])
            heads = _POU_HEAD.findall(before)
            if heads:
                e.pou = heads[-1].upper()
                e.element = f"POU {e.pou}"
        raise
    p = Parser(toks, file=file)
    return p.parse_file()


def _parser(text, file, pou, line0=1, col0=1):
    return Parser(tokenize(text, file=file, pou=pou, line0=line0, col0=col0), file=file, pou=pou)


def parse_statements(text: str, *, file=None, pou=None, line0=1) -> list:
    p = _parser(text, file, pou, line0)
    stmts = p.parse_statements()
    if p.tok.kind != "EOF":
        raise p.error(f"unexpected {p.describe()}")
    return stmts


def parse_expression(text: str, *, file=None, pou=None, line0=1, col0=1):
    p = _parser(text, file, pou, line0, col0)
    e = p.parse_expression()
    if p.tok.kind != "EOF":
        raise p.error(f"unexpected {p.describe()} after the expression")
    return e


def parse_initializer(text: str, *, file=None, pou=None):
    p = _parser(text, file, pou)
    e = p.parse_initializer()
    if p.tok.kind != "EOF":
        raise p.error(f"unexpected {p.describe()} after the value")
    return e


def parse_type_spec(text: str, *, file=None, pou=None):
    p = _parser(text, file, pou)
    t = p.parse_type_spec()
    if p.tok.kind != "EOF":
        raise p.error(f"unexpected {p.describe()} after the type")
    return t


def parse_declarations(text: str, *, file=None, pou=None) -> list:
    p = _parser(text, file, pou)
    decls = p.parse_var_blocks()
    if p.tok.kind != "EOF":
        raise p.error(f"unexpected {p.describe()} in the declarations")
    return decls
