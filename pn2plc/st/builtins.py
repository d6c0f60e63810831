"""Standard functions, compiled inline: conversions, arithmetic, selection, bit shifts, strings,
and the CODESYS operators ADR, SIZEOF, __NEW, __DELETE, __ISVALIDREF, and the
IEC 61131-3 ed. 3 REF().

A handler gets the compiler, the call node and the context, and returns (python code, type).
"""

from __future__ import annotations

import re

from pn2plc.st import ast as A
from pn2plc.st import types as T
from pn2plc.st.symbols import NotConstant

CONVERSION_TYPES = frozenset()
_CONV = re.compile(r"^(?:([A-Z_]+)_)?TO_([A-Z_]+)$")


def _args(comp, e, ctx, n=None, names=None):
    """Positional (or IN/IN1.. named) argument codes and types."""
    vals = []
    for a in e.args:
        if a.output:
            raise ctx.err("standard functions have no outputs", a.pos)
        vals.append(comp.expr(a.value, ctx))
    if n is not None and len(vals) != n:
        raise ctx.err(f"{_fname(e)} takes {n} argument{'s' if n != 1 else ''}, {len(vals)} given", e.pos)
    return vals


def _fname(e):
    f = e.func
    return f.name if isinstance(f, A.Name) else getattr(f, "name", "function")


def _num(t, ctx, e, what="a number"):
    if t.kind == "enum":
        return t.base
    if t.kind not in ("int", "real", "opaque"):
        raise ctx.err(f"{_fname(e)} needs {what}, found {t.name}", e.pos)
    return t


def _common(types):
    out = types[0]
    for t in types[1:]:
        if out.kind == "opaque" or t.kind == "opaque":
            continue
        if out.kind == "real" or t.kind == "real":
            out = T.LREAL if T.LREAL in (out, t) else (T.REAL if T.REAL in (out, t) else T.ANY_REAL)
        elif out.kind == "int" and t.kind == "int":
            out = T.int_result(out, t)
        elif out.kind != t.kind and not (out.kind in ("enum", "int") and t.kind in ("enum", "int")):
            return None
    return out


# ---------------------------------------------------------------------- numeric
def f_abs(comp, e, ctx):
    (c, t), = _args(comp, e, ctx, 1)
    t = _num(t, ctx, e)
    return (T_wrap(f"abs({c})", t), t)


def T_wrap(code, t):
    from pn2plc.st.codeutil import wrap
    return wrap(code, t)


def _math(fn):
    def handler(comp, e, ctx):
        (c, t), = _args(comp, e, ctx, 1)
        _num(t, ctx, e)
        rt = t if t.kind == "real" and t is not T.ANY_REAL else (T.LREAL if t is T.LREAL else T.REAL)
        return f"_math.{fn}({c})", rt
    return handler


def f_log(comp, e, ctx):
    (c, t), = _args(comp, e, ctx, 1)
    _num(t, ctx, e)
    return f"_math.log10({c})", T.REAL if t is not T.LREAL else T.LREAL


def f_expt(comp, e, ctx):
    (a, ta), (b, tb) = _args(comp, e, ctx, 2)
    _num(ta, ctx, e)
    _num(tb, ctx, e)
    return f"_expt({a}, {b})", T.LREAL if T.LREAL in (ta, tb) else T.REAL


def f_trunc(comp, e, ctx, target=T.DINT):
    (c, t), = _args(comp, e, ctx, 1)
    _num(t, ctx, e)
    return T_wrap(f"int({c})", target), target


def f_minmax(which):
    def handler(comp, e, ctx):
        vals = _args(comp, e, ctx)
        if len(vals) < 2:
            raise ctx.err(f"{which.upper()} needs at least 2 arguments", e.pos)
        t = _common([v[1] for v in vals])
        if t is None:
            raise ctx.err(f"{which.upper()} of mixed types", e.pos)
        return f"{which}({', '.join(v[0] for v in vals)})", t
    return handler


def f_limit(comp, e, ctx):
    (lo, tl), (x, tx), (hi, th) = _args(comp, e, ctx, 3)
    t = _common([tl, tx, th])
    if t is None:
        raise ctx.err("LIMIT of mixed types", e.pos)
    return f"min(max({x}, {lo}), {hi})", t


def f_sel(comp, e, ctx):
    (g, tg), (a, ta), (b, tb) = _args(comp, e, ctx, 3)
    comp.check_bool(tg, ctx, e)
    t = _common([ta, tb]) or ta
    return f"({b} if {g} else {a})", t


def f_mux(comp, e, ctx):
    vals = _args(comp, e, ctx)
    if len(vals) < 2:
        raise ctx.err("MUX needs a selector and at least one input", e.pos)
    k, tk = vals[0]
    if tk.kind not in ("int", "opaque"):
        raise ctx.err("the MUX selector must be an integer", e.pos)
    t = _common([v[1] for v in vals[1:]]) or vals[1][1]
    items = ", ".join(f"lambda: {v[0]}" for v in vals[1:])
    return f"_mux({k}, ({items},))", t


def f_move(comp, e, ctx):
    (c, t), = _args(comp, e, ctx, 1)
    return c, t


def _shift(kind):
    def handler(comp, e, ctx):
        (a, ta), (n, tn) = _args(comp, e, ctx, 2)
        if ta.kind != "int" and ta.kind != "opaque":
            raise ctx.err(f"{kind} needs a bit string or integer", e.pos)
        t = ta if ta is not T.ANY_INT else T.DWORD
        if t.kind == "opaque":
            return f"_no_code({kind!r})", t
        bits, mask = t.bits, t.mask
        if kind == "SHL":
            return T_wrap(f"{a} << {n}", t), t
        if kind == "SHR":
            return f"(({a} & {mask}) >> {n})" if t.signed else f"({a} >> {n})", t
        if kind == "ROL":
            return T_wrap(f"_rol({a} & {mask}, {n}, {bits})", t), t
        return T_wrap(f"_ror({a} & {mask}, {n}, {bits})", t), t
    return handler


T.DWORD = T.ELEMENTARY["DWORD"]


# ---------------------------------------------------------------------- conversions
def conversion(src_name, dst_name):
    dst = T.ELEMENTARY.get(dst_name)
    if dst_name in ("STRING", "WSTRING"):
        dst = T.StringT(255 if dst_name == "STRING" else 255, dst_name == "WSTRING")
    if dst is None:
        return None

    def handler(comp, e, ctx):
        (c, t), = _args(comp, e, ctx, 1)
        if src_name and src_name not in ("ANY",):
            want = T.ELEMENTARY.get(src_name)
            if src_name in ("STRING", "WSTRING"):
                if t.kind not in ("string", "opaque"):
                    raise ctx.err(f"{_fname(e)} needs a STRING, found {t.name}", e.pos)
            elif want is None:
                raise ctx.err(f"unknown conversion {_fname(e)}", e.pos)
            elif t.kind not in (want.kind, "opaque", "enum") and not (t is T.ANY_INT and want.kind == "real") \
                    and not (t.kind == "int" and want.kind == "int"):
                raise ctx.err(f"{_fname(e)} needs a {src_name}, found {t.name}", e.pos)
        return convert_value(c, t, dst, ctx), dst
    return handler


def convert_value(c, t, dst, ctx):
    sk, dk = t.kind, dst.kind
    if sk == "opaque":
        return c
    if dk == "string":
        if sk == "string":
            return c
        return f"_to_string({c}, {t.name!r})"
    if sk == "string":
        if dk == "int":
            return T_wrap(f"_string_to_num({c})", dst)
        if dk == "real":
            return f"float(_string_to_num({c}, False))"
        if dk == "bool":
            return f"({c}.strip().upper() == 'TRUE')"
        raise ctx.err(f"cannot convert STRING to {dst.name}")
    if dk == "bool":
        return f"({c} != 0)"
    if dk == "int":
        if sk == "bool":
            return f"(1 if {c} else 0)"
        if sk == "real":
            return T_wrap(f"_real_to_int({c})", dst)
        return T_wrap(c, dst) if t is T.ANY_INT or t.kind != "int" or t.lo < dst.lo or t.hi > dst.hi else c
    if dk == "real":
        if sk == "bool":
            return f"(1.0 if {c} else 0.0)"
        return f"float({c})"
    if dk == "date":
        if sk == "date":
            return _date_to_date(c, t, dst, ctx)
        if sk in ("int", "enum"):
            return f"(({c}) & {dst.mask})"
        if sk == "real":
            return f"(_real_to_int({c}) & {dst.mask})"
    raise ctx.err(f"cannot convert {t.name} to {dst.name}")


def _date_to_date(c, t, dst, ctx):
    """DT_TO_DATE (midnight of the day), DT_TO_TOD (the time of day), DATE_TO_DT, and the
    long/short forms of each (the unit changes: seconds or milliseconds)."""
    if t.name == dst.name:
        return c
    if t.family != dst.family and (t.family, dst.family) not in (("dt", "date"), ("dt", "tod"), ("date", "dt")):
        raise ctx.err(f"cannot convert {t.name} to {dst.name}")
    ms = c if t.unit_ms == 1 else f"{c} * {t.unit_ms}"
    if dst.family == "date" and t.family != "date":
        ms = f"({ms}) // 86400000 * 86400000"
    elif dst.family == "tod" and t.family == "dt":
        ms = f"({ms}) % 86400000"
    return f"(({ms}) // {dst.unit_ms} & {dst.mask})" if dst.unit_ms != 1 else f"(({ms}) & {dst.mask})"


def f_concat_date_tod(comp, e, ctx):
    """CONCAT_DATE_TOD(DATE, TOD) : DT (and CONCAT_LDATE_LTOD : LDT)."""
    (d, dt), (tod, tt) = _args(comp, e, ctx, 2)
    long_form = _fname(e) == "CONCAT_LDATE_LTOD"
    want_d, want_t = ("LDATE", "LTOD") if long_form else ("DATE", "TIME_OF_DAY")
    if dt.name != want_d or tt.name != want_t:
        raise ctx.err(f"{_fname(e)} needs a {want_d} and a {want_t}, found {dt.name} and {tt.name}", e.pos)
    res = T.ELEMENTARY["LDT" if long_form else "DT"]
    if long_form:
        return f"(({d} + {tod}) & {res.mask})", res
    return f"(({d} + {tod} // 1000) & {res.mask})", res


# ---------------------------------------------------------------------- strings
def _str_args(comp, e, ctx, kinds):
    vals = _args(comp, e, ctx, len(kinds))
    for (c, t), k in zip(vals, kinds):
        if k == "s" and t.kind not in ("string", "opaque"):
            raise ctx.err(f"{_fname(e)} needs a STRING, found {t.name}", e.pos)
        if k == "i" and t.kind not in ("int", "opaque"):
            raise ctx.err(f"{_fname(e)} needs an integer, found {t.name}", e.pos)
    return [c for c, _ in vals], vals


def f_len(comp, e, ctx):
    (c,), _ = _str_args(comp, e, ctx, "s")
    return f"len({c})", T.INT


def f_concat(comp, e, ctx):
    vals = _args(comp, e, ctx)
    for c, t in vals:
        if t.kind not in ("string", "opaque"):
            raise ctx.err(f"CONCAT needs STRINGs, found {t.name}", e.pos)
    return "(" + " + ".join(c for c, _ in vals) + ")", T.StringT(255)


def _strfn(py, kinds, rtype):
    def handler(comp, e, ctx):
        codes, _ = _str_args(comp, e, ctx, kinds)
        return f"{py}({', '.join(codes)})", rtype
    return handler


# ---------------------------------------------------------------------- memory
def f_adr(comp, e, ctx):
    if len(e.args) != 1 or e.args[0].output:
        raise ctx.err("ADR takes one variable", e.pos)
    arg = e.args[0].value
    if isinstance(arg, A.Lit):
        code, t = comp.expr(arg, ctx)       # ADR('text'): the address of a constant
        return f"_ItemPtr([{code}], 0)", T.PointerT(t)
    if isinstance(arg, A.This):  # ADR(THIS^): an FB hands its own address on (e.g. to register itself)
        code, t = comp.expr(arg, ctx)
        return f"_ObjPtr({code})", T.PointerT(t)
    lv = comp.lvalue(arg, ctx)
    if lv.type.kind == "opaque":
        return lv.get(), T.PointerT(lv.type)
    p = lv.ptr()
    if p is None:
        if lv.kind == "local":
            raise ctx.err("ADR of a function/method local is not supported (declare it in the FB)", e.pos)
        raise ctx.err("ADR needs a variable", e.pos)
    return p, T.PointerT(lv.type)


def f_ref(comp, e, ctx):
    """IEC 61131-3 ed. 3 REF(): the reference to a variable (never to a constant)."""
    if len(e.args) != 1 or e.args[0].output or not isinstance(e.args[0].value, (A.Name, A.Member, A.Index,
                                                                                 A.Deref)):
        raise ctx.err("REF takes one variable", e.pos)
    root = e.args[0].value
    while isinstance(root, (A.Member, A.Index)):  # an element of a constant is constant too
        root = root.obj
    lv = comp.lvalue(root, ctx)
    if getattr(lv, "const", False):
        raise ctx.err(f"REF of the constant '{lv.const}'", e.pos)
    code, t = f_adr(comp, e, ctx)
    return code, T.RefToT(t.base)


def f_sizeof(comp, e, ctx):
    if len(e.args) != 1:
        raise ctx.err("SIZEOF takes one argument", e.pos)
    v = e.args[0].value
    t = None
    if isinstance(v, A.Name):
        r = comp.lookup(v.name, ctx, v.pos)
        if isinstance(r, tuple) and r[0] == "type":
            t = r[1]
        elif v.name in T.ELEMENTARY:
            t = T.ELEMENTARY[v.name]
    if t is None:
        _, t = comp.expr(v, ctx)
    return str(T.sizeof(t)), T.UDINT


def f_new(comp, e, ctx):
    if not 1 <= len(e.args) <= 2:
        raise ctx.err("__NEW takes a type and an optional count", e.pos)
    v = e.args[0].value
    if not isinstance(v, A.Name):
        raise ctx.err("__NEW needs a type name", e.pos)
    t = T.ELEMENTARY.get(v.name)
    if t is None:
        r = comp.lookup(v.name, ctx, v.pos)
        if isinstance(r, tuple) and r[0] == "type":
            t = r[1]
        elif v.name in ("STRING", "WSTRING"):
            t = T.StringT()
    if t is None:
        raise ctx.err(f"__NEW: unknown type '{v.name}'", e.pos)
    if len(e.args) == 2:
        n, tn = comp.expr(e.args[1].value, ctx)
        el = comp.default_code(t, ctx)
        if t.kind in ("struct", "fb"):
            return f"_ItemPtr([{el} for _ in range({n})], 0)", T.PointerT(t)
        return f"_ItemPtr([{el}] * _new_count({n}), 0)", T.PointerT(t)
    if t.kind in ("struct", "fb"):
        return f"_ObjPtr({comp.default_code(t, ctx)})", T.PointerT(t)
    return f"_ItemPtr([{comp.default_code(t, ctx)}], 0)", T.PointerT(t)


def f_delete(comp, e, ctx):
    if len(e.args) != 1:
        raise ctx.err("__DELETE takes one pointer", e.pos)
    lv = comp.lvalue(e.args[0].value, ctx)
    if lv.type.kind != "pointer":
        raise ctx.err("__DELETE needs a pointer variable", e.pos)
    ctx.pre.append(lv.set("None"))
    return "", T.VOID


def f_isvalidref(comp, e, ctx):
    if len(e.args) != 1:
        raise ctx.err("__ISVALIDREF takes one reference", e.pos)
    lv = comp.lvalue(e.args[0].value, ctx)
    if getattr(lv, "is_ref", False):
        return f"({lv.extra.get()} is not None)", T.BOOL
    return f"({lv.get()} is not None)", T.BOOL


def f_time(comp, e, ctx):
    """CODESYS TIME(): the time since the PLC started (here the runtime's simulated clock)."""
    if e.args:
        raise ctx.err("TIME() takes no arguments", e.pos)
    return f"(_rt.time_ms & {T.TIME.mask})", T.TIME


def _bound(upper):
    """LOWER_BOUND(arr, dim) / UPPER_BOUND(arr, dim): constant for a declared array, read from
    the caller's array for an ARRAY[*] parameter."""
    def handler(comp, e, ctx):
        name = "UPPER_BOUND" if upper else "LOWER_BOUND"
        if len(e.args) != 2 or any(a.output for a in e.args):
            raise ctx.err(f"{name} takes an array and a dimension", e.pos)
        lv = comp.lvalue(e.args[0].value, ctx)
        t = lv.type
        if t.kind == "opaque":
            return f"_no_code({name!r})", T.OpaqueT(name)
        if t.kind not in ("array", "vla"):
            raise ctx.err(f"{name} needs an array, found {t.name}", e.pos)
        try:
            dim = comp.fold(e.args[1].value, ctx)
        except NotConstant:
            dim = None
        ndims = t.ndims if t.kind == "vla" else len(t.dims)
        if not isinstance(dim, int) or not 1 <= dim <= ndims:
            raise ctx.err(f"{name}: the dimension must be a constant 1..{ndims}", e.pos)
        if t.kind == "array":
            return str(t.dims[dim - 1][1 if upper else 0]), T.DINT
        return f"{comp.vla_code(lv)}.bound({dim}, {upper})", T.DINT
    return handler


def _interface_arg(comp, a, ctx, what):
    code, t = comp.expr(a.value, ctx)
    if t.kind not in ("interface", "fb", "opaque"):
        raise ctx.err(f"{what} needs an interface reference, found {t.name}", a.pos)
    return code, t


def _query_args(comp, e, ctx, what: str, kind: str):
    """(source code, target lvalue) of __QUERYINTERFACE/__QUERYPOINTER, or None when either side's
    type is opaque (a library type not in the project: no code to run)."""
    if len(e.args) != 2 or any(a.output for a in e.args):
        raise ctx.err(f"{what} takes an interface reference and {'an' if kind == 'interface' else 'a'} "
                      f"{kind} variable", e.pos)
    src, st = _interface_arg(comp, e.args[0], ctx, what)
    target = comp.lvalue(e.args[1].value, ctx)
    if target.type.kind == "opaque" or st.kind == "opaque":
        return None
    if target.type.kind != kind:
        raise ctx.err(f"{what}: the second argument must be {'an' if kind == 'interface' else 'a'} {kind} "
                      f"variable, found {target.type.name}", e.args[1].pos)
    return src, target


def f_queryinterface(comp, e, ctx):
    """__QUERYINTERFACE(itf, itf2): itf2 := the object behind itf if it implements itf2's
    interface (TRUE), else 0 (FALSE)."""
    args = _query_args(comp, e, ctx, "__QUERYINTERFACE", "interface")
    if args is None:
        return "_no_code('__QUERYINTERFACE')", T.BOOL
    src, target = args
    itf = target.type
    classes = sorted(pt.pyclass for pt in comp.sym.pous.values() if pt.std is None and pt.implements(itf))
    tmp = ctx.temp("q")
    test = f"isinstance({tmp}, ({''.join(c + ', ' for c in classes)}))" if classes else "False"
    ctx.pre.append(f"{tmp} = {src}")
    ctx.pre.append(f"{tmp} = {tmp} if {test} else None")
    ctx.pre.append(target.set(tmp))
    return f"({tmp} is not None)", T.BOOL


def f_querypointer(comp, e, ctx):
    """__QUERYPOINTER(itf, p): p := a pointer to the object behind itf (TRUE), 0 if itf is 0."""
    args = _query_args(comp, e, ctx, "__QUERYPOINTER", "pointer")
    if args is None:
        return "_no_code('__QUERYPOINTER')", T.BOOL
    src, target = args
    tmp = ctx.temp("q")
    ctx.pre.append(f"{tmp} = {src}")
    ctx.pre.append(target.set(f"(None if {tmp} is None else _ObjPtr({tmp}))"))
    return f"({tmp} is not None)", T.BOOL


_TABLE = {
    "ABS": f_abs, "SQRT": _math("sqrt"), "LN": _math("log"), "LOG": f_log, "EXP": _math("exp"),
    "SIN": _math("sin"), "COS": _math("cos"), "TAN": _math("tan"), "ASIN": _math("asin"),
    "ACOS": _math("acos"), "ATAN": _math("atan"), "EXPT": f_expt, "TRUNC": f_trunc,
    "TRUNC_INT": lambda c, e, x: f_trunc(c, e, x, T.INT),
    "MIN": f_minmax("min"), "MAX": f_minmax("max"), "LIMIT": f_limit, "SEL": f_sel, "MUX": f_mux,
    "MOVE": f_move, "SHL": _shift("SHL"), "SHR": _shift("SHR"), "ROL": _shift("ROL"), "ROR": _shift("ROR"),
    "LEN": f_len, "CONCAT": f_concat,
    "LEFT": _strfn("_s_left", "si", T.StringT(255)), "RIGHT": _strfn("_s_right", "si", T.StringT(255)),
    "MID": _strfn("_s_mid", "sii", T.StringT(255)), "INSERT": _strfn("_s_insert", "ssi", T.StringT(255)),
    "DELETE": _strfn("_s_delete", "sii", T.StringT(255)),
    "REPLACE": _strfn("_s_replace", "ssii", T.StringT(255)), "FIND": _strfn("_s_find", "ss", T.INT),
    "ADR": f_adr, "REF": f_ref, "SIZEOF": f_sizeof, "__NEW": f_new, "__DELETE": f_delete, "__ISVALIDREF": f_isvalidref,
    "__QUERYINTERFACE": f_queryinterface, "__QUERYPOINTER": f_querypointer,
    "LOWER_BOUND": _bound(False), "UPPER_BOUND": _bound(True),
    "CONCAT_DATE_TOD": f_concat_date_tod, "TIME": f_time, "CONCAT_LDATE_LTOD": f_concat_date_tod,
}


def lookup(name):
    h = _TABLE.get(name)
    if h is not None:
        return h
    m = _CONV.match(name)
    if m:
        src, dst = m.group(1), m.group(2)
        if src is not None and src not in T.ELEMENTARY and src not in ("STRING", "WSTRING", "ANY"):
            return None
        return conversion(src, dst)
    return None
