"""The end of a Co-Simulation step without a solution of the continuous equations
(lg_model.h: ``step_end_lazy``, lg_cosim.c: lg_do_step).

A falling body, h(0) = 1 m, v(0) = 0, g = 9.81 m/s2: h = 1 - g t^2 / 2, v = -g t.  The
algebraic variables hh = h^2 and kin = v^2 / 2 are read only through fmi2GetReal.  An assert on
the state, ``h > 0.4``, reads no algebraic variable: the generator marks the model
``step_end_lazy`` and DoStep leaves the algebraics to the next read.  The same bound on the
algebraic variable, ``hh > 0.16``, needs them: the flag is 0.  Either way

- the outputs at every communication point are those of the closed form (so a lazily solved
  value is the one of its own communication point, not of the solver's last trial point), and
- the assert fails where h = 0.4 m, at t = sqrt(1.2 / g) = 0.3497487... s (its relation is an
  event indicator: the step stops there): the run to 0.34 s ends, the run to 0.36 s fails.
"""

from __future__ import annotations

import math
import re
import zipfile

import pytest

G = 9.81
T_BOUND = math.sqrt(1.2 / G)  # h = 0.4 m

MODEL = """model {name}
  parameter Real g = 9.81;
  Real h(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Real hh = h * h;
  Real kin = 0.5 * v * v;
equation
  der(h) = v;
  der(v) = -g;
  assert({condition}, "below the bound");
  annotation(experiment(StopTime = 0.34, Interval = 0.01, Tolerance = 1e-8));
end {name};
"""
CASES = {"LazyStateAssert": ("h > 0.4", 1), "AlgebraicAssert": ("hh > 0.16", 0)}


def _fmu(fmu_of, name):
    condition, _ = CASES[name]
    return fmu_of(name, source=MODEL.format(name=name, condition=condition))


@pytest.mark.parametrize("name", sorted(CASES))
def test_flag_and_outputs_at_communication_points(fmu_of, name):
    fmpy = pytest.importorskip("fmpy")
    fmu = _fmu(fmu_of, name)
    with zipfile.ZipFile(fmu) as z:
        model_c = z.read("sources/model.c").decode()
    assert re.search(r"\.step_end_lazy = (\d),", model_c).group(1) == str(CASES[name][1])
    r = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=0.34, output_interval=0.01,
                          relative_tolerance=1e-8, output=["kin", "hh"])
    assert r["time"][-1] == pytest.approx(0.34)
    for tk, kin, hh in zip(r["time"], r["kin"], r["hh"]):
        assert kin == pytest.approx(0.5 * (G * tk) ** 2, rel=1e-6, abs=1e-12)
        assert hh == pytest.approx((1.0 - 0.5 * G * tk * tk) ** 2, rel=1e-6, abs=1e-7)


@pytest.mark.parametrize("name", sorted(CASES))
def test_assert_fails_where_the_bound_is_crossed(fmu_of, name):
    fmpy = pytest.importorskip("fmpy")
    fmu = _fmu(fmu_of, name)
    assert 0.34 < T_BOUND < 0.35
    messages = []
    with pytest.raises(Exception):
        fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=0.36, output_interval=0.01,
                          relative_tolerance=1e-8, output=["kin"],
                          logger=lambda c, i, st, cat, msg: messages.append(
                              msg.decode("utf-8", "replace") if isinstance(msg, bytes) else str(msg)))
    failed = [m for m in messages if "assert failed" in m]
    assert failed and "below the bound" in failed[0]
    t_fail = float(re.search(r"assert failed at t=([0-9.eE+-]+)", failed[0]).group(1))
    assert t_fail == pytest.approx(T_BOUND, abs=2e-6)  # (the message prints 6 digits)
