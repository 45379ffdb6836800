"""Translate Modelica functions (rumoca's DAE IR: SSA definitions, folds for loops) into C.

rumoca lowers a function's algorithm into SSA *definitions* (one per assignment of a value),
``for`` loops into *folds* (loop-carried parameter definitions, update definitions and output
definitions), and ``if`` statements into conditional expressions.  Each definition becomes a
C local; a fold becomes a C ``for`` loop.  Array-valued locals are supported element-wise
for the expression kinds below; anything else raises UnsupportedConstruct.
"""

from __future__ import annotations

import json

from .cgen import cnum

_BINOP = {
    "add": "+", "subtract": "-", "multiply": "*", "divide": "/",
    "less": "<", "less_equal": "<=", "greater": ">", "greater_equal": ">=",
    "equal": "==", "not_equal": "!=", "and": "&&", "or": "||",
    "elementwise_add": "+", "elementwise_subtract": "-", "elementwise_multiply": "*",
    "elementwise_divide": "/",
}
_FUN1 = {
    "abs": "fabs", "sqrt": "sqrt", "sin": "sin", "cos": "cos", "tan": "tan", "asin": "asin",
    "acos": "acos", "atan": "atan", "sinh": "sinh", "cosh": "cosh", "tanh": "tanh", "exp": "exp",
    "log": "log", "log10": "log10", "floor": "floor", "ceil": "ceil", "sign": "lg_sign",
    "integer": "floor", "noEvent": "", "no_event": "", "smooth": None,
}


class _FnCtx:
    def __init__(self, dae, fn, ctx, names):
        self.dae = dae
        self.E = dae["expressions"]
        self.types = {vt["id"]: vt["value_type"] for vt in dae.get("value_types", [])}
        self.fn = fn
        self.ctx = ctx
        self.names = names
        self.domains = {d["id"]: d for d in dae.get("domains", [])}
        self.defs = {d["ordinal"]: d for d in fn.get("definitions", [])}
        self.folds = {f["ordinal"]: f for f in fn.get("folds", [])}
        self.values = {v["ordinal"]: v for v in fn.get("values", [])}
        self.params = {p["ordinal"]: p for p in fn.get("parameters", [])}
        self.tmpn = 0
        self.helpers = set()  # (function id, output number) of the _o<k> wrappers in use
        self.pre = []  # statements the expression being generated needs before it (reductions)

    def fail(self, what, eid=None):
        span = None
        if eid is not None:
            span = (self.E[eid].get("provenance") or {}).get("span")
        self.ctx.where = f"function {self.fn['name']}"
        self.ctx.fail(what, span)

    def vtype(self, tid):
        return self.types.get(tid, {"scalar": "real", "dimensions": []})

    def dims_of_value(self, ordinal):
        return self.vtype(self.values[ordinal]["value_type"]).get("dimensions") or []

    def dims_of_param(self, ordinal):
        return self.vtype(self.params[ordinal]["value_type"]).get("dimensions") or []

    def edims(self, eid):
        return (self.E[eid].get("value_type") or {}).get("dimensions") or []

    # -- expressions ----------------------------------------------------------------------------
    def base_ref(self, eid):
        """(C pointer expression, dims) of an array-valued reference."""
        op = self.E[eid]["operation"]
        k = op["kind"]
        if k == "coordinate":
            c = op["coordinate"]
            if c["kind"] == "function_parameter":
                return f"a{c['ordinal']}", self.dims_of_param(c["ordinal"])
            self.fail(f"array reference {c['kind']}", eid)
        if k == "function_value":
            return f"d{op['definition']}", self.dims_of_value(op["value"])
        if k in ("function_fold_parameter", "function_fold_output"):
            return f"d{op['definition']}", self.edims(eid)
        self.fail(f"array-valued expression '{k}'", eid)

    def expr(self, eid, elem=None):
        """C expression (double) of expression eid; elem = flat element index for arrays."""
        e = self.E[eid]
        op = e["operation"]
        k = op["kind"]
        dims = self.edims(eid)
        if k == "literal":
            v = op["value"]
            (vk, vv), = v.items() if isinstance(v, dict) else (("real", v),)
            if vk == "boolean":
                return "1.0" if vv else "0.0"
            if vk in ("real", "integer"):
                return cnum(vv)
            if vk == "enumeration" and isinstance(vv, (int, float)):
                return cnum(vv)
            if vk == "enumeration" and isinstance(vv, dict) and "index" in vv:
                return cnum(vv["index"])
            self.fail(f"literal of kind {vk}", eid)
        if k == "coordinate":
            c = op["coordinate"]
            if c["kind"] == "function_parameter":
                pd = self.dims_of_param(c["ordinal"])
                if pd:
                    if elem is None:
                        self.fail("whole-array use of a function input", eid)
                    return f"a{c['ordinal']}[{elem}]"
                return f"a{c['ordinal']}"
            if c["kind"] == "binder":
                return f"((double)b{c['domain']}_{c['ordinal']})"
            self.fail(f"reference to {c['kind']}", eid)
        if k in ("function_value", "function_fold_parameter", "function_fold_output"):
            d = op["definition"]
            if dims:
                if elem is None:
                    self.fail("whole-array use of an array local", eid)
                return f"d{d}[{elem}]"
            return f"d{d}"
        if k == "binary":
            o = op["operator"]
            if o == "power" or o == "elementwise_power":
                return f"pow({self.expr(op['lhs'], elem)}, {self.expr(op['rhs'], elem)})"
            if o not in _BINOP:
                self.fail(f"operator {o}", eid)
            if o in ("multiply",) and (self.edims(op["lhs"]) and self.edims(op["rhs"])):
                self.fail("matrix/vector product in a function", eid)
            le = self.expr(op["lhs"], elem if self.edims(op["lhs"]) else None)
            re_ = self.expr(op["rhs"], elem if self.edims(op["rhs"]) else None)
            return f"((double)({le} {_BINOP[o]} {re_}))"
        if k == "unary":
            o = op["operator"]
            a = self.expr(op["operand"] if "operand" in op else op["argument"], elem)
            if o in ("minus", "negate", "neg"):
                return f"(-{a})"
            if o == "not":
                return f"((double)!({a}))"
            if o == "plus":
                return a
            self.fail(f"unary operator {o}", eid)
        if k == "conditional":
            ops = op["operands"]
            if len(ops) % 2 != 1:
                self.fail("conditional expression layout", eid)
            out = self.expr(ops[-1], elem)
            for i in range(len(ops) - 3, -1, -2):
                out = f"(({self.expr(ops[i])}) != 0.0 ? {self.expr(ops[i + 1], elem)} : {out})"
            return out
        if k == "index":
            bop = self.E[op["base"]]["operation"]
            if bop["kind"] == "call":
                ptr, bdims = None, self.edims(op["base"])
            else:
                ptr, bdims = self.base_ref(op["base"])
            subs = op["subscripts"]
            if len(subs) != len(bdims):
                self.fail("slice of an array in a function", eid)
            flat = "0"
            for s, dsz in zip(subs, bdims):
                if s.get("kind") != "index":
                    self.fail(f"subscript {s.get('kind')}", eid)
                flat = f"(({flat})*{dsz} + ((int)({self.expr(s['expression'])}) - 1))"
            if ptr is None:
                return self.call(op["base"], bop, flat)
            return f"{ptr}[{flat}]"
        if k == "builtin":
            return self.builtin(eid, op, elem)
        if k == "call":
            return self.call(eid, op, elem if dims else None)
        if k == "array":
            if elem is None:
                self.fail("array constructor in scalar context", eid)
            # flat element of a (possibly nested) constructor
            if isinstance(elem, int):
                sub = self._array_elem(op, eid, elem)
                return sub
            self.fail("array constructor indexed by a loop variable", eid)
        if k == "string_conversion":
            self.fail("String() inside a function", eid)
        self.fail(f"expression kind '{k}'", eid)

    def _array_elem(self, op, eid, elem):
        items = op.get("elements") or op.get("operands") or []
        dims = self.edims(eid)
        inner = 1
        for d in dims[1:]:
            inner *= d
        i, rest = divmod(elem, inner) if inner else (elem, 0)
        sub = items[i]
        if self.edims(sub):
            return self.expr(sub, rest)
        return self.expr(sub)

    def builtin(self, eid, op, elem):
        name = op["builtin"]
        args = op.get("arguments", [])
        if name in ("sum", "product", "min", "max") and len(args) == 1:
            a = args[0]
            ae = self.E[a]["operation"]
            if ae["kind"] == "comprehension":
                dom = self.domains[ae["domain"]]["domain"]["binders"]
                # standard C (no statement expressions): the reduction is accumulated by
                # statements placed before the statement that uses it (self.pre)
                outer, self.pre = self.pre, []
                body = self.expr(ae["body"])
                inner, self.pre = self.pre, outer
                acc = f"acc{len(self.pre)}_{eid}"
                init = {"sum": "0.0", "product": "1.0", "min": "INFINITY", "max": "(-INFINITY)"}[name]
                upd = {"sum": f"{acc} += v;", "product": f"{acc} *= v;", "min": f"if (v < {acc}) {acc} = v;",
                       "max": f"if (v > {acc}) {acc} = v;"}[name]
                loops = ""
                dspan = (self.domains[ae["domain"]].get("provenance") or {}).get("span")
                for b, (lo, up, st) in zip(dom, self.loop_bounds(dspan, dom, ae["domain"])):
                    var = f"b{ae['domain']}_{b['id']}"
                    cmp_ = "<=" if b.get("step", 1) > 0 else ">="
                    loops += f"for (int {var} = {lo}; {var} {cmp_} {up}; {var} += {st}) "
                self.pre.append(f"double {acc} = {init};")
                self.pre.append(f"{loops}{{ {' '.join(inner)} double v = {body}; {upd} }}")
                return acc
            n = 1
            for d in self.edims(a):
                n *= d
            if n == 0:
                self.fail(f"{name}() of an empty array", eid)
            terms = [self.expr(a, i) for i in range(n)]
            if name == "sum":
                return "(" + " + ".join(terms) + ")"
            if name == "product":
                return "(" + " * ".join(terms) + ")"
            f = "fmin" if name == "min" else "fmax"
            out = terms[0]
            for t in terms[1:]:
                out = f"{f}({out}, {t})"
            return out
        if name in ("min", "max") and len(args) == 2:
            f = "fmin" if name == "min" else "fmax"
            return f"{f}({self.expr(args[0], elem)}, {self.expr(args[1], elem)})"
        if name in ("div",) and len(args) == 2:
            return f"trunc({self.expr(args[0])} / {self.expr(args[1])})"
        if name in ("mod",) and len(args) == 2:
            return f"lg_mod({self.expr(args[0])}, {self.expr(args[1])})"
        if name in ("rem",) and len(args) == 2:
            return f"fmod({self.expr(args[0])}, {self.expr(args[1])})"
        if name in ("atan2",) and len(args) == 2:
            return f"atan2({self.expr(args[0])}, {self.expr(args[1])})"
        if name in ("smooth",) and len(args) == 2:
            return self.expr(args[1], elem)
        if name in ("noEvent", "no_event", "homotopy") and args:
            return self.expr(args[0], elem)
        if name in ("pre",):
            self.fail("pre() inside a function", eid)
        if name in ("size",) and len(args) >= 1:
            d = self.edims(args[0])
            if len(args) == 2:
                idx = self.E[args[1]]["operation"]
                if idx.get("kind") == "literal":
                    (vk, vv), = idx["value"].items()
                    return cnum(d[int(vv) - 1])
            self.fail("size() with a non-constant dimension", eid)
        if name in _FUN1 and len(args) == 1:
            f = _FUN1[name]
            if f is None:
                self.fail(f"builtin {name}", eid)
            return f"{f}({self.expr(args[0], elem)})"
        if name in ("exp", "log") and len(args) == 1:
            return f"{name}({self.expr(args[0], elem)})"
        self.fail(f"builtin {name}()", eid)

    def call(self, eid, op, elem=None):
        """A call in an expression.  A function with one scalar output is called through its
        ``_v`` wrapper; one output of a function with several (or array) outputs, the form
        rumoca gives ``(a, b) := f(x)`` and ``f(x)[i]``, through a wrapper ``_o<k>`` that calls the
        function into temporaries and returns output k (element ``elem`` of an array output)."""
        fid = op.get("function")
        if fid is None or fid not in self.names:
            self.fail("call of an unknown function", eid)
        callee = next(f for f in self.dae["functions"] if f["id"] == fid)
        nres = len(callee.get("results", []))
        single = nres == 1 and not self._fn_out_dims(callee)
        k = op.get("output", 0 if nres == 1 else None)
        if not single:
            if not isinstance(k, int) or not 0 <= k < nres:
                self.fail(f"call of {callee['name']} (several outputs) without a selected output", eid)
            odims = result_dims(self.dae, callee, self.types)[k]
            if odims and elem is None:
                self.fail(f"whole-array use of the array output of {callee['name']}", eid)
        args = self._call_args(callee, op, eid)
        if single:
            return f"{self.names[fid]}_v({', '.join(args)})"
        self.helpers.add((fid, k))
        if odims:
            args.append(f"(int)({elem})")
        return f"{self.names[fid]}_o{k}({', '.join(args)})"

    def _call_args(self, callee, op, eid):
        args = []
        for i, a in enumerate(op.get("arguments", [])):
            if isinstance(a, dict):
                a = a.get("expression", a.get("value"))
            pd = self.vtype(callee["parameters"][i]["value_type"]).get("dimensions") or []
            if pd:
                args.append(self._array_arg(a, pd, eid))
            else:
                args.append(self.expr(a))
        return args

    def _multi_call(self, dnums, ind):
        """Definitions dnums whose right-hand sides are outputs of one call of a function with
        several (or array) outputs, ``(a, b, c) := f(x)`` or ``v := f(x)``: the function is called
        once into temporaries, then the targets are set (they may be arguments of the call).
        None when they are not of that form."""
        rhs = [self.E[self.defs[d]["rhs"]] for d in dnums]
        ops = [r["operation"] for r in rhs]
        if any(o["kind"] != "call" or not isinstance(o.get("output"), int) for o in ops):
            return None
        fid = ops[0].get("function")
        key = lambda o: (o.get("function"), json.dumps(o.get("arguments")))  # noqa: E731
        if fid not in self.names or any(key(o) != key(ops[0]) for o in ops):
            return None
        outs = [o["output"] for o in ops]
        if len(set(outs)) != len(outs):
            return None
        callee = next(f for f in self.dae["functions"] if f["id"] == fid)
        if len(callee.get("results", [])) == 1 and not self._fn_out_dims(callee):
            return None
        rdims = result_dims(self.dae, callee, self.types)
        for d, k in zip(dnums, outs):
            if not 0 <= k < len(rdims) or list(self.def_dims(d)) != list(rdims[k]):
                return None
        self.pre = []
        args = self._call_args(callee, ops[0], self.defs[dnums[0]]["rhs"])
        self.tmpn += 1
        t = f"m{self.tmpn}_"
        locs, oargs = [], []
        for i, dd in enumerate(rdims):
            n = 1
            for x in dd:
                n *= x
            locs.append(f"double {t}{i}[{max(n, 1)}];" if dd else f"double {t}{i};")
            oargs.append(f"{t}{i}" if dd else f"&{t}{i}")
        out = [f"{ind}{{ {' '.join(locs)}", f"{ind}  {self.names[fid]}({', '.join(args + oargs)});"]
        for d, k in zip(dnums, outs):
            if rdims[k]:
                out.append(f"{ind}  memcpy(d{d}, {t}{k}, sizeof d{d});")
            else:
                out.append(f"{ind}  d{d} = {t}{k};")
        out[-1] += " }"
        return self._with_pre(out, ind)

    def _array_arg(self, a, pd, eid):
        op = self.E[a]["operation"]
        if op["kind"] == "coordinate" and op["coordinate"]["kind"] == "function_parameter":
            return f"a{op['coordinate']['ordinal']}"
        if op["kind"] in ("function_value", "function_fold_parameter", "function_fold_output"):
            return f"d{op['definition']}"
        n = 1
        for d in pd:
            n *= d
        elems = ", ".join(self.expr(a, i) for i in range(n))
        return f"(const double[{n}]){{{elems}}}"

    def _fn_out_dims(self, fn):
        outs = [v for v in fn.get("values", []) if v.get("role") == "output"]
        return any(self.vtype(v["value_type"]).get("dimensions") for v in outs)

    # -- statements -----------------------------------------------------------------------------
    def def_dims(self, d):
        return self.dims_of_value(self.defs[d]["target"])

    def assign(self, d, ind):
        rhs = self.defs[d]["rhs"]
        dims = self.def_dims(d)
        rk = self.E[rhs]["operation"]["kind"]
        if rk in ("function_fold_parameter", "function_fold_output"):
            return []  # set by the loop code
        if rk == "call":
            one = self._multi_call([d], ind)
            if one is not None:
                return one
        self.pre = []
        if not dims:
            line = f"{ind}d{d} = {self.expr(rhs)};"
            return self._with_pre([line], ind)
        n = 1
        for x in dims:
            n *= x
        # array definition: element-wise (through a temporary, the rhs may read the old value)
        out = [f"{ind}{{ double tmp[{n}];"]
        for i in range(n):
            out.append(f"{ind}  tmp[{i}] = {self.expr(rhs, i)};")
        out.append(f"{ind}  memcpy(d{d}, tmp, sizeof tmp); }}")
        return self._with_pre(out, ind)

    def _with_pre(self, lines, ind):
        """Statements (reductions) the expressions of lines need first, in a block of their own."""
        if not self.pre:
            return lines
        pre, self.pre = self.pre, []
        return [f"{ind}{{"] + [f"{ind}  {p}" for p in pre] + ["  " + x for x in lines] + [f"{ind}}}"]

    def copy(self, dst, src, ind):
        if self.def_dims(dst):
            return [f"{ind}memcpy(d{dst}, d{src}, sizeof d{dst});"]
        return [f"{ind}d{dst} = d{src};"]

    def _children(self, op):
        for key in ("lhs", "rhs", "operand", "base", "body"):
            if isinstance(op.get(key), int):
                yield op[key]
        for key in ("arguments", "operands", "elements"):
            for x in op.get(key) or []:
                if isinstance(x, int):
                    yield x
        for sub in op.get("subscripts") or []:
            if isinstance(sub.get("expression"), int):
                yield sub["expression"]
        if op.get("kind") == "function_value" and op.get("definition") in self.defs:
            yield self.defs[op["definition"]]["rhs"]

    def _uses_binder(self, eid, dom, seen):
        if eid in seen:
            return False
        seen.add(eid)
        op = self.E[eid]["operation"]
        c = op.get("coordinate") or {}
        if op["kind"] == "coordinate" and c.get("kind") == "binder" and c.get("domain") == dom:
            return True
        return any(self._uses_binder(x, dom, seen) for x in self._children(op))

    def indexes_with(self, dom):
        """True when an array subscript in this function depends on an iterator of domain dom."""
        seen = set()
        todo = [d["rhs"] for d in self.defs.values() if isinstance(d.get("rhs"), int)]
        while todo:
            eid = todo.pop()
            if eid in seen:
                continue
            seen.add(eid)
            op = self.E[eid]["operation"]
            if op["kind"] == "index" and any(
                    self._uses_binder(sub["expression"], dom, set()) for sub in op.get("subscripts") or []
                    if isinstance(sub.get("expression"), int)):
                return True
            todo.extend(self._children(op))
        return False

    def loop_bounds(self, span, binders, dom=None):
        """C bounds (lower, upper, step) of the iterators of a for statement.

        rumoca 0.10.2 unrolls a for-loop of a function with its range evaluated at compile time,
        so ``for k in 1:n`` with an input ``n`` keeps the compile-time value of the argument
        (silently wrong when the argument is a tunable parameter changed in the FMU).  The range
        is read back from the source: a bound that is an expression of scalar inputs is
        evaluated at run time.  Other ranges keep the folded bounds, unless the range
        names an input and its iterator indexes an array: then the build fails rather than risk an
        index out of range."""
        import ast
        import re

        folded = [(str(b["lower"]), str(b["upper"]), str(b.get("step", 1))) for b in binders]
        text_of = getattr(self.ctx.locate, "text", None)
        if not span or text_of is None:
            return folded
        # the span of a loop domain is its range expression ("1:nGrid")
        rng = text_of(span)
        if not rng or len(binders) != 1:
            return folded
        parts = [x.strip() for x in rng.split(":")]
        if len(parts) not in (2, 3):
            return folded
        if len(parts) == 2:
            parts = [parts[0], "1", parts[1]]
        inputs = {p.get("name"): p for p in self.fn.get("parameters", [])}
        used = set()

        def cexpr(node):
            if isinstance(node, ast.Constant) and isinstance(node.value, int):
                return str(node.value)
            if isinstance(node, ast.Name):
                p = inputs.get(node.id)
                if p is None or self.dims_of_param(p["ordinal"]):
                    raise ValueError(node.id)
                used.add(node.id)
                return f"(int)floor(a{p['ordinal']} + 0.5)"
            if isinstance(node, ast.BinOp) and type(node.op) in (ast.Add, ast.Sub, ast.Mult):
                op = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*"}[type(node.op)]
                return f"({cexpr(node.left)} {op} {cexpr(node.right)})"
            if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
                return f"(-{cexpr(node.operand)})"
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("min", "max")
                    and len(node.args) == 2 and not node.keywords):
                a_, b_ = (cexpr(x) for x in node.args)
                cmp = "<" if node.func.id == "min" else ">"
                return f"(({a_}) {cmp} ({b_}) ? ({a_}) : ({b_}))"
            raise ValueError(ast.dump(node))

        try:
            lo, st, up = (cexpr(ast.parse(x, mode="eval").body) for x in parts)
        except (ValueError, SyntaxError):
            # constants, size(), locals: rumoca's folded value is the value; sizes of array
            # inputs are fixed at compile time, scalar inputs are not
            bare = re.sub(r"\bsize\s*\([^()]*\)", "0", rng)
            names = {x for x in set(re.findall(r"[A-Za-z_]\w*", bare)) & set(inputs)
                     if not self.dims_of_param(inputs[x]["ordinal"])}
            if names:
                self.ctx.where = f"function {self.fn['name']}"
                self.ctx.fail(f"for-loop range '{rng.strip()}' that depends on the input(s) "
                              f"{', '.join(sorted(names))} through more than + - * min max (rumoca 0.10.2 fixes "
                              "it at compile time)", span)
            return folded
        if not used:
            return folded
        if dom is None or self.indexes_with(dom):
            self.ctx.where = f"function {self.fn['name']}"
            self.ctx.fail(f"for-loop range '{rng.strip()}' set by the input(s) {', '.join(sorted(used))} "
                          "whose iterator indexes an array (rumoca 0.10.2 fixes the range at compile time; "
                          "use size() of the array or constants)", span)
        return [(lo, up, st)]

    def statements(self, stmts, ind):
        out = []
        for s in stmts:
            k = s["kind"]
            if k == "assignment":
                out += self.assign(s["definition"], ind)
            elif k == "assignment_group":
                sub = s["statements"]
                grp = None
                if len(sub) > 1 and all(x["kind"] == "assignment" for x in sub):
                    grp = self._multi_call([x["definition"] for x in sub], ind)
                out += grp if grp is not None else self.statements(sub, ind)
            elif k == "for":
                f = self.folds[s["fold"]]
                for p, i0 in zip(f["parameter_definitions"], f["initial_definitions"]):
                    out += self.copy(p, i0, ind)
                binders = self.domains[f["domain"]]["domain"]["binders"]
                dspan = (self.domains[f["domain"]].get("provenance") or s.get("provenance") or {}).get("span")
                bounds = self.loop_bounds(dspan, binders, f["domain"])
                loop_ind = ind
                for b, (lo, up, step) in zip(binders, bounds):
                    var = f"b{f['domain']}_{b['id']}"
                    cmp_ = "<=" if b.get("step", 1) > 0 else ">="
                    out.append(f"{loop_ind}for (int {var} = {lo}; {var} {cmp_} {up}; {var} += {step}) {{")
                    loop_ind += "  "
                out += self.statements(s["statements"], loop_ind)
                for p, u in zip(f["parameter_definitions"], f["update_definitions"]):
                    out += self.copy(p, u, loop_ind)
                for _ in binders:
                    loop_ind = loop_ind[:-2]
                    out.append(f"{loop_ind}}}")
                for o, p in zip(f["output_definitions"], f["parameter_definitions"]):
                    out += self.copy(o, p, ind)
            else:
                span = (s.get("provenance") or {}).get("span")
                self.ctx.where = f"function {self.fn['name']}"
                self.ctx.fail(f"'{k}' statement", span)
        return out


class _ParamExprCtx(_FnCtx):
    """A DAE expression of parameters outside a function (a start value bound to parameters):
    a parameter's coordinate reads its P slot, ``slot_of(variable id, element)``."""

    def __init__(self, dae, ctx, names, slot_of, what):
        super().__init__(dae, {"name": what}, ctx, names)
        self.slot_of = slot_of
        self.what = what

    def fail(self, what, eid=None):
        span = (self.E[eid].get("provenance") or {}).get("span") if eid is not None else None
        self.ctx.where = self.what
        self.ctx.fail(what, span)

    def expr(self, eid, elem=None):
        op = self.E[eid]["operation"]
        c = op.get("coordinate") or {}
        if op["kind"] == "coordinate" and c.get("kind") in ("parameter", "constant"):
            s = self.slot_of(c.get("id"), elem or 0)
            if s is None:
                self.fail(f"reference to a {c.get('kind')} without a value slot", eid)
            return s
        return super().expr(eid, elem)


def parameter_expression(dae: dict, ctx, names: dict, eid: int, slot_of, what: str, elem=None):
    """(statements, C expression) of the DAE expression ``eid`` of parameters, element ``elem``
    of an array; the statements (reductions) go before it. UnsupportedConstruct (through ``ctx``)
    for what it cannot translate, naming ``what``."""
    fc = _ParamExprCtx(dae, ctx, names, slot_of, what)
    e = fc.expr(eid, elem)
    if fc.helpers:
        fc.fail("a call of one output of a function with several outputs", eid)
    return list(fc.pre), e


def result_dims(dae, fn, types=None):
    """Dimensions of each output of function fn (in the order of its results)."""
    if types is None:
        types = {vt["id"]: vt["value_type"] for vt in dae.get("value_types", [])}
    defs = {d["ordinal"]: d for d in fn.get("definitions", [])}
    vals = {v["ordinal"]: v for v in fn.get("values", [])}
    out = []
    for i, r in enumerate(fn.get("results", [])):
        tid = None
        if r in defs and defs[r]["target"] in vals:
            tid = vals[defs[r]["target"]]["value_type"]
        elif i < len(fn.get("result_types") or []):
            tid = fn["result_types"][i]
        out.append(list((types.get(tid) or {}).get("dimensions") or []))
    return out


def _output_wrapper(dae, fn, k, cname, types):
    """``static double <cname>_o<k>(inputs[, int e])``: output k (element e) of fn."""
    params, args = [], []
    for p in fn.get("parameters", []):
        pd = (types.get(p["value_type"]) or {}).get("dimensions") or []
        params.append(f"const double *a{p['ordinal']}" if pd else f"double a{p['ordinal']}")
        args.append(f"a{p['ordinal']}")
    dims = result_dims(dae, fn, types)
    locs, oargs = [], []
    for i, d in enumerate(dims):
        n = 1
        for x in d:
            n *= x
        if d:
            locs.append(f"double o{i}[{max(n, 1)}];")
            oargs.append(f"o{i}")
        else:
            locs.append(f"double o{i};")
            oargs.append(f"&o{i}")
    if dims[k]:
        params.append("int e")
    sig = f"static double {cname}_o{k}({', '.join(params) or 'void'})"
    ret = f"o{k}[e]" if dims[k] else f"o{k}"
    body = f"{sig} {{ {' '.join(locs)} {cname}({', '.join(args + oargs)}); return {ret}; }}"
    return sig + ";", body


def generate(dae: dict, ctx):
    """Return (C source, {function id: C name}, {function id: its C code with its own name
    blanked}) for the functions of the model (the last to tell rumoca's copies of a function
    apart)."""
    fns = dae.get("functions", []) or []
    names = {f["id"]: f"lgf_{f['id']}" for f in fns}
    protos, bodies, code = [], [], {}
    types = {vt["id"]: vt["value_type"] for vt in dae.get("value_types", [])}
    helpers = set()
    algorithms = getattr(ctx, "algorithms", None) or {}
    if any(f["name"].rsplit(".", 1)[-1] in algorithms for f in fns):
        from .algorithms import C_HELPERS
        protos.append(C_HELPERS)
    for fn in fns:
        if fn.get("external"):
            ctx.where = f"function {fn['name']}"
            ctx.fail("external function", (fn.get("declaration") or {}).get("span"))
        fc = _FnCtx(dae, fn, ctx, names)
        cname = names[fn["id"]]
        plan = algorithms.get(fn["name"].rsplit(".", 1)[-1])
        if plan is not None:  # a model's algorithm section: its own translation (fmu.algorithms)
            dims = [fc.dims_of_param(p["ordinal"]) for p in fn.get("parameters", [])]
            fname = fn["name"].rsplit(".", 1)[-1]
            bodies.append(plan.c_function(fname, cname, dims))
            protos.append(bodies[-1].split("\n", 1)[0] + ";")
            code[fn["id"]] = bodies[-1].replace(cname, "SELF")
            continue
        params = []
        for p in fn.get("parameters", []):
            if fc.dims_of_param(p["ordinal"]):
                params.append(f"const double *a{p['ordinal']}")
            else:
                params.append(f"double a{p['ordinal']}")
        outs = [v for v in fn.get("values", []) if v.get("role") == "output"]
        results = fn.get("results", [])
        oparams = [f"double *o{i}" for i in range(len(results))]
        sig = f"static void {cname}({', '.join(params + oparams) or 'void'})"
        protos.append(sig + ";")
        body = [sig, "{"]
        for d, dd in sorted(fc.defs.items()):
            dims = fc.def_dims(d)
            if dims:
                n = 1
                for x in dims:
                    n *= x
                body.append(f"  double d{d}[{n}] = {{0}};")
            else:
                body.append(f"  double d{d} = 0.0;")
        body += fc.statements(fn.get("statements", []), "  ")
        for i, r in enumerate(results):
            dims = fc.def_dims(r)
            if dims:
                body.append(f"  memcpy(o{i}, d{r}, sizeof d{r});")
            else:
                body.append(f"  *o{i} = d{r};")
        for p in fn.get("parameters", []):
            body.append(f"  (void)a{p['ordinal']};")
        body.append("}")
        if len(results) == 1 and not fc._fn_out_dims(fn):
            vsig = f"static double {cname}_v({', '.join(params) or 'void'})"
            protos.append(vsig + ";")
            args = ", ".join(f"a{p['ordinal']}" for p in fn.get("parameters", []))
            body.append(vsig + " { double r; " + f"{cname}({args + ', ' if args else ''}&r); return r; }}")
        del outs
        bodies.append("\n".join(body))
        code[fn["id"]] = bodies[-1].replace(cname, "SELF")
        helpers |= fc.helpers
    byid = {f["id"]: f for f in fns}
    for fid, k in sorted(helpers):
        proto, body = _output_wrapper(dae, byid[fid], k, names[fid], types)
        protos.append(proto)
        bodies.append(body)
    return "\n".join(protos) + "\n\n" + "\n\n".join(bodies) + "\n", names, code
