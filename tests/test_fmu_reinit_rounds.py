"""reinit() between the rounds of the event iteration (MLS 8.3.6, appendix B).

"reinit(x, expr) in equations evaluates expr to a value, then at the end of the current event
iteration step it assigns this value to x (this copying from values to reinitialized state(s) is
done after all other evaluations of the model and before copying x to pre(x))." Within a round the
state keeps its value before the event; the equations of the round (relations, when-conditions,
the other discrete equations) all see that value.

- ``BounceOnV``: ``reinit(v, -e*v)`` reads the state itself. The runtime used to write the state
  inside the round, so the next sweep of the same round applied the reinit again to its own
  result (v, -e v, e^2 v, ...) and the event iteration did not converge.
- ``Sawtooth``: ``when x > 1 then reinit(x, 0); n = pre(n) + 1;``. Written inside the round,
  x = 0 made the condition false in the next sweep, and a when-equation that keeps pre(n) when
  its condition is false (Tests.Hybrid.LatchAtStart) lost the count.
"""

from __future__ import annotations

import math

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

BOUNCE = """
model BounceOnV "falling ball whose bounce reads the velocity itself: reinit(v, -e*v)"
  parameter Real e = 0.5 "restitution";
  parameter Real g = 9.81 "gravity";
  parameter Real h0 = 1 "drop height";
  Real h(start=h0, fixed=true) "height";
  Real v(start=0, fixed=true) "velocity";
  discrete Integer n(start=0, fixed=true) "bounces";
equation
  der(h) = v;
  der(v) = -g;
  when h < 0 then
    reinit(v, -e*v);
    n = pre(n) + 1;
  end when;
  annotation (experiment(StopTime=0.8, Interval=0.01));
end BounceOnV;
"""

SAW = """
model Sawtooth "ramp reset to 0 when it passes 1, with a counter in the same when-clause"
  Real x(start=0, fixed=true) "ramp";
  discrete Integer n(start=0, fixed=true) "resets";
  discrete Boolean odd(start=false, fixed=true) "n is odd";
equation
  der(x) = 1;
  when x > 1 then
    reinit(x, 0);
    n = pre(n) + 1;
    odd = not pre(odd);
  end when;
  annotation (experiment(StopTime=3.5, Interval=0.01));
end Sawtooth;
"""


def bounce_closed_form(t, e=0.5, g=9.81, h0=1.0):
    """(h, v, n) before the second impact (t < 3 t1)."""
    t1 = math.sqrt(2 * h0 / g)  # 0.45152 s
    if t < t1:
        return h0 - 0.5 * g * t * t, -g * t, 0
    v1 = e * g * t1  # 2.21472 m/s up
    d = t - t1
    return v1 * d - 0.5 * g * d * d, v1 - g * d, 1


def test_bounce_closed_form_numbers():
    h, v, n = bounce_closed_form(0.8)
    assert (h, v, n) == pytest.approx((0.176136, -1.203830, 1), abs=1e-6)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_reinit_reads_the_state_before_the_event(fmu_of, fmi_type):
    fmu = fmu_of("BounceOnV", source=BOUNCE)
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, output=["h", "v", "n"], stop_time=0.8,
                     relative_tolerance=1e-8)
    h, v, n = bounce_closed_form(0.8)
    assert int(r["n"][-1]) == n
    assert float(r["v"][-1]) == pytest.approx(v, abs=1e-5)
    assert float(r["h"][-1]) == pytest.approx(h, abs=1e-5)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_reinit_and_a_count_in_one_when_clause(fmu_of, fmi_type):
    """n = floor(t), odd = n mod 2 = 1, x = t - n: at t = 3.5, n = 3, odd, x = 0.5."""
    fmu = fmu_of("Sawtooth", source=SAW)
    r = simulate_fmu(str(fmu), fmi_type=fmi_type, output=["x", "n", "odd"], stop_time=3.5,
                     output_interval=0.01, relative_tolerance=1e-8)
    for i in range(len(r["time"])):
        t = float(r["time"][i])
        if abs(t - round(t)) < 1e-6:
            continue  # at a reset (pre/post rows)
        assert int(r["n"][i]) == math.floor(t), t
        assert bool(r["odd"][i]) == (math.floor(t) % 2 == 1), t
        assert float(r["x"][i]) == pytest.approx(t - math.floor(t), abs=1e-6), t
    assert int(r["n"][-1]) == 3 and float(r["x"][-1]) == pytest.approx(0.5, abs=1e-6)
