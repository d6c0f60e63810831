"""Code generation for expressions: names, lvalues, operators, implicit conversions."""

from __future__ import annotations

import re

from pn2plc.st import ast as A
from pn2plc.st import types as T
from pn2plc.st.codeutil import LV, _f32, _float_lit, _is_simple, wrap
from pn2plc.st.symbols import NotConstant

_MAX_OR_TERMS = 64          # of a longer OR chain, the first 64 terms are compared at once
_PLAIN = re.compile(r"(?:[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*|\[\d+\])*|-?\d+|True|False)\Z")


def _plain_node(node) -> bool:
    """A variable, member, element at a literal index, or literal: reading it cannot fault."""
    while isinstance(node, (A.Member, A.Index)):
        if isinstance(node, A.Index) and not all(isinstance(i, A.Lit) for i in node.indexes):
            return False
        node = node.obj
    return isinstance(node, (A.Name, A.Lit))


class ExpressionsMixin:
    # ------------------------------------------------------------------ type helpers
    def check_bool(self, t, ctx, node=None):
        if t.kind not in ("bool", "opaque"):
            raise ctx.err(f"expected a BOOL condition, found {t.name}", getattr(node, "pos", None))

    def check_assignable(self, src, dst, ctx):
        if src.kind == "opaque" or dst.kind == "opaque":
            return
        if dst.kind in ("struct", "fb") and src is not dst and not (
                isinstance(src, T.PouT) and src.derives_from(dst)):
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dst.kind == "array":
            if src.kind != "array" or src.count != dst.count:
                raise ctx.err(f"cannot assign {src.name} to {dst.name}")

    def check_constant_fits(self, node, dst, ctx):
        """An untyped integer literal (the parser folds a leading minus into it) stored as a whole
        into ``dst`` must be one of dst's values, as IEC 61131-3 and matiec require; a literal
        inside an expression takes its type from the operation and is not checked here."""
        if isinstance(node, A.Lit) and node.kind == "int" and node.type is None:
            self._check_in_range(node.value, dst, ctx, node.pos)

    def _check_in_range(self, value, t, ctx, pos):
        bounds = T.constant_range(t)
        if bounds is not None and not bounds[0] <= value <= bounds[1]:
            raise ctx.err(f"{value} is out of range for {t.name} ({bounds[0]}..{bounds[1]})", pos)

    def convert(self, code, src, dst, ctx):
        """Code for the value ``code`` (of type src) stored into a variable of type dst."""
        if dst is T.REAL and src.kind != "opaque" and not (src is T.REAL and _is_simple(code)):
            pass                      # REAL results are rounded to single precision below
        elif src is dst or dst.kind == "opaque" or src.kind == "opaque":
            return code
        dk, sk = dst.kind, src.kind
        if dk == "int":
            if sk == "int":
                if src is T.ANY_INT:
                    try:
                        return repr(dst.wrap(int(eval(code, {}))))
                    except Exception:
                        return wrap(code, dst)
                if src.lo >= dst.lo and src.hi <= dst.hi:
                    return code
                return wrap(code, dst)
            if sk == "real":
                return wrap(f"_real_to_int({code})", dst)
            if sk == "enum":
                return code
            if sk == "bool":
                raise ctx.err(f"cannot assign BOOL to {dst.name} (use BOOL_TO_{dst.name})")
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dk == "real":
            # REAL is stored in single precision: round what is computed in double
            single = dst is T.REAL
            if sk == "real":
                if not single or (src is T.REAL and _is_simple(code)):
                    return code
                if src is T.ANY_REAL:
                    try:
                        return _float_lit(_f32(float(eval(code, {}))))
                    except Exception:
                        pass
                return f"_f32({code})"
            if sk in ("int", "enum"):
                if src is T.ANY_INT:
                    v = float(eval(code, {}))
                    return _float_lit(_f32(v) if single else v)
                return f"_f32({code})" if single else f"float({code})"
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dk == "bool":
            if sk == "bool":
                return code
            if src is T.ANY_INT and code in ("0", "1"):
                return "True" if code == "1" else "False"    # CODESYS accepts 0/1 for BOOL
            raise ctx.err(f"cannot assign {src.name} to BOOL")
        if dk == "string":
            if sk != "string":
                raise ctx.err(f"cannot assign {src.name} to {dst.name} (use TO_STRING)")
            if src.length <= dst.length:
                return code
            return f"{code}[:{dst.length}]"
        if dk == "enum":
            if sk == "enum" and src is not dst:
                raise ctx.err(f"cannot assign {src.name} to {dst.name}")
            if sk in ("enum", "int"):
                return code
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dk == "pointer" and isinstance(dst, T.RefToT):  # ed. 3: typed, set only by REF() or NULL
            if sk == "null" or (isinstance(src, T.RefToT) and T.reference_compatible(src.base, dst.base)):
                return code
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dk == "pointer":
            if sk in ("pointer", "void", "null"):
                return code
            if sk == "int" and code in ("0",) and not isinstance(dst, T.RefToT):
                return "None"
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dk == "interface":
            if sk == "interface":
                return code
            if sk == "fb":
                if not src.implements(dst) and src.std is None and not getattr(src, "opaque_base", None):
                    raise ctx.err(f"'{src.name}' does not implement '{dst.name}'")
                return code
            if sk == "int" and code == "0":
                return "None"
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dk == "date":
            if sk == "date" and src.name == dst.name:
                return code
            raise ctx.err(f"cannot assign {src.name} to {dst.name}")
        if dk == "vla":
            raise ctx.err(f"cannot assign to the whole {dst.name} (assign its elements)")
        if dk in ("struct", "fb", "array"):
            self.check_assignable(src, dst, ctx)
            return f"_copy_value({code})"
        if dk == "ref":
            return code
        raise ctx.err(f"cannot assign {src.name} to {dst.name}")

    # ------------------------------------------------------------------ names
    def lookup(self, name, ctx, pos):
        """What a bare name means here: an LV (variable) or a tagged tuple."""
        if name in ctx.counted:                   # read only in the loop: its Python range variable
            local, vt, _ = ctx.counted[name]
            return LV("local", vt, local)
        if name in ctx.locals:
            vi = ctx.locals[name]
            if vi.local and vi.framed:
                lv = LV("attr", vi.type, "_fr", vi.name)
            elif vi.local:
                lv = LV("local", vi.type, vi.name)
            else:
                lv = LV("attr", vi.type, "s", vi.pyname)
            return self._var_lv(lv, vi)
        owner = ctx.owner
        if isinstance(owner, T.PouT):
            vi = owner.vars.get(name)
            if vi is not None:
                return self._var_lv(LV("attr", vi.type, "s", vi.pyname), vi)
            if ctx.kind != "init":
                if name in owner.methods:
                    return ("method", "s", owner.methods[name])
                if name in owner.actions or (owner.pou and owner.pou.body.sfc and name in owner.pou.body.sfc.actions):
                    return ("action", "s", name)
                if name in owner.properties:
                    pi = owner.properties[name]
                    return LV("prop", pi.type, "s", name, pi)
        g = self.sym.globals.get(name)
        if g is not None:
            gv, vi = g
            return self._global_lv(gv, vi)
        if name in self.sym.enum_values:
            vals = self.sym.enum_values[name]
            et, v = vals[0]
            return LV("value", et, str(v))
        if name in self.sym.funcs:
            return ("func", self.sym.funcs[name])
        if name in self.sym.pous:
            pt = self.sym.pous[name]
            if pt.is_program:
                return LV("value", pt, f"p_{name}")
            return ("type", pt)
        if name in self.sym.types:
            return ("type", self.sym.types[name])
        if name in self.sym.interfaces:
            return ("type", self.sym.interfaces[name])
        if name in self.sym.gvls:
            return ("gvl", self.sym.gvls[name])
        return None

    def _var_lv(self, lv, vi):
        if vi.section == "VAR_IN_OUT" or isinstance(vi.type, T.RefT):
            base = vi.type.base if isinstance(vi.type, T.RefT) else vi.type
            out = LV("deref", base, lv.get())
            out.is_ref = True
            out.extra = LV(lv.kind, vi.type, lv.a, lv.b)
            if vi.constant:                   # VAR_IN_OUT CONSTANT: read only
                out.const = vi.name
            return out
        if vi.constant:
            lv.const = vi.name
        return lv

    def _global_lv(self, gv, vi):
        if vi.constant and vi.decl.init is not None:
            try:
                v = self.sym._global_const(vi)
                lv = LV("value", vi.type, repr(v))
                lv.const = vi.name
                return lv
            except NotConstant:
                pass
        return self._var_lv(LV("attr", vi.type, gv.pyname, vi.name), vi)

    # ------------------------------------------------------------------ lvalues
    def lvalue(self, e, ctx) -> LV:
        if isinstance(e, A.Name):
            r = self.lookup(e.name, ctx, e.pos)
            if isinstance(r, LV):
                return r
            if r is None:
                return self.unknown_name(e, ctx)
            raise ctx.err(f"'{e.name}' is not a variable", e.pos)
        if isinstance(e, A.Member):
            return self.member(e, ctx)
        if isinstance(e, A.Index):
            return self.index(e, ctx)
        if isinstance(e, A.Deref):
            code, t = self.expr(e.obj, ctx)
            if t.kind == "opaque":
                return LV("opaque", t, code)
            if t.kind == "pointer" and t.base.kind == "opaque":
                return LV("opaque", t.base, f"{code}.get()")
            if t.kind != "pointer":
                raise ctx.err(f"'^' needs a pointer, found {t.name}", e.pos)
            return LV("deref", t.base, code)
        if isinstance(e, A.This):
            return LV("value", ctx.owner, "s")
        if isinstance(e, A.Call):
            code, t = self.call(e, ctx)
            return LV("value", t, code)
        code, t = self.expr(e, ctx)
        return LV("value", t, code)

    def member(self, e: A.Member, ctx) -> LV:
        obj = e.obj
        if isinstance(obj, A.Name):
            r = self.lookup(obj.name, ctx, obj.pos)
            if isinstance(r, tuple):
                tag = r[0]
                if tag == "type" and isinstance(r[1], T.EnumT):
                    et = r[1]
                    if e.name not in et.values:
                        raise ctx.err(f"'{et.name}' has no value '{e.name}'", e.pos)
                    return LV("value", et, str(et.values[e.name]))
                if tag == "gvl":
                    gv = r[1]
                    vi = gv.vars.get(e.name)
                    if vi is None:
                        raise ctx.err(f"'{obj.name}' has no variable '{e.name}'", e.pos)
                    return self._global_lv(gv, vi)
            if r is None:
                if obj.name in self.sym.libraries or self._library_like(obj.name):
                    self.sym.warn(f"'{obj.name}.{e.name}' is from a library that is not in the project",
                                  ctx.file, ctx.where, e.pos)
                    return LV("opaque", T.OpaqueT(f"{obj.name}.{e.name}"),
                              f"_no_code({(obj.name + '.' + e.name)!r})")
                raise ctx.err(f"unknown variable '{obj.name}'", obj.pos)
        if isinstance(obj, A.Super):
            pt = ctx.owner
            if not isinstance(pt, T.PouT) or (pt.base is None and not getattr(pt, "opaque_base", None)):
                raise ctx.err("SUPER^ needs a function block that EXTENDS another", e.pos)
            base = LV("value", pt.base or pt, "s")
        else:
            base = self.lvalue(obj, ctx)
        t = base.type
        code = base.get()
        if e.name.isdigit():
            if t.kind != "int":
                raise ctx.err(f"bit access on a {t.name}", e.pos)
            n = int(e.name)
            if n >= t.bits:
                raise ctx.err(f"bit {n} outside a {t.name}", e.pos)
            return LV("bit", T.BOOL, base, n)
        if t.kind == "pointer" and isinstance(t.base, (T.PouT, T.StructT)):
            raise ctx.err("use '^.' to reach members through the pointer", e.pos)
        if t.kind == "struct":
            f = t.fields.get(e.name)
            if f is None and getattr(t, "opaque_base", None):
                self.sym.warn(f"member '{e.name}' of '{t.name}' may come from library base "
                              f"'{t.opaque_base}'", ctx.file, ctx.where, e.pos)
                return LV("opaque", T.OpaqueT(e.name), f"_no_code({e.name!r})")
            if f is None:
                raise ctx.err(f"'{t.name}' has no member '{e.name}'", e.pos)
            ft = f[0]
            lv = LV("attr", ft, code, e.name)
            if isinstance(ft, T.RefT):
                out = LV("deref", ft.base, lv.get())
                out.is_ref, out.extra = True, lv
                return out
            return lv
        if t.kind == "fb":
            vi = t.vars.get(e.name)
            if vi is not None:
                # CODESYS hides an FB's VAR from outside; pn2plc lets them be read (tests need it)
                return self._var_lv(LV("attr", vi.type, code, vi.pyname), vi)
            if e.name in t.properties:
                pi = t.properties[e.name]
                return LV("prop", pi.type, code, e.name, pi)
            if e.name in t.methods:
                return LV("value", T.VOID, code, extra=("method", t.methods[e.name]))
            if e.name in t.actions:
                return LV("value", T.VOID, code, extra=("action", e.name))
            if getattr(t, "opaque_base", None):
                self.sym.warn(f"member '{e.name}' of '{t.name}' may come from library base "
                              f"'{t.opaque_base}'", ctx.file, ctx.where, e.pos)
                return LV("opaque", T.OpaqueT(e.name), f"_no_code({e.name!r})")
            raise ctx.err(f"'{t.name}' has no member '{e.name}'", e.pos)
        if t.kind == "interface":
            pi = self.sym.interface_property(t, e.name)
            if pi is not None:
                return LV("prop", pi.type, code, e.name, pi)
            mi = self.sym.interface_method(t, e.name)
            if mi is not None:
                return LV("value", T.VOID, code, extra=("method", mi))
            raise ctx.err(f"interface '{t.name}' has no member '{e.name}'", e.pos)
        if t.kind == "opaque":
            return LV("opaque", T.OpaqueT(f"{t.name}.{e.name}"), f"_no_code({(t.name + '.' + e.name)!r})")
        if t is self.sym.step_type:
            return LV("attr", self.sym.step_type.fields[e.name][0] if e.name in ("X", "T") else T.BOOL,
                      code, e.name)
        raise ctx.err(f"'{e.name}': {t.name} has no members", e.pos)

    def unknown_name(self, e, ctx):
        """A name declared nowhere: an error, unless the project uses libraries (then it may be
        one of their constants or a device I/O variable, and the checker only warns)."""
        if not self.sym.libraries:
            raise ctx.err(f"unknown variable '{e.name}'", e.pos)
        self.sym.warn(f"unknown name '{e.name}' (not in the project: a library or device I/O name?)",
                      ctx.file, ctx.where, e.pos)
        return LV("opaque", T.OpaqueT(e.name), f"_no_code({e.name!r})")

    def _library_like(self, name):
        return bool(self.sym.libraries) or self.check_only

    def index(self, e: A.Index, ctx) -> LV:
        base = self.lvalue(e.obj, ctx)
        t = base.type
        code = base.get()
        if ctx.arrays is not None and base.kind == "attr" and base.a == "s" and t.kind == "array" \
                and base.b not in ctx.rebound:
            code = ctx.arrays.setdefault(base.b, f"_a_{base.b}")
        if t.kind == "opaque":
            for ix in e.indexes:
                self.expr(ix, ctx)
            return LV("opaque", T.OpaqueT(t.name + "[]"), f"_no_code({t.name!r})")
        if t.kind == "pointer":
            if len(e.indexes) != 1:
                raise ctx.err("a pointer takes one index", e.pos)
            ic, it = self.expr(e.indexes[0], ctx)
            if it.kind != "int":
                raise ctx.err("an index must be an integer", e.pos)
            return LV("deref", t.base, f"_pindex({code}, {ic})")
        if t.kind == "string":
            return self._string_byte(base, t, e, ctx)
        if t.kind == "vla":
            return self._vla_item(base, t, e, ctx)
        if t.kind != "array":
            raise ctx.err(f"'[...]' needs an array, found {t.name}", e.pos)
        dims = t.dims
        if len(e.indexes) > len(dims):
            raise ctx.err(f"{len(e.indexes)} indexes for a {len(dims)}-dimensional array", e.pos)
        if len(e.indexes) < len(dims):
            raise ctx.err("partial indexing of a multi-dimensional array is not supported", e.pos)
        parts, checks = [], []
        stride = 1
        strides = []
        for lo, hi in reversed(dims):
            strides.append(stride)
            stride *= hi - lo + 1
        strides.reverse()
        for ix, (lo, hi), sd in zip(e.indexes, dims, strides):
            try:
                v = self.fold(ix, ctx)
                if not isinstance(v, int) or not lo <= v <= hi:
                    raise ctx.err(f"index {v} out of range {lo}..{hi}", getattr(ix, "pos", e.pos))
                parts.append(str((v - lo) * sd))
                continue
            except NotConstant:
                pass
            ic, it = self.expr(ix, ctx)
            if it.kind not in ("int", "enum", "opaque"):
                raise ctx.err(f"an array index must be an integer, found {it.name}", getattr(ix, "pos", e.pos))
            span = ctx.counted[ix.name][2] if isinstance(ix, A.Name) and ix.name in ctx.counted else None
            if span is not None and lo <= span[0] and span[1] <= hi:
                off = f"({ic} - {lo})" if lo else ic   # a counted loop's variable inside the bounds
                parts.append(f"{off} * {sd}" if sd != 1 else off)
                continue
            if not _is_simple(ic):
                tmp = ctx.temp("i")
                ic = f"({tmp} := {ic})"
                ref = tmp
            else:
                ref = ic
            checks.append((ic, ref, lo, hi))
            off = f"({ref} - {lo})" if lo else ref
            parts.append(f"{off} * {sd}" if sd != 1 else off)
        flat = " + ".join(parts) if parts else "0"
        if checks:
            conds = []
            for ic, ref, lo, hi in checks:
                conds.append(f"{lo} <= {ic} <= {hi}")
            if len(checks) == 1:
                ic, ref, lo, hi = checks[0]
                idx = f"({flat} if {lo} <= {ic} <= {hi} else _oob({ref}, {lo}, {hi}))"
            else:
                oob = "_oob2(" + ", ".join(f"({ref}, {lo}, {hi})" for _, ref, lo, hi in checks) + ")"
                idx = f"({flat} if {' and '.join(conds)} else {oob})"
        else:
            idx = flat
        return LV("item", t.elem, code, idx)

    def _string_byte(self, base, t, e, ctx) -> LV:
        """``s[i]``: byte i (from 0) of a STRING as a BYTE (a WORD of a WSTRING), as CODESYS reads
        and writes it; the index runs over the declared length (past the text it reads 0)."""
        if len(e.indexes) != 1:
            raise ctx.err("a STRING takes one index", e.pos)
        ic, it = self.expr(e.indexes[0], ctx)
        if it.kind not in ("int", "opaque"):
            raise ctx.err(f"a STRING index must be an integer, found {it.name}", e.pos)
        if not _is_simple(ic):
            tmp = ctx.temp("i")
            ctx.pre.append(f"{tmp} = {ic}")
            ic = tmp
        return LV("strbyte", T.ELEMENTARY["WORD" if t.wide else "BYTE"], base, ic, t.length)

    def vla_code(self, base) -> str:
        """The run-time Vla object behind an ARRAY[*] place (a VAR_IN_OUT holds it by reference)."""
        return base.a if base.kind == "deref" else base.get()

    def _vla_item(self, base, t, e, ctx) -> LV:
        if len(e.indexes) != t.ndims:
            raise ctx.err(f"{len(e.indexes)} indexes for a {t.ndims}-dimensional {t.name}", e.pos)
        codes = []
        for ix in e.indexes:
            ic, it = self.expr(ix, ctx)
            if it.kind not in ("int", "enum", "opaque"):
                raise ctx.err(f"an array index must be an integer, found {it.name}", getattr(ix, "pos", e.pos))
            codes.append(ic)
        vla = self.vla_code(base)
        if not _is_simple(vla):
            tmp = ctx.temp("v")
            ctx.pre.append(f"{tmp} = {vla}")
            vla = tmp
        return LV("item", t.elem, f"{vla}.c", f"{vla}.ix({', '.join(codes)})")

    # ------------------------------------------------------------------ expressions
    def expr(self, e, ctx):
        m = getattr(self, "ex_" + type(e).__name__, None)
        if m is None:
            raise ctx.err(f"unexpected {type(e).__name__} in an expression", getattr(e, "pos", None))
        return m(e, ctx)

    def ex_Lit(self, e, ctx):
        k = e.kind
        if k == "bool":
            return ("True" if e.value else "False"), T.BOOL
        if k == "int":
            if e.type:
                t = self._lit_type(e, ctx)
                if t.kind == "bool":
                    return ("True" if e.value else "False"), T.BOOL
                if t.kind == "real":
                    return repr(float(e.value)), t
                if t.kind == "enum":
                    return str(e.value), t
                self._check_in_range(e.value, t, ctx, e.pos)
                return repr(t.wrap(e.value) if t.kind == "int" else e.value), t
            return repr(e.value), T.ANY_INT
        if k == "real":
            t = self._lit_type(e, ctx) if e.type else T.ANY_REAL
            return repr(float(e.value)), t
        if k == "time":
            t = T.ELEMENTARY[e.type]
            return repr(int(e.value) & t.mask), t
        if k == "string":
            return repr(e.value), T.StringT(max(len(e.value), 1), e.type == "WSTRING")
        if k == "enum":
            et = self.sym.types.get(e.type)
            if not isinstance(et, T.EnumT):
                raise ctx.err(f"unknown enumeration type '{e.type}'", e.pos)
            if e.value not in et.values:
                raise ctx.err(f"'{et.name}' has no value '{e.value}'", e.pos)
            return str(et.values[e.value]), et
        if k == "date":
            return repr(e.value), T.ELEMENTARY[e.type]
        raise ctx.err(f"unsupported literal {e.value!r}", e.pos)

    def _lit_type(self, e, ctx):
        t = T.ELEMENTARY.get(e.type) or self.sym.types.get(e.type)
        if t is None:
            raise ctx.err(f"unknown type '{e.type}' in a typed literal", e.pos)
        return t

    def _as_value(self, lv: LV, ctx, pos):
        if lv.extra and isinstance(lv.extra, tuple):
            raise ctx.err("a method or action is not a value (missing '()')", pos)
        if lv.kind == "prop" and not lv.extra.has_get:
            raise ctx.err(f"property '{lv.b}' has no GET accessor", pos)
        return lv.get(), lv.type

    def ex_Name(self, e, ctx):
        r = self.lookup(e.name, ctx, e.pos)
        if isinstance(r, LV):
            return self._as_value(r, ctx, e.pos)
        if r is None:
            if e.name.upper() == "NULL":  # ed. 3 reference literal; not a keyword, CODESYS code uses the name
                return "None", T.NULL
            lv = self.unknown_name(e, ctx)
            return lv.get(), lv.type
        raise ctx.err(f"'{e.name}' is not a value", e.pos)

    def ex_Member(self, e, ctx):
        return self._as_value(self.member(e, ctx), ctx, e.pos)

    def ex_Index(self, e, ctx):
        return self._as_value(self.index(e, ctx), ctx, e.pos)

    def ex_Deref(self, e, ctx):
        return self._as_value(self.lvalue(e, ctx), ctx, e.pos)

    def ex_This(self, e, ctx):
        if not isinstance(ctx.owner, T.PouT):
            raise ctx.err("THIS^ outside a function block", e.pos)
        return "s", ctx.owner

    def ex_Super(self, e, ctx):
        raise ctx.err("SUPER^ can only be used for calls", e.pos)

    def ex_Call(self, e, ctx):
        return self.call(e, ctx)

    def ex_ArrayInit(self, e, ctx):
        raise ctx.err("an array initialiser is only allowed in a declaration", e.pos)

    def ex_Unary(self, e, ctx):
        code, t = self.expr(e.operand, ctx)
        if t.kind == "opaque":
            return code, t
        if e.op == "NOT":
            if t.kind == "bool":
                return f"(not {code})", T.BOOL
            if t.kind == "int":
                if t.signed or t is T.ANY_INT:
                    return f"(~{code})", t
                return f"(~{code} & {t.mask})", t
            raise ctx.err(f"NOT of a {t.name}", e.pos)
        if e.op == "-":
            if t.kind == "int":
                return wrap(f"-{code}", t), t
            if t.kind == "real":
                return f"(-{code})", t
            raise ctx.err(f"unary minus of a {t.name}", e.pos)
        return code, t

    def ex_Binary(self, e, ctx):
        op = e.op
        if op == "OR":
            changed = self._any_differs(e, ctx)
            if changed is not None:
                return changed, T.BOOL
        lc, lt = self.expr(e.left, ctx)
        rc, rt = self.expr(e.right, ctx)
        if lt.kind == "opaque" or rt.kind == "opaque":
            return self._opaque_binary(op, lc, rc, lt, rt)
        if lt.kind == "date" or rt.kind == "date":
            return self._date_binary(op, lc, rc, lt, rt, ctx, e)
        if op in ("AND", "OR", "XOR", "AND_THEN", "OR_ELSE"):
            if lt.kind == "bool" and rt.kind == "bool":
                py = {"AND": "&", "OR": "|", "XOR": "!=", "AND_THEN": "and", "OR_ELSE": "or"}[op]
                return f"({lc} {py} {rc})", T.BOOL
            if lt.kind == "int" and rt.kind == "int" and op in ("AND", "OR", "XOR"):
                rtp = T.int_result(lt, rt)
                py = {"AND": "&", "OR": "|", "XOR": "^"}[op]
                return f"({lc} {py} {rc})", rtp
            raise ctx.err(f"{op} of {lt.name} and {rt.name}", e.pos)
        if op in ("=", "<>", "<", ">", "<=", ">="):
            py = {"=": "==", "<>": "!=", "<": "<", ">": ">", "<=": "<=", ">=": ">="}[op]
            if lt.kind in ("pointer", "interface", "ref") or rt.kind in ("pointer", "interface", "ref"):
                if op in ("=", "<>"):
                    if rc == "0":
                        rc = "None"
                    if lc == "0":
                        lc = "None"
                    if "None" in (lc, rc):
                        return f"({lc} {'is' if op == '=' else 'is not'} {rc})", T.BOOL
                    return f"({lc} {py} {rc})", T.BOOL
                raise ctx.err(f"'{op}' on pointers is not supported", e.pos)
            self._comparable(lt, rt, ctx, e)
            return f"({lc} {py} {rc})", T.BOOL
        if op in ("+", "-") and lt.kind == "pointer" and rt.kind == "int" and not isinstance(lt, T.RefToT):
            # byte-level pointer arithmetic, allowed in steps of the element size
            size = T.sizeof(lt.base) or 1
            return f"_padd({lc}, {rc if op == '+' else '-(' + rc + ')'}, {size})", lt
        if op in ("+", "-", "*", "/", "MOD", "**"):
            if lt.kind == "string" or rt.kind == "string":
                raise ctx.err(f"'{op}' on strings (use CONCAT)", e.pos)
            if lt.kind == "enum":
                lt = lt.base
            if rt.kind == "enum":
                rt = rt.base
            if not (lt.is_num and rt.is_num):
                raise ctx.err(f"'{op}' on {lt.name} and {rt.name}", e.pos)
            if op == "**":
                rtp = T.LREAL if T.LREAL in (lt, rt) else T.REAL
                return f"_expt({lc}, {rc})", rtp
            if lt.kind == "real" or rt.kind == "real":
                rtp = T.LREAL if (lt is T.LREAL or rt is T.LREAL) else (
                    T.REAL if (lt is T.REAL or rt is T.REAL) else T.ANY_REAL)
                if op == "MOD":
                    raise ctx.err("MOD needs integers", e.pos)
                return f"({lc} {op} {rc})", rtp
            # an untyped literal takes the type of the other operand (and wraps to it)
            if lt is T.ANY_INT and rt is not T.ANY_INT:
                lc, lt = self.convert(lc, lt, rt, ctx), rt
            elif rt is T.ANY_INT and lt is not T.ANY_INT:
                rc, rt = self.convert(rc, rt, lt, ctx), lt
            rtp = T.int_result(lt, rt)
            if op == "/":
                if not rtp.signed and not (lt.signed or rt.signed):
                    return f"({lc} // {rc})", rtp
                return wrap(f"_idiv({lc}, {rc})", rtp), rtp
            if op == "MOD":
                if not rtp.signed and not (lt.signed or rt.signed):
                    return f"({lc} % {rc})", rtp
                return f"_imod({lc}, {rc})", rtp
            if rtp is T.ANY_INT:
                return f"({lc} {op} {rc})", rtp
            return wrap(f"{lc} {op} {rc}", rtp), rtp
        raise ctx.err(f"unknown operator {op}", e.pos)

    def _any_differs(self, e, ctx):
        """``a0 <> b0 OR a1 <> b1 OR ...`` (edge detection compares inputs with their memories) as
        one comparison of two tuples, when every operand is a BOOL or integer variable, member or
        element at a constant index: all are read either way, none can fault or has an effect, and
        for these types tuple equality is the element-wise one. None if the chain is not such."""
        terms, node = [], e
        while isinstance(node, A.Binary) and node.op == "OR" and len(terms) <= _MAX_OR_TERMS:
            terms.append(node.right)
            node = node.left
        terms.append(node)
        if not 4 <= len(terms) <= _MAX_OR_TERMS or not all(
                isinstance(t, A.Binary) and t.op == "<>" and _plain_node(t.left) and _plain_node(t.right)
                for t in terms):
            return None
        warned = len(self.sym.warnings)
        lefts, rights = [], []
        for t in reversed(terms):
            lc, lt = self.expr(t.left, ctx)
            rc, rt = self.expr(t.right, ctx)
            if lt.kind != rt.kind or lt.kind not in ("bool", "int") or not (_PLAIN.match(lc) and _PLAIN.match(rc)):
                del self.sym.warnings[warned:]            # the general form evaluates them again
                return None
            lefts.append(lc)
            rights.append(rc)
        return f"(({', '.join(lefts)},) != ({', '.join(rights)},))"

    def _date_binary(self, op, lc, rc, lt, rt, ctx, e):
        """IEC 61131-3 date arithmetic: TOD/DT +- TIME, and DATE/TOD/DT - the same type = TIME;
        comparisons between values of one type."""
        if op in ("=", "<>", "<", ">", "<=", ">="):
            if lt.kind != rt.kind or lt.name != rt.name:
                raise ctx.err(f"comparison of {lt.name} and {rt.name}", e.pos)
            py = {"=": "==", "<>": "!=", "<": "<", ">": ">", "<=": "<=", ">=": ">="}[op]
            return f"({lc} {py} {rc})", T.BOOL
        if op == "-" and lt.kind == rt.kind == "date" and lt.name == rt.name:
            diff = f"({lc} - {rc})" if lt.unit_ms == 1 else f"({lc} - {rc}) * {lt.unit_ms}"
            return wrap(diff, lt.duration), lt.duration
        if op in ("+", "-") and lt.kind == "date" and lt.family != "date" and getattr(rt, "is_time", False) \
                or op == "+" and rt.kind == "date" and rt.family != "date" and getattr(lt, "is_time", False):
            d, dc, tc = (lt, lc, rc) if lt.kind == "date" else (rt, rc, lc)
            step = tc if d.unit_ms == 1 else f"_idiv({tc}, {d.unit_ms})"
            return f"(({dc} {op} {step}) & {d.mask})", d
        allowed = "TOD/DT/LTOD/LDT +- TIME, and the difference of two DATEs, TODs or DTs"
        raise ctx.err(f"'{op}' on {lt.name} and {rt.name} (allowed: {allowed})", e.pos)

    def _opaque_binary(self, op, lc, rc, lt, rt):
        if op in ("=", "<>", "<", ">", "<=", ">=", "AND_THEN", "OR_ELSE"):
            t = T.BOOL
        elif op in ("AND", "OR", "XOR") and (lt.kind == "bool" or rt.kind == "bool"):
            t = T.BOOL
        else:
            t = lt if lt.kind == "opaque" else rt
        py = {"=": "==", "<>": "!=", "MOD": "%", "AND": "&", "OR": "|", "XOR": "^", "AND_THEN": "and",
              "OR_ELSE": "or"}.get(op, op)
        return f"({lc} {py} {rc})", t

    def _comparable(self, a, b, ctx, e):
        ka, kb = a.kind, b.kind
        if ka == kb:
            if ka == "enum" and a is not b:
                raise ctx.err(f"comparison of {a.name} and {b.name}", e.pos)
            return
        num = ("int", "real", "enum")
        if ka in num and kb in num:
            return
        raise ctx.err(f"comparison of {a.name} and {b.name}", e.pos)
