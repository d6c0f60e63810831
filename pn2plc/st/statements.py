"""Code generation for statements (and the SFC hooks of a POU body)."""

from __future__ import annotations

from pn2plc.st import ast as A
from pn2plc.st import types as T
from pn2plc.st.codeutil import LV, Ctx, _is_simple, wrap
from pn2plc.st.symbols import NotConstant


class StatementsMixin:
    # ------------------------------------------------------------------ statements
    def flush(self, ind, ctx):
        for line in ctx.pre:
            self.emit(ind, line, ctx)
        ctx.pre = []

    def gen_block(self, ind, stmts, ctx):
        if any(isinstance(st, A.Label) for st in stmts):
            self.gen_jump_region(ind, stmts, ctx)
            return
        if not stmts:
            self.emit(ind, "pass", ctx)
            return
        self.emit(ind, f"_steps += {len(stmts)}", ctx, getattr(stmts[0], "pos", ctx.pos))
        for st in stmts:
            self.gen_stmt(ind, st, ctx)

    def gen_stmt(self, ind, st, ctx):
        ctx.pos = st.pos
        m = getattr(self, "st_" + type(st).__name__)
        m(ind, st, ctx)

    def st_Empty(self, ind, st, ctx):
        self.emit(ind, "pass", ctx)

    def st_Assign(self, ind, st, ctx):
        lv = self.lvalue(st.target, ctx)
        if st.op == "REF=":
            if not (isinstance(lv.type, T.RefT) or getattr(lv, "is_ref", False)):
                raise ctx.err("REF= needs a REFERENCE TO variable on the left")
            slot = lv.extra
            target = self.lvalue(st.value, ctx)
            p = target.ptr()
            if p is None:
                raise ctx.err("cannot take a reference of this expression")
            self.flush(ind, ctx)
            self.emit(ind, slot.set(p), ctx)
            return
        code, vt = self.expr(st.value, ctx)
        if lv.kind == "value":
            raise ctx.err("cannot assign to this expression")
        if st.op == ":=":
            self.check_constant_fits(st.value, lv.type, ctx)
        const = getattr(lv, "const", False) or self._constant_root(st.target, ctx)
        if const:
            raise ctx.err(f"cannot assign to the constant '{const}'")
        if st.op in ("S=", "R="):
            self.flush(ind, ctx)
            self.emit(ind, f"if {code}:", ctx)
            self.emit(ind + 1, lv.set("True" if st.op == "S=" else "False"), ctx)
            return
        t = lv.type
        self.flush(ind, ctx)
        if t.kind in ("struct", "fb") and vt.kind == t.kind:
            self.check_assignable(vt, t, ctx)
            self.emit(ind, f"{lv.get()}._assign({code})", ctx)
            return
        if t.kind == "array":
            self.check_assignable(vt, t, ctx)
            self.emit(ind, lv.set(f"_copy_value({code})"), ctx)
            if ctx.arrays is not None and lv.kind == "attr" and lv.a == "s":   # a new list in s
                if lv.b in ctx.arrays:
                    self.emit(ind, f"{ctx.arrays[lv.b]} = s.{lv.b}", ctx)
                else:
                    ctx.rebound.add(lv.b)
            return
        self.emit(ind, lv.set(self.convert(code, vt, t, ctx)), ctx)

    def _constant_root(self, target, ctx):
        """The constant a member or element assignment writes into (``a[1] := 5`` of a CONSTANT
        array, a VAR_IN_OUT CONSTANT), if any; writing through a pointer (``p^``) is not one."""
        if not isinstance(target, (A.Member, A.Index)):
            return None
        root = target
        while isinstance(root, (A.Member, A.Index)):
            root = root.obj
        if not isinstance(root, A.Name):
            return None
        lv = self.lookup(root.name, ctx, root.pos)
        return getattr(lv, "const", None) if isinstance(lv, LV) else None

    def st_CallStmt(self, ind, st, ctx):
        code, t = self.call(st.call, ctx, statement=True)
        self.flush(ind, ctx)
        if code:
            self.emit(ind, code, ctx)

    def st_If(self, ind, st, ctx):
        first = True
        depth = 0
        for cond, body in st.branches:
            code, t = self.expr(cond, ctx)
            self.check_bool(t, ctx, cond)
            if first:
                self.flush(ind, ctx)
                self.emit(ind, f"if {code}:", ctx)
            elif ctx.pre:
                self.emit(ind + depth, "else:", ctx)
                depth += 1
                self.flush(ind + depth, ctx)
                self.emit(ind + depth, f"if {code}:", ctx)
            else:
                self.emit(ind + depth, f"elif {code}:", ctx)
            self.gen_block(ind + depth + 1, body, ctx)
            first = False
        if st.orelse:
            self.emit(ind + depth, "else:", ctx, st.pos)
            self.gen_block(ind + depth + 1, st.orelse, ctx)

    def st_Case(self, ind, st, ctx):
        sel, t = self.expr(st.selector, ctx)
        self.flush(ind, ctx)
        if not _is_simple(sel):
            tmp = ctx.temp("c")
            self.emit(ind, f"{tmp} = {sel}", ctx)
            sel = tmp
        enum = t if t.kind == "enum" else None
        first = True
        for labels, body in st.branches:
            tests = []
            for lab in labels:
                if isinstance(lab, tuple):
                    lo = self.case_label(lab[0], enum, ctx)
                    hi = self.case_label(lab[1], enum, ctx)
                    tests.append(f"{lo} <= {sel} <= {hi}")
                else:
                    tests.append(f"{sel} == {self.case_label(lab, enum, ctx)}")
            self.emit(ind, f"{'if' if first else 'elif'} {' or '.join(tests)}:", ctx)
            self.gen_block(ind + 1, body, ctx)
            first = False
        if st.orelse:
            if first:
                self.gen_block(ind, st.orelse, ctx)
            else:
                self.emit(ind, "else:", ctx)
                self.gen_block(ind + 1, st.orelse, ctx)
        elif first:
            self.emit(ind, "pass", ctx)

    def case_label(self, e, enum, ctx):
        if enum is not None and isinstance(e, A.Name) and e.name in enum.values:
            return str(enum.values[e.name])
        try:
            v = self.fold(e, ctx)
        except NotConstant:
            code, t = self.expr(e, ctx)
            return code
        return repr(v)

    def fold(self, e, ctx):
        """A compile-time constant, unless a name in it is a variable visible here."""
        stack = [e]
        while stack:
            n = stack.pop()
            if isinstance(n, A.Name):
                r = self.lookup(n.name, ctx, n.pos)
                if isinstance(r, LV) and r.kind != "value":
                    raise NotConstant
            elif isinstance(n, A.Member):
                stack.append(n.obj)
            elif isinstance(n, A.Unary):
                stack.append(n.operand)
            elif isinstance(n, A.Binary):
                stack += [n.left, n.right]
        return self.sym.fold(e)

    def _loop_guard(self, ind, ctx, body=None):
        if body is not None and not body:
            self.emit(ind, "_steps += 1", ctx)       # an empty body still spends the budget
        self.emit(ind, "if _steps > _step_limit: _loop_budget()", ctx)

    def st_For(self, ind, st, ctx):
        counted = self._counted_loop(st, ctx)
        if counted is not None:
            start_line, warned = len(self.lines), len(self.sym.warnings)
            if self._gen_counted_for(ind, st, ctx, *counted):
                return
            del self.lines[start_line:], self.locs[start_line:], self.sym.warnings[warned:]
        lv = self.lvalue(st.var, ctx)
        vt = lv.type
        if vt.kind != "int":
            raise ctx.err("the FOR variable must be an integer")
        start, st_t = self.expr(st.start, ctx)
        stop, sp_t = self.expr(st.stop, ctx)
        if st.step is not None:
            step, _ = self.expr(st.step, ctx)
            try:
                step_v = self.fold(st.step, ctx)
            except NotConstant:
                step_v = None
        else:
            step, step_v = "1", 1
        self.flush(ind, ctx)
        self.emit(ind, lv.set(self.convert(start, st_t, vt, ctx)), ctx)
        if not _is_simple(stop):
            tmp = ctx.temp("e")
            self.emit(ind, f"{tmp} = {stop}", ctx)
            stop = tmp
        if step_v is None:
            tmp = ctx.temp("b")
            self.emit(ind, f"{tmp} = {step}", ctx)
            step = tmp
            cond = f"({lv.get()} <= {stop}) if {step} > 0 else ({lv.get()} >= {stop})"
        elif step_v == 0:
            raise ctx.err("FOR ... BY 0 never ends")
        else:
            cond = f"{lv.get()} {'<=' if step_v > 0 else '>='} {stop}"
        incr = lv.set(wrap(f"{lv.get()} + {step}", vt))
        self.emit(ind, f"while {cond}:", ctx)
        self._loop_guard(ind + 1, ctx, st.body)
        ctx.loops.append(("for", incr, []))
        self.gen_block(ind + 1, st.body, ctx)
        loop = ctx.loops.pop()
        self.emit(ind + 1, incr, ctx)
        self._after_loop(ind, ctx, loop)

    def _counted_loop(self, st, ctx):
        """(variable place, stop, step) when a FOR loop can run as a Python ``for`` over a range:
        constant bounds whose end plus step stays in the variable's type (so the IEC increment
        never wraps), and a body that cannot write the variable (no calls, pointers, jumps or
        nested loops, no assignment naming it). Then the variable holds the range's value in
        every iteration and the end value after the last one, as the general form computes."""
        if not isinstance(st.var, A.Name) or st.var.name in ctx.counted:
            return None
        lv = self.lvalue(st.var, ctx)
        if lv.kind not in ("attr", "local") or lv.type.kind != "int" or getattr(lv, "const", None):
            return None
        try:
            stop = self.fold(st.stop, ctx)
            step = 1 if st.step is None else self.fold(st.step, ctx)
        except NotConstant:
            return None
        if not isinstance(stop, int) or not isinstance(step, int) or step == 0 \
                or not lv.type.lo <= stop + step <= lv.type.hi:
            return None
        if not _cannot_write(st.body, st.var.name):
            return None
        return lv, stop, step

    def _gen_counted_for(self, ind, st, ctx, lv, stop, step):
        """The counted form (see _counted_loop); False if the body's code turns out to call
        generated code (a property accessor) or to go through a pointer after all.

        A body of plain assignments spends the same budget in every iteration: when the whole
        loop fits in what is left, it runs without counting and checking per iteration, and
        the variable is stored once at the end (or where a statement faults)."""
        vt = lv.type
        start, st_t = self.expr(st.start, ctx)
        self.flush(ind, ctx)
        try:
            first = self.fold(st.start, ctx)
        except NotConstant:
            first = None
        first = vt.wrap(first) if isinstance(first, int) else None
        span = None if first is None else ((first, stop) if step > 0 else (stop, first))
        k0, k, n = ctx.temp("k"), ctx.temp("k"), ctx.temp("n")
        loop_range = f"range({k0}, {stop + (1 if step > 0 else -1)}, {step})"
        self.emit(ind, lv.set(self.convert(start, st_t, vt, ctx)), ctx)
        self.emit(ind, f"{k0} = {lv.get()}", ctx)
        self.emit(ind, f"{n} = len({loop_range})", ctx)
        straight = bool(st.body) and all(isinstance(x, A.Assign) and x.op == ":=" for x in st.body)
        inner = ind
        if straight:
            per = len(st.body)
            self.emit(ind, f"if _steps + ({n} - 1) * {per} <= _step_limit:", ctx)
            fill = self._fill_idiom(st, ctx, span, step)
            if fill is not None:              # FOR i := a TO b DO x[i] := constant: a slice
                place, lo, value = fill
                first_item = f"{k0} - {lo}" if step > 0 else f"{k0} - {lo} - {n} + 1"
                self.emit(ind + 1, f"if {n}:", ctx)
                self.emit(ind + 2, f"{place}[{first_item}:{first_item} + {n}] = [{value}] * {n}", ctx)
                self.emit(ind + 2, lv.set(f"{k0} + {n} * {step}"), ctx)
                self.emit(ind + 2, f"_steps += {n}", ctx)
                self.emit(ind, "else:", ctx)
                return self._gen_general_counted(ind + 1, st, ctx, lv, k, n, loop_range, vt, span, step, True)
            self.emit(ind + 1, "try:", ctx)
            self.emit(ind + 2, f"for {k} in {loop_range}:", ctx)
            if not self._gen_counted_body(ind + 3, st, ctx, k, vt, span, None):
                return False
            self.emit(ind + 1, "except BaseException:", ctx)
            self.emit(ind + 2, lv.set(k), ctx)
            self.emit(ind + 2, f"_steps += (({k} - {k0}) // {step} + 1) * {per}", ctx)
            self.emit(ind + 2, "raise", ctx)
            self.emit(ind + 1, f"_steps += {n} * {per}", ctx)
            self.emit(ind + 1, f"if {n}:", ctx)
            self.emit(ind + 2, lv.set(f"{k} + {step}"), ctx)
            self.emit(ind, "else:", ctx)
            inner = ind + 1
        return self._gen_general_counted(inner, st, ctx, lv, k, n, loop_range, vt, span, step, straight)

    def _gen_general_counted(self, ind, st, ctx, lv, k, n, loop_range, vt, span, step, again):
        self.emit(ind, f"for {k} in {loop_range}:", ctx)
        warned = len(self.sym.warnings)
        loop = self._gen_counted_body(ind + 1, st, ctx, k, vt, span, lv)
        if not loop:
            return False
        if again:
            del self.sym.warnings[warned:]    # the same body a second time: warned once already
        self.emit(ind, "else:", ctx)
        self.emit(ind + 1, f"if {n}:", ctx)
        self.emit(ind + 2, lv.set(f"{k} + {step}"), ctx)
        self._after_loop(ind, ctx, loop)
        return True

    def _fill_idiom(self, st, ctx, span, step):
        """(list code, its lower bound, value code) when the body is one assignment of a constant
        scalar to the element of a one-dimensional array at the loop variable, inside its bounds."""
        if span is None or abs(step) != 1 or len(st.body) != 1:
            return None
        a = st.body[0]
        target = a.target
        if not (isinstance(target, A.Index) and len(target.indexes) == 1 and isinstance(target.indexes[0], A.Name)
                and target.indexes[0].name == st.var.name and isinstance(target.obj, (A.Name, A.Member))):
            return None
        place = self.lvalue(target.obj, ctx)
        t = place.type
        if place.kind not in ("attr", "local") or t.kind != "array" or len(t.dims) != 1 \
                or t.elem.kind not in ("bool", "int", "real", "enum") or getattr(place, "const", None) \
                or self._constant_root(target, ctx):
            return None
        lo, hi = t.dims[0]
        if not (lo <= span[0] and span[1] <= hi):
            return None
        try:
            self.fold(a.value, ctx)
        except NotConstant:
            return None
        code, vt = self.expr(a.value, ctx)
        if ctx.pre:
            ctx.pre = []
            return None
        value = self.convert(code, vt, t.elem, ctx)
        code = place.get()
        if ctx.arrays is not None and place.kind == "attr" and place.a == "s" and place.b not in ctx.rebound:
            code = ctx.arrays.setdefault(place.b, f"_a_{place.b}")
        return code, lo, value

    def _gen_counted_body(self, ind, st, ctx, k, vt, span, lv):
        """One iteration of a counted loop; with ``lv``, the general one that stores the variable
        and spends the budget itself. The loop record, or None if the code calls out."""
        body_start = len(self.lines)
        if lv is not None:
            self.emit(ind, lv.set(k), ctx)
            self._loop_guard(ind, ctx, st.body)
        ctx.counted[st.var.name] = (k, vt, span)
        ctx.loops.append(("counted", None, []))
        try:
            if lv is None:                    # counted outside the loop
                for x in st.body:
                    self.gen_stmt(ind, x, ctx)
            else:
                self.gen_block(ind, st.body, ctx)
        finally:
            del ctx.counted[st.var.name]
        loop = ctx.loops.pop()
        body = "\n".join(self.lines[body_start:])
        if any(call in body for call in (".pget_", ".pset_", ".get()", ".set(", "._body(")):
            return None
        return loop

    def st_While(self, ind, st, ctx):
        code, t = self.expr(st.cond, ctx)
        self.check_bool(t, ctx, st.cond)
        if ctx.pre:
            self.emit(ind, "while True:", ctx)
            self.flush(ind + 1, ctx)
            self.emit(ind + 1, f"if not ({code}): break", ctx)
        else:
            self.emit(ind, f"while {code}:", ctx)
        self._loop_guard(ind + 1, ctx, st.body)
        ctx.loops.append(("while", None, []))
        self.gen_block(ind + 1, st.body, ctx)
        self._after_loop(ind, ctx, ctx.loops.pop())

    def st_Repeat(self, ind, st, ctx):
        self.emit(ind, "while True:", ctx)
        self._loop_guard(ind + 1, ctx, st.body)
        saved = ctx.pos
        code, t = self.expr(st.cond, ctx)
        self.check_bool(t, ctx, st.cond)
        pre = ctx.pre
        ctx.pre = []
        ctx.loops.append(("repeat", (pre, code), []))
        self.gen_block(ind + 1, st.body, ctx)
        loop = ctx.loops.pop()
        ctx.pos = saved
        for line in pre:
            self.emit(ind + 1, line, ctx)
        self.emit(ind + 1, f"if {code}: break", ctx)
        self._after_loop(ind, ctx, loop)

    def st_Exit(self, ind, st, ctx):
        if not any(loop[0] != "region" for loop in ctx.loops):
            raise ctx.err("EXIT outside a loop")
        if ctx.loops[-1][0] == "region":
            self._leave_region(ind, ctx, -1, "exit")
            return
        self.emit(ind, "break", ctx)

    def st_Continue(self, ind, st, ctx):
        if not any(loop[0] != "region" for loop in ctx.loops):
            raise ctx.err("CONTINUE outside a loop")
        kind, extra, _ = ctx.loops[-1]
        if kind == "region":
            self._leave_region(ind, ctx, -2, "continue")
            return
        if kind == "for":
            self.emit(ind, extra, ctx)
        elif kind == "repeat":
            pre, code = extra
            for line in pre:
                self.emit(ind, line, ctx)
            self.emit(ind, f"if {code}: break", ctx)
        self.emit(ind, "continue", ctx)

    # ------------------------------------------------------------------ JMP and labels
    def gen_jump_region(self, ind, stmts, ctx):
        """A statement list with labels runs as a loop over its segments: ``_jN`` is the segment
        to start from; JMP sets it and restarts the loop, falling through runs the next one."""
        segments, labels = [[]], {}
        for st in stmts:
            if isinstance(st, A.Label):
                if st.name in labels or any(loop[0] == "region" and st.name in loop[1].labels for loop in ctx.loops):
                    raise ctx.err(f"label '{st.name}' is declared twice", st.pos)
                labels[st.name] = len(segments)
                segments.append([])
            else:
                segments[-1].append(st)
        region = _Region(ctx.temp("j"), labels)
        self.emit(ind, f"{region.var} = 0", ctx)
        self.emit(ind, "while True:", ctx)
        ctx.loops.append(("region", region, []))
        for k, seg in enumerate(segments):
            self.emit(ind + 1, f"if {region.var} <= {k}:", ctx)
            self.gen_block(ind + 2, seg, ctx)
        self.emit(ind + 1, "break", ctx)
        loop = ctx.loops.pop()
        # an EXIT or CONTINUE inside that belongs to a loop around this list goes on outside
        for marker, what in region.exits.items():
            self.emit(ind, f"if {region.var} == {marker}:", ctx)
            if what == "exit":
                self.st_Exit(ind + 1, None, ctx)
            else:
                self.st_Continue(ind + 1, None, ctx)
        self._after_loop(ind, ctx, loop)

    def _leave_region(self, ind, ctx, marker, what):
        region = ctx.loops[-1][1]
        region.exits.setdefault(marker, what)
        self.emit(ind, f"{region.var} = {marker}", ctx)
        self.emit(ind, "break", ctx)

    def _after_loop(self, ind, ctx, loop):
        """After a Python loop that a JMP inside left: go on leaving loops up to its target."""
        for target in loop[2]:
            self.emit(ind, f"if {target.var} <= {_PENDING}:", ctx)
            self._resume_jump(ind + 1, ctx, target)

    def _resume_jump(self, ind, ctx, target):
        """Continue the target list's loop (its variable holds -1000 - segment: decode it), or
        break out of the loop in between and let its _after_loop go on."""
        top = ctx.loops[-1]
        if top[1] is target:
            self.emit(ind, f"{target.var} = {_PENDING} - {target.var}", ctx)
            self.emit(ind, "continue", ctx)
            return
        if target not in top[2]:
            top[2].append(target)
        self.emit(ind, "break", ctx)

    def st_Jmp(self, ind, st, ctx):
        target = next((loop[1] for loop in reversed(ctx.loops)
                       if loop[0] == "region" and st.label in loop[1].labels), None)
        if target is None:
            raise ctx.err(f"unknown label '{st.label}' (a JMP goes to a label of its own statement list "
                          "or of one around it)")
        self.emit(ind, "_steps += 1", ctx)              # a backward JMP loops: it spends the budget
        self.emit(ind, "if _steps > _step_limit: _loop_budget()", ctx)
        k = target.labels[st.label]
        if ctx.loops[-1][1] is target:
            self.emit(ind, f"{target.var} = {k}", ctx)
            self.emit(ind, "continue", ctx)
            return
        self.emit(ind, f"{target.var} = {_PENDING - k}", ctx)   # pending: leave the loops in between
        self._resume_jump(ind, ctx, target)

    def st_Return(self, ind, st, ctx):
        self.emit(ind, f"return {ctx.ret_expr}" if ctx.ret_expr else "return", ctx)

    # ------------------------------------------------------------------ SFC
    def gen_sfc(self, pt, ctx):
        from pn2plc.st.sfc import build_chart
        chart = pt.pou.body.sfc
        desc = build_chart(chart, pt, ctx, self)
        self.charts[pt.name] = desc
        self.emit(2, "_sfc_run(s, s._sfc)", ctx, pt.pou.pos)
        # conditions and inline actions become methods of the class
        for i, cond in enumerate(desc.conditions):
            cctx = Ctx(self, pt, ctx.where, ctx.file, "cond")
            cctx.pos = getattr(cond, "pos", pt.pou.pos)
            code, t = self.expr(cond, cctx)
            self.check_bool(t, cctx, cond)
            self.emit(1, f"def t_{i}(s):", cctx)
            self.flush(2, cctx)
            self.emit(2, f"return {code}", cctx)
        for name, body in chart.actions.items():
            if name in pt.actions:
                continue
            actx = Ctx(self, pt, f"{pt.name}.{name}", ctx.file, "action")
            self.emit(1, f"def a_{name}(s):")
            self.gen_block(2, body.stmts, actx)
        for i, (kind, target) in enumerate(desc.bool_targets):
            actx = Ctx(self, pt, ctx.where, ctx.file, "action")
            actx.pos = target.pos
            if kind in ("bool", "int"):
                lv = self.lvalue(target, actx)
                self.emit(1, f"def q_{i}(s, v):", actx)
                self.flush(2, actx)
                self.emit(2, lv.set("v" if kind == "bool" else "(1 if v else 0)"), actx)
            else:
                code, t = self.expr(target, actx)
                self.emit(1, f"def q_{i}(s, v):", actx)
                self.flush(2, actx)
                self.emit(2, f"{code}._body()", actx)


def _cannot_write(stmts, name) -> bool:
    """True when nothing in ``stmts`` can change the variable ``name``: no call (ADR, FB, method,
    function), no pointer dereference, no jump or loop, and no assignment whose target names it."""
    stack = list(stmts)
    while stack:
        node = stack.pop()
        if isinstance(node, (A.Call, A.CallStmt, A.Deref, A.Label, A.Jmp, A.For, A.While, A.Repeat)):
            return False
        if isinstance(node, A.Assign):
            if node.op == "REF=":
                return False
            target = node.target
            while isinstance(target, (A.Member, A.Index)):
                if isinstance(target, A.Member) and target.name == name:
                    return False
                target = target.obj
            if not isinstance(target, A.Name) or target.name == name:
                return False
        if isinstance(node, list):
            stack.extend(node)
        elif isinstance(node, tuple):
            stack.extend(node)
        elif hasattr(node, "__dataclass_fields__"):
            stack.extend(getattr(node, f) for f in node.__dataclass_fields__)
    return True


_PENDING = -1000     # a region variable <= this: a JMP to segment (-1000 - value) is leaving inner loops


class _Region:
    """A statement list with labels: its segment variable, label -> segment, and the EXIT/CONTINUE
    of an outer loop that leave it (marker -1 / -2 in the variable)."""

    def __init__(self, var, labels):
        self.var = var
        self.labels = labels
        self.exits = {}                               # marker -> "exit" | "continue"
