"""IEC data types as the compiler sees them (sizes, ranges, defaults, assignability)."""

from __future__ import annotations


class Type:
    name = "?"
    kind = "?"          # bool int real time string date array pointer ref enum struct fb interface opaque void
    bits = 0
    signed = False

    def __repr__(self):
        return self.name

    @property
    def is_int(self):
        return self.kind == "int"

    @property
    def is_num(self):
        return self.kind in ("int", "real")


class Elem(Type):
    """Elementary type: BOOL, the integers and bit strings, REAL/LREAL, TIME, dates."""

    def __init__(self, name, kind, bits=0, signed=False, size=0):
        self.name, self.kind, self.bits, self.signed, self.size = name, kind, bits, signed, size
        if kind == "int":
            self.lo = -(1 << (bits - 1)) if signed else 0
            self.hi = (1 << (bits - 1)) - 1 if signed else (1 << bits) - 1
            self.mask = (1 << bits) - 1

    def wrap(self, value: int) -> int:
        """The value as this type stores it (two's-complement wrap-around)."""
        v = int(value) & self.mask
        if self.signed and v > self.hi:
            v -= 1 << self.bits
        return v


def _i(name, bits, signed):
    return Elem(name, "int", bits, signed, bits // 8)


ELEMENTARY = {
    "BOOL": Elem("BOOL", "bool", 1, size=1), "BIT": Elem("BOOL", "bool", 1, size=1),
    "SINT": _i("SINT", 8, True), "INT": _i("INT", 16, True), "DINT": _i("DINT", 32, True),
    "LINT": _i("LINT", 64, True), "USINT": _i("USINT", 8, False), "UINT": _i("UINT", 16, False),
    "UDINT": _i("UDINT", 32, False), "ULINT": _i("ULINT", 64, False),
    "BYTE": _i("BYTE", 8, False), "WORD": _i("WORD", 16, False), "DWORD": _i("DWORD", 32, False),
    "LWORD": _i("LWORD", 64, False),
    "REAL": Elem("REAL", "real", 32, True, 4), "LREAL": Elem("LREAL", "real", 64, True, 8),
    # TIME is kept in milliseconds (32-bit unsigned like CODESYS); LTIME also in ms, 64-bit.
    "TIME": _i("TIME", 32, False), "LTIME": _i("LTIME", 64, False),
}
for _t in ("TIME", "LTIME"):
    ELEMENTARY[_t].is_time = True


class DateT(Elem):
    """DATE, TIME_OF_DAY, DATE_AND_TIME and their long forms: an unsigned count of ``unit_ms``
    since 1970-01-01 (dates) or since midnight (times of day). DATE and DT count seconds and TOD
    milliseconds, as CODESYS stores them (DWORD); the long forms count milliseconds like LTIME."""

    def __init__(self, name, bits, unit_ms, family, duration):
        super().__init__(name, "date", bits, False, bits // 8)
        self.lo, self.hi, self.mask = 0, (1 << bits) - 1, (1 << bits) - 1
        self.unit_ms = unit_ms
        self.family = family        # 'date', 'tod' or 'dt'
        self.duration = duration    # the duration type of a difference (TIME or LTIME)


for _names, _bits, _unit, _fam, _dur in ((("DATE", "D"), 32, 1000, "date", "TIME"),
                                          (("TIME_OF_DAY", "TOD"), 32, 1, "tod", "TIME"),
                                          (("DATE_AND_TIME", "DT"), 32, 1000, "dt", "TIME"),
                                          (("LDATE", "LD"), 64, 1, "date", "LTIME"),
                                          (("LTOD", "LTIME_OF_DAY"), 64, 1, "tod", "LTIME"),
                                          (("LDT", "LDATE_AND_TIME"), 64, 1, "dt", "LTIME")):
    _dt = DateT(_names[0], _bits, _unit, _fam, ELEMENTARY[_dur])
    for _n in _names:
        if _n not in ("D", "LD"):          # D# / LD# are literal prefixes, not type names
            ELEMENTARY[_n] = _dt
DATE_TYPES = {"D": ELEMENTARY["DATE"], "DATE": ELEMENTARY["DATE"], "LD": ELEMENTARY["LDATE"],
              "LDATE": ELEMENTARY["LDATE"], "TOD": ELEMENTARY["TOD"], "TIME_OF_DAY": ELEMENTARY["TOD"],
              "LTOD": ELEMENTARY["LTOD"], "LTIME_OF_DAY": ELEMENTARY["LTOD"], "DT": ELEMENTARY["DT"],
              "DATE_AND_TIME": ELEMENTARY["DT"], "LDT": ELEMENTARY["LDT"], "LDATE_AND_TIME": ELEMENTARY["LDT"]}
BOOL = ELEMENTARY["BOOL"]
INT = ELEMENTARY["INT"]
DINT = ELEMENTARY["DINT"]
LINT = ELEMENTARY["LINT"]
UDINT = ELEMENTARY["UDINT"]
ULINT = ELEMENTARY["ULINT"]
REAL = ELEMENTARY["REAL"]
LREAL = ELEMENTARY["LREAL"]
TIME = ELEMENTARY["TIME"]
BITSTRINGS = frozenset({"BYTE", "WORD", "DWORD", "LWORD"})
# Widths for picking the result type of mixed integer arithmetic.
INT_RANK = {"SINT": 1, "USINT": 1, "BYTE": 1, "INT": 2, "UINT": 2, "WORD": 2, "DINT": 3, "UDINT": 3,
            "DWORD": 3, "TIME": 3, "LINT": 4, "ULINT": 4, "LWORD": 4, "LTIME": 4}


def constant_range(t: Type):
    """(lo, hi) an integer constant must lie in to be a value of ``t`` (a literal typed ``t#`` or an
    untyped one stored into ``t``); None for types whose constants are not range-checked."""
    if isinstance(t, Elem) and t.kind == "int" and not getattr(t, "is_time", False):
        return t.lo, t.hi
    return None


class AnyInt(Type):
    """The type of an untyped integer literal: it takes the type of the other operand."""
    name, kind, bits, signed = "ANY_INT", "int", 64, True
    lo, hi, mask = -(1 << 63), (1 << 64) - 1, (1 << 64) - 1

    def wrap(self, v):
        return v


class AnyReal(Type):
    name, kind, bits, signed = "ANY_REAL", "real", 64, True


ANY_INT = AnyInt()
ANY_REAL = AnyReal()


class StringT(Type):
    kind = "string"

    def __init__(self, length=80, wide=False):
        self.length, self.wide = length, wide
        self.name = ("WSTRING" if wide else "STRING") + (f"({length})" if length != 80 else "")
        self.size = (length + 1) * (2 if wide else 1)


STRING = StringT()


class ArrayT(Type):
    kind = "array"

    def __init__(self, dims, elem):
        self.dims = dims          # [(lo, hi)]
        self.elem = elem
        self.count = 1
        for lo, hi in dims:
            self.count *= hi - lo + 1
        self.name = f"ARRAY[{', '.join(f'{lo}..{hi}' for lo, hi in dims)}] OF {elem.name}"


class VlaT(Type):
    """A variable-length array parameter ``ARRAY[*, ...] OF elem``: it takes its bounds from the
    array the caller passes (values.Vla holds the elements and the bounds at run time)."""
    kind = "vla"
    size = 8

    def __init__(self, ndims, elem):
        self.ndims = ndims
        self.elem = elem
        self.name = f"ARRAY[{', '.join('*' * ndims)}] OF {elem.name}"


class PointerT(Type):
    kind = "pointer"
    size = 8

    def __init__(self, base):
        self.base = base
        self.name = f"POINTER TO {base.name}"


class RefToT(PointerT):
    """IEC 61131-3 ed. 3 ``REF_TO``: a pointer without arithmetic, set by REF() or NULL."""

    def __init__(self, base):
        super().__init__(base)
        self.name = f"REF_TO {base.name}"


def reference_compatible(src, dst) -> bool:
    """A REF_TO src may be assigned to a REF_TO dst: the same type, or an FB derived from it."""
    if src is dst or src.name == dst.name or "opaque" in (src.kind, dst.kind):
        return True
    return isinstance(src, PouT) and isinstance(dst, PouT) and src.derives_from(dst)


class RefT(Type):
    kind = "ref"
    size = 8

    def __init__(self, base):
        self.base = base
        self.name = f"REFERENCE TO {base.name}"


class EnumT(Type):
    kind = "enum"

    def __init__(self, name, values, base=None):
        self.name = name
        self.values = values      # {NAME: int} in declaration order
        self.base = base or INT
        self.size = self.base.size
        self.default = next(iter(values.values())) if values else 0


class StructT(Type):
    kind = "struct"

    def __init__(self, name):
        self.name = name
        self.fields = {}          # NAME -> (Type, VarDecl)
        self.base = None
        self.pyclass = "s_" + name.replace(".", "_")

    @property
    def size(self):
        return sum(sizeof(t) for t, _ in self.fields.values())


class PouT(Type):
    """A FUNCTION_BLOCK or PROGRAM type (the class of its instances), or a standard FB."""
    kind = "fb"

    def __init__(self, name, pou=None, std=None):
        self.name = name
        self.pou = pou            # ast.Pou, None for a standard FB
        self.std = std            # python class for a standard FB
        self.vars = {}            # NAME -> VarInfo (own and inherited)
        self.methods = {}         # NAME -> MethodInfo (own and inherited)
        self.properties = {}      # NAME -> PropInfo
        self.actions = {}         # NAME -> ast.Action
        self.base = None
        self.interfaces = []
        self.pyclass = "c_" + name.replace(".", "_")
        self.is_program = bool(pou and pou.kind == "PROGRAM")
        self.steps = {}           # SFC steps

    @property
    def size(self):
        return sum(sizeof(v.type) for v in self.vars.values()) or 1

    def implements(self, itf) -> bool:
        t = self
        while t is not None:
            for i in t.interfaces:
                if i is itf or i.extends_interface(itf):
                    return True
            t = t.base
        return False

    def derives_from(self, other) -> bool:
        t = self
        while t is not None:
            if t is other:
                return True
            t = t.base
        return False


class InterfaceT(Type):
    kind = "interface"
    size = 8

    def __init__(self, name, node=None):
        self.name = name
        self.node = node
        self.bases = []
        self.methods = {}
        self.properties = {}

    def extends_interface(self, other) -> bool:
        return any(b is other or b.extends_interface(other) for b in self.bases)


class FuncT(Type):
    kind = "function"

    def __init__(self, name, pou):
        self.name = name
        self.pou = pou
        self.params = []          # [VarInfo] inputs / in-outs in declaration order
        self.outputs = []         # [VarInfo]
        self.ret = None
        self.pyname = "f_" + name.replace(".", "_")


class OpaqueT(Type):
    """A type from a library that is not in the project: checked loosely, never executed."""
    kind = "opaque"

    def __init__(self, name):
        self.name = name
        self.size = 0


class VoidT(Type):
    name, kind = "VOID", "void"


VOID = VoidT()


class NullT(Type):
    """The type of ed. 3 NULL: assignable to a REF_TO or a pointer, nothing else."""
    name, kind = "NULL", "null"


NULL = NullT()


class VarInfo:
    __slots__ = ("name", "type", "section", "decl", "owner", "constant", "pyname", "local", "value", "framed",
                 "retain", "persistent")

    def __init__(self, name, type, section, decl=None, owner=None, constant=False, pyname=None, local=False):
        self.name, self.type, self.section, self.decl = name, type, section, decl
        self.owner, self.constant, self.local = owner, constant, local
        self.pyname = pyname or name
        self.value = None         # folded constant value when known
        self.framed = False       # a function/method local whose address is taken (kept in a frame)
        # kept by a warm restart (RETAIN or PERSISTENT) / by a cold one too (PERSISTENT); set by the
        # symbol table where the keyword has an effect: variables of programs, FBs and global lists
        self.retain = self.persistent = False


class MethodInfo:
    def __init__(self, name, node, owner):
        self.name = name
        self.node = node          # ast.Method
        self.owner = owner        # PouT or InterfaceT
        self.params = []          # [VarInfo] inputs and in-outs
        self.outputs = []
        self.locals = []
        self.ret = None
        self.pyname = "m_" + name


class PropInfo:
    def __init__(self, name, node, owner, type):
        self.name, self.node, self.owner, self.type = name, node, owner, type
        self.has_get = node.getter is not None
        self.has_set = node.setter is not None


def sizeof(t: Type) -> int:
    if isinstance(t, ArrayT):
        return t.count * sizeof(t.elem)
    return getattr(t, "size", 0) or 0


def int_result(a: Type, b: Type) -> Type:
    """Result type of integer arithmetic on ``a`` and ``b`` (an untyped literal adapts)."""
    if a is ANY_INT:
        return b
    if b is ANY_INT or a is b:
        return a
    ra, rb = INT_RANK.get(a.name, 2), INT_RANK.get(b.name, 2)
    if ra != rb:
        return a if ra > rb else b
    return a if a.signed or not b.signed else b
