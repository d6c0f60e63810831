"""Code generation for calls: FB instances, functions, methods, SUPER^, standard functions."""

from __future__ import annotations

from pn2plc.st import ast as A
from pn2plc.st import types as T
from pn2plc.st.codeutil import _is_simple


class CallsMixin:
    # ------------------------------------------------------------------ calls
    def call(self, e: A.Call, ctx, statement=False):
        from pn2plc.st import builtins
        f = e.func
        if isinstance(f, A.Name):
            name = f.name
            r = self.lookup(name, ctx, f.pos)
            if r is None or (isinstance(r, tuple) and r[0] == "type" and name in builtins.CONVERSION_TYPES):
                handler = builtins.lookup(name)
                if handler is not None:
                    return handler(self, e, ctx)
                if r is None:
                    self.sym.warn(f"unknown function '{name}' (from a library that is not in the project?)",
                                  ctx.file, ctx.where, e.pos)
                    for a in e.args:
                        if a.value is not None and not a.output:
                            self.expr(a.value, ctx)
                    return f"_no_code({name!r})", T.OpaqueT(name)
            if isinstance(r, tuple):
                tag = r[0]
                if tag == "func":
                    return self.call_function(r[1], e, ctx)
                if tag == "method":
                    return self.call_method(r[2], "s", e, ctx)
                if tag == "action":
                    self._no_args(e, ctx)
                    return f"s.a_{r[2]}()", T.VOID
                raise ctx.err(f"'{name}' cannot be called", e.pos)
            lv = r
        elif isinstance(f, A.Super):
            pt = ctx.owner
            if not isinstance(pt, T.PouT) or pt.base is None:
                raise ctx.err("SUPER^ needs a function block that EXTENDS another", e.pos)
            self._no_args(e, ctx)
            return f"{pt.base.pyclass}._body(s)", T.VOID
        elif isinstance(f, A.Member) and isinstance(f.obj, A.Super):
            pt = ctx.owner
            if not isinstance(pt, T.PouT) or pt.base is None:
                raise ctx.err("SUPER^ needs a function block that EXTENDS another", e.pos)
            mi = pt.base.methods.get(f.name)
            if mi is None:
                raise ctx.err(f"base '{pt.base.name}' has no method '{f.name}'", f.pos)
            return self.call_method(mi, "s", e, ctx, klass=mi.owner.pyclass)
        elif isinstance(f, A.Member) and isinstance(f.obj, A.Name) and \
                self.lookup(f.obj.name, ctx, f.pos) is None and builtins.lookup(f"{f.obj.name}.{f.name}"):
            return builtins.lookup(f"{f.obj.name}.{f.name}")(self, e, ctx)
        else:
            lv = self.lvalue(f, ctx)
        if isinstance(lv.extra, tuple):
            tag, what = lv.extra
            if tag == "method":
                return self.call_method(what, lv.a, e, ctx)
            if tag == "action":
                self._no_args(e, ctx)
                return f"{lv.a}.a_{what}()", T.VOID
        t = lv.type
        if t.kind == "opaque":
            for a in e.args:
                if a.value is not None and not a.output:
                    self.expr(a.value, ctx)
            return f"_no_code({t.name!r})", T.OpaqueT(t.name)
        if t.kind == "fb":
            if not statement:
                raise ctx.err("a function block call is a statement, not an expression", e.pos)
            return self.call_fb(lv, e, ctx)
        raise ctx.err(f"a {t.name} cannot be called", e.pos)

    def _no_args(self, e, ctx):
        if e.args:
            raise ctx.err("this call takes no arguments", e.pos)

    def call_fb(self, lv, e, ctx):
        t = lv.type
        inst = lv.get()
        if not _is_simple(inst) or inst.count(".") > 1:
            tmp = ctx.temp("f")
            ctx.pre.append(f"{tmp} = {inst}")
            inst = tmp
        outs, given = [], set()
        for a in e.args:
            if a.name is None:
                raise ctx.err(f"calls of function block '{t.name}' need named arguments (IN := ...)", a.pos)
            vi = t.vars.get(a.name)
            if vi is None:
                raise ctx.err(f"'{t.name}' has no input or output '{a.name}'", a.pos)
            if a.output:
                if vi.section != "VAR_OUTPUT":
                    raise ctx.err(f"'{a.name}' is not an output of '{t.name}'", a.pos)
                if a.value is not None:
                    outs.append((vi, a))
                continue
            given.add(vi.name)
            if vi.type.kind == "vla":
                ctx.pre.append(f"{inst}.{vi.pyname} = {self.vla_arg(vi, a, ctx)}")
                continue
            if vi.section == "VAR_IN_OUT":
                target = self.lvalue(a.value, ctx)
                p = target.ptr()
                if p is None:
                    raise ctx.err(f"VAR_IN_OUT '{a.name}' needs a variable", a.pos)
                if vi.type.kind == "fb" and not (isinstance(target.type, T.PouT)
                                                 and target.type.derives_from(vi.type)):
                    raise ctx.err(f"VAR_IN_OUT '{a.name}' of '{t.name}' takes an instance of {vi.type.name}, "
                                  f"not of {target.type.name}", a.pos)
                ctx.pre.append(f"{inst}.{vi.pyname} = {p}")
                continue
            if vi.section != "VAR_INPUT":
                raise ctx.err(f"'{a.name}' is not an input of '{t.name}'", a.pos)
            code, vt = self.expr(a.value, ctx)
            ctx.pre.append(f"{inst}.{vi.pyname} = {self.convert(code, vt, vi.type, ctx)}")
        # IEC 61131-3: a VAR_IN_OUT is connected at every call (it is a reference the call lends)
        missing = [v.name for v in t.vars.values() if v.section == "VAR_IN_OUT" and v.name not in given]
        if missing:
            raise ctx.err(f"VAR_IN_OUT '{missing[0]}' of '{t.name}' must be given at every call", e.pos)
        ctx.pre.append(f"{inst}._body()")
        for vi, a in outs:
            target = self.lvalue(a.value, ctx)
            val = f"{inst}.{vi.pyname}"
            if a.negate:
                val = f"(not {val})"
            ctx.pre.append(target.set(self.convert(val, vi.type, target.type, ctx)))
        return "", T.VOID

    def _bind_args(self, params, outputs, e, ctx, what):
        """Map call arguments to (input codes in parameter order, output bindings)."""
        values = [None] * len(params)
        outs = []
        pos_i = 0
        index = {p.name: i for i, p in enumerate(params)}
        onames = {o.name: i for i, o in enumerate(outputs)}
        for a in e.args:
            if a.output:
                if a.name not in onames:
                    raise ctx.err(f"{what} has no output '{a.name}'", a.pos)
                if a.value is not None:
                    outs.append((onames[a.name], a))
                continue
            if a.name is None:
                if pos_i >= len(params):
                    raise ctx.err(f"too many arguments for {what}", a.pos)
                i = pos_i
                pos_i += 1
            else:
                if a.name not in index:
                    raise ctx.err(f"{what} has no input '{a.name}'", a.pos)
                i = index[a.name]
                pos_i = i + 1           # CODESYS: positional arguments continue after a named one
            p = params[i]
            if p.type.kind == "vla":
                code = self.vla_arg(p, a, ctx)
            elif p.section == "VAR_IN_OUT":
                target = self.lvalue(a.value, ctx)
                code = target.ptr()
                if code is None:
                    raise ctx.err(f"VAR_IN_OUT '{p.name}' needs a variable", a.pos)
            else:
                code, vt = self.expr(a.value, ctx)
                code = self.convert(code, vt, p.type, ctx) if p.type.kind not in ("struct", "fb", "array") \
                    else f"_copy_value({code})"
            values[i] = code
        for i, p in enumerate(params):
            if values[i] is None:
                if p.section == "VAR_IN_OUT":
                    raise ctx.err(f"VAR_IN_OUT '{p.name}' of {what} must be given", e.pos)
                if p.decl is not None and p.decl.init is not None and not isinstance(
                        p.decl.init, (A.ArrayInit, A.StructInit)):
                    code, vt = self.expr(p.decl.init, ctx)
                    values[i] = self.convert(code, vt, p.type, ctx)
                else:
                    values[i] = self.default_code(p.type, ctx)
        return values, outs

    def vla_arg(self, p, a, ctx):
        """The run-time Vla for an ARRAY[*] parameter: the caller's array with its bounds, shared
        for VAR_IN_OUT, a copy for VAR_INPUT."""
        target = self.lvalue(a.value, ctx)
        t = target.type
        if t.kind == "opaque":
            return "None"
        if t.kind not in ("array", "vla") or (t.ndims if t.kind == "vla" else len(t.dims)) != p.type.ndims:
            raise ctx.err(f"'{p.name}' needs an array of {p.type.ndims} dimension"
                          f"{'s' if p.type.ndims != 1 else ''} ({p.type.name}), found {t.name}", a.pos)
        if t.elem.name != p.type.elem.name and "opaque" not in (t.elem.kind, p.type.elem.kind):
            raise ctx.err(f"'{p.name}' is {p.type.name}, found {t.name}", a.pos)
        if t.kind == "vla":
            code = self.vla_code(target)
            return code if p.section == "VAR_IN_OUT" else f"_Vla(_copy_value({code}.c), {code}.dims)"
        items = target.get() if p.section == "VAR_IN_OUT" else f"_copy_value({target.get()})"
        return f"_Vla({items}, {tuple(t.dims)!r})"

    def _finish_call(self, callcode, ret, outputs, outs, ctx, statement):
        if not outs:
            if outputs:
                return f"{callcode}[0]", ret
            return callcode, ret
        tmp = ctx.temp("r")
        ctx.pre.append(f"{tmp} = {callcode}")
        for i, a in outs:
            target = self.lvalue(a.value, ctx)
            ctx.pre.append(target.set(self.convert(f"{tmp}[{i + 1}]", outputs[i].type, target.type, ctx)))
        return (f"{tmp}[0]", ret) if not statement else ("", T.VOID)

    def call_function(self, f: T.FuncT, e, ctx, statement=False):
        values, outs = self._bind_args(f.params, f.outputs, e, ctx, f"function '{f.name}'")
        return self._finish_call(f"{f.pyname}({', '.join(values)})", f.ret, f.outputs, outs, ctx, statement)

    def call_method(self, mi: T.MethodInfo, obj, e, ctx, klass=None, statement=False):
        values, outs = self._bind_args(mi.params, mi.outputs, e, ctx, f"method '{mi.name}'")
        if klass:
            callcode = f"{klass}.{mi.pyname}({', '.join([obj] + values)})"
        else:
            callcode = f"{obj}.{mi.pyname}({', '.join(values)})"
        return self._finish_call(callcode, mi.ret, mi.outputs, outs, ctx, statement)
