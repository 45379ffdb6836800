"""Event indicators of the Co-Simulation solver (lg_cosim.c: cs_ind) on a falling body.

h(0) = 1 m, v(0) = 0, g = 9.81 m/s2: h = 1 - g t^2 / 2 reaches 0.5 m at t = sqrt(1 / g) =
0.319275... s.  The relation ``h < 0.5`` reads only a state: the generator marks the model
``roots_states_only`` and the solver evaluates its indicator without solving the continuous
equations (the algebraics stay marked for recomputation).  The relation ``hh < 0.25`` with
hh = h^2 an algebraic variable needs them: the flag is 0 and the indicator values at a
communication point serve the outputs there as well (the memo of cs_ind).  The solver then
solves only the algebraic blocks the relation reads (``nroot_blocks``: hh alone; for ``h4 <
0.0625`` with h4 = hh^2, the same instant, h4 and the hh it reads), not kin's: kin at the
communication points must still be that of the point.  Either way the event time and the
algebraic output ``kin = v^2 / 2 = (g t)^2 / 2`` at every communication point are those of the
closed form.
"""

from __future__ import annotations

import math
import re
import zipfile

import pytest

G = 9.81
T_HALF = math.sqrt(1.0 / G)

MODEL = """model {name}
  parameter Real g = 9.81;
  Real h(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Real hh = h * h;
  Real kin = 0.5 * v * v;
  Real h4 = hh * hh;
  discrete Real tHalf(start = -1, fixed = true);
equation
  der(h) = v;
  der(v) = -g;
  when {relation} then
    tHalf = time;
  end when;
  annotation(experiment(StopTime = 0.5, Interval = 0.01, Tolerance = 1e-8));
end {name};
"""
# relation, roots_states_only, nroot_blocks (-1: no table, the relations read states only)
CASES = {"StateRelation": ("h < 0.5", 1, -1), "AlgebraicRelation": ("hh < 0.25", 0, 1),
         "ChainRelation": ("h4 < 0.0625", 0, 2)}


@pytest.mark.parametrize("name", sorted(CASES))
def test_indicator_flag_and_event_time(fmu_of, name):
    fmpy = pytest.importorskip("fmpy")
    relation, flag, nroot = CASES[name]
    fmu = fmu_of(name, source=MODEL.format(name=name, relation=relation))
    with zipfile.ZipFile(fmu) as z:
        model_c = z.read("sources/model.c").decode()
    assert re.search(r"\.roots_states_only = (\d),", model_c).group(1) == str(flag)
    assert int(re.search(r"\.nroot_blocks = (-?\d+),", model_c).group(1)) == nroot
    r = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=0.5, output_interval=0.01,
                          relative_tolerance=1e-8, output=["tHalf", "kin", "hh"])
    assert r["tHalf"][-1] == pytest.approx(T_HALF, abs=1e-8)
    t = r["time"]
    for tk, kin, hh in zip(t, r["kin"], r["hh"]):
        assert kin == pytest.approx(0.5 * (G * tk) ** 2, rel=1e-6, abs=1e-12)
        assert hh == pytest.approx((1.0 - 0.5 * G * tk * tk) ** 2, rel=1e-6, abs=1e-7)
