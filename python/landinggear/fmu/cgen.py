"""Translate rumoca's checked Solve IR (as dumped by our target's ir.jinja) into C.

The Solve IR holds every equation as small register programs ("LinearOp" lists).  Each program
becomes a C block with local registers; the generated ``model.c`` fills an ``lg_model`` table
that the generic runtime (target/runtime/lg_fmi2.c) drives for Model Exchange and Co-Simulation.

Anything we cannot translate raises :class:`UnsupportedConstruct` naming the construct and its
source location, so a build never produces a silently wrong FMU.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


class UnsupportedConstruct(RuntimeError):
    """The model uses something the FMU target cannot translate."""


def cnum(v) -> str:
    v = float(v)
    if math.isnan(v):
        return "NAN"
    if math.isinf(v):
        return "INFINITY" if v > 0 else "(-INFINITY)"
    r = repr(v)
    if "e" not in r and "." not in r and "n" not in r:
        r += ".0"
    return r


def cstr(s: str) -> str:
    out = []
    for ch in s:
        if ch == "\\":
            out.append("\\\\")
        elif ch == '"':
            out.append('\\"')
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif ord(ch) < 32 or ord(ch) > 126:
            out.append("\\%03o" % (ord(ch) & 0xFF) if ord(ch) < 256 else "?")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


_BIN = {
    "Add": "({a} + {b})", "Sub": "({a} - {b})", "Mul": "({a} * {b})", "Div": "({a} / {b})",
    "Pow": "lg_pow({a}, {b})", "And": "(double)(({a}) != 0.0 && ({b}) != 0.0)",
    "Or": "(double)(({a}) != 0.0 || ({b}) != 0.0)", "Min": "fmin({a}, {b})", "Max": "fmax({a}, {b})",
    "Atan2": "atan2({a}, {b})", "Mod": "lg_mod({a}, {b})", "Rem": "fmod({a}, {b})",
    "Div_int": "lg_div({a}, {b})", "Hypot": "hypot({a}, {b})",
}
_CMP = {"Gt": ">", "Ge": ">=", "Lt": "<", "Le": "<=", "Eq": "==", "Ne": "!=", "Neq": "!="}
_UN = {
    "Neg": "(-{a})", "Not": "(double)(({a}) == 0.0)", "Sin": "sin({a})", "Cos": "cos({a})",
    "Tan": "tan({a})", "Asin": "asin({a})", "Acos": "acos({a})", "Atan": "atan({a})",
    "Sinh": "sinh({a})", "Cosh": "cosh({a})", "Tanh": "tanh({a})", "Exp": "exp({a})",
    "Log": "log({a})", "Ln": "log({a})", "Log10": "log10({a})", "Sqrt": "sqrt({a})", "Abs": "fabs({a})",
    "Sign": "lg_sign({a})", "Floor": "floor({a})", "Ceil": "ceil({a})", "Integer": "floor({a})",
    "Trunc": "trunc({a})", "Round": "round({a})", "Asinh": "asinh({a})", "Acosh": "acosh({a})",
    "Atanh": "atanh({a})", "Identity": "({a})", "Der": None,
}


@dataclass
class Ctx:
    model: str
    where: str
    spans: list = field(default_factory=list)
    fn_names: dict = field(default_factory=dict)  # DAE function id -> C name
    locate: object = None  # callable(span) -> "file:line:col"
    fn_resolve: object = None  # callable(owner, site, text=None) -> C name, for call sites of other tables

    def fail(self, what: str, span=None):
        loc = self.locate(span) if (self.locate and span) else "unknown location"
        raise UnsupportedConstruct(f"{self.model}: cannot translate {what} in {self.where} ({loc})")


class ProgEmitter:
    """Emit one register program as C statements."""

    def __init__(self, ctx: Ctx, span=None):
        self.ctx = ctx
        self.span = span
        self.n = 0
        self._folds = []  # enclosing inlined for-loops: (outer register fn, carried, index vars, capture start)

    def tmp(self, prefix="r"):
        self.n += 1
        return f"{prefix}{self.n}"

    def program(self, ops, sink, indent="    ", reg="r"):
        """Return C lines for ops; sink(k, expr) -> C statement storing output number k."""
        nreg = _reg_count(ops)
        lines = [f"{indent}double {reg}[{max(nreg, 1)}];"] if nreg else []
        k = 0
        R = lambda i: f"{reg}[{i}]"  # noqa: E731
        for op in ops:
            (kind, a), = op.items()
            if kind == "LoadY":
                lines.append(f"{indent}{R(a['dst'])} = Y[{a['index']}];")
            elif kind == "LoadP":
                lines.append(f"{indent}{R(a['dst'])} = P[{a['index']}];")
            elif kind == "LoadTime":
                lines.append(f"{indent}{R(a['dst'])} = t;")
            elif kind == "LoadSeed":
                lines.append(f"{indent}{R(a['dst'])} = 0.0;")
            elif kind == "Const":
                lines.append(f"{indent}{R(a['dst'])} = {cnum(a['value'])};")
            elif kind == "Binary":
                tpl = _BIN.get(a["op"])
                if tpl is None:
                    self.ctx.fail(f"binary operator {a['op']}", self.span)
                lines.append(f"{indent}{R(a['dst'])} = " + tpl.format(a=R(a['lhs']), b=R(a['rhs'])) + ";")
            elif kind == "Compare":
                c = _CMP.get(a["op"])
                if c is None:
                    self.ctx.fail(f"comparison {a['op']}", self.span)
                lines.append(f"{indent}{R(a['dst'])} = (double)({R(a['lhs'])} {c} {R(a['rhs'])});")
            elif kind == "Unary":
                tpl = _UN.get(a["op"])
                if tpl is None:
                    self.ctx.fail(f"operator {a['op']}()", self.span)
                lines.append(f"{indent}{R(a['dst'])} = " + tpl.format(a=R(a['arg'])) + ";")
            elif kind == "Select":
                lines.append(f"{indent}{R(a['dst'])} = ({R(a['cond'])} != 0.0) ? {R(a['if_true'])} : {R(a['if_false'])};")
            elif kind == "StoreOutput":
                lines.append(indent + sink(k, R(a["src"])))
                k += 1
            elif kind == "StoreOutputRange":
                for i in range(a["count"]):
                    lines.append(indent + sink(k, R(a["start"] + i * a["stride"])))
                    k += 1
            elif kind == "TensorLoad":
                src = {"Y": "Y", "P": "P"}.get(a["input"])
                if src is None or a.get("lanes", 1) != 1:
                    self.ctx.fail(f"tensor load from {a['input']}", self.span)
                for i in range(a["count"]):
                    lines.append(f"{indent}{R(a['dst_start'] + i)} = {src}[{a['input_start'] + i}];")
            elif kind == "TensorBinary":
                tpl = _BIN.get(a["op"])
                if tpl is None or a.get("lanes", 1) != 1:
                    self.ctx.fail(f"tensor operator {a['op']}", self.span)
                for i in range(a["count"]):
                    lines.append(f"{indent}{R(a['dst_start'] + i)} = " + tpl.format(
                        a=R(a['lhs_start'] + i * a['lhs_stride']), b=R(a['rhs_start'] + i * a['rhs_stride'])) + ";")
            elif kind == "TensorUnary":
                tpl = _UN.get(a.get("op"))
                if tpl is None or a.get("lanes", 1) != 1:
                    self.ctx.fail(f"tensor operator {a.get('op')}", self.span)
                stride = a.get("arg_stride", 1)
                for i in range(a["count"]):
                    lines.append(f"{indent}{R(a['dst_start'] + i)} = " + tpl.format(
                        a=R(a['arg_start'] + i * stride)) + ";")
            elif kind == "Move":
                lines.append(f"{indent}{R(a['dst'])} = {R(a['src'])};")
            elif kind == "TensorCopy" or kind == "Copy":
                src = a.get("src_start", a.get("src"))
                cnt = a.get("count", 1)
                dst = a.get("dst_start", a.get("dst"))
                for i in range(cnt):
                    lines.append(f"{indent}{R(dst + i)} = {R(src + i)};")
            elif kind == "TensorConcatenate":
                lines.extend(self._concat(a, R, indent))
            elif kind == "TensorTranspose":
                # the result is rows x columns (row-major, blocks of element_width scalars: the
                # first two dimensions swap); the source is columns x rows
                if a.get("lanes", 1) != 1:
                    self.ctx.fail("tensor transpose with lanes", self.span)
                rows, cols, w = a["rows"], a["columns"], a.get("element_width", 1)
                dst, src = a.get("dst_start", a.get("dst")), a["src_start"]
                n = rows * cols * w
                if dst < src + n and src < dst + n:
                    self.ctx.fail("in-place tensor transpose", self.span)
                for i in range(rows):
                    for j in range(cols):
                        for e in range(w):
                            lines.append(f"{indent}{R(dst + (i * cols + j) * w + e)} = "
                                         f"{R(src + (j * rows + i) * w + e)};")
            elif kind == "FunctionConditional":
                lines.extend(self._fcond(a, R, indent, reg))
            elif kind == "PureCall":
                lines.extend(self._call(a, R, indent))
            elif kind == "FunctionFold":
                lines.extend(self._fold(a, R, indent))
            elif kind in ("LoadFoldIndex", "LoadFoldCarried", "LoadFoldCapture") and self._folds:
                outer, carried, ivars, cap0 = self._folds[-1]
                if kind == "LoadFoldIndex":
                    if a["dimension"] >= len(ivars):
                        self.ctx.fail("loop index of an outer loop inside an inlined for-loop", self.span)
                    val = f"(double){ivars[a['dimension']]}"
                elif kind == "LoadFoldCarried":
                    val = f"{carried}[{a['index']}]"
                else:
                    val = outer(cap0 + a["index"])
                lines.append(f"{indent}{R(a['dst'])} = {val};")
            else:
                self.ctx.fail(f"operation {kind}", self.span)
        return lines

    def _concat(self, a, R, indent):
        dims = a["dimensions"]
        axis = a["axis"]
        srcs = a["sources"]
        if len(dims) == 1:
            out, pos = [], a["dst_start"]
            for s in srcs:
                n = 1
                for d in s["dimensions"]:
                    n *= d
                for i in range(n):
                    out.append(f"{indent}{R(pos)} = {R(s['start'] + i)};")
                    pos += 1
            return out
        if len(dims) != 2:
            self.ctx.fail("concatenation of arrays with more than 2 dimensions", self.span)
        rows, cols = dims
        out = []
        if axis == 0:
            pos = a["dst_start"]
            for s in srcs:
                n = s["dimensions"][0] * (s["dimensions"][1] if len(s["dimensions"]) > 1 else 1)
                for i in range(n):
                    out.append(f"{indent}{R(pos)} = {R(s['start'] + i)};")
                    pos += 1
            return out
        c0 = 0
        for s in srcs:
            sr = s["dimensions"][0]
            sc = s["dimensions"][1] if len(s["dimensions"]) > 1 else 1
            for i in range(sr):
                for j in range(sc):
                    out.append(f"{indent}{R(a['dst_start'] + i * cols + c0 + j)} = {R(s['start'] + i * sc + j)};")
            c0 += sc
        return out

    def _fold(self, a, R, indent):
        """An inlined for-loop (rumoca's FunctionFold): carried values start from registers
        initial_start.., the update program runs once per index tuple of the loop domain (reading
        the index, the carried values and captured outer registers) and its outputs become the
        new carried values; at the end they are the fold's results (dst_start..)."""
        prog = a["program"]
        binders = prog["domain"]["binders"]
        nc = prog["carried_count"]
        for b in binders:
            if not all(isinstance(b.get(k, 1), int) for k in ("lower", "upper", "step")):
                self.ctx.fail("inlined for-loop with a non-constant range", self.span)
        fc, nw = self.tmp("fc"), self.tmp("fn")
        out = [f"{indent}{{ double {fc}[{max(nc, 1)}];"]
        out += [f"{indent}  {fc}[{k}] = {R(a['initial_start'] + k)};" for k in range(nc)]
        ind, ivars = indent + "  ", []
        for b in binders:
            v = self.tmp("fi")
            ivars.append(v)
            step = b.get("step", 1)
            cmp_ = "<=" if step > 0 else ">="
            out.append(f"{ind}for (int {v} = {b['lower']}; {v} {cmp_} {b['upper']}; {v} += {step}) {{")
            ind += "  "
        out.append(f"{ind}double {nw}[{max(nc, 1)}];")
        self._folds.append((R, fc, ivars, a["capture_start"]))
        try:
            out += self.program(prog["update"], lambda k, e: f"{nw}[{k}] = {e};", ind, self.tmp("u"))
        finally:
            self._folds.pop()
        out += [f"{ind}{fc}[{k}] = {nw}[{k}];" for k in range(nc)]
        for _ in binders:
            ind = ind[:-2]
            out.append(f"{ind}}}")
        out += [f"{indent}  {R(a['dst_start'] + k)} = {fc}[{k}];" for k in range(nc)]
        out.append(f"{indent}}}")
        return out

    def _fcond(self, a, R, indent, reg):
        prog = a["program"]
        if prog.get("capture_count", a.get("capture_count", 0)):
            self.ctx.fail("conditional with captured registers", self.span)
        dst = a["dst_start"]
        arms = prog["arms"]

        def code(i, ind):
            if i == len(arms):
                return self.program(prog["fallback"], lambda k, e: f"{R(dst + k)} = {e};", ind, self.tmp("f"))
            arm = arms[i]
            cvar = self.tmp("cv")
            out = [f"{ind}{{ double {cvar} = 0.0;"]
            out += self.program(arm["condition"], lambda k, e: f"{cvar} = {e};", ind + "  ", self.tmp("c"))
            out.append(f"{ind}  if ({cvar} != 0.0) {{")
            out += self.program(arm["result"], lambda k, e: f"{R(dst + k)} = {e};", ind + "    ", self.tmp("a"))
            out.append(f"{ind}  }} else {{")
            out += code(i + 1, ind + "    ")
            out.append(f"{ind}  }}")
            out.append(f"{ind}}}")
            return out

        return code(0, indent)

    def _call(self, a, R, indent):
        site = a["site"]
        owner = site.get("owner")
        # call-site owners are not function ids: the callee is identified by its signature
        name = self.ctx.fn_resolve(owner, site) if self.ctx.fn_resolve is not None else None
        if isinstance(name, tuple):
            # functions of one signature: the one the source of this equation calls by name
            text_of = getattr(self.ctx.locate, "text", None)
            text = text_of(self.span) if (text_of is not None and self.span) else None
            if text:
                name = self.ctx.fn_resolve(owner, site, text)
        if isinstance(name, tuple):
            self.ctx.fail(f"call of a function whose signature is shared by {', '.join(name)} "
                          "(cannot tell which one is called)", self.span)
        if name is None:
            self.ctx.fail(f"call of function #{owner} (no function with its signature)", self.span)
        ins = site["inputs"]
        args = []
        for st, inp in zip(a["input_starts"], ins):
            n = inp.get("scalar_count", 1)
            if n == 1 and not inp.get("dimensions"):
                args.append(R(st))
            else:
                args.append(f"&{R(st)}")
        outs = site["outputs"]
        pos = a["dst_start"]
        outargs = []
        for o in outs:
            n = o["value_type"].get("scalar_count", 1)
            outargs.append(f"&{R(pos)}")
            pos += n
        return [f"{indent}{name}({', '.join(args + outargs)});"]


def _reg_count(ops) -> int:
    m = -1
    for op in ops:
        (kind, a), = op.items()
        for key in ("dst", "lhs", "rhs", "arg", "src", "cond", "if_true", "if_false"):
            if isinstance(a.get(key), int):
                m = max(m, a[key])
        if "dst_start" in a:
            cnt = a.get("count", 1)
            if kind == "TensorConcatenate":
                cnt = 1
                for d in a["dimensions"]:
                    cnt *= d
            if kind == "TensorTranspose":
                cnt = a["rows"] * a["columns"] * a.get("element_width", 1)
                m = max(m, a["src_start"] + cnt - 1)
            if kind == "FunctionConditional":
                cnt = a["program"]["result_count"]
                cnt = max(cnt, sum(a["program"].get("target_widths", [1])))
            if kind == "PureCall":
                cnt = sum(o["value_type"].get("scalar_count", 1) for o in a["site"]["outputs"])
            if kind == "FunctionFold":
                cnt = a["program"]["carried_count"]
                m = max(m, a["initial_start"] + cnt - 1, a["capture_start"] + a["program"]["capture_count"] - 1)
            m = max(m, a["dst_start"] + cnt - 1)
        if kind == "StoreOutputRange":
            m = max(m, a["start"] + (a["count"] - 1) * a["stride"])
        if kind in ("TensorBinary",):
            m = max(m, a["lhs_start"] + (a["count"] - 1) * a["lhs_stride"], a["rhs_start"] + (a["count"] - 1) * a["rhs_stride"])
        if kind == "TensorConcatenate":
            for s in a["sources"]:
                n = 1
                for d in s["dimensions"]:
                    n *= d
                m = max(m, s["start"] + n - 1)
        if kind == "PureCall":
            for st, inp in zip(a["input_starts"], a["site"]["inputs"]):
                m = max(m, st + inp.get("scalar_count", 1) - 1)
    return m + 1


def slot(s) -> str:
    """C lvalue of a ScalarSlot {"Y": {...}} / {"P": {...}}."""
    (k, v), = s.items()
    return f"{k}[{v['index']}]"


def block_programs(block, what: str, ctx: Ctx):
    """The scalar programs of a ComputeBlock or ScalarProgramBlock, with output indices."""
    if block is None:
        return [], [], []
    if "scalar_programs" in block:
        sp = block["scalar_programs"]
        if block.get("tensor_node_count", 0) and not sp.get("programs"):
            ctx.fail(f"tensor node in {what}")
    elif "programs" in block and "output_indices" in block:
        sp = block
    elif "nodes" in block:
        progs, outs, spans, cursor = [], [], [], 0
        for node in block["nodes"]:
            (kind, nd), = node.items()
            if kind != "ScalarPrograms":
                ctx.fail(f"{kind} node in {what}")
            n = sum(_store_count(p) for p in nd["programs"])
            oi = nd.get("output_indices") or []
            if list(oi) == list(range(n)):
                oi = list(range(cursor, cursor + n))
            progs += nd["programs"]
            outs += oi
            spans += nd.get("program_spans", [None] * len(nd["programs"]))
            if oi:
                cursor = max(cursor, max(oi) + 1)
        return progs, outs, spans
    else:
        ctx.fail(f"block layout of {what}")
    progs = sp.get("programs", [])
    outs = sp.get("output_indices", [])
    spans = sp.get("program_spans", [None] * len(progs))
    return progs, outs, spans


def split_outputs(progs, outs):
    """Per program, the list of output indices it stores (in order)."""
    res, pos = [], 0
    for p in progs:
        n = _store_count(p)
        res.append(outs[pos:pos + n])
        pos += n
    return res


def _store_count(ops) -> int:
    n = 0
    for op in ops:
        (kind, a), = op.items()
        if kind == "StoreOutput":
            n += 1
        elif kind == "StoreOutputRange":
            n += a["count"]
    return n
