"""The example FMUs under an importer that follows the FMI 2.0 event flags literally
(tests/me_driver.py: BDF, root finding on the indicators, restart only on
valuesOfContinuousStatesChanged).  Another importer of that kind stopped DropTest,
GearWalkBraking and both NH90 cases with CVODE's "root found at and very near t" (constant and
zero indicators, every event reporting the flag false).  Each must run to its stop time here and
end where Co-Simulation (the embedded Rosenbrock solver) and fmpy's CVODE end: every Real output
within 1e-3 of its largest magnitude over the run."""

from __future__ import annotations

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description, simulate_fmu  # noqa: E402

from landinggear.build import build_fmu  # noqa: E402

from me_driver import simulate_literal  # noqa: E402

# model -> stop time of the comparison (None: the experiment's; GearWalkBraking's 1600 events
# over its whole run take a minute in the Python importer: its first 10 s have 80)
CASES = {
    "LandingGear.Examples.DropTest": None,
    "LandingGear.Examples.GearWalkBraking": 10.0,
    "LandingGear.Examples.NH90HardLanding": None,
    "LandingGear.Examples.NH90CrashLanding": None,
    "LandingGear.Examples.AntiSkidLanding": None,
    "LandingGear.Examples.CoSim.AntiSkidMonolithic": None,
}


@pytest.mark.parametrize("model", list(CASES))
def test_literal_importer_matches_cs_and_cvode(model):
    fmu = str(build_fmu(model))
    md = read_model_description(fmu)
    outs = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    stop = float(CASES[model] or md.defaultExperiment.stopTime)
    lit = simulate_literal(fmu, stop_time=stop, outputs=outs)
    assert all(changed for _, kind, changed in lit.events if kind == "state"), \
        "a state event reported valuesOfContinuousStatesChanged = false"
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=stop, output=outs)
    me = simulate_fmu(fmu, fmi_type="ModelExchange", stop_time=stop, output=outs)
    # to the stop time, or to the terminate() of the model (AntiSkidLanding at standstill)
    assert lit.time[-1] == pytest.approx(cs["time"][-1], abs=1e-3) and lit.time[-1] <= stop + 1e-9
    bad = []
    for o in outs:
        scale = max(np.max(np.abs(cs[o])), 1e-9)
        for other, res in (("literal", lit.values[o][-1]), ("CVODE", me[o][-1])):
            if abs(res - cs[o][-1]) > 1e-3 * scale:
                bad.append(f"{o}: {other} {res:.6g}, CS {cs[o][-1]:.6g}")
    assert not bad, "; ".join(bad)
