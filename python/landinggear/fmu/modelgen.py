"""Generate model.c (the model-specific part of an FMU) from the IR dump."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from .cgen import Ctx, ProgEmitter, _reg_count, block_programs, cnum, cstr, slot, split_outputs
from . import funcgen, xml


_SLOT_RE = re.compile(r"\b[YP]\[\d+\]")


def _dependency_order(blocks):
    """Order (lines, written slots) blocks so that each runs after the blocks writing the slots it reads.

    rumoca lists the initial assignments of the states first, so a state start bound to a parameter
    expression (``v(start = -sinkSpeedStart)`` with ``sinkSpeedStart = sinkSpeed``) read the compiled
    default of that expression instead of the value set before initialisation. Stable: blocks keep their
    order where no dependency decides; a cycle keeps the remaining blocks in their given order."""
    writer = {}
    for k, (_, written) in enumerate(blocks):
        for sl in written:
            writer.setdefault(sl, k)
    deps = []
    for k, (lines, written) in enumerate(blocks):
        reads = set(_SLOT_RE.findall("\n".join(lines))) - written
        deps.append({writer[r] for r in reads if r in writer and writer[r] != k})
    done, order = set(), []
    while len(order) < len(blocks):
        ready = [k for k in range(len(blocks)) if k not in done and deps[k] <= done]
        if not ready:  # a cycle: keep the given order for the rest
            ready = [k for k in range(len(blocks)) if k not in done][:1]
        done.add(ready[0])
        order.append(ready[0])
    return [blocks[k] for k in order]

@dataclass
class Var:
    name: str
    vr: int
    kind: str  # slot kind: "Y", "P", "D" or "S" (the letters of lg_slot_kind, see SLOT)
    index: int
    type: str  # Real, Integer, Boolean, Enumeration, String
    causality: str  # parameter, calculatedParameter, input, output, local
    variability: str  # fixed, tunable, continuous, discrete
    start: float | None = None
    initial: str | None = None
    unit: str | None = None
    description: str | None = None
    derivative_of: int | None = None  # vr of the state (for der vars)
    min: float | None = None
    max: float | None = None
    nominal: float | None = None
    enum_literals: list | None = None
    text: str | None = None  # start value of a String


@dataclass
class ModelInfo:
    name: str
    identifier: str
    ny: int
    nx: int
    np: int
    nz: int
    variables: list[Var] = field(default_factory=list)
    states: list[int] = field(default_factory=list)  # Y indices
    outputs: list[int] = field(default_factory=list)  # vrs
    derivatives: list[int] = field(default_factory=list)  # vrs
    dependencies: dict = field(default_factory=dict)  # vr of a derivative/output -> vrs it depends on
    n_time_events: int = 0
    n_clocks: int = 0


def _slot_enum(header: Path, enum: str) -> dict:
    """{letter: value} of the C enum ``enum`` of ``header`` whose constants are LG_SLOT_<letter>."""
    m = re.search(r"enum\s+" + enum + r"\s*\{(.*?)\}", header.read_text(), re.S)
    if m is None:
        raise RuntimeError(f"{header}: enum {enum} not found")
    return {k: int(v) for k, v in re.findall(r"LG_SLOT_([A-Z])\s*=\s*(\d+)", m.group(1))}


def _define(header: Path, name: str) -> int:
    """The integer value of ``#define name`` in ``header``."""
    m = re.search(r"#define\s+" + name + r"\s+(\d+)", header.read_text())
    if m is None:
        raise RuntimeError(f"{header}: #define {name} not found")
    return int(m.group(1))


# The contract with the runtime is lg_model.h: these are read from it, not repeated here.
MODEL_HEADER = Path(__file__).resolve().parents[1] / "target" / "runtime" / "lg_model.h"
SLOT = _slot_enum(MODEL_HEADER, "lg_slot_kind")  # where a value lives: {"Y": 0, "P": 1, "D": 2, "S": 3}
SLOT_Y, SLOT_P = SLOT["Y"], SLOT["P"]
MAX_CLOCKS = _define(MODEL_HEADER, "LG_MAX_CLOCKS")


def _slotpair(s):
    """(slot kind, index) of a ScalarSlot {"Y": {"index": i}} / {"P": {...}}."""
    (k, v), = s.items()
    return (SLOT_Y if k == "Y" else SLOT_P), v["index"]


def generate(ir: dict, model: str, identifier: str, param_values: dict, locate=None,
             enum_info: dict | None = None, structural: set | None = None,
             algorithms: dict | None = None) -> tuple[str, ModelInfo]:
    """C source of the model table; ``structural``: parameters exported as constants (their
    value is built into the code: see fmu.structural_loop_parameters); ``algorithms``: the
    algorithm sections the build took over, by generated function name (fmu.algorithms)."""
    g = _ModelEmitter(ir, model, locate, algorithms)
    g.functions()
    g.continuous()
    g.initialization()
    g.discrete()
    g.events()
    g.clocks()
    g.variables(identifier, param_values, enum_info or {}, structural or set())
    g.dependencies()
    g.model_table()
    return "\n".join(g.out) + "\n", g.info


class _ModelEmitter:
    """Writes model.c section by section into ``out``.

    Each section method appends the C of one part of the Solve IR (the functions, the continuous
    equations, initialization, the discrete equations, events, clocks, the variables) and keeps
    the counts and tables later sections and :meth:`model_table` need as attributes."""

    def __init__(self, ir: dict, model: str, locate, algorithms: dict | None):
        self.solve = ir["solve"]
        self.dae = ir["dae"]
        self.model = model
        self.locate = locate
        self.L = self.solve["solve_layout"]
        self.nx = self.L["state_scalar_count"]
        self.ny = self.solve["layout"]["y_scalars"]
        self.npar = max(self.solve["layout"]["p_scalars"], self.L["compiled_parameter_len"])
        self.hold_p = -1  # P slot of the runtime's flag: when-equations keep v, not pre(v) (_hold_from_pre)
        self.ctx = Ctx(model, "model", locate=locate)
        self.ctx.algorithms = algorithms or {}
        self._reject_delays()
        self.out = ['/* Generated by landinggear.fmu from rumoca Solve IR. Do not edit. */',
                    '#include "lg_model.h"', ""]

    def _reject_delays(self):
        delays = ((self.dae.get("systems") or {}).get("temporal") or {}).get("delays") or []
        if delays:
            # rumoca's solve IR leaves delayed values to the host (an unfilled parameter slot): the
            # FMU would see 0 for delay(u, T); Control.Components.PadeDelay is the exportable approximation
            self.ctx.where = "equations"
            self.ctx.fail("delay() (the target keeps no delay buffers; use Control.Components.PadeDelay)",
                          (delays[0].get("provenance") or {}).get("span"))

    # ---- shared emitters ----------------------------------------------------------------
    def emit_block(self, fname, block, what, sinkfmt, sig):
        """``static void fname(sig)``: every program of ``block``, each output k stored by
        ``sinkfmt(output index, expression)``; returns the programs and their output indices."""
        self.ctx.where = what
        progs, outs, spans = block_programs(block, what, self.ctx)
        per = split_outputs(progs, outs)
        self.out.append(f"static void {fname}({sig})")
        self.out.append("{")
        self.out.append("    (void)t; (void)Y; (void)P;")
        for p, o, sp in zip(progs, per, spans):
            self.out.append("    {")
            self.out.extend(ProgEmitter(self.ctx, sp).program(p, lambda k, e, o=o: sinkfmt(o[k], e), "        "))
            self.out.append("    }")
        self.out.append("}")
        self.out.append("")
        return progs, outs

    def residual_switch(self, fname, progs, per, spans):
        """``static void fname(int prog, ...)``: residual rows, one switch case per program."""
        self.out.append(f"static void {fname}(int prog, double t, const double *Y, const double *P, double *res)")
        self.out.append("{\n    (void)t; (void)Y; (void)P;\n    switch (prog) {")
        for pi, (p, o, sp) in enumerate(zip(progs, per, spans)):
            self.out.append(f"    case {pi}: {{")
            self.out.extend(ProgEmitter(self.ctx, sp).program(p, lambda k, e, o=o: f"res[{o[k]}] = {e};", "        "))
            self.out.append("        break; }")
        self.out.append("    default: break;\n    }\n}\n")

    @staticmethod
    def row_programs(per, nrows):
        """The program computing each of ``nrows`` residual rows (-1: none)."""
        row_prog = [-1] * nrows
        for pi, o in enumerate(per):
            for r in o:
                if r < nrows:
                    row_prog[r] = pi
        return row_prog

    # ---- functions ------------------------------------------------------------------
    def functions(self):
        """The Modelica functions the equations call (fmu.funcgen)."""
        fn_src, fn_names, fn_code = funcgen.generate(self.dae, self.ctx)
        self.ctx.fn_names = fn_names
        self.ctx.fn_resolve = lambda owner, site, text=None: _resolve_call(self.dae, fn_names, owner, site, fn_code,
                                                                           text)
        self.out.append(fn_src)

    # ---- continuous -----------------------------------------------------------------
    def continuous(self):
        """Derivatives, residual rows and the algebraic blocks (explicit, torn, Newton)."""
        cont = self.solve["continuous"]
        self.emit_block("lg_deriv", cont["derivative_rhs"], "derivative equations",
                        lambda i, e: f"dx[{i}] = {e};",
                        "double t, const double *Y, const double *P, double *dx")
        # residual rows: one C function per program, dispatched by row
        self.ctx.where = "algebraic equations"
        rblock = cont["residual"] if cont.get("residual") else cont["implicit_rhs"]
        progs, outs, spans = block_programs(rblock, "algebraic equations", self.ctx)
        per = split_outputs(progs, outs)
        self.residual_switch("lg_residual_prog", progs, per, spans)
        row_prog = self.row_programs(per, self.ny)
        self.blocks = cont["algebraic_projection_plan"]["blocks"]
        _int_array(self.out, "lg_row_prog", row_prog)
        explicit, torn = self._explicit_solves(progs, per, spans, row_prog)
        self.all_explicit = all(e >= 0 for e in explicit)
        _int_array(self.out, "lg_block_explicit", explicit)
        self._block_tables()
        self._tear_tables(torn)

    def _explicit_solves(self, progs, per, spans, row_prog):
        """``lg_explicit``: the scalar rows solved exactly; per block its explicit program (-1:
        none) and its tearing (tear Y indices, causal program ids, residual rows) or None."""
        out = self.out
        # scalar blocks whose residual is affine in its unknown along one path (y - f, f - y, y + d,
        # k*y - f, (y - a)/k ...; y appears once): solved exactly by undoing the path (a Newton
        # iteration on  f - y  loses y when f and y are large and their difference is small)
        # each exact solution is a function of its own (lg_exN), called by lg_explicit (one
        # program by its id: the causal steps of torn blocks) and inlined into lg_explicit_run
        out = []
        cases = []
        emitted = set()
        multi = {}  # (program, row) -> case id of a row of a program with several outputs

        def emit_explicit_multi(pi, row, y):
            """emit_explicit for one row of a program that stores several residuals (an array
            equation such as x = y): the program without its other stores, as a case of its own
            (ids after the program indices); the rows were Newton iterations on the whole program."""
            if (pi, row) in multi:
                return multi[(pi, row)]
            if row not in per[pi]:
                return -1
            ops = one_output(progs[pi], per[pi].index(row))
            path = affine_path(ops, y)
            if path is None:
                return -1
            cid = len(progs) + len(multi)
            em = ProgEmitter(self.ctx, spans[pi])
            out.append(f"static inline int lg_ex{cid}(double t, double *Y, const double *P)\n{{")
            out.append("    (void)t; (void)Y; (void)P;")
            out.extend(em.program([op for op in ops if "StoreOutput" not in op], lambda k, x: "", "    "))
            out.extend(_inverse_lines(path, y, "    "))
            out.append("}")
            cases.append(cid)
            multi[(pi, row)] = cid
            return cid

        def emit_explicit(row, y):
            """Case of lg_explicit solving row for Y[y] exactly; its program index, or -1."""
            pi = row_prog[row] if 0 <= row < len(row_prog) else -1
            if pi >= 0 and len(per[pi]) > 1:
                return emit_explicit_multi(pi, row, y)
            if pi < 0 or len(per[pi]) != 1:
                return -1
            if pi in emitted:
                return pi
            path = affine_path(progs[pi], y)
            if path is None:
                return -1
            em = ProgEmitter(self.ctx, spans[pi])
            ops = [op for op in progs[pi] if "StoreOutput" not in op]
            out.append(f"static inline int lg_ex{pi}(double t, double *Y, const double *P)\n{{")
            out.append("    (void)t; (void)Y; (void)P;")
            out.extend(em.program(ops, lambda k, x: "", "    "))
            out.extend(_inverse_lines(path, y, "    "))
            out.append("}")
            cases.append(pi)
            emitted.add(pi)
            return pi

        # coupled blocks rumoca tore (causal steps solving one unknown each, residual rows for the
        # tear unknowns): Newton on the tear unknowns only, the causal steps solved exactly in order
        explicit, torn = [], []
        for b in self.blocks:
            e = -1
            if len(b["rows"]) == 1 and len(b["y_indices"]) == 1:
                e = emit_explicit(b["rows"][0], b["y_indices"][0])
            explicit.append(e)
            tr = b.get("tearing") or {}
            steps, resid = tr.get("causal_steps") or [], tr.get("residual_rows") or []
            tvars = tr.get("tear_y_indices") or []
            t = None
            if len(b["rows"]) > 1 and steps and resid and len(resid) == len(tvars) and \
                    len(steps) + len(resid) == len(b["rows"]):
                cp = [emit_explicit(st["row"], st["y_index"]) for st in steps]
                if all(x >= 0 for x in cp):
                    t = (list(tvars), cp, list(resid))
            torn.append(t)
        out.append("static int lg_explicit(int prog, double t, double *Y, const double *P)")
        out.append("{\n    switch (prog) {")
        out.extend(f"    case {cid}: return lg_ex{cid}(t, Y, P);" for cid in cases)
        out.append("    default: break;\n    }\n    (void)t; (void)Y; (void)P;\n    return 1;\n}\n")
        out.extend(_explicit_run_lines(explicit))
        self.out.extend(out)
        return explicit, torn

    def _block_tables(self):
        """Rows and unknowns of every algebraic block (lg_block_rows/vars/off)."""
        brow, bvar, boff = [], [], [0]
        for b in self.blocks:
            if len(b["rows"]) != len(b["y_indices"]):
                self.ctx.fail(f"non-square algebraic block (rows {b['rows']}, unknowns {b['y_indices']})")
            brow += b["rows"]
            bvar += b["y_indices"]
            boff.append(len(brow))
        _int_array(self.out, "lg_block_rows", brow)
        _int_array(self.out, "lg_block_vars", bvar)
        _int_array(self.out, "lg_block_off", boff)

    def _tear_tables(self, torn):
        """Tear unknowns, causal steps and residual rows of every block (lg_tear_*)."""
        tv, tc, trr, toff, coff, roff = [], [], [], [0], [0], [0]
        for t in torn:
            if t is not None:
                tv += t[0]
                tc += t[1]
                trr += t[2]
            toff.append(len(tv))
            coff.append(len(tc))
            roff.append(len(trr))
        _int_array(self.out, "lg_tear_vars", tv)
        _int_array(self.out, "lg_tear_off", toff)
        _int_array(self.out, "lg_tear_causal", tc)
        _int_array(self.out, "lg_tear_causal_off", coff)
        _int_array(self.out, "lg_tear_rows", trr)
        _int_array(self.out, "lg_tear_rows_off", roff)

    # ---- initialization -------------------------------------------------------------
    def initialization(self):
        """Initial assignments (in dependency order), implicit initial equations and their blocks."""
        ini = self.solve["initialization"]
        self.ctx.where = "initial equations"
        self._initial_assignments(ini)
        # implicit initial equations (residual rows) solved by Newton on their projection blocks
        iprogs, iouts, ispans = block_programs(ini.get("residual"), "initial equations", self.ctx)
        iper = split_outputs(iprogs, iouts)
        self.n_init_rows = max([max(o) + 1 for o in iper if o] + [0])
        self.residual_switch("lg_init_residual_prog", iprogs, iper, ispans)
        _int_array(self.out, "lg_init_row_prog", self.row_programs(iper, self.n_init_rows))
        self._init_row_text = self._row_texts(iper, ispans, self.n_init_rows)
        self._initial_blocks(ini)

    def _row_texts(self, per, spans, nrows):
        """Per row: its source text and location, for messages."""
        texts = [f"row {r}" for r in range(nrows)]
        text = getattr(self.locate, "text", None)
        for o, sp in zip(per, spans):
            src = (text(sp) if (text and sp) else None) or ""
            where = self.locate(sp) if (self.locate and sp) else "unknown location"
            for r in o:
                if r < nrows:
                    texts[r] = f"'{' '.join(src.split())[:80]}' ({where})"
        return texts

    def _initial_assignments(self, ini):
        """``lg_init_update``; records the (kind, index) slots it sets in ``init_targets``."""
        progs, outs, spans = block_programs(ini.get("update_rhs"), "initial assignments", self.ctx)
        per = split_outputs(progs, outs)
        targets = ini.get("update_targets", [])
        self.init_targets = set()
        self.out.append("static void lg_init_update(double t, double *Y, double *P)\n{\n    (void)t; (void)Y; (void)P;")
        init_blocks = []
        for p, o, sp in zip(progs, per, spans):
            em = ProgEmitter(self.ctx, sp)
            lines = em.program(p, lambda k, e, o=o: f"{slot(targets[o[k]])} = {e};", "        ")
            init_blocks.append((lines, {slot(targets[i]) for i in o}))
            for i in o:
                self.init_targets.add(_slotpair(targets[i]))
        init_blocks += self._discrete_starts()
        for lines, _ in _dependency_order(init_blocks):
            self.out.append("    {")
            self.out.extend(lines)
            self.out.append("    }")
        self.out.append("}\n")

    def _discrete_starts(self):
        """Initial assignments of the discrete variables whose start value is an expression of
        parameters (``Boolean closed(start = startLocked, fixed = true)``): rumoca 0.10.2 gives
        them no initial assignment and at most the compiled default of the expression, so their
        value before the first event is computed here from the parameters as set before
        initialisation (MLS 8.6: pre(v) = v.start at the initial event). Returns (lines,
        written slots) blocks and records the slots in ``init_targets``."""
        E = self.dae["expressions"]
        bindings = self.solve["layout"]["bindings"]
        byid = {v["id"]: v for v in self.dae["variables"]}

        def slot_of(vid, elem):
            v = byid.get(vid)
            names = (v.get("scalar_names") or [v["name"]]) if v else []
            b = bindings.get(names[elem]) if elem < len(names) else None
            return slot(b) if b is not None else None

        blocks = []
        for v in self.dae["variables"]:
            if not v["role"].startswith("discrete"):
                continue
            st = (v.get("attributes") or {}).get("start")
            if not isinstance(st, int) or not 0 <= st < len(E) or E[st].get("variability") != "parameter":
                continue
            names = v.get("scalar_names") or [v["name"]]
            dims = (E[st].get("value_type") or {}).get("dimensions") or []
            for si, sname in enumerate(names):
                b = bindings.get(sname)
                if b is None or _slotpair(b) in self.init_targets:
                    continue
                pre, e = funcgen.parameter_expression(self.dae, self.ctx, self.ctx.fn_names, st, slot_of,
                                                      f"start value of {v['name']}", si if dims else None)
                lines = [f"        {x}" for x in pre] + [f"        {slot(b)} = {e};"]
                blocks.append((lines, {slot(b)}))
                self.init_targets.add(_slotpair(b))
        return blocks

    def _initial_blocks(self, ini):
        """Rows and unknowns of the blocks of initial equations (lg_iblock_*); an unknown in P
        (a calculated parameter) is stored as -1 - index."""
        n = self.n_init_rows
        iblocks = (ini.get("projection_plan") or {}).get("blocks", [])
        row_targets = ini.get("row_targets") or []
        roles = ini.get("row_roles") or []
        # surplus rows (MLS 8.6: an over-determined initial system must be consistent): rumoca's
        # index reduction can make start conditions surplus rows with no unknown (a flange angle
        # fixed both by its own initial equation and by the state it is tied to). Every such row
        # is checked after the initial assignments and blocks (lg_events.c check_surplus_rows:
        # an inconsistent start fails naming the equation), also next to blocks that solve rows
        # (Tests: TiedMixed in test_fmu_surplus_init.py), and taken out of a block it was put in.
        surplus = [r for r in range(n) if r < len(roles) and roles[r] in SURPLUS_ROLES]
        if n and not iblocks:
            # one block: every row that is not surplus, unknowns from row_targets
            rows = [r for r in range(n) if r not in surplus]
            if rows and len(row_targets) == n and all(row_targets[r] for r in rows):
                iblocks = [{"rows": rows, "y_indices": [_slotpair(row_targets[r]) for r in rows]}]
            elif rows:
                self.ctx.fail("implicit initial equations without a solvable unknown set")
        else:
            iblocks = [dict(b, rows=[r for r in b["rows"] if r not in surplus])
                       if len(b["rows"]) > len(b.get("unknowns", b.get("y_indices", []))) else b for b in iblocks]
            iblocks = [b for b in iblocks if b["rows"]]
        solved = {r for b in iblocks for r in b["rows"]}
        self.init_checks = [r for r in surplus if r not in solved]
        _int_array(self.out, "lg_init_check_rows", self.init_checks)
        self.out.append(f"static const char *const lg_init_check_text[{max(len(self.init_checks), 1)}] = {{"
                        + ", ".join(cstr(x) for x in [self._init_row_text[r] for r in self.init_checks] or [""])
                        + "};")
        ib_rows, ib_vars, ib_off = [], [], [0]
        for b in iblocks:
            if "unknowns" in b:
                ys = [_slotpair(u) for u in b["unknowns"]]
            else:
                ys = [y if isinstance(y, tuple) else (SLOT_Y, y) for y in b["y_indices"]]
            if len(ys) != len(b["rows"]):
                self.ctx.fail("non-square block of initial equations")
            ib_rows += b["rows"]
            ib_vars += [i if k == SLOT_Y else -1 - i for k, i in ys]
            ib_off.append(len(ib_rows))
        self.iblocks = iblocks
        _int_array(self.out, "lg_iblock_rows", ib_rows)
        _int_array(self.out, "lg_iblock_vars", ib_vars)
        _int_array(self.out, "lg_iblock_off", ib_off)

    # ---- discrete -------------------------------------------------------------------
    def discrete(self):
        """Runtime assignments, the discrete rows (when-clauses) with their targets, clocks and
        pre() modes, and the pre() snapshot bindings."""
        dis = self.solve["discrete"]
        self._runtime_assignments(dis)
        self.dtargets = dis.get("update_targets", [])
        tk = [_slotpair(s) for s in self.dtargets]
        self.pre = [dict(b) for b in self.L.get("pre_param_bindings", [])]
        self.emit_block("lg_discrete", self._hold_from_pre(dis.get("rhs"), tk), "when-clauses and discrete equations",
                        lambda i, e: f"out[{i}] = {e};",
                        "double t, const double *Y, const double *P, double *out")
        _int_array(self.out, "lg_disc_kind", [k for k, _ in tk])
        _int_array(self.out, "lg_disc_index", [i for _, i in tk])
        slot_clock = self._slot_clocks()
        _int_array(self.out, "lg_disc_clock", [slot_clock.get(p, -1) for p in tk])
        user_slots = {_slotpair(b) for b in self.solve["layout"]["bindings"].values()}
        _int_array(self.out, "lg_disc_internal", [0 if p in user_slots else 1 for p in tk])
        _int_array(self.out, "lg_pre_dest", [b["dest_p_index"] for b in self.pre])
        _int_array(self.out, "lg_pre_kind", [SLOT_Y if "Y" in b["source"] else SLOT_P for b in self.pre])
        _int_array(self.out, "lg_pre_src", [list(b["source"].values())[0]["index"] for b in self.pre])

    def _hold_from_pre(self, block, tk):
        """The discrete rows with the value a when-equation keeps when none of its branches is
        active read from pre(v), not from v (MLS 8.3.5.1: ``v = if edge(c) then e else pre(v)``).

        rumoca writes the ``else`` of a when-equation as a load of the variable itself, which is
        pre(v) only before anything of the event has been committed. The runtime solves each
        round of the event iteration by repeated sweeps with pre() fixed (MLS appendix B), so a
        branch that fired in one sweep on a value that was still settling (a relation or a
        discrete variable of the sweep before) stayed fired: Tests.Hybrid.LatchAtStart opened at
        t = 0. The loads of a row's own discrete targets in the fallback of its when-conditional
        are redirected to their pre() snapshots; a target without one gets a snapshot slot of its
        own, appended to P (taken with the others at each round). A reinit row (a state target)
        keeps its load of the state: the state is not written inside a round (lg_events.c
        commits reinit between rounds, MLS 8.3.6), so within the round it is its value before.

        A round whose equations have no solution with pre(v) (a when-condition that its own
        branch makes false: InertiaWithFriction's ``sticks = ... pre(dir)*a < 0`` with a = 0 once
        stuck) is solved again by the runtime with the branch that fired kept for the rest of the
        round, the reading of rumoca's simulator: the kept value is ``P[hold] ? v : pre(v)``, with
        ``hold_p`` (a P slot appended here, 0 outside that second solution) in the model table."""
        import copy

        progs, outs, _ = block_programs(block, "when-clauses and discrete equations", self.ctx)
        if not progs:
            return block
        block = copy.deepcopy(block)
        progs, outs, _ = block_programs(block, "when-clauses and discrete equations", self.ctx)
        pre_of = {b["source"]["P"]["index"]: b["dest_p_index"] for b in self.pre if "P" in b["source"]}

        def pre_slot(i):
            if self.hold_p < 0:
                self.hold_p = self.npar
                self.npar += 1
            if i not in pre_of:
                pre_of[i] = self.npar
                self.pre.append({"clock_schedule": None, "dest_p_index": self.npar, "source": {"P": {"index": i}}})
                self.npar += 1
            return pre_of[i]

        for prog, o in zip(progs, split_outputs(progs, outs)):
            own = {tk[i][1] for i in o if i < len(tk) and tk[i][0] == SLOT_P}
            if not own:
                continue
            for op in prog:
                (kind, a), = op.items()
                if kind == "FunctionConditional":
                    fb = a["program"]["fallback"]
                    fb[:] = _loads_redirected(fb, own, pre_slot, lambda: self.hold_p)
        return block

    def _runtime_assignments(self, dis):
        """``lg_runtime_assign``: the values computed into P at every evaluation."""
        self.ctx.where = "runtime discrete assignments"
        rprogs, routs, rspans = block_programs(dis.get("runtime_assignment_rhs"), self.ctx.where, self.ctx)
        rper = split_outputs(rprogs, routs)
        rtargets = dis.get("runtime_assignment_targets", [])
        self.runtime_assign_states_only = not any(y >= self.nx for p in rprogs for y in _prog_loads(p)[0])
        self.out.append("static void lg_runtime_assign(double t, const double *Y, double *P)")
        self.out.append("{\n    (void)t; (void)Y; (void)P;")
        for p, o, sp in zip(rprogs, rper, rspans):
            em = ProgEmitter(self.ctx, sp)
            self.out.append("    {")
            self.out.extend(em.program(p, lambda k, e, o=o: f"{slot(rtargets[o[k]])} = {e};", "        "))
            self.out.append("    }")
        self.out.append("}\n")

    def _slot_clocks(self):
        """{(kind, index): clock} of the variables of clocked partitions: rows of clocked
        (sample) partitions are active only while their clock ticks."""
        slot_clock = {}
        var_by_id = {v["id"]: v for v in self.dae["variables"]}
        for own in (self.dae.get("systems", {}).get("clocks", {}) or {}).get("ownerships", []):
            v = var_by_id.get(own.get("variable"))
            if v is None:
                continue
            for sname in v.get("scalar_names") or [v["name"]]:
                b = self.solve["layout"]["bindings"].get(sname)
                if b is not None:
                    slot_clock[_slotpair(b)] = own.get("clock", 0)
        return slot_clock

    # ---- events ---------------------------------------------------------------------
    def events(self):
        """Relations (event indicators), time events and assert/terminate actions."""
        self._relations()
        self._time_events()
        self._actions()

    def _relations(self):
        """``lg_roots``, relation memories, zero domains, the indicator map and relation names."""
        ev = self.solve["events"]
        progs, outs = self.emit_block("lg_roots", ev.get("root_conditions"), "event indicators (relations)",
                                      lambda i, e: f"z[{i}] = {e};",
                                      "double t, const double *Y, const double *P, double *z")
        nz = max(len(ev.get("root_relation_memory_targets", [])), max(outs) + 1 if outs else 0)
        mem = ev.get("root_relation_memory_targets", [])
        _int_array(self.out, "lg_rel_mem", [(_slotpair(m)[1] if m else -1) for m in mem] + [-1] * (nz - len(mem)))
        doms = ev.get("root_zero_domains", [])
        # rumoca's zero domain: the side z = 0 belongs to; "NonPositive" (a >= b, a <= b: z <= 0 is
        # true) holds at z = 0, "Positive" (a > b, a < b) does not (tests/test_fmu_event_rounds.py)
        _int_array(self.out, "lg_rel_dom", [1 if d in ("NonPositive", "Negative") else 0 for d in doms]
                   + [0] * (nz - len(doms)))
        # relations on discrete-time values (parameters, discrete variables) have no zero-crossing
        # function: the runtime evaluates them at initialization and in every round of an event
        # iteration; the event indicators of the FMU are the relations on continuous values only
        inputs = {sn for v in self.dae["variables"] if v["role"] == "input"
                  for sn in (v.get("scalar_names") or [v["name"]])}
        self.nz = nz
        self.zmap, rel_names = _relation_tables(self.solve, progs, outs, nz, self.locate, inputs)
        self.roots_states_only = _roots_read_states_only(self.solve, progs, self.nx)
        # the algebraic blocks the relations read (when they read algebraics): the Co-Simulation
        # solver evaluates its event indicators on those only (cs_ind, compute_roots)
        self.root_blocks = None
        if not self.roots_states_only and self.runtime_assign_states_only:
            self.root_blocks = _root_blocks(self.solve, progs, self.nx, self.blocks, self.ctx)
        _int_array(self.out, "lg_root_blocks", self.root_blocks or [-1])
        _int_array(self.out, "lg_zmap", self.zmap)
        self.out.append(f"static const char *const lg_rel_name[{max(nz, 1)}] = {{"
                        + ", ".join(cstr(x) for x in rel_names or [""]) + "};")

    def _time_events(self):
        """Scheduled time events (lg_time_events) and ``lg_dyn_time``: the dynamic ones and the
        time thresholds that depend on parameters."""
        ev = self.solve["events"]
        self.ste = sorted(ev.get("scheduled_time_events", []))
        _dbl_array(self.out, "lg_time_events", self.ste)
        # roots that are sampled in time (scheduled_root_conditions) are still located as roots
        _, douts = self.emit_block("lg_dyn_time_ir", ev.get("dynamic_time_event_rhs"), "time events",
                                   lambda i, e: f"out[{i}] = {e};",
                                   "double t, const double *Y, const double *P, double *out")
        n_dyn = (max(douts) + 1) if douts else 0
        # time comparisons with parameter expressions: rumoca lists them in scheduled_time_events
        # folded with the default parameter values; evaluate them from the current P at run time
        # (the folded defaults stay in lg_time_events: an extra event instant changes nothing)
        pthr = parametric_time_thresholds(self.solve)
        self.out.append("static void lg_dyn_time(double t, const double *Y, const double *P, double *out)\n{")
        self.out.append("    lg_dyn_time_ir(t, Y, P, out);")
        for k, e in enumerate(pthr):
            self.out.append(f"    out[{n_dyn + k}] = {e};")
        self.out.append("}\n")
        self.n_dyn = n_dyn + len(pthr)

    def _actions(self):
        """assert / terminate: their conditions, messages and kinds."""
        out = self.out
        self.actions = self.solve["events"].get("actions", [])
        aprogs, _ = self.emit_block("lg_action_cond", self.solve["events"].get("action_conditions"),
                                    "assert/terminate conditions", lambda i, e: f"out[{i}] = {e};",
                                    "double t, const double *Y, const double *P, double *out")
        # (the values runtime_assign computes into P count when their programs read no algebraics:
        # the runtime evaluates them before the conditions, see step_end_lazy)
        self.actions_states_only = not any(y >= self.nx for p in aprogs for y in _prog_loads(p)[0])
        out.append("static void lg_action_msg(int i, double t, const double *Y, const double *P, char *buf, size_t n)")
        out.append("{\n    size_t pos = 0; buf[0] = 0; (void)t; (void)Y; (void)P;\n    switch (i) {")
        for ai, act in enumerate(self.actions):
            out.append(f"    case {ai}: {{")
            for part in act.get("message", {}).get("parts", []):
                self._message_part(part, act.get("span"))
            out.append("        break; }")
        out.append("    default: break;\n    }\n    (void)pos;\n}\n")
        _int_array(out, "lg_action_kind", [1 if a["kind"] == "Terminate" else 0 for a in self.actions])

    def _message_part(self, part, span):
        """The C appending one part (text or formatted number) of an assert message to buf."""
        (pk, pv), = part.items()
        if pk == "Text":
            self.out.append(f"        pos += lg_cat(buf + pos, n - pos, {cstr(pv)});")
        elif pk in ("Conversion", "Number"):
            ops = pv["value"] if pk == "Conversion" else pv
            src = pv.get("source", "Real") if pk == "Conversion" else "Real"
            em = ProgEmitter(self.ctx, span)
            self.out.append("        { double v = 0.0;")
            self.out.extend(em.program(ops, lambda k, e: f"v = {e};", "          "))
            fmt = {"Integer": 1, "Boolean": 2}.get(src, 0)
            self.out.append(f"          pos += lg_fmtnum(buf + pos, n - pos, v, {fmt}); }}")
        else:
            self.ctx.where = "assert message"
            self.ctx.fail(f"message part {pk}", span)

    # ---- clocks ---------------------------------------------------------------------
    def clocks(self):
        """Periodic clocks: default lattice, ``lg_clock_sched`` and the activation slots."""
        clk = self.solve["clocks"]
        per_sched = clk.get("periodic_event_schedules", [])
        periods, phases = [], []
        for s in per_sched:
            lat = s.get("lattice", s)
            periods.append(_frac(lat.get("period")))
            phases.append(_frac(lat.get("phase")))
        # sample(start, interval) with parameter arguments: rumoca folds them into the lattice
        # with the default values; re-evaluate the arguments from P at run time
        clock_exprs = _clock_param_exprs(self.dae, self.solve, per_sched, self.locate, self.ctx)
        acts = clk.get("activation_parameter_indices", [])
        if len(acts) != len(periods):
            self.ctx.where = "clocks"
            self.ctx.fail("clock schedule without activation slot")
        if len(periods) > MAX_CLOCKS:
            self.ctx.where = "clocks"
            self.ctx.fail(f"{len(periods)} clocks (the runtime keeps at most LG_MAX_CLOCKS = {MAX_CLOCKS})")
        self.nclocks = len(periods)
        _dbl_array(self.out, "lg_clock_period0", periods)
        _dbl_array(self.out, "lg_clock_phase0", phases)
        self.out.append("static void lg_clock_sched(int i, const double *P, double *per, double *ph)\n{\n    (void)P;")
        self.out.append("    *per = lg_clock_period0[i]; *ph = lg_clock_phase0[i];")
        self.out.append("    switch (i) {")
        for i, (pe, ph) in clock_exprs.items():
            self.out.append(f"    case {i}:")
            if pe is not None:
                self.out.append(f"        *per = {pe};")
            if ph is not None:
                self.out.append(f"        *ph = {ph};")
            self.out.append("        break;")
        self.out.append("    default: break;\n    }\n}\n")
        _int_array(self.out, "lg_clock_act", acts)

    # ---- variables ------------------------------------------------------------------
    def variables(self, identifier, param_values, enum_info, structural):
        """The FMU's model variables (``info``) and the start, kind, index, type, settable and
        nominal tables of the runtime."""
        self.info = ModelInfo(self.model, identifier, self.ny, self.nx, self.npar, len(self.zmap))
        self.info.n_time_events = len(self.ste) + self.n_dyn
        self.info.n_clocks = self.nclocks
        self.pstart = [0.0] * self.npar
        self.ystart = [0.0] * self.ny
        self.state_vr = {}
        self.strings = []  # start values of the String variables (the runtime's string table)
        for v in self.dae["variables"]:
            vt = (v.get("value_type") or {}).get("scalar", "real")
            if vt == "string":
                self._string_variable(v)
            else:
                self._scalar_variables(v, vt, param_values, enum_info, structural)
        self._derivatives()
        self._variable_tables()

    def _add(self, var: Var) -> Var:
        """Append ``var`` with the next value reference."""
        var.vr = len(self.info.variables)
        self.info.variables.append(var)
        return var

    def _string_variable(self, v):
        """A String parameter or constant (literal value, kept in the string table)."""
        a = v.get("attributes") or {}
        role = v["role"]
        text = _string_literal(self.dae, a.get("binding"))
        if text is None:
            text = _string_literal(self.dae, a.get("start"))
        span = (v.get("declaration") or {}).get("span")
        if role not in ("parameter", "constant") or (v.get("value_type") or {}).get("dimensions"):
            self.ctx.where = "variables"
            self.ctx.fail(f"String variable {v['name']} that is not a scalar parameter or constant", span)
        if text is None:
            self.ctx.where = "variables"
            self.ctx.fail(f"String parameter {v['name']} whose value is not a literal", span)
        caus, var = ("parameter", "fixed") if role == "parameter" else ("local", "constant")
        self._add(Var(v["name"], 0, "S", len(self.strings), "String", caus, var, None, "exact",
                      description=a.get("description"), text=text))
        self.strings.append(text)

    def _start_values(self, v, a):
        """Start values of the scalars of ``v`` from the IR (None where unknown)."""
        role = v["role"]
        starts = a.get("start_values") or a.get("binding_values")
        if role == "parameter" and a.get("binding_values") is not None:
            starts = a.get("binding_values")
        if starts is None:
            for key in (("binding", "start") if role == "parameter" else ("start", "binding")):
                if a.get(key) is not None:
                    starts = _const_eval(self.dae["expressions"], a[key])
                    if starts is not None:
                        break
        return starts

    def _scalar_variables(self, v, vt, param_values, enum_info, structural):
        """One model variable per scalar of a Real/Integer/Boolean/enumeration variable ``v``."""
        a = v.get("attributes") or {}
        role = v["role"]
        starts = self._start_values(v, a)
        calc_params = {i for k, i in self.init_targets if k == SLOT_P}
        for si, sname in enumerate(v.get("scalar_names") or [v["name"]]):
            b = self.solve["layout"]["bindings"].get(sname)
            if b is None:
                continue
            kind, idx = _slotpair(b)
            kind = "Y" if kind == SLOT_Y else "P"
            st = None
            if starts is not None and si < len(starts) and starts[si] is not None:
                st = float(starts[si])
            if role == "parameter" and sname in param_values and param_values[sname] is not None:
                st = float(param_values[sname])
            if st is None:
                st = 0.0
            if kind == "Y":
                self.ystart[idx] = st
            else:
                self.pstart[idx] = st
            typ = {"real": "Real", "integer": "Integer", "boolean": "Boolean"}.get(vt, "Integer")
            enum_lits = enum_info.get(v["name"])
            if enum_lits:
                typ = "Enumeration"
            calculated = idx in calc_params if role == "parameter" else \
                (SLOT_Y if kind == "Y" else SLOT_P, idx) in self.init_targets
            # FMI 2.0 (2.2.7): a value the importer cannot change is causality local, variability
            # constant, initial exact; fmi2Set* on it fails naming it
            frozen = role == "parameter" and v["name"] in structural and not calculated
            caus, var, initial = _causality(role, a, typ, kind, calculated, frozen)
            desc = a.get("description")
            if frozen:
                desc = (desc + " " if desc else "") + \
                    ("(constant of this FMU: rumoca built its value into the code; landinggear run/sweep "
                     "rebuild the FMU for another value)")
            vv = self._add(Var(sname, 0, kind, idx, typ, caus, var, st, initial, a.get("unit"), desc,
                               min=_num(a.get("minimum_values"), si), max=_num(a.get("maximum_values"), si),
                               nominal=_num(a.get("nominal_values"), si), enum_literals=enum_lits))
            if initial == "calculated" or caus == "calculatedParameter":
                vv.start = None
            if role == "state":
                self.state_vr[idx] = vv.vr
            if caus == "output":
                self.info.outputs.append(vv.vr)

    def _derivatives(self):
        """A variable per state rumoca introduced itself, and der(x) of every state."""
        names = self.L.get("solver_maps", {}).get("names", [])
        info = self.info
        self.coordinate_of = _coordinate_rows(self.solve, self.nx)
        y_var = {v.index: v for v in info.variables if v.kind == "Y"}
        for i in range(self.nx):
            if i not in self.state_vr:
                # a state rumoca introduced itself (e.g. a state coordinate of a selected subset)
                nm = (names[i] if i < len(names) else f"x{i}").replace("$", "_")
                calc = (SLOT_Y, i) in self.init_targets
                of = y_var.get(self.coordinate_of.get(i))  # the variable it stands for: its nominal too
                vv = self._add(Var(nm, 0, "Y", i, "Real", "local", "continuous",
                                   None if calc else self.ystart[i], "calculated" if calc else "exact",
                                   description="state introduced by the compiler" + (f": {of.name}" if of else ""),
                                   nominal=of.nominal if of else None))
                self.state_vr[i] = vv.vr
            sname = next(x.name for x in info.variables if x.vr == self.state_vr[i])
            dv = self._add(Var(f"der({sname})", 0, "D", i, "Real", "local", "continuous",
                               None, "calculated", derivative_of=self.state_vr[i], unit=None))
            info.derivatives.append(dv.vr)
            info.states.append(self.state_vr[i])

    def _variable_tables(self):
        """Start values, per value reference its slot kind, index, type and settability, the
        state nominals and the string table."""
        out, variables = self.out, self.info.variables
        _dbl_array(out, "lg_p_start", self.pstart)
        _dbl_array(out, "lg_y_start", self.ystart)
        types = {"Real": 0, "Integer": 1, "Boolean": 2, "Enumeration": 1, "String": 3}
        _int_array(out, "lg_var_kind", [SLOT[v.kind] for v in variables])
        _int_array(out, "lg_var_index", [v.index for v in variables])
        _int_array(out, "lg_var_type", [types[v.type] for v in variables])
        _int_array(out, "lg_var_settable", [1 if (v.causality in ("parameter", "input") or
                                                  (v.initial == "exact" and v.kind == "Y")) else 0
                                             for v in variables])
        nominals = [1.0] * self.nx
        for v in variables:
            if v.kind == "Y" and v.index < self.nx and v.nominal:
                nominals[v.index] = abs(v.nominal)
        _dbl_array(out, "lg_x_nominal", nominals)
        out.append(f"static const char *const lg_str_start[{max(len(self.strings), 1)}] = {{"
                   + ", ".join(cstr(x) for x in self.strings or [""]) + "};")
        _int_array(out, "lg_var_elements", xml.fmi3_element_counts(self.info))

    # ---- dependencies ---------------------------------------------------------------
    def dependencies(self):
        """One dependency analysis: the structural pattern of d(der x)/dx for the CS solver's
        grouped difference quotients (lg_jac_pattern), and the ModelStructure dependencies
        (states and inputs) of the derivatives and the outputs (``info.dependencies``)."""
        info, nx = self.info, self.nx
        seeds = {(v.kind, v.index): ("u", v.vr) for v in info.variables
                 if v.causality == "input" and v.kind in ("Y", "P")}
        full = state_jacobian_pattern(self.solve, nx, self.ctx, seeds=seeds, full=True)
        self.pattern = [sorted(k for k in r if isinstance(k, int)) for r in full[0]] if (full is not None and nx) else None
        if full is not None:
            self._model_structure(*full)
        if self.pattern is not None:
            flat = [0] * (nx * nx)
            for i, cols in enumerate(self.pattern):
                for j in cols:
                    flat[i * nx + j] = 1
            self.out.append(f"static const unsigned char lg_jac_pattern[{nx * nx}] = {{" + ",".join(map(str, flat)) + "};")

    def _model_structure(self, rows, dep):
        """``info.dependencies``: the state and input vrs each derivative and output depends on
        (None: unknown)."""
        info, nx = self.info, self.nx
        svrs = set(info.states)
        state_vr_of = {v.index: v.vr for v in info.variables if v.kind == "Y" and v.index < nx and v.vr in svrs}

        def known_vrs(ks):
            found = set()
            for k in ks:
                if isinstance(k, int):
                    if k not in state_vr_of:
                        return None
                    found.add(state_vr_of[k])
                else:
                    found.add(k[1])
            return sorted(found)

        for v in info.variables:
            if v.derivative_of is not None and v.kind == "D":
                info.dependencies[v.vr] = known_vrs(rows[v.index]) if v.index < len(rows) else None
            elif v.vr in info.outputs and v.kind in ("Y", "P"):
                if v.kind == "Y" and v.index < nx:
                    info.dependencies[v.vr] = [state_vr_of[v.index]] if v.index in state_vr_of else None
                elif v.kind == "Y":
                    info.dependencies[v.vr] = known_vrs(dep.get(("Y", v.index), set()))
                else:  # a discrete output: no continuous dependency
                    info.dependencies[v.vr] = []

    # ---- the model table ------------------------------------------------------------
    def model_table(self):
        """``const lg_model LG_MODEL``: every field of lg_model.h by name (designated initialisers)."""
        iep = self.L.get("initial_event_parameter_index")
        fields = [
            ("name", cstr(self.model)), ("nx", self.nx), ("ny", self.ny), ("np", self.npar), ("nz", self.nz),
            ("ndisc", len(self.dtargets)), ("nact", len(self.actions)), ("nblocks", len(self.blocks)),
            ("niblocks", len(self.iblocks)), ("ninitrows", self.n_init_rows), ("npre", len(self.pre)),
            ("ntimeev", len(self.ste)), ("ndyntime", self.n_dyn), ("nclocks", self.nclocks),
            ("nvars", len(self.info.variables)),
            ("deriv", "lg_deriv"), ("residual_prog", "lg_residual_prog"), ("row_prog", "lg_row_prog"),
            ("block_rows", "lg_block_rows"), ("block_vars", "lg_block_vars"), ("block_off", "lg_block_off"),
            ("explicit_prog", "lg_explicit"), ("block_explicit", "lg_block_explicit"),
            ("explicit_run", "lg_explicit_run"),
            ("init_update", "lg_init_update"), ("init_residual_prog", "lg_init_residual_prog"),
            ("init_row_prog", "lg_init_row_prog"), ("iblock_rows", "lg_iblock_rows"),
            ("iblock_vars", "lg_iblock_vars"), ("iblock_off", "lg_iblock_off"),
            ("ninitchecks", len(self.init_checks)), ("init_check_rows", "lg_init_check_rows"),
            ("init_check_text", "lg_init_check_text"),
            ("runtime_assign", "lg_runtime_assign"), ("discrete", "lg_discrete"),
            ("disc_kind", "lg_disc_kind"), ("disc_index", "lg_disc_index"),
            ("disc_clock", "lg_disc_clock"), ("disc_internal", "lg_disc_internal"),
            ("pre_dest", "lg_pre_dest"), ("pre_kind", "lg_pre_kind"), ("pre_src", "lg_pre_src"),
            ("roots", "lg_roots"), ("rel_mem", "lg_rel_mem"), ("rel_dom", "lg_rel_dom"),
            ("time_events", "lg_time_events"), ("dyn_time", "lg_dyn_time"),
            ("action_cond", "lg_action_cond"), ("action_msg", "lg_action_msg"), ("action_kind", "lg_action_kind"),
            ("clock_sched", "lg_clock_sched"), ("clock_act", "lg_clock_act"),
            ("p_start", "lg_p_start"), ("y_start", "lg_y_start"), ("var_kind", "lg_var_kind"),
            ("var_index", "lg_var_index"), ("var_type", "lg_var_type"), ("var_settable", "lg_var_settable"),
            ("x_nominal", "lg_x_nominal"), ("initial_event_p", iep if iep is not None else -1),
            ("jac_pattern", "lg_jac_pattern" if self.pattern is not None else "NULL"),
            ("nstr", len(self.strings)), ("str_start", "lg_str_start"),
            ("tear_vars", "lg_tear_vars"), ("tear_off", "lg_tear_off"), ("tear_causal", "lg_tear_causal"),
            ("tear_causal_off", "lg_tear_causal_off"), ("tear_rows", "lg_tear_rows"),
            ("tear_rows_off", "lg_tear_rows_off"),
            ("nzx", len(self.zmap)), ("zmap", "lg_zmap"), ("rel_name", "lg_rel_name"),
            ("var_elements", "lg_var_elements"),
            ("roots_states_only", int(self.roots_states_only)),
            ("step_end_lazy", int(self.roots_states_only and self.actions_states_only and self.all_explicit
                                  and self.runtime_assign_states_only)),
            ("hold_p", self.hold_p),
            ("nroot_blocks", len(self.root_blocks) if self.root_blocks is not None else -1),
            ("root_blocks", "lg_root_blocks"),
        ]
        _emit_var_names(self.out, self.info.variables)
        self.out.append("const lg_model LG_MODEL = {")
        self.out.extend(f"    .{name} = {value}," for name, value in fields)
        self.out.append("};")


# rumoca's roles of initial rows with no unknown of their own (checked, not solved)
SURPLUS_ROLES = ("SurplusAlgebraicCheck", "SurplusCheck")


def _emit_var_names(out, variables):
    """lg_var_name(vr): the name of a variable, for the runtime's messages (lg_model.h)."""
    out.append(f"static const char *const lg_var_names[{max(len(variables), 1)}] = {{"
               + ", ".join(cstr(v.name) for v in variables or [Var("", 0, "Y", 0, "Real", "local", "continuous")])
               + "};")
    out.append("const char *lg_var_name(unsigned vr)\n{")
    out.append(f"    return vr < {len(variables)}u ? lg_var_names[vr] : \"?\";\n}}\n")


def _causality(role, a, typ, kind, calculated, frozen):
    """(causality, variability, initial) of one scalar variable; ``calculated``: the initial
    assignments set its slot; ``frozen``: a structural parameter exported as a constant."""
    if frozen or role == "constant":
        return "local", "constant", "exact"
    if role == "parameter":
        caus = "calculatedParameter" if calculated else "parameter"
        var = "tunable" if a.get("tunable") and caus == "parameter" else "fixed"
        return caus, var, "calculated" if calculated else "exact"
    caus = "output" if a.get("causality") == "output" or role == "output" else (
        "input" if role == "input" else "local")
    var = "continuous" if (typ == "Real" and (kind == "Y" or role == "input")) else "discrete"
    if role == "state":
        initial = "calculated" if calculated else "exact"
    elif caus == "output":
        initial = "calculated"
    elif kind == "P":
        initial = "calculated" if calculated else "exact"
    else:
        initial = "calculated"
    if caus == "input":
        initial = None
    return caus, var, initial


def _roots_read_states_only(solve, progs, nx) -> bool:
    """True when the relation functions read nothing that an evaluation of the continuous
    equations computes: only states (Y[0..nx-1]), time and P slots other than the runtime
    assignments' targets.  The Co-Simulation solver then evaluates its event indicators without
    solving the algebraic blocks (AntiSkidLanding: v < vStop, a state against a parameter)."""
    dis = solve["discrete"]
    computed_p = {list(t.values())[0]["index"] for t in dis.get("runtime_assignment_targets", []) if "P" in t}
    for p in progs:
        ys, ps = _prog_loads(p)
        if any(y >= nx for y in ys) or ps & computed_p:
            return False
    return True


def _root_blocks(solve, root_progs, nx, blocks, ctx) -> list[int] | None:
    """The algebraic blocks (ascending) that the relation programs ``root_progs`` read, with the
    blocks those read in turn, or None when a block row has no residual program.  The blocks are
    in evaluation order (each reads only itself and earlier blocks), so one pass from the last
    block back collects them.  GearWalkBraking: the relations read the wheel speed, the PBM
    mode quantities, the brake pressure and the sensed deceleration, a few of the model's blocks
    (the tyre, the brake and the fuzzy inference are not among them)."""
    rblock = solve["continuous"]["residual"] if solve["continuous"].get("residual") \
        else solve["continuous"]["implicit_rhs"]
    progs, outs, _ = block_programs(rblock, "algebraic equations", ctx)
    row_prog = {r: pi for pi, o in enumerate(split_outputs(progs, outs)) for r in o}
    need = {y for p in root_progs for y in _prog_loads(p)[0] if y >= nx}
    picked = []
    for b in reversed(range(len(blocks))):
        ys = {y if isinstance(y, int) else _slotpair(y)[1] for y in blocks[b]["y_indices"]}
        if not ys & need:
            continue
        if any(r not in row_prog for r in blocks[b]["rows"]):
            return None
        picked.append(b)
        for r in blocks[b]["rows"]:
            need |= {y for y in _prog_loads(progs[row_prog[r]])[0] if y >= nx}
    return sorted(picked)


def _relation_tables(solve, progs, outs, nz, locate, inputs):
    """(zmap, names): the relation index of each event indicator (the relations that read a
    continuous quantity: a state or algebraic variable, time, an input or a value the runtime
    assignments compute), and per relation a text for messages: its source, location and the
    variables it reads (the component is their prefix)."""
    dis = solve["discrete"]
    cont_p = {list(t.values())[0]["index"] for t in dis.get("runtime_assignment_targets", []) if "P" in t}
    slot_name = {}
    for name, b in solve["layout"]["bindings"].items():
        slot_name.setdefault(_slotpair(b), name)
    # inputs stored in P change continuously too
    cont_p |= {i for (k, i), n in slot_name.items() if k == 1 and n in inputs}
    per = split_outputs(progs, outs)
    continuous = [False] * nz
    names = [f"relation {i}" for i in range(nz)]
    plan = ((solve["events"].get("root_plan") or {}).get("programs")) or []
    for pi, (p, o) in enumerate(zip(progs, per)):
        ys, ps = _prog_loads(p)
        timed = _reads_time(p)
        cont = bool(ys) or timed or bool(ps & cont_p)
        read = sorted({slot_name[(0, y)] for y in ys if (0, y) in slot_name} |
                      {slot_name[(1, q)] for q in ps if (1, q) in slot_name})
        span = plan[pi].get("span") if pi < len(plan) else None
        text = getattr(locate, "text", None)
        src = (text(span) if (text and span) else None) or ""
        where = locate(span) if (locate and span) else "unknown location"
        desc = f"'{' '.join(src.split())[:80]}' ({where}" + (f", reads {', '.join(read[:4])}" if read else "") + ")"
        for i in o:
            if i < nz:
                continuous[i] = cont
                names[i] = desc
    return [i for i in range(nz) if continuous[i]], names


def _loads_redirected(ops, own, pre_slot, hold):
    """``ops`` with each scalar load of a P slot ``i`` in ``own`` replaced by the kept value
    ``P[hold()] ? P[i] : P[pre_slot(i)]`` (registers past those of ``ops``)."""
    base = _reg_count(ops)

    def kept(dst, i):
        pi = pre_slot(i)
        return [{"LoadP": {"dst": base, "index": hold()}}, {"LoadP": {"dst": base + 1, "index": i}},
                {"LoadP": {"dst": base + 2, "index": pi}},
                {"Select": {"dst": dst, "cond": base, "if_true": base + 1, "if_false": base + 2}}]

    new = []
    for op in ops:
        (k, a), = op.items()
        if k == "LoadP" and a["index"] in own:
            new += kept(a["dst"], a["index"])
        elif (k == "TensorLoad" and a.get("input") == "P" and a.get("lanes", 1) == 1
              and a.get("seed_start") is None and all(a["input_start"] + i in own for i in range(a["count"]))):
            for i in range(a["count"]):
                new += kept(a["dst_start"] + i, a["input_start"] + i)
        else:
            if k == "FunctionConditional":  # an else that is itself a conditional: its own else keeps too
                fb = a["program"]["fallback"]
                fb[:] = _loads_redirected(fb, own, pre_slot, hold)
            new.append(op)
    return new


def _reads_time(ops) -> bool:
    found = False

    def walk(x):
        nonlocal found
        if isinstance(x, dict):
            for k, v in x.items():
                if k == "LoadTime":
                    found = True
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)
    walk(ops)
    return found


_AFFINE_BINARY = ("Add", "Sub", "Mul", "Div")


def _reads(kind, a):
    if kind in ("Binary", "Compare"):
        return [a["lhs"], a["rhs"]]
    if kind == "Unary":
        return [a["arg"]]
    if kind == "Select":
        return [a["cond"], a["if_true"], a["if_false"]]
    if kind in ("Move", "StoreOutput"):
        return [a["src"]]
    if kind == "PureCall":
        return [st + i for st, inp in zip(a["input_starts"], a["site"]["inputs"])
                for i in range(inp.get("scalar_count", 1))]
    return []


def _loads_y(x, y) -> bool:
    """Whether the nested programs of an op load Y[y]."""
    if isinstance(x, dict):
        ld = x.get("LoadY")
        if isinstance(ld, dict) and ld.get("index") == y:
            return True
        if "TensorLoad" in x and x["TensorLoad"].get("input") == "Y":
            t = x["TensorLoad"]
            if t["input_start"] <= y < t["input_start"] + t["count"] * max(t.get("lanes", 1), 1):
                return True
        return any(_loads_y(v, y) for v in x.values())
    if isinstance(x, list):
        return any(_loads_y(v, y) for v in x)
    return False


def _writes(kind, a):
    if kind == "FunctionConditional":  # its arms store their results from dst_start on
        from .cgen import _store_count

        return list(range(a["dst_start"], a["dst_start"] + _store_count(a["program"]["fallback"])))
    if kind == "PureCall":
        n = sum(o["value_type"].get("scalar_count", 1) for o in a["site"]["outputs"])
        return list(range(a["dst_start"], a["dst_start"] + n))
    return [a["dst"]] if "dst" in a else []


def _scalar_ops(op):
    """A TensorLoad or TensorBinary of one lane as the scalar LoadY/LoadP/Binary ops cgen emits
    for it (so that affine_path can follow one element); any other op as it is."""
    (kind, a), = op.items()
    if a.get("lanes", 1) != 1 or a.get("seed_start") is not None:
        return [op]
    if kind == "TensorLoad" and a.get("input") in ("Y", "P"):
        load = "LoadY" if a["input"] == "Y" else "LoadP"
        return [{load: {"dst": a["dst_start"] + i, "index": a["input_start"] + i}} for i in range(a["count"])]
    if kind == "TensorBinary":
        return [{"Binary": {"dst": a["dst_start"] + i, "op": a["op"], "lhs": a["lhs_start"] + i * a["lhs_stride"],
                            "rhs": a["rhs_start"] + i * a["rhs_stride"]}} for i in range(a["count"])]
    return [op]


def one_output(ops, k):
    """The program ops of several outputs reduced to its output number k: its other stores
    dropped, stores of ranges and one-lane tensor loads and binaries written per element."""
    out, n = [], 0
    for op in ops:
        (kind, a), = op.items()
        if kind == "StoreOutputRange":  # one store per element, as cgen emits it
            srcs = [a["start"] + i * a["stride"] for i in range(a["count"])]
        elif kind == "StoreOutput":
            srcs = [a["src"]]
        else:
            out.extend(_scalar_ops(op))
            continue
        if n <= k < n + len(srcs):
            out.append({"StoreOutput": {"src": srcs[k - n]}})
        n += len(srcs)
    return out


def affine_path(ops, y):
    """The chain of operations from the only load of Y[y] to the residual output when the
    residual is affine in Y[y] along it (each step adds, subtracts, multiplies or divides by a
    value that does not depend on y, or negates); None otherwise.  Entries: (kind, args, side)
    with side the operand slot ("lhs", "rhs", "arg", "src") that carries y."""
    path, live, used, loaded = [], {}, set(), False
    for op in ops:
        (kind, a), = op.items()
        if kind not in ("LoadY", "LoadP", "LoadTime", "Const", "Binary", "Compare", "Unary",
                        "Select", "Move", "PureCall", "StoreOutput", "FunctionConditional"):
            return None
        if kind == "FunctionConditional" and _loads_y(a, y):
            return None  # (a lazy if-expression, f = if c then g(..) else h: a value unless it reads y)
        reads = _reads(kind, a)
        tainted = [r for r in reads if r in live or r in used]
        if kind == "LoadY" and a["index"] == y:
            if loaded:
                return None
            loaded = True
            path.append((kind, a, None))
        elif tainted:
            r = tainted[0]
            if len(tainted) != 1 or reads.count(r) != 1 or r in used or live[r] != len(path) - 1:
                return None  # y used twice, or a branch of the path
            used.add(r)
            del live[r]
            if not ((kind == "Binary" and a["op"] in _AFFINE_BINARY) or kind in ("Move", "StoreOutput")
                    or (kind == "Unary" and a["op"] in ("Neg", "Identity"))):
                return None
            side = next(k for k in ("lhs", "rhs", "arg", "src") if a.get(k) == r)
            if kind == "Binary" and a["op"] == "Div" and side == "rhs":
                return None  # y in a denominator
            path.append((kind, a, side))
            if kind == "StoreOutput":
                continue
        for w in _writes(kind, a):
            live.pop(w, None)
            used.discard(w)
        if path and path[-1][1] is a and kind != "StoreOutput":
            live[a["dst"]] = len(path) - 1
    if len(path) < 2 or path[-1][0] != "StoreOutput":
        return None
    return path


def _explicit_run_lines(explicit):
    """``lg_explicit_run(b, ...)``: the blocks from b on solved in order by their exact solutions
    (lg_exN inlined, one straight run instead of a call and a dispatch per block) up to the first
    block that is not explicit or whose exact solution fails; returns that block (nblocks: all
    solved).  The same arithmetic in the same order as lg_explicit block by block."""
    nb = len(explicit)
    lines = ["static int lg_explicit_run(int b, double t, double *Y, const double *P)", "{",
             "    (void)t; (void)Y; (void)P;", "    switch (b) {"]
    for b, e in enumerate(explicit):
        lines.append(f"    case {b}: if (lg_ex{e}(t, Y, P)) return {b}; /* fall through */" if e >= 0
                     else f"    case {b}: return {b};")
    lines += ["    default: break;", "    }", f"    return {nb};", "}", ""]
    return lines


def _inverse_lines(path, y, ind):
    """C lines that solve residual = 0 for Y[y] by undoing the affine path backwards
    (returns 1 -- use Newton -- when a factor is zero or the result is not finite)."""
    lines = [f"{ind}double v = 0.0;"]
    for kind, a, side in reversed(path[1:-1]):
        if kind != "Binary":
            if kind == "Unary" and a["op"] == "Neg":
                lines.append(f"{ind}v = -v;")
            continue
        other = f"r[{a['rhs'] if side == 'lhs' else a['lhs']}]"
        op = a["op"]
        if op == "Add":
            lines.append(f"{ind}v = v - {other};")
        elif op == "Sub":
            lines.append(f"{ind}v = v + {other};" if side == "lhs" else f"{ind}v = {other} - v;")
        elif op == "Mul":
            lines.append(f"{ind}if ({other} == 0.0) return 1;")
            lines.append(f"{ind}v = v / {other};")
        else:  # Div, y in the numerator
            lines.append(f"{ind}if ({other} == 0.0) return 1;")
            lines.append(f"{ind}v = v * {other};")
    lines.append(f"{ind}if (!isfinite(v)) return 1;")
    lines.append(f"{ind}Y[{y}] = v;")
    lines.append(f"{ind}return 0;")
    return lines


def _string_literal(dae, eid):
    """The text of a String literal expression (None if eid is not one)."""
    if not isinstance(eid, int):
        return None
    op = dae["expressions"][eid]["operation"]
    if op.get("kind") == "literal" and isinstance(op.get("value"), dict) and "string" in op["value"]:
        return op["value"]["string"]
    return None


def _signature(dae, fn):
    types = {vt["id"]: vt["value_type"] for vt in dae.get("value_types", [])}
    kind = {"real": "real", "integer": "integer", "boolean": "boolean"}
    ins = tuple((tuple(types.get(p["value_type"], {}).get("dimensions") or []),
                 kind.get(types.get(p["value_type"], {}).get("scalar"), "integer"))
                for p in fn.get("parameters", []))
    outs = tuple(tuple(types.get(v["value_type"], {}).get("dimensions") or [])
                 for v in fn.get("values", []) if v.get("role") == "output")
    return ins, outs


def _resolve_call(dae, names, owner, site, code=None, text=None):
    """The C function of a PureCall site, found by the callee's signature (input shapes and
    scalar kinds, output shapes); a tuple of names when several functions share it. ``text``:
    the source of the equation that makes the call; of functions that share the signature, the
    one whose name is called there (``esduForce(`` or ``Vertical.esduForce(``), when only one is."""
    fns = dae.get("functions", []) or []
    kind = {"real": "real", "integer": "integer", "boolean": "boolean"}
    ins = tuple((tuple(i.get("dimensions") or []), kind.get((i.get("scalar") or {}).get("kind"), "integer"))
                for i in site.get("inputs", []))
    outs = tuple(tuple((o.get("value_type") or {}).get("dimensions") or []) for o in site.get("outputs", []))
    cands = [f for f in fns if _signature(dae, f) == (ins, outs)]
    if not cands:  # enumeration/integer kinds may be reported differently: shapes only
        cands = [f for f in fns if tuple(d for d, _ in _signature(dae, f)[0]) == tuple(d for d, _ in ins)
                 and _signature(dae, f)[1] == outs]
    # rumoca may hold one function twice, under its full name and under the short name a call
    # inside its package used (same declaration): those are one function
    def ident(f):
        sp = (f.get("declaration") or {}).get("span")
        return (sp.get("source"), sp.get("start"), sp.get("end")) if sp else f["name"]

    distinct = {ident(f): f["name"] for f in cands}
    if len(distinct) > 1 and text:
        called = [f for f in cands
                  if re.search(r"(?<![\w.])(?:\w+\.)*" + re.escape(f["name"].rsplit(".", 1)[-1]) + r"\s*\(", text)]
        if len({ident(f) for f in called}) == 1:
            cands = called
            distinct = {ident(f): f["name"] for f in cands}
    if len(distinct) == 1:
        # ... but rumoca also specialises a function per call (loop ranges folded with the
        # arguments): those copies are one function only when their C code is the same
        if code is not None and len({code.get(f["id"]) for f in cands}) > 1:
            return tuple(sorted(f"{f['name']} (#{f['id']})" for f in cands))
        return names.get(cands[0]["id"])
    if len(distinct) > 1:
        return tuple(sorted(distinct.values()))
    return None


def _const_eval(E, eid):
    """Flat list of values of a constant (literal) expression, or None."""
    try:
        op = E[eid]["operation"]
    except (IndexError, KeyError, TypeError):
        return None
    k = op.get("kind")
    if k == "literal":
        v = op.get("value")
        if isinstance(v, dict) and len(v) == 1:
            (vk, vv), = v.items()
            if vk in ("real", "integer"):
                return [float(vv)]
            if vk == "boolean":
                return [1.0 if vv else 0.0]
            if vk == "enumeration" and isinstance(vv, (int, float)):
                return [float(vv)]
            if vk in ("enumeration", "enum") and isinstance(vv, dict):
                idx = vv.get("index", vv.get("ordinal"))
                return [float(idx)] if idx is not None else None
        return None
    if k == "unary" and op.get("operator") in ("minus", "negate", "neg"):
        inner = _const_eval(E, op.get("operand", op.get("argument")))
        return [-x for x in inner] if inner else None
    if k == "array":
        out = []
        for item in op.get("elements") or op.get("operands") or []:
            sub = _const_eval(E, item)
            if sub is None:
                return None
            out += sub
        return out
    return None


def _coordinate_rows(solve: dict, nx: int) -> dict:
    """{coordinate slot: variable slot} from the identity rows of the continuous residual,
    ``$state_coordinates[k] - v = 0``: rumoca writes them as one tensor row (a TensorLoad of the
    coordinates, LoadY of the variables, a TensorBinary Sub) or as scalar rows (LoadY, LoadY, Sub)."""
    progs = ((((solve.get("continuous") or {}).get("residual") or {}).get("scalar_programs") or {})
             .get("programs") or [])
    out = {}
    for prog in progs:
        reg = {}  # register -> Y slot of a plain load
        for op in prog:
            (kind, a), = op.items()
            if kind == "LoadY":
                reg[a["dst"]] = a["index"]
            elif kind == "TensorLoad" and a.get("input") == "Y" and a.get("lanes", 1) == 1:
                for k in range(a["count"]):
                    reg[a["dst_start"] + k] = a["input_start"] + k
            elif kind == "TensorBinary" and a.get("op") == "Sub" and a.get("lanes", 1) == 1:
                for k in range(a["count"]):
                    _identity_pair(out, reg.get(a["lhs_start"] + k * a["lhs_stride"]),
                                   reg.get(a["rhs_start"] + k * a["rhs_stride"]), nx)
            elif kind == "Binary" and a.get("op") == "Sub" and len(prog) == 4:
                _identity_pair(out, reg.get(a["lhs"]), reg.get(a["rhs"]), nx)
            if kind not in ("LoadY", "TensorLoad"):  # a register written otherwise holds no plain load
                reg.pop(a.get("dst"), None)
                for k in range(a.get("count", 0) if "dst_start" in a else 0):
                    reg.pop(a["dst_start"] + k, None)
    return out


def _identity_pair(out: dict, a, b, nx: int) -> None:
    """Record a residual ``Y[a] - Y[b]`` that ties a coordinate (slot < nx) to a variable."""
    if a is None or b is None or (a < nx) == (b < nx):
        return
    i, j = (a, b) if a < nx else (b, a)
    out.setdefault(i, j)


def _num(vals, i):
    if vals is None or i >= len(vals) or vals[i] is None:
        return None
    try:
        return float(vals[i])
    except (TypeError, ValueError):
        return None


def _frac(x):
    if x is None:
        return 0.0
    if isinstance(x, dict):
        return float(x.get("num", 0)) / float(x.get("den", 1))
    return float(x)


def _int_array(out, name, vals):
    vals = list(vals) or [0]
    out.append(f"static const int {name}[{len(vals)}] = {{{', '.join(str(int(v)) for v in vals)}}};")


def _dbl_array(out, name, vals):
    vals = list(vals) or [0.0]
    out.append(f"static const double {name}[{len(vals)}] = {{{', '.join(cnum(v) for v in vals)}}};")


_OPNAMES = {"LoadY", "LoadP", "LoadTime", "Const", "Binary", "Compare", "Unary", "Select", "StoreOutput",
            "Move", "Copy", "LoadSeed", "PureCall", "TensorLoad", "TensorBinary", "TensorUnary",
            "TensorCopy", "TensorConcatenate", "FunctionConditional", "StoreOutputRange"}


def _iter_programs(node):
    """Every register program (list of single-key op dicts) anywhere in an IR subtree."""
    if isinstance(node, list):
        if node and all(isinstance(o, dict) and len(o) == 1 and next(iter(o)) in _OPNAMES for o in node):
            yield node
            return
        for x in node:
            yield from _iter_programs(x)
    elif isinstance(node, dict):
        for k, v in node.items():
            if k.endswith("_plan"):
                continue  # the same programs in the verbose form
            yield from _iter_programs(v)


_SCALAR_OPS = {"LoadY", "LoadP", "LoadTime", "LoadSeed", "Const", "Binary", "Compare", "Unary", "Select",
               "Move", "Copy"}


def _lin_shift(x, off):
    """(time*scale + offset) + off"""
    return ("t", off if x[1] is None else f"({x[1]} + {off})", x[2])


def _lin_scale(x, k):
    """(time*scale + offset) * k"""
    return ("t", None if x[1] is None else f"({x[1]} * {k})", k if x[2] is None else f"({x[2]} * {k})")


def parametric_time_thresholds(solve: dict) -> list[str]:
    """C expressions (of P) of the thresholds of every comparison of an affine function of time
    with an expression of parameters (``time >= tStop``, ``time - t0 > delay``,
    ``k*time >= p``, ``p - time < q`` ...).

    rumoca folds such thresholds with the *default* parameter values into
    ``scheduled_time_events``; an FMU whose parameters were changed would then miss (or
    misplace) the event.  The runtime evaluates these expressions from the current P instead,
    after initialization and after every event."""
    from .cgen import _BIN, _UN

    found: list[str] = []
    for prog in _iter_programs(solve):
        R: dict[int, tuple] = {}
        for op in prog:
            (kind, a), = op.items()
            d = a.get("dst") if isinstance(a, dict) else None
            val = None
            if kind == "LoadP":
                val = ("p", f"P[{a['index']}]")
            elif kind == "Const":
                val = ("p", cnum(a["value"]))
            elif kind == "LoadTime":
                val = ("t", None, None)  # time*scale + offset (None: scale 1, offset 0)
            elif kind in ("Move", "Copy") and "src" in a and a.get("count", 1) == 1:
                val = R.get(a["src"])
            elif kind == "Unary":
                x = R.get(a["arg"])
                tpl = _UN.get(a["op"])
                if x and x[0] == "p" and tpl:
                    val = ("p", tpl.format(a=x[1]))
                elif x and x[0] == "t" and a["op"] == "Neg":
                    val = _lin_scale(x, "(-1.0)")
            elif kind == "Binary":
                x, y, op_ = R.get(a["lhs"]), R.get(a["rhs"]), a["op"]
                if x and y:
                    if x[0] == "p" and y[0] == "p" and _BIN.get(op_):
                        val = ("p", _BIN[op_].format(a=x[1], b=y[1]))
                    elif x[0] == "t" and y[0] == "p" and op_ in ("Add", "Sub"):
                        val = _lin_shift(x, y[1] if op_ == "Add" else f"(-{y[1]})")
                    elif x[0] == "p" and y[0] == "t" and op_ == "Add":
                        val = _lin_shift(y, x[1])
                    elif x[0] == "p" and y[0] == "t" and op_ == "Sub":  # p - (a t + b)
                        val = _lin_shift(_lin_scale(y, "(-1.0)"), x[1])
                    elif x[0] == "t" and y[0] == "p" and op_ == "Mul":
                        val = _lin_scale(x, y[1])
                    elif x[0] == "p" and y[0] == "t" and op_ == "Mul":
                        val = _lin_scale(y, x[1])
                    elif x[0] == "t" and y[0] == "p" and op_ == "Div":
                        val = _lin_scale(x, f"(1.0 / {y[1]})")
            elif kind == "Select":
                c_, x, y = R.get(a["cond"]), R.get(a["if_true"]), R.get(a["if_false"])
                if c_ and x and y and c_[0] == x[0] == y[0] == "p":
                    val = ("p", f"(({c_[1]}) != 0.0 ? {x[1]} : {y[1]})")
            elif kind == "Compare":
                x, y = R.get(a["lhs"]), R.get(a["rhs"])
                if x and y and {x[0], y[0]} == {"t", "p"}:
                    tt, pp = (x, y) if x[0] == "t" else (y, x)
                    # scale*t + offset = threshold  ->  t = (threshold - offset)/scale
                    thr = pp[1] if tt[1] is None else f"({pp[1]} - {tt[1]})"
                    if tt[2] is not None:
                        thr = f"({thr} / {tt[2]})"
                    if "P[" in thr and thr not in found:
                        found.append(thr)
            if kind in _SCALAR_OPS and d is not None and (kind not in ("Move", "Copy") or a.get("count", 1) == 1):
                if val is None:
                    R.pop(d, None)
                else:
                    R[d] = val
            elif kind not in ("StoreOutput", "StoreOutputRange"):
                R.clear()  # calls, tensor ops, multi-register copies: forget everything (conservative)
    return found


def _clock_param_exprs(dae, solve, per_sched, locate, ctx) -> dict:
    """{clock index: (period C expr | None, phase C expr | None)} for sample() clocks whose
    arguments are parameter expressions (read back from the source text of the clock)."""
    import ast

    res = {}
    clocks = ((dae.get("systems", {}) or {}).get("clocks", {}) or {}).get("clocks", [])
    text_of = getattr(locate, "text", None)
    bindings = solve["layout"]["bindings"]
    names = {v["id"]: v["name"] for v in dae["variables"]}
    owners = {}
    for own in ((dae.get("systems", {}) or {}).get("clocks", {}) or {}).get("ownerships", []):
        owners.setdefault(own.get("clock"), []).append(names.get(own.get("variable"), ""))
    for i, _ in enumerate(per_sched):
        if i >= len(clocks):
            break
        span = (clocks[i].get("provenance") or {}).get("span")
        txt = text_of(span) if (text_of and span) else None
        if not txt:
            continue
        try:
            call = ast.parse(txt.strip(), mode="eval").body
        except SyntaxError:
            call = None
        if not (isinstance(call, ast.Call) and getattr(call.func, "id", "") == "sample" and len(call.args) == 2):
            ctx.where = "clocks"
            ctx.fail(f"clock '{txt.strip()[:60]}'", span)
        if all(isinstance(a, ast.Constant) or (isinstance(a, ast.UnaryOp) and isinstance(a.operand, ast.Constant))
               for a in call.args):
            continue
        # scopes to resolve names in: the prefixes of the variables the clock owns
        prefixes = []
        for n in owners.get(clocks[i].get("id", i), []):
            parts = n.split(".")[:-1]
            for k in range(len(parts), -1, -1):
                pre = ".".join(parts[:k])
                if pre not in prefixes:
                    prefixes.append(pre)
        if not prefixes:
            prefixes = [""]

        def cexpr(node):
            if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
                return cnum(float(node.value))
            if isinstance(node, (ast.Name, ast.Attribute)):
                parts = []
                x = node
                while isinstance(x, ast.Attribute):
                    parts.append(x.attr)
                    x = x.value
                if not isinstance(x, ast.Name):
                    raise ValueError
                parts.append(x.id)
                nm = ".".join(reversed(parts))
                for pre in prefixes:
                    b = bindings.get(f"{pre}.{nm}" if pre else nm)
                    if b is not None and "P" in b:
                        return f"P[{b['P']['index']}]"
                raise ValueError(nm)
            if isinstance(node, ast.BinOp):
                op = {ast.Add: "+", ast.Sub: "-", ast.Mult: "*", ast.Div: "/"}.get(type(node.op))
                if op is None:
                    raise ValueError
                return f"({cexpr(node.left)} {op} {cexpr(node.right)})"
            if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
                return f"({'-' if isinstance(node.op, ast.USub) else ''}{cexpr(node.operand)})"
            raise ValueError
        try:
            ph, pe = (cexpr(a) for a in call.args)
        except ValueError:
            ctx.where = "clocks"
            ctx.fail(f"sample() argument that is not an expression of parameters in '{txt.strip()[:60]}'", span)
        res[i] = (pe, ph)
    return res


def _prog_loads(ops):
    """(Y indices, P indices, exact) read by a register program (nested ops included)."""
    ys, ps = set(), set()

    def walk(x):
        if isinstance(x, dict):
            for k, v in x.items():
                if k == "LoadY" and isinstance(v, dict):
                    ys.add(v["index"])
                elif k == "LoadP" and isinstance(v, dict):
                    ps.add(v["index"])
                elif k == "TensorLoad" and isinstance(v, dict):
                    tgt = ys if v.get("input") == "Y" else ps if v.get("input") == "P" else None
                    if tgt is not None:
                        for i in range(v.get("count", 1) * max(v.get("lanes", 1), 1)):
                            tgt.add(v["input_start"] + i)
                walk(v)
        elif isinstance(x, list):
            for v in x:
                walk(v)
    walk(ops)
    return ys, ps


def state_jacobian_pattern(solve: dict, nx: int, ctx, seeds: dict | None = None, full: bool = False):
    """Rows: for each derivative dx_i the set of states it may depend on (a superset), traced
    through the runtime assignments and the algebraic blocks of one rhs evaluation.

    ``seeds``: more independent quantities, {("Y"|"P", index): key} (inputs); with ``full`` the
    result is (rows, dep) with dep[("Y"|"P", index)] = the states (ints) and seed keys that
    slot depends on."""
    cont = solve["continuous"]
    dep: dict = {("Y", j): {j} for j in range(nx)}
    for slot_, key in (seeds or {}).items():
        dep.setdefault(slot_, set()).add(key)

    def deps_of(ops):
        ys, ps = _prog_loads(ops)
        s = set()
        for y in ys:
            s |= dep.get(("Y", y), set())
        for p in ps:
            s |= dep.get(("P", p), set())
        return s

    rblock = cont["residual"] if cont.get("residual") else cont["implicit_rhs"]
    progs, outs, _ = block_programs(rblock, "algebraic equations", ctx)
    per = split_outputs(progs, outs)
    row_prog = {}
    for pi, o in enumerate(per):
        for r in o:
            row_prog[r] = pi
    blocks = cont["algebraic_projection_plan"]["blocks"]
    dis = solve["discrete"]
    rprogs, routs, _ = block_programs(dis.get("runtime_assignment_rhs"), "runtime assignments", ctx)
    rper = split_outputs(rprogs, routs)
    rtargets = dis.get("runtime_assignment_targets", [])
    for _ in range(50):
        changed = False

        def add(key, s):
            nonlocal changed
            cur = dep.setdefault(key, set())
            if not s <= cur:
                cur |= s
                changed = True

        for p, o in zip(rprogs, rper):
            s = deps_of(p)
            for k in o:
                (kind, v), = rtargets[k].items()
                add((kind, v["index"]), s)
        for b in blocks:
            s = set()
            for r in b["rows"]:
                if r not in row_prog:
                    return None
                s |= deps_of(progs[row_prog[r]])
            for y in b["y_indices"]:
                add(("Y", y if isinstance(y, int) else _slotpair(y)[1]), s)
        if not changed:
            break
    else:
        return None
    dprogs, douts, _ = block_programs(cont["derivative_rhs"], "derivative equations", ctx)
    rows = [set() for _ in range(nx)]
    for p, o in zip(dprogs, split_outputs(dprogs, douts)):
        s = deps_of(p)
        for i in o:
            if i < nx:
                rows[i] |= s
    if full:
        return rows, dep
    return [sorted(r) for r in rows]
