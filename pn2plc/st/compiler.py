"""Compile a whole project into one Python module (source text), once.

Every FB / PROGRAM / STRUCT becomes a class with ``__slots__`` (upper-case attribute per
variable), every FUNCTION a Python function, methods ``m_NAME``, property accessors
``pget_NAME``/``pset_NAME``, actions ``a_NAME``. Generated internal names always contain a
lower-case letter, IEC names are upper-cased: they cannot collide. Integer arithmetic is
wrapped to the IEC type of each operation. Each generated line maps back to the ST
statement it came from, so a run-time exception is reported at its ST position.
"""

from __future__ import annotations

from pn2plc.st import ast as A
from pn2plc.st import types as T
from pn2plc.st.calls import CallsMixin
from pn2plc.st.codeutil import LV, Ctx
from pn2plc.st.errors import StError
from pn2plc.st.expressions import ExpressionsMixin
from pn2plc.st.statements import StatementsMixin
from pn2plc.st.symbols import Symbols


class Compiler(StatementsMixin, ExpressionsMixin, CallsMixin):
    def __init__(self, project: A.Project, *, check_only=False):
        self.project = project
        self.sym = Symbols(project)
        self.check_only = check_only
        self.lines: list[str] = []
        self.locs: list[tuple] = []           # per generated line: (file, pou, line, col)
        self.errors: list[StError] = []
        self.pou_status: dict[str, str] = {}
        self.charts = {}                      # pou name -> sfc chart descriptor (for the SFC engine)
        self.collect_errors = check_only

    # ------------------------------------------------------------------ output
    def emit(self, indent, text, ctx=None, pos=None):
        loc = (ctx.file, ctx.where, *(pos or ctx.pos)) if ctx else (None, None, 0, 0)
        for line in text.split("\n"):
            self.lines.append("    " * indent + line)
            self.locs.append(loc)
            if line.startswith("def ") and line.endswith(":"):
                # the statement counter is a plain global of the runtime's namespace: cheaper to
                # add to than an item of a list, and every generated function may count
                self.lines.append("    " * (indent + 1) + "global _steps")
                self.locs.append(loc)

    def source(self) -> str:
        return "\n".join(self.lines) + "\n"

    # ------------------------------------------------------------------ whole project
    def compile_project(self):
        sym = self.sym
        self.emit(0, "# generated from IEC 61131-3 source")
        done_structs = set()

        def struct(st):
            if st.name in done_structs:
                return
            done_structs.add(st.name)
            if st.base is not None:
                struct(st.base)
            self._guard(st.name, lambda: self.gen_struct(st))
        for name, st in sym.types.items():
            if isinstance(st, T.StructT):
                struct(st)
        for st in sym.anonymous_structs:
            struct(st)
        order = []
        seen = set()

        def visit(pt):
            if pt.name in seen or pt.std is not None:
                return
            seen.add(pt.name)
            if pt.base is not None:
                visit(pt.base)
            order.append(pt)
        for pt in sym.pous.values():
            visit(pt)
        for name in sym.pous:
            pt = sym.pous[name]
            if pt.std is not None:
                self.emit(0, f"def {pt.pyclass}(): return _std_{name}(_rt)")
        for pt in order:
            self._guard(pt.name, lambda pt=pt: self.gen_pou(pt), file=pt.pou.file)
        for f in sym.funcs.values():
            self._guard(f.name, lambda f=f: self.gen_func(f), file=f.pou.file)
        for key, gv in sym.gvls.items():
            self._guard(gv.name or "VAR_GLOBAL", lambda gv=gv: self.gen_gvl(gv), file=gv.node.file)
        self.emit(0, "def _make_globals():")
        self.emit(1, "g = globals()")
        # two phases, so initial values may refer to any global list (ADR(GVL.x), GVL.y)
        for gv in sym.gvls.values():
            self.emit(1, f"g[{gv.pyname!r}] = object.__new__(c_{gv.pyname})")
        for gv in sym.gvls.values():
            self.emit(1, f"{gv.pyname}.__init__()")
        for pt in order:
            if pt.is_program:
                self.emit(1, f"g['p_{pt.name}'] = {pt.pyclass}()")
        self.emit(1, "return g")

    def _guard(self, name, fn, file=None):
        if not self.collect_errors:
            fn()
            return
        start = len(self.lines)
        try:
            fn()
        except StError as e:
            del self.lines[start:]
            del self.locs[start:]
            self.errors.append(e)

    # ------------------------------------------------------------------ declarations
    def gen_struct(self, st: T.StructT):
        base = st.base.pyclass if st.base else "_Obj"
        td = self.project.types.get(st.name)
        own = [n for n in st.fields if not (st.base and n in st.base.fields)]
        ctx = Ctx(self, None, st.name, td.file if td else st.file, "init")
        self.emit(0, f"class {st.pyclass}({base}):")
        self.emit(1, f"__slots__ = {tuple(own)!r}")
        self.emit(1, "def __init__(s):")
        if st.base:
            self.emit(2, f"{base}.__init__(s)")
        else:
            self.emit(2, "s._rt = _rt")
        for n in own:
            ft, d = st.fields[n]
            ctx.pos = d.pos if d else (0, 0)
            self.gen_init(2, LV("attr", ft, "s", n), ft, d.init if d else None, ctx)

    def gen_gvl(self, gv):
        names = [v.name for v in gv.vars.values()]
        ctx = Ctx(self, None, f"GVL {gv.name}" if gv.name else "VAR_GLOBAL", gv.node.file, "init")
        self.emit(0, f"class c_{gv.pyname}(_Obj):")
        self.emit(1, f"__slots__ = {tuple(names)!r}")
        self.emit(1, "def __init__(s):")
        self.emit(2, "s._rt = _rt")
        for vi in gv.vars.values():
            ctx.pos = vi.decl.pos
            self.gen_init(2, LV("attr", vi.type, "s", vi.name), vi.type, vi.decl.init, ctx)

    def gen_pou(self, pt: T.PouT):
        pou = pt.pou
        base = pt.base.pyclass if pt.base else "_Obj"
        own = [v for v in pt.vars.values() if v.owner is pt]
        slots = [v.pyname for v in own]
        for m in pou.methods:
            for d in m.vars:
                if d.section == "VAR_INST":
                    slots.append(f"mi_{m.name}__{d.name}")
        if pou.body.language == "SFC":
            slots.append("_sfc")
        self.emit(0, f"class {pt.pyclass}({base}):")
        self.emit(1, f"__slots__ = {tuple(slots)!r}")
        ctx = Ctx(self, pt, pou.name, pou.file, "init")
        self.emit(1, "def __init__(s, _fbinit=True):")
        if pt.base:
            self.emit(2, f"{base}.__init__(s, False)")
        else:
            self.emit(2, "s._rt = _rt")
        for v in own:
            if v.section == "STEP":
                self.emit(2, f"s.{v.pyname} = _Step()")
                continue
            if v.section == "VAR_IN_OUT" or isinstance(v.type, T.RefT):
                self.emit(2, f"s.{v.pyname} = None")
                continue
            ctx.pos = v.decl.pos if v.decl else pou.pos
            self.gen_init(2, LV("attr", v.type, "s", v.pyname), v.type, v.decl.init if v.decl else None, ctx)
        for m in pou.methods:
            mi = pt.methods[m.name]
            for vi in mi.locals:
                if vi.section == "VAR_INST":
                    ctx.pos = vi.decl.pos
                    self.gen_init(2, LV("attr", vi.type, "s", vi.pyname), vi.type, vi.decl.init, ctx)
        if pou.body.language == "SFC":
            self.emit(2, f"s._sfc = _SfcState(_charts[{pou.name!r}], s)")
        fb_init = pt.methods.get("FB_INIT")
        if fb_init is not None:
            # CODESYS calls FB_init once for every new instance (explicit arguments: see gen_init)
            ctx.pos = fb_init.node.pos
            code, _ = self.call_method(fb_init, "s", A.Call(A.Name("FB_INIT"), [], fb_init.node.pos), ctx)
            self.flush(2, ctx)
            self.emit(2, "if _fbinit:", ctx)
            self.emit(3, code, ctx)
        # body
        self._guard(pou.name, lambda: self.gen_body(pt, pou, own))
        for a in pou.actions:
            self._guard(a.name, lambda a=a: self.gen_action(pt, pou, a))
        for m in pou.methods:
            self._guard(m.name, lambda m=m: self.gen_method(pt.methods[m.name], pt, pou))
        for p in pou.properties:
            self._guard(p.name, lambda p=p: self.gen_property(pt.properties[p.name], pt, pou))

    def gen_body(self, pt, pou, own):
        ctx = Ctx(self, pt, pou.name, pou.file, "body")
        self.emit(1, "def _body(s):")
        for v in own:
            if v.section == "VAR_TEMP":       # temporaries start from their initial value on every call
                ctx.pos = v.decl.pos
                self.gen_init(2, LV("attr", v.type, "s", v.pyname), v.type, v.decl.init, ctx)
        if pou.body.language == "ST":
            if not self._gen_cached_body(pou.body.stmts, ctx):
                self.gen_block(2, pou.body.stmts, ctx)
        elif pou.body.language == "SFC":
            self.gen_sfc(pt, ctx)
        else:
            self.emit(2, f"_no_code({(pou.body.language + ' body of ' + pou.name)!r})", ctx, pou.pos)

    def _gen_cached_body(self, stmts, ctx) -> bool:
        """A body that calls nothing reaches each array of its instance through a local taken once
        per call (``_a_M = s.M``) instead of an attribute load per element access. Only calls
        (an FB, method, property, function), pointer writes and whole-instance assignments could
        make the attribute hold another list while the body runs: with any of them, False and
        nothing emitted. A whole-array assignment in the body refreshes its local."""
        if not _calls_nothing(stmts):
            return False
        start, warned = len(self.lines), len(self.sym.warnings)
        self.emit(2, "pass", ctx)                          # becomes the loads, once they are known
        ctx.arrays = {}
        try:
            self.gen_block(2, stmts, ctx)
        finally:
            arrays, ctx.arrays = ctx.arrays, None
        code = "\n".join(self.lines[start + 1:])
        if any(out in code for out in (".set(", "._assign(", ".pget_", ".pset_", "._body(")):
            del self.lines[start:], self.locs[start:], self.sym.warnings[warned:]
            return False
        if arrays:
            loads = ", ".join(f"s.{name}" for name in arrays)
            self.lines[start] = f"        {', '.join(arrays.values())}, = {loads},"
        return True

    def gen_action(self, pt, pou, a):
        actx = Ctx(self, pt, f"{pou.name}.{a.name}", pou.file, "action")
        self.emit(1, f"def a_{a.name}(s):")
        if a.body.language == "ST":
            self.gen_block(2, a.body.stmts, actx)
        else:
            self.emit(2, f"_no_code({(a.body.language + ' action ' + a.name)!r})", actx, a.pos)

    def _local_scope(self, infos):
        return {vi.name: vi for vi in infos}

    def gen_method(self, mi: T.MethodInfo, pt, pou):
        m = mi.node
        where = f"{pou.name}.{m.name}"
        scope = self._local_scope(mi.params + mi.outputs + [v for v in mi.locals if v.section != "VAR_INST"])
        for vi in mi.locals:
            if vi.section == "VAR_INST":
                scope[vi.name] = vi
                vi.local = False
        has_ret = mi.ret is not T.VOID
        if has_ret:
            scope[m.name] = T.VarInfo(m.name, mi.ret, "RETURN", owner=mi, local=True)
        ctx = Ctx(self, pt, where, pou.file, "method", scope)
        ctx.method = mi
        params = ", ".join(["s"] + [p.name for p in mi.params])
        self.emit(1, f"def {mi.pyname}({params}):")
        self._gen_callable_body(2, ctx, mi.params, mi.outputs, mi.locals, mi.ret, m.name if has_ret else None,
                                m.body, m.pos)

    def _gen_callable_body(self, ind, ctx, params, outputs, locs, ret, retname, body, pos):
        framed = _addressed_names(body.stmts) if body is not None and body.language == "ST" else set()
        framed_vars = [vi for vi in ctx.locals.values() if vi.local and vi.name in framed]
        if framed_vars:
            # locals whose address is taken live in a frame object, so pointers can reach them
            self.emit(ind, "_fr = _Frame()", ctx, pos)
            for vi in ctx.locals.values():
                vi.framed = vi.local and vi.name in framed
            for vi in params:
                if vi.framed:
                    self.emit(ind, f"_fr.{vi.name} = {vi.name}", ctx, pos)
        for vi in outputs + [v for v in locs if v.section != "VAR_INST"]:
            ctx.pos = vi.decl.pos if vi.decl else pos
            self.gen_init(ind, LV("local", vi.type, vi.name), vi.type, vi.decl.init if vi.decl else None, ctx)
        if retname:
            ctx.pos = pos
            self.gen_init(ind, LV("local", ret, retname), ret, None, ctx)
        parts = ([retname] if retname else ["None"]) + [o.name for o in outputs]
        ctx.ret_expr = parts[0] if len(parts) == 1 else "(" + ", ".join(parts) + ")"
        if body is None:
            self.emit(ind, f"_no_code({('abstract ' + ctx.where)!r})", ctx, pos)
            return
        if body.language != "ST":
            self.emit(ind, f"_no_code({(body.language + ' body of ' + ctx.where)!r})", ctx, pos)
            return
        self.gen_block(ind, body.stmts, ctx)
        self.emit(ind, f"return {ctx.ret_expr}", ctx)

    def gen_property(self, pi: T.PropInfo, pt, pou):
        p = pi.node
        for acc, name in ((p.getter, "pget"), (p.setter, "pset")):
            if acc is None:
                continue
            where = f"{pou.name}.{p.name}.{'GET' if name == 'pget' else 'SET'}"
            scope = {}
            locs = []
            for d in acc.vars:
                vi = T.VarInfo(d.name, self.sym.resolve(d.type, pou.file, where), d.section, d, local=True)
                scope[d.name] = vi
                locs.append(vi)
            scope[p.name] = T.VarInfo(p.name, pi.type, "RETURN", local=True)
            ctx = Ctx(self, pt, where, pou.file, "get" if name == "pget" else "set", scope)
            if name == "pget":
                self.emit(1, f"def pget_{p.name}(s):")
                self._gen_callable_body(2, ctx, [], [], locs, pi.type, p.name, acc.body, acc.pos)
            else:
                self.emit(1, f"def pset_{p.name}(s, {p.name}):")
                self._gen_callable_body(2, ctx, [], [], locs, T.VOID, None, acc.body, acc.pos)

    def gen_func(self, f: T.FuncT):
        pou = f.pou
        scope = self._local_scope(f.params + f.outputs + f.locals)
        has_ret = f.ret is not T.VOID
        if has_ret:
            scope[pou.name] = T.VarInfo(pou.name, f.ret, "RETURN", local=True)
        ctx = Ctx(self, f, pou.name, pou.file, "func", scope)
        self.emit(0, f"def {f.pyname}({', '.join(p.name for p in f.params)}):")
        self._gen_callable_body(1, ctx, f.params, f.outputs, f.locals, f.ret, pou.name if has_ret else None,
                                pou.body, pou.pos)

    # ------------------------------------------------------------------ initial values
    def default_code(self, t, ctx):
        k = t.kind
        if k == "bool":
            return "False"
        if k == "int":
            return "0"
        if k == "real":
            return "0.0"
        if k == "string":
            return "''"
        if k == "enum":
            return str(t.default)
        if k in ("pointer", "ref", "interface", "opaque", "void", "date", "vla"):
            return "None" if k != "date" else "0"
        if k == "struct":
            return f"{t.pyclass}()"
        if k == "fb":
            if getattr(t, "pou", None) is not None and t.pou.kind == "PROGRAM":
                raise ctx.err(f"a PROGRAM ('{t.name}') cannot be instantiated as a variable")
            return f"{t.pyclass}()"
        if k == "array":
            el = self.default_code(t.elem, ctx)
            if t.elem.kind in ("struct", "fb", "array"):
                return f"[{el} for _ in range({t.count})]"
            return f"[{el}] * {t.count}"
        raise ctx.err(f"no default value for type {t.name}")

    def gen_init(self, ind, lv: LV, t, init, ctx):
        if init is None:
            self.emit(ind, lv.set(self.default_code(t, ctx)), ctx)
            return
        if isinstance(init, A.ArrayInit):
            if t.kind != "array":
                raise ctx.err(f"array initialiser for a variable of type {t.name}", init.pos)
            items = []
            for count, value in init.items:
                n = 1
                if count is not None:
                    n = self.sym.const(count, ctx.file, ctx.where)
                items += [value] * n
            if len(items) > t.count:
                raise ctx.err(f"{len(items)} initial values for an array of {t.count} elements", init.pos)
            if t.elem.kind in ("bool", "int", "real", "enum", "string") and all(
                    v is None or isinstance(v, (A.Lit, A.Unary, A.Name, A.Member)) for v in items):
                codes = []
                for v in items:
                    if v is None:
                        codes.append(self.default_code(t.elem, ctx))
                        continue
                    c, vt = self.expr(v, ctx)
                    self.check_constant_fits(v, t.elem, ctx)
                    codes.append(self.convert(c, vt, t.elem, ctx))
                if not ctx.pre:
                    rest = t.count - len(codes)
                    tail = f" + [{self.default_code(t.elem, ctx)}] * {rest}" if rest else ""
                    self.emit(ind, lv.set(f"[{', '.join(codes)}]{tail}"), ctx)
                    return
                ctx.pre = []
            self.emit(ind, lv.set(self.default_code(t, ctx)), ctx)
            tmp = ctx.temp("a")
            self.emit(ind, f"{tmp} = {lv.get()}", ctx)
            for i, value in enumerate(items):
                if value is None:
                    continue
                self.gen_init(ind, LV("item", t.elem, tmp, str(i)), t.elem, value, ctx)
            return
        if isinstance(init, A.StructInit) and t.kind == "opaque":
            self.emit(ind, lv.set("None"), ctx)
            return
        if isinstance(init, A.StructInit):
            if t.kind not in ("struct", "fb"):
                raise ctx.err(f"structured initialiser for a variable of type {t.name}", init.pos)
            fb_init = t.methods.get("FB_INIT") if t.kind == "fb" else None
            explicit = fb_init is not None and any(
                fname not in t.vars and any(p.name == fname for p in fb_init.params) for fname, _ in init.fields)
            self.emit(ind, lv.set(f"{t.pyclass}(False)" if explicit else self.default_code(t, ctx)), ctx)
            tmp = ctx.temp("o")
            self.emit(ind, f"{tmp} = {lv.get()}", ctx)
            init_args = []
            for fname, value in init.fields:
                if fb_init is not None and fname not in t.vars and any(p.name == fname for p in fb_init.params):
                    init_args.append(A.Arg(fname, value, pos=init.pos))
                    continue
                if t.kind == "struct":
                    if fname not in t.fields:
                        raise ctx.err(f"'{t.name}' has no member '{fname}'", init.pos)
                    ft = t.fields[fname][0]
                else:
                    vi = t.vars.get(fname)
                    if vi is None:
                        raise ctx.err(f"'{t.name}' has no input '{fname}'", init.pos)
                    ft = vi.type
                    if vi.section == "VAR_IN_OUT" or isinstance(ft, T.RefT):
                        lvm = LV("attr", ft, tmp, fname)
                        code, vt = self.expr(value, ctx)
                        self.emit(ind, lvm.set(code), ctx)
                        continue
                self.gen_init(ind, LV("attr", ft, tmp, fname), ft, value, ctx)
            if init_args:
                code, _ = self.call_method(fb_init, tmp, A.Call(A.Name("FB_INIT"), init_args, init.pos), ctx)
                self.flush(ind, ctx)
                self.emit(ind, code, ctx)
            return
        if t.kind == "array" and not isinstance(init, A.ArrayInit):
            code, vt = self.expr(init, ctx)
            self.flush(ind, ctx)
            self.emit(ind, lv.set(f"_copy_value({self.convert(code, vt, t, ctx)})"), ctx)
            return
        code, vt = self.expr(init, ctx)
        self.check_constant_fits(init, t, ctx)
        if vt.kind == "opaque":
            # a library constant: unknown until used; using the variable is what faults
            ctx.pre = []
            self.emit(ind, lv.set(self.default_code(t, ctx) if t.kind != "opaque" else "None"), ctx)
            return
        self.flush(ind, ctx)
        self.emit(ind, lv.set(self.convert(code, vt, t, ctx)), ctx)


_CALLS = (A.Call, A.CallStmt, A.Label, A.Jmp)
_CHILD_FIELDS: dict[type, tuple] = {}      # node class -> its fields that may hold nodes


def _calls_nothing(stmts) -> bool:
    """No call of any kind (FB, function, method, ADR), no REF= and no jump in the statements."""
    stack = [stmts]
    pop, extend, append = stack.pop, stack.extend, stack.append
    while stack:
        node = pop()
        kind = type(node)
        if kind is list:
            extend(node)
            continue
        if kind is tuple:                      # IF/CASE branches: (condition or labels, statements)
            extend(node)
            continue
        names = _CHILD_FIELDS.get(kind)
        if names is None:
            if not hasattr(node, "__dataclass_fields__"):
                continue
            if isinstance(node, _CALLS):
                return False
            names = _CHILD_FIELDS[kind] = tuple(f for f in node.__dataclass_fields__ if f not in ("pos", "name", "op"))
        if kind is A.Assign and node.op == "REF=":
            return False
        for f in names:
            append(getattr(node, f))
    return True


def _addressed_names(stmts) -> set:
    """Names used as ADR(name...) or REF(name...) anywhere in the statements."""
    out = set()

    def walk(node):
        if isinstance(node, list):
            for x in node:
                walk(x)
            return
        if isinstance(node, tuple):
            for x in node:
                walk(x)
            return
        if not hasattr(node, "__dataclass_fields__"):
            return
        if isinstance(node, A.Call) and isinstance(node.func, A.Name) and node.func.name in ("ADR", "REF") and node.args:
            root = node.args[0].value
            while isinstance(root, (A.Member, A.Index)):
                root = root.obj
            if isinstance(root, A.Name):
                out.add(root.name)
        for f in node.__dataclass_fields__:
            walk(getattr(node, f))
    walk(stmts)
    return out


def compile_project(project: A.Project, *, check_only=False) -> Compiler:
    c = Compiler(project, check_only=check_only)
    c.compile_project()
    return c
