"""Survey of state nominals against the size of the states (issue 9).

An importer takes its absolute tolerances from the state nominals (fmpy's CVODE and the FMUs' own
CS solver: atol = rtol*nominal). A state far below its nominal is not error-controlled (Line's
inertance flows had nominal 1 against 6e-5 m3/s); one far above it is held needlessly tight. For every
FMU given (default: the FMI 2.0 FMUs of fmus/), run its default experiment in Co-Simulation with every
state recorded at the experiment's output interval and list each state with its nominal and
max|x| over the run; flag max|x|/nominal outside [LOW, HIGH] (states that stay zero to rounding are listed
as unused, not flagged: max|x| below 1e-12 x nominal).

    python -m landinggear.state_scales [FMU ...] [--low 1e-2] [--high 1e6] [--all]
"""

from __future__ import annotations

import argparse
import glob
import sys

# The bound: below 1e-2 the absolute tolerance rtol*nominal is more than 100 x the relative one at
# the state's largest value (the defects found: volumes and flows with nominal 1 at 1e-3 of it);
# above 1 it is only tighter than needed while the state is near 0 (energies, heat from 0 J).
LOW, HIGH = 1e-2, 1e6
ROUNDING = 1e-12  # max|x| below ROUNDING*nominal: a state that stays zero to rounding (unused in the run)


def state_table(fmu: str, stop_time: float | None = None) -> list[tuple[str, float, float]]:
    """[(state, nominal, max|x| over the default experiment in CS)] of one FMU."""
    import numpy as np
    from fmpy import read_model_description, simulate_fmu

    md = read_model_description(fmu)
    states = [(d.variable.derivative.name, float(d.variable.derivative.nominal or 1.0)) for d in md.derivatives]
    exp = md.defaultExperiment
    stop = stop_time or (float(exp.stopTime) if exp is not None and exp.stopTime else 1.0)
    step = float(exp.stepSize) if exp is not None and exp.stepSize else stop / 500
    step = max(step, stop / 20000)
    res = simulate_fmu(fmu, validate=False, fmi_type="CoSimulation", stop_time=stop, output_interval=step,
                       output=[s for s, _ in states])
    return [(s, nom, float(np.max(np.abs(res[s])))) for s, nom in states]


def flagged(table, low: float = LOW, high: float = HIGH) -> list[tuple[str, float, float, float]]:
    """The rows whose max|x|/nominal lies outside [low, high] (states zero to rounding: not flagged)."""
    out = []
    for s, nom, mx in table:
        ratio = mx / nom
        if ratio > ROUNDING and not (low <= ratio <= high):
            out.append((s, nom, mx, ratio))
    return out


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("fmus", nargs="*")
    p.add_argument("--low", type=float, default=LOW)
    p.add_argument("--high", type=float, default=HIGH)
    p.add_argument("--all", action="store_true", help="list every state, not only the flagged ones")
    a = p.parse_args(argv)
    files = a.fmus or sorted(f for f in glob.glob("fmus/*.fmu") if not f.endswith(".fmi3.fmu"))
    bad = 0
    for f in files:
        name = f.rsplit("/", 1)[-1].removesuffix(".fmu")
        try:
            table = state_table(f)
        except Exception as exc:  # inputs without values, or a run that fails: say so, go on
            print(f"{name}: not run ({str(exc).splitlines()[0][:100]})")
            continue
        flags = {r[0] for r in flagged(table, a.low, a.high)}
        bad += len(flags)
        print(f"{name}: {len(table)} states, {len(flags)} flagged")
        for s, nom, mx in table:
            if a.all or s in flags:
                mark = "FLAG" if s in flags else ("unused" if mx <= ROUNDING * nom else "")
                print(f"  {s:50s} nominal {nom:10.3g}  max|x| {mx:10.3g}  ratio {mx / nom:10.3g}  {mark}")
    print(f"{bad} state(s) outside [{a.low:g}, {a.high:g}]")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
