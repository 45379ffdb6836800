"""`landinggear linearize` and `landinggear stability`: the linearisation of a model's FMU at an
operating point, and the least-damped eigenvalue over a parameter range.

A, B, C, D come from the FMU's ``fmi2GetDirectionalDerivative`` (Model Exchange): column j of A is
the derivative of the state derivatives in the direction of state j, and likewise for the inputs
(B, D) and the outputs (C, D). They are checked against central finite differences of
``fmi2GetDerivatives`` / ``fmi2GetReal``. The operating point is the initial state, or the state
a Co-Simulation run reaches at ``--at T``; ``--steady`` then solves der(x) = 0 by Newton (minimal-norm
steps, so states nothing depends on, such as energy integrals, stay where they are).
"""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .harness.io import atomic_write_json
from .harness.model import HarnessError


FD_TOLERANCE = 1e-4  # above this relative difference the finite-difference matrices are used (and said so)


@dataclass
class Linearization:
    model: str
    time: float
    parameters: dict
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    x: np.ndarray
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    fd_error: float  # largest |A - A_fd| relative to the largest |A| entry of its row (and so on)
    residual: float = 0.0  # |der(x)| at the operating point
    notes: list[str] = field(default_factory=list)

    @property
    def eigenvalues(self) -> np.ndarray:
        return np.linalg.eigvals(self.A) if self.A.size else np.zeros(0, complex)

    def modes(self) -> list[dict]:
        """Eigenvalues with damping ratio, damped and natural frequency, sorted by damping ratio."""
        out = []
        for lam in self.eigenvalues:
            mag = abs(lam)
            out.append({"re": float(lam.real), "im": float(lam.imag),
                        "damping_ratio": float(-lam.real / mag) if mag > 0 else 0.0,
                        "frequency_hz": float(abs(lam.imag) / (2 * math.pi)),
                        "natural_frequency_hz": float(mag / (2 * math.pi))})
        return sorted(out, key=lambda m: (m["damping_ratio"], -m["natural_frequency_hz"]))

    def to_json(self) -> dict:
        m = self.modes()
        return {"model": self.model, "time": self.time, "parameters": self.parameters,
                "states": self.states, "inputs": self.inputs, "outputs": self.outputs,
                "state_values": self.x.tolist(),
                "A": self.A.tolist(), "B": self.B.tolist(), "C": self.C.tolist(), "D": self.D.tolist(),
                "eigenvalues": [[d["re"], d["im"]] for d in m],
                "damping_ratios": [d["damping_ratio"] for d in m],
                "frequencies_hz": [d["frequency_hz"] for d in m],
                "natural_frequencies_hz": [d["natural_frequency_hz"] for d in m],
                "finite_difference_check": {"max_relative_error": self.fd_error},
                "residual": self.residual, "notes": self.notes}


def least_damped(eigenvalues, tiny: float = 1e-9) -> complex | None:
    """The eigenvalue of smallest damping ratio, leaving out (near-)zero eigenvalues (integrators,
    conserved quantities), relative to the largest magnitude."""
    ev = np.asarray(eigenvalues, complex)
    if ev.size == 0:
        return None
    scale = max(1.0, float(np.max(np.abs(ev))))
    keep = [e for e in ev if abs(e) > tiny * scale]
    if not keep:
        return None
    return min(keep, key=lambda e: (-e.real / abs(e), -e.imag))


class Linearizer:
    """An FMU opened once (unzipped, model description read) and linearised at several points."""

    def __init__(self, fmu: str | Path, model: str):
        from fmpy import extract, read_model_description

        self.path, self.model = Path(fmu), model
        self.md = read_model_description(str(fmu), validate=False)
        if self.md.modelExchange is None:
            raise HarnessError(f"{model}: the FMU has no Model Exchange interface; linearisation needs it")
        if not self.md.modelExchange.providesDirectionalDerivative:
            raise HarnessError(f"{model}: the FMU does not provide fmi2GetDirectionalDerivative")
        self.unzip = extract(str(fmu))
        self.byname = {v.name: v for v in self.md.modelVariables}
        self.der_refs = [d.variable.valueReference for d in self.md.derivatives]
        self.state_vars = [d.variable.derivative for d in self.md.derivatives]
        self.state_refs = [v.valueReference for v in self.state_vars]
        self.input_vars = [v for v in self.md.modelVariables if v.causality == "input" and v.type == "Real"]
        self.output_vars = [o.variable for o in self.md.outputs if o.variable.type == "Real"]

    def _instance(self, values: dict):
        from fmpy.fmi2 import FMU2Model
        from fmpy.simulation import apply_start_values

        fmu = FMU2Model(guid=self.md.guid, unzipDirectory=self.unzip,
                        modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName="linearize")
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        apply_start_values(fmu, self.md, dict(values))
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        self._event_iteration(fmu)
        fmu.enterContinuousTimeMode()
        return fmu

    def _resync(self, fmu):
        """After states were set far from the integrated path: an event update, so that relations
        (if-branches, modes) are evaluated at the new state instead of kept from the old one."""
        fmu.enterEventMode()
        self._event_iteration(fmu)
        fmu.enterContinuousTimeMode()

    @staticmethod
    def _event_iteration(fmu):
        while True:
            flags = fmu.newDiscreteStates()
            if not flags[0]:  # newDiscreteStatesNeeded
                break
            if flags[1]:
                raise HarnessError("the model terminated during initialisation")

    def _state_at(self, values: dict, at: float) -> np.ndarray:
        from .harness.backends import run_fmu

        names = [v.name for v in self.state_vars]
        res = run_fmu(self.path, self.model, values, stop_time=at, interface="cs", outputs=[], record=names,
                      md=self.md)
        if res.status == "failed":
            raise HarnessError(f"{self.model}: the run to t = {at:g} failed: {res.error}")
        return np.array([float(res.values[n][-1]) for n in names])

    def _jac(self, fmu, unknown, known) -> np.ndarray:
        out = np.zeros((len(unknown), len(known)))
        if not unknown:
            return out
        for j, k in enumerate(known):
            out[:, j] = fmu.getDirectionalDerivative(unknown, [k], [1.0])
        return out

    def _fd(self, fmu, x, unknown_fn, nominal) -> np.ndarray:
        cols = []
        for j in range(len(x)):
            h = 1e-6 * max(abs(x[j]), 1e-3 * nominal[j])  # relative to the state where it is not ~0
            xp, xm = x.copy(), x.copy()
            xp[j] += h
            xm[j] -= h
            _set_states(fmu, xp)
            fp = unknown_fn()
            _set_states(fmu, xm)
            fm = unknown_fn()
            cols.append((fp - fm) / (2 * h))
        _set_states(fmu, x)
        return np.array(cols).T if cols else np.zeros((0, 0))

    def linearize(self, values: dict | None = None, at: float = 0.0, steady: bool = False,
                  check: bool = True, states: dict | None = None) -> Linearization:
        values = dict(values or {})
        notes = []
        x_at = self._state_at(values, at) if at > 0 else None
        fmu = self._instance(values)
        try:
            n = len(self.state_refs)
            if at > 0:
                fmu.setTime(at)
                _set_states(fmu, x_at)
                self._resync(fmu)
                notes.append("continuous states from a Co-Simulation run to t = at; discrete variables "
                             "(when-clauses, modes) are those after initialisation")
            x = _get_states(fmu, n)
            if states:
                x = self._override(x, states)
                _set_states(fmu, x)
                self._resync(fmu)
                notes.append("states set: " + ", ".join(f"{k} = {v:g}" for k, v in states.items()))
            nominal = np.array([abs(float(v.nominal)) if v.nominal else 1.0 for v in self.state_vars])
            nominal = np.maximum(nominal, 1e-6)

            def derivatives():
                return _get_derivatives(fmu, n)

            if steady and n:
                x = self._newton(fmu, x, derivatives, notes, nominal)
                self._resync(fmu)
                x = _get_states(fmu, n)
            A = self._jac(fmu, self.der_refs, self.state_refs)
            B = self._jac(fmu, self.der_refs, [v.valueReference for v in self.input_vars])
            out_refs = [v.valueReference for v in self.output_vars]
            C = self._jac(fmu, out_refs, self.state_refs)
            D = self._jac(fmu, out_refs, [v.valueReference for v in self.input_vars])
            residual = float(np.max(np.abs(derivatives()))) if n else 0.0
            fd_error = 0.0
            if check and n:
                A_fd = self._fd(fmu, x, derivatives, nominal)
                C_fd = (self._fd(fmu, x, lambda: np.array(fmu.getReal(out_refs)), nominal) if out_refs
                        else np.zeros((0, n)))
                fd_error = max(_relative_error(A, A_fd), _relative_error(C, C_fd))
                if fd_error > FD_TOLERANCE:
                    notes.append(self._disagreement(A, A_fd, "A") + "; A and C are the finite differences "
                                 "(relative step 1e-6 of each state)")
                    A, C = A_fd, C_fd
        finally:
            try:
                fmu.terminate()
            finally:
                fmu.freeInstance()
        return Linearization(self.model, float(at), _plain(values), [v.name for v in self.state_vars],
                             [v.name for v in self.input_vars], [v.name for v in self.output_vars],
                             x, A, B, C, D, fd_error, residual, notes)

    def _disagreement(self, J, J_fd, what) -> str:
        scale = np.maximum(np.max(np.abs(J), axis=1, keepdims=True), 1e-12)
        i, j = np.unravel_index(int(np.argmax(np.abs(J - J_fd) / scale)), J.shape)
        names = [v.name for v in self.state_vars]
        return (f"fmi2GetDirectionalDerivative and finite differences disagree, largest in {what}: "
                f"d der({names[i]})/d {names[j]} = {J[i, j]:.6g} (FMU) vs {J_fd[i, j]:.6g}")

    def _override(self, x: np.ndarray, states: dict) -> np.ndarray:
        names = [v.name for v in self.state_vars]
        x = x.copy()
        for k, v in states.items():
            if k not in names:
                import difflib

                close = difflib.get_close_matches(k, names, n=4, cutoff=0.4)
                raise HarnessError(f"{self.model}: '{k}' is not a continuous state"
                                   + (f" (closest: {', '.join(close)})" if close else "")
                                   + f"; states: {', '.join(names)}")
            x[names.index(k)] = float(v)
        return x

    def _newton(self, fmu, x, derivatives, notes, nominal, iterations: int = 100) -> np.ndarray:
        """Solve der(x) = 0: Newton on scaled states (x_j / max(|x_j|, nominal_j)) and scaled rows,
        minimal-norm least-squares steps with backtracking on the scaled residual."""
        f = derivatives()

        def size(J, v):
            return float(np.max(np.abs(v / rows))) if v.size else 0.0

        J = self._jac(fmu, self.der_refs, self.state_refs)
        rows = np.maximum(np.max(np.abs(J), axis=1), 1e-300)
        rows[np.max(np.abs(J), axis=1) == 0] = 1.0
        for _ in range(iterations):
            cols = np.maximum(np.abs(x), nominal)
            norm = size(J, f)
            if norm < 1e-12:
                break
            Js = (J / rows[:, None]) * cols[None, :]
            dz = np.linalg.lstsq(Js, -f / rows, rcond=1e-12)[0]
            step, xn, fn = 1.0, x, f
            while step > 1e-8:
                xn = x + step * dz * cols
                _set_states(fmu, xn)
                fn = derivatives()
                if size(J, fn) < norm:
                    break
                step /= 2
            x, f = xn, fn
            J = self._jac(fmu, self.der_refs, self.state_refs)
        _set_states(fmu, x)
        notes.append(f"steady state by Newton: max |der(x)| = {float(np.max(np.abs(f))):.3g}")
        return x


def _c(arr: np.ndarray):
    from ctypes import POINTER, c_double

    return arr.ctypes.data_as(POINTER(c_double))


def _get_states(fmu, n: int) -> np.ndarray:
    x = np.zeros(n)
    fmu.getContinuousStates(_c(x), n)
    return x


def _set_states(fmu, x: np.ndarray) -> None:
    x = np.ascontiguousarray(x, dtype=float)
    fmu.setContinuousStates(_c(x), len(x))


def _get_derivatives(fmu, n: int) -> np.ndarray:
    dx = np.zeros(n)
    fmu.getDerivatives(_c(dx), n)
    return dx


def _relative_error(J: np.ndarray, J_fd: np.ndarray) -> float:
    if J.size == 0:
        return 0.0
    scale = np.maximum(np.max(np.abs(J), axis=1, keepdims=True), 1e-12)
    return float(np.max(np.abs(J - J_fd) / scale))


def _plain(values: dict) -> dict:
    return {k: (v if isinstance(v, (str, bool, int, float)) else float(v)) for k, v in values.items()}


def open_model(model: str, fmu: str | None = None, file: str | None = None):
    """(ModelInfo, Linearizer) of a model's FMU, built if missing or stale."""
    from .run import model_info

    info, path = model_info(model, "fmu", fmu, file)
    return info, Linearizer(path, model)


def prepare(info, lin: "Linearizer", parameters: dict | None) -> tuple["Linearizer", dict]:
    """(Linearizer, values to set) for ``parameters``: a structural value (built into the FMU's
    code) other than the built one selects a variant FMU with it (harness.structural)."""
    from .harness import structural

    values = info.resolve(parameters)
    if not info.structural:
        return lin, values
    path, values = structural.apply(info, lin.path, values)
    if Path(path) != Path(lin.path):
        cache = getattr(lin, "_variants", None)
        if cache is None:
            cache = lin._variants = {}
        if str(path) not in cache:
            cache[str(path)] = Linearizer(path, lin.model)
        lin = cache[str(path)]
    return lin, values


def linearize(model: str, parameters: dict | None = None, at: float = 0.0, steady: bool = False,
              fmu: str | None = None, file: str | None = None, check: bool = True,
              states: dict | None = None) -> Linearization:
    """Linearise ``model`` (its FMU) at ``at`` with ``parameters`` (names as for `landinggear run`);
    ``states`` overrides continuous states of the operating point by name."""
    info, lin = open_model(model, fmu, file)
    lin, values = prepare(info, lin, parameters)
    return lin.linearize(values, at=at, steady=steady, check=check, states=states)


# ---------------------------------------------------------------- stability map

def parse_range(text: str) -> tuple[str, np.ndarray]:
    """NAME=a:b:n -> (NAME, linspace(a, b, n)); NAME=v1,v2,... -> the listed values."""
    if "=" not in text:
        raise HarnessError(f"--vary expects NAME=a:b:n or NAME=v1,v2,..., got '{text}'")
    name, spec = (s.strip() for s in text.split("=", 1))
    try:
        if ":" in spec:
            a, b, n = spec.split(":")
            if int(n) < 1:
                raise ValueError
            return name, np.linspace(float(a), float(b), int(n))
        return name, np.array([float(v) for v in spec.split(",")])
    except ValueError as exc:
        raise HarnessError(f"--vary {text}: expected NAME=a:b:n (n >= 1) or NAME=v1,v2,...") from exc


def stability_map(model: str, vary: str, series: str | None = None, parameters: dict | None = None,
                  at: float = 0.0, steady: bool = False, fmu: str | None = None, file: str | None = None,
                  states: dict | None = None) -> dict:
    """Least-damped eigenvalue over the ``vary`` range, for each value of ``series`` (optional)."""
    info, lin = open_model(model, fmu, file)
    name, xs = parse_range(vary)
    sname, svals = parse_range(series) if series else (None, np.array([np.nan]))
    base = dict(parameters or {})
    curves = []
    for sv in svals:
        rows = []
        for xv in xs:
            p = {**base, name: float(xv)}
            if sname:
                p[sname] = float(sv)
            lin_p, values = prepare(info, lin, p)
            res = lin_p.linearize(values, at=at, steady=steady, check=False, states=states)
            lam = least_damped(res.eigenvalues)
            rows.append({"value": float(xv),
                         "re": None if lam is None else float(lam.real),
                         "im": None if lam is None else float(abs(lam.imag)),
                         "damping_ratio": None if lam is None else float(-lam.real / abs(lam)),
                         "frequency_hz": None if lam is None else float(abs(lam.imag) / (2 * math.pi))})
        curves.append({"series": None if sname is None else {sname: float(sv)}, "points": rows})
    return {"model": model, "vary": name, "series": sname, "parameters": base, "curves": curves}


def plot_stability(result: dict, out: str, title: str | None = None) -> str:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from .plot import save_figure

    fig, ax = plt.subplots(figsize=(6.4, 4.0), dpi=110)
    for c in result["curves"]:
        xs = [r["value"] for r in c["points"] if r["damping_ratio"] is not None]
        ys = [r["damping_ratio"] for r in c["points"] if r["damping_ratio"] is not None]
        label = ", ".join(f"{k} = {v:g}" for k, v in c["series"].items()) if c["series"] else None
        ax.plot(xs, ys, marker=".", label=label)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xlabel(result["vary"])
    ax.set_ylabel("damping ratio of the least-damped mode")
    ax.set_title(title or f"{result['model'].rsplit('.', 1)[-1]}: stability chart", fontsize=10)
    ax.grid(True, alpha=0.3)
    if any(c["series"] for c in result["curves"]):
        ax.legend(fontsize=8)
    return str(save_figure(fig, Path(out)))


# ---------------------------------------------------------------- command line

def register(sub) -> None:
    from .run import parse_sets  # noqa: F401 -- same --set syntax as `run`

    p = sub.add_parser("linearize", help="A, B, C, D and eigenvalues of a model's FMU at an operating point",
                       description="Linearise a model's FMU (Model Exchange, fmi2GetDirectionalDerivative, "
                                   "checked against finite differences) and print its eigenvalues, damping "
                                   "ratios and frequencies.",
                       epilog="Examples:\n  landinggear linearize LandingGear.Examples.NoseGearShimmy --json lin.json\n"
                              "  landinggear linearize LandingGear.Examples.DropTest --set sinkSpeed=0 --steady\n"
                              "  landinggear linearize My.Model --file My.mo --at 2.5",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    _common(p)
    p.add_argument("--json", default=None, dest="json_file", help="write states, A, B, C, D, eigenvalues to FILE")
    p.set_defaults(func=_main_linearize)

    s = sub.add_parser("stability", help="least-damped eigenvalue of a model over a parameter range, and a stability chart",
                       description="Linearise the model for each value of a parameter (and of a second, "
                                   "series parameter) and map the least-damped eigenvalue; plot damping ratio "
                                   "against the parameter.",
                       epilog="Example:\n  landinggear stability LandingGear.Examples.NoseGearShimmy "
                              "--vary forwardSpeed=2:60:30 --series damperCoefficient=0,50,100,200 --plot chart.png",
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    _common(s)
    s.add_argument("--vary", required=True, metavar="NAME=a:b:n", help="parameter and range (or NAME=v1,v2,...)")
    s.add_argument("--series", default=None, metavar="NAME=v1,v2,...", help="one curve per value of this parameter")
    s.add_argument("--json", default=None, dest="json_file", help="write the map to FILE")
    s.add_argument("--plot", default=None, help="write the stability chart to FILE.png")
    s.set_defaults(func=_main_stability)


def _common(p) -> None:
    p.add_argument("model", help="full model name, e.g. LandingGear.Examples.NoseGearShimmy")
    p.add_argument("--file", default=None, help="a .mo file of your own that defines MODEL")
    p.add_argument("--fmu", default=None, help="use this FMU file instead of building one")
    p.add_argument("--at", type=float, default=0.0, metavar="T", help="operating point: the state at time T (default 0)")
    p.add_argument("--steady", action="store_true", help="then solve der(x) = 0 by Newton (an equilibrium)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="set a parameter (repeatable)")
    p.add_argument("--state", action="append", default=[], metavar="NAME=VALUE",
                   help="set a continuous state of the operating point (repeatable; after --at, before --steady)")


def _main_linearize(args) -> int:
    from .run import parse_sets

    try:
        states = {k: float(v) for k, v in parse_sets(args.state).items()}
        res = linearize(args.model, parse_sets(args.set), at=args.at, steady=args.steady, fmu=args.fmu,
                        file=args.file, states=states)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"{res.model} at t = {res.time:g}: {len(res.states)} states, {len(res.inputs)} inputs, "
          f"{len(res.outputs)} outputs; directional derivatives vs finite differences: "
          f"max relative difference {res.fd_error:.2e}")
    for note in res.notes:
        print(f"  note: {note}")
    print(f"  {'eigenvalue':>30s}  {'damping':>9s}  {'f [Hz]':>10s}  {'f_n [Hz]':>10s}")
    for m in res.modes():
        lam = f"{m['re']:.6g} {'+' if m['im'] >= 0 else '-'} {abs(m['im']):.6g}j"
        print(f"  {lam:>30s}  {m['damping_ratio']:9.4f}  {m['frequency_hz']:10.4g}  {m['natural_frequency_hz']:10.4g}")
    if args.json_file:
        atomic_write_json(args.json_file, res.to_json())
        print(f"wrote {args.json_file}")
    return 0


def _main_stability(args) -> int:
    from .run import parse_sets

    try:
        states = {k: float(v) for k, v in parse_sets(args.state).items()}
        res = stability_map(args.model, args.vary, args.series, parse_sets(args.set), at=args.at,
                            steady=args.steady, fmu=args.fmu, file=args.file, states=states)
    except HarnessError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for c in res["curves"]:
        head = ", ".join(f"{k} = {v:g}" for k, v in c["series"].items()) if c["series"] else res["model"]
        print(head)
        print(f"  {res['vary']:>16s}  {'damping':>9s}  {'re':>10s}  {'f [Hz]':>9s}")
        for r in c["points"]:
            if r["damping_ratio"] is None:
                print(f"  {r['value']:16.6g}  (no eigenvalue)")
            else:
                print(f"  {r['value']:16.6g}  {r['damping_ratio']:9.4f}  {r['re']:10.4g}  {r['frequency_hz']:9.4g}")
    if args.json_file:
        atomic_write_json(args.json_file, res)
        print(f"wrote {args.json_file}")
    if args.plot:
        print(f"wrote {plot_stability(res, args.plot)}")
    return 0
