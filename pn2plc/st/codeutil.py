"""Shared pieces of code generation: the context, assignable places, integer wrapping."""

from __future__ import annotations

from pn2plc.st import types as T
from pn2plc.st.errors import StError
from pn2plc.st.values import f32

_SIMPLE = frozenset("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.")


class Ctx:
    """Where code is being generated: POU, local scope, function kind."""

    def __init__(self, comp, owner, where, file, kind, locals_=None):
        self.comp = comp
        self.owner = owner          # PouT, FuncT, or None (global initialisers)
        self.where = where          # POU name for messages ("FB.METHOD")
        self.file = file
        self.kind = kind            # body, method, func, get, set, action, init, read, cond
        self.locals = dict(locals_ or {})
        self.pos = (0, 0)
        self.pre = []               # lines to run before the current statement
        self.tmp = 0
        self.ret_expr = None        # what RETURN returns
        self.loops = []             # stack of (kind, continue-code lines)
        self.method = None
        self.counted = {}           # FOR variable of an enclosing counted loop -> (local, type, value span)
        self.arrays = None          # in a body that calls nothing: array attribute of s -> its local
        self.rebound = set()        # arrays the body assigns whole before reaching an element

    def err(self, msg, pos=None):
        p = pos or self.pos
        return StError(msg, file=self.file, line=p[0] if p else None, column=p[1] if p else None,
                       pou=self.where)

    def temp(self, prefix="t"):
        self.tmp += 1
        return f"_{prefix}{self.tmp}"


class LV:
    """An assignable place: how to read it, write it and take its address."""

    def __init__(self, kind, type, a, b=None, extra=None):
        self.kind, self.type, self.a, self.b, self.extra = kind, type, a, b, extra

    def get(self):
        k = self.kind
        if k == "attr":
            return f"{self.a}.{self.b}"
        if k == "local":
            return self.a
        if k == "item":
            return f"{self.a}[{self.b}]"
        if k == "deref":
            return f"{self.a}.get()"
        if k == "prop":
            return f"{self.a}.pget_{self.b}()"
        if k == "bit":
            return f"((({self.a.get()}) >> {self.b}) & 1 == 1)"
        if k == "strbyte":
            return f"_s_byte({self.a.get()}, {self.b}, {self.extra})"
        if k in ("value", "opaque"):
            return self.a
        raise AssertionError(k)

    def set(self, v):
        k = self.kind
        if k == "attr":
            return f"{self.a}.{self.b} = {v}"
        if k == "local":
            return f"{self.a} = {v}"
        if k == "item":
            return f"{self.a}[{self.b}] = {v}"
        if k == "deref":
            return f"{self.a}.set({v})"
        if k == "prop":
            return f"{self.a}.pset_{self.b}({v})"
        if k == "bit":
            base = self.a
            m = 1 << self.b
            cur = base.get()
            return base.set(f"(({cur}) | {m}) if ({v}) else (({cur}) & {base.type.mask ^ m})")
        if k == "strbyte":
            return self.a.set(f"_s_setbyte({self.a.get()}, {self.b}, {v}, {self.extra})")
        if k == "opaque":
            return f"_no_code({self.type.name!r})"
        return None

    def ptr(self):
        k = self.kind
        if k == "attr":
            return f"_AttrPtr({self.a}, {self.b!r})"
        if k == "item":
            return f"_ItemPtr({self.a}, {self.b})"
        if k == "deref":
            return self.a
        return None


def _f32(x: float) -> float:
    return f32(x)


def _float_lit(v: float) -> str:
    if v != v:
        return "_math.nan"
    if v in (float("inf"), float("-inf")):
        return "_math.inf" if v > 0 else "(-_math.inf)"
    return repr(v)


def _is_simple(code: str) -> bool:
    return all(c in _SIMPLE for c in code) and not code[:1].isdigit() or code.lstrip("-").isdigit()


def wrap(code: str, t) -> str:
    if t is T.ANY_INT or t.kind != "int":
        return code
    if t.signed:
        h = 1 << (t.bits - 1)
        return f"((({code}) + {h} & {t.mask}) - {h})"
    return f"(({code}) & {t.mask})"
