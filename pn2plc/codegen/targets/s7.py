"""``--target s7``: Siemens S7-1200/1500 SCL external sources, as TIA Portal imports them.

The user adds the files under "External source files > Add new external file" and runs
"Generate blocks from source" (the README says how). Written, in this order of import:

1. one ``.udt`` per STRUCT data type (a PLC data type);
2. ``<PROGRAM>.scl``: the coordination logic as ``FUNCTION_BLOCK "<PROGRAM>"`` with
   ``{ S7_Optimized_Access := 'TRUE' }``, ``VERSION : 0.1``, its VAR_INPUT / VAR_OUTPUT /
   VAR / VAR_TEMP declarations, BEGIN, the body with every local written ``#NAME``, and the
   IEC timers as multi-instances (``TON_TIME``, ``TOF_TIME``, ``TP_TIME``; ``CTU_INT`` ...);
3. ``<PROGRAM>_DB.db``: its instance DB;
4. ``<PROGRAM>_CYCLE.scl``: a cyclic interrupt OB that calls the instance once per cycle.
   A cyclic interrupt rather than OB1 because the scan contract counts scans of a fixed
   period (``--dt``): a TON's delay is met in the scan the reference engine expects only if
   every cycle lasts the same, which OB1's free cycle does not promise. TIA Portal keeps an
   OB's cyclic time in its properties, not in the source: the OB's header comment gives it.

Flat style only (SCL has no methods, interfaces or EXTENDS), and no pointers: an instance
bound to another (``FIL1: {silo: S1}``) gets the bound instance as a VAR_IN_OUT at each call
(``bindings = "in_out"``), as an S7 programmer passes a multi-instance to the FB that works
on it. A VAR_IN_OUT has one type and SCL no EXTENDS, so an FB type whose instances bind
instances of different types is declared once per bound type (``FILLING`` for the SILO,
``FILLING_SILO_WITH_MIXER_AND_HEATER`` for the others: pn2plc.codegen.bound_type_variants),
and the user provides both blocks. The service FB types are external: the program's header lists them; TIA Portal's
"Generate blocks from source" needs them in the project first.
"""

from __future__ import annotations

from functools import lru_cache

from pn2plc.codegen.printer import StPrinter
from pn2plc.codegen.statements import Assign, Call, Case, For, If
from pn2plc.codegen.targets.base import Target, register
from pn2plc.errors import ModelError, Pn2plcError

# TIA Portal's instruction types for the IEC standard FBs (multi-instances of them).
STANDARD_FB_TYPES = {"TON": "TON_TIME", "TOF": "TOF_TIME", "TP": "TP_TIME", "CTU": "CTU_INT", "CTD": "CTD_INT",
                     "CTUD": "CTUD_INT", "R_TRIG": "R_TRIG", "F_TRIG": "F_TRIG", "RS": "RS", "SR": "SR"}
ELEMENTARY = frozenset("BOOL BYTE WORD DWORD LWORD SINT INT DINT LINT USINT UINT UDINT ULINT REAL LREAL TIME LTIME "
                       "DATE TIME_OF_DAY TOD DATE_AND_TIME DT LDT DTL STRING WSTRING CHAR WCHAR".split())
# SCL's words that IEC 61131-3 does not reserve: the block syntax of TIA Portal's external sources
# (BEGIN, REGION, the block properties), S7-SCL's declaration sections (CONST, LABEL) and the
# S7 data types that name no IEC type. TIA Portal publishes no list of reserved words that pn2plc
# could cite; these are the words its sources use as keywords. No generated name takes one.
SCL_WORDS = ("BEGIN", "REGION", "END_REGION", "ORGANIZATION_BLOCK", "END_ORGANIZATION_BLOCK", "DATA_BLOCK",
             "END_DATA_BLOCK", "GOTO", "TITLE", "VERSION", "AUTHOR", "FAMILY", "NAME", "KNOW_HOW_PROTECT",
             "CODE_VERSION1", "UNLINKED", "NETWORK", "CONST", "END_CONST", "LABEL", "END_LABEL", "VOID", "VARIANT",
             "DB_ANY", "DTL", "NIL")


@lru_cache(maxsize=1 << 16)  # a scan repeats its targets and conditions for every transition
def local_references(text: str) -> str:
    """``text`` (ST) with ``#`` before every name of a local: every identifier that is not a
    member (after ``.``) and not a called function (before ``(``). Found with the runtime's
    lexer, so strings, comments and typed literals (``T#1s``, ``E#X``) are left as they are."""
    from pn2plc.st.lexer import tokenize

    tokens = tokenize(text)
    starts = [0]
    for k, ch in enumerate(text):
        if ch == "\n":
            starts.append(k + 1)
    cuts = []
    for k, t in enumerate(tokens):
        if t.kind != "IDENT":
            continue
        before = tokens[k - 1] if k else None
        after = tokens[k + 1]
        if before is not None and before.kind == "OP" and before.value == ".":
            continue
        if after.kind == "OP" and after.value == "(":
            continue
        cuts.append(starts[t.line - 1] + t.col - 1)
    if not cuts:
        return text
    parts, last = [], 0
    for cut in cuts:
        parts += [text[last:cut], "#"]
        last = cut
    parts.append(text[last:])
    return "".join(parts)


def type_text(view_type) -> str:
    """A declaration's type in SCL: elementary types as they are, the IEC standard FBs as TIA
    Portal's instruction types, every other named type (FB, UDT) quoted."""
    kind = type(view_type).__name__
    if kind == "Array":
        dims = ", ".join(f"{lo}..{hi}" for lo, hi in view_type.ranges)
        return f"ARRAY[{dims}] OF {type_text(view_type.base)}"
    if kind == "Pointer":
        raise Pn2plcError("the s7 target has no pointers (its bindings are VAR_IN_OUT)")
    name = view_type.name
    if name.upper() in ELEMENTARY:
        return name
    return STANDARD_FB_TYPES.get(name.upper()) or f'"{name}"'


class SclPrinter(StPrinter):
    """SCL statements: every local ``#``-prefixed, in targets, values, conditions, calls and loops."""

    def assign(self, node):
        return super().assign(Assign(local_references(node.target), local_references(node.value), node.comment))

    def if_(self, node):
        branches = tuple((local_references(c), body) for c, body in node.branches)
        return super().if_(If(branches, node.orelse))

    def for_(self, node):
        return super().for_(For(local_references(node.var), local_references(str(node.start)),
                                local_references(str(node.stop)), node.body))

    def call(self, node):
        return super().call(Call(local_references(node.callee),
                                 tuple((pin, local_references(str(value))) for pin, value in node.args)))

    def case(self, node):
        return super().case(Case(local_references(node.selector), node.cases))


@register
class S7(Target):
    name = "s7"
    help = "Siemens S7-1200/1500 SCL external sources for TIA Portal (flat style only; service FBs external)"
    oop = False
    bindings = "in_out"
    vendor_pins = False  # TIA Portal's CTU/CTD take R/LD/PV/CV, the standard's pins
    service_form = None
    container = "st-files"
    # TIA Portal: block names at most 125 characters with their namespace (SIMATIC AX "AX2TIA" manual,
    # "Maximum name length for namespace and blocks"), tag names 128: the smaller one.
    identifier_limit = 125
    reserved = SCL_WORDS

    @classmethod
    def printer(cls):
        return SclPrinter

    @classmethod
    def names(cls, plan) -> dict:
        """The blocks the target adds around the coordination FB."""
        return {"fb": plan.program, "db": f"{plan.program}_DB", "ob": f"{plan.program}_CYCLE"}

    @classmethod
    def check_plan(cls, plan) -> None:
        names = cls.names(plan)
        typed = {inst.type.upper(): inst.original for inst in plan.instances}
        for role in ("db", "ob"):
            if names[role].upper() in typed:
                raise ModelError(f"the s7 target names its {'instance DB' if role == 'db' else 'cyclic OB'} "
                                 f"{names[role]}, which is an FB type of the net: rename the FB type",
                                 element=f"instance '{typed[names[role].upper()]}'", key=("type",))

    @classmethod
    def warnings(cls, plan) -> tuple:
        """The block names the target adds are held to the identifier limit too; FB types declared
        once per bound type are named, since the user's project must provide each of them."""
        said = [f"block name {name} is longer than {cls.identifier_limit} characters, the limit TIA Portal "
                f"documents" for role, name in cls.names(plan).items()
                if role != "fb" and len(name) > cls.identifier_limit]
        variants = {inst.type: inst.variant_of for inst in plan.instances if inst.variant_of}
        if variants:
            said.append(f"SCL has no inheritance and a VAR_IN_OUT takes one FB type, so FB types bound to instances "
                        f"of different types are declared once per bound type: "
                        f"{', '.join(f'{name} (the same FB as {of})' for name, of in variants.items())}; "
                        f"the project must provide each of these blocks too")
        return tuple(said)

    @classmethod
    def mapping_extra(cls, plan, options) -> dict:
        from pn2plc.model import format_duration

        names = cls.names(plan)
        # The CPU runs the OB, the OB calls the FB through its instance DB: the paths of mapping.json
        # are the FB's, reached through that DB (what verify and simulate do with the files).
        return {"entry": {"program": names["ob"], "instance": names["db"], "interval": format_duration(options.dt_ms)}}

    @classmethod
    def emit(cls, project, plan, options):
        from pn2plc.codegen.render import render, var_view
        from pn2plc.model import format_duration

        names = cls.names(plan)
        header = f"(* {project.header} *)" if project.header else ""
        pointer = f"(* {project.header.split(chr(10), 1)[0]} The project header is in {names['fb']}.scl. *)" \
            if project.header else ""

        starts = []  # the instance DB's start values: structured initialisers go there, not into
        #              the declaration (TIA Portal's DB sources give a member's start value in BEGIN)

        def declared(variables, db_starts=None):
            out = []
            for v in variables:
                initial = None if v.initial is None else local_free(v.initial)
                if initial is not None and initial.startswith("(") and db_starts is not None:
                    db_starts += start_values(v.name, initial)
                    initial = None
                out.append({**var_view(v), "type_text": type_text(v.type), "initial": initial})
            return out

        files = {}
        for dt in project.data_types:
            if type(dt).__name__ != "StructType":
                raise Pn2plcError(f"the s7 target cannot write data type {dt.name}: a PLC data type is a STRUCT")
            files[f"{dt.name}.udt"] = render("s7/udt.udt.j2", d={"name": dt.name, "members": declared(dt.members)},
                                             header=pointer)
        others = [p.name for p in project.pous if p.name != plan.program]
        if others:
            raise Pn2plcError(f"the s7 target writes the coordination FB only, not {', '.join(others)}")
        program = project.pou(plan.program)
        var_lists = [{"kind": vl.kind, "constant": vl.constant, "retain": vl.retain, "variables": declared(vl.variables, starts)}
                     for vl in program.var_lists]
        marked = render("s7/fb.scl.j2", name=names["fb"], var_lists=var_lists, body="\0", header=header)
        first_line = marked[:marked.index("\0")].count("\n") + 1
        fb_file = f"{names['fb']}.scl"
        files[fb_file] = render("s7/fb.scl.j2", name=names["fb"], var_lists=var_lists, body=program.body.text,
                                header=header) + "\n"
        files[f"{names['db']}.db"] = render("s7/instance_db.db.j2", name=names["db"], fb=names["fb"],
                                            starts=starts, header=pointer) + "\n"
        interval = format_duration(options.dt_ms)
        ob_header = (f"(* Cyclic interrupt OB: set its cyclic time to {interval} (Properties > Cyclic interrupt), "
                     f"the period the program was generated and verified for. It calls {names['db']} once per "
                     f"cycle; write the inputs of {names['fb']} into {names['db']} or pass them in the call. *)")
        files[f"{names['ob']}.scl"] = render("s7/cyclic_ob.scl.j2", name=names["ob"], db=names["db"],
                                             header=ob_header) + "\n"
        return {name: text.encode("utf-8") for name, text in files.items()}, fb_file, first_line


def start_values(path: str, initial: str) -> list:
    """``HEA2`` with ``(T_HEAT := 60.0)`` -> ``["HEA2.T_HEAT := 60.0;"]``: a structured initialiser
    as the member start values of a DB source (nested ones as longer paths). Split with the
    runtime's lexer at the top-level commas, so strings and nested parentheses stay whole."""
    from pn2plc.st.lexer import tokenize

    tokens = tokenize(initial)
    starts = [0]
    for k, ch in enumerate(initial):
        if ch == "\n":
            starts.append(k + 1)

    def offset(t):
        return len(initial) if t.kind == "EOF" else starts[t.line - 1] + t.col - 1

    if not (tokens[0].value == "(" and tokens[-2].value == ")"):
        raise Pn2plcError(f"the s7 target cannot write the start value {initial} of {path}")
    out, k = [], 1
    while k < len(tokens) - 2:
        name, assign = tokens[k], tokens[k + 1]
        if name.kind != "IDENT" or assign.value != ":=":
            raise Pn2plcError(f"the s7 target cannot write the start value {initial} of {path}")
        j, depth = k + 2, 0
        while j < len(tokens) - 2 and not (depth == 0 and tokens[j].value == ","):
            if tokens[j].value in ("(", "["):
                depth += 1
            elif tokens[j].value in (")", "]"):
                depth -= 1
            j += 1
        value = initial[offset(tokens[k + 2]):offset(tokens[j])].strip()
        member = f"{path}.{initial[offset(name):offset(assign)].strip()}"
        nested = value.startswith("(") and len(tokens) > k + 4 and tokens[k + 3].kind == "IDENT" \
            and tokens[k + 4].value == ":="
        out += start_values(member, value) if nested else [f"{member} := {value};"]
        k = j + 1
    return out


def local_free(initial: str) -> str:
    """A declaration's start value: SCL writes no ``#`` there (start values are constants)."""
    if "ADR(" in initial.upper() or "REF(" in initial.upper():
        raise Pn2plcError(f"the s7 target has no pointers: start value {initial}")
    return initial
