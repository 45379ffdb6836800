"""Closed forms that decide the conformance disagreements of library models outside Tests.Hybrid
(`landinggear conform`, python/landinggear/data/conform_explained.toml).

- Examples.DropTest: ``strokeEstimate`` is seed 000 eq. 5.7 evaluated with the drop's own load
  factor and efficiency, 0.384 m; the CS FMU gives 0 (its ``if eta*(n - 1) - 1/3 > 1e-3`` relation
  on values that change only at events keeps the value it had at the start; issue 9).
- Tests.ShockAbsorbers.EfficiencyRectangle: the force tracker ``der(forceHeld) =
  noEvent(max(F - forceHeld, 0))/T`` approaches F = 1000 N from below and never passes it
  (forceHeld = F (1 - exp(-t/T))). fmpy's CVODE (Model Exchange) steps over the kink at F and
  leaves it 0.115 N above, where the rate is zero: an integration error of the importer at
  rtol 1e-6, not of the FMU's equations (CS and rumoca stay within 3e-6 relative). An event on the
  kink (``force <= forceHeld``) removes it in ME, but was reverted: it added 7 events to DropTest and
  made one point of the shipped DropTest sweep cost 5 times its CPU in ME (16x the sweep median).
- Disagreements that are integration error at the experiment's tolerance: see the convergence
  studies (GearWalkBraking, GearRetraction) further down; Tests.Hydraulic.ServoActuator against an
  integration of its equations written out by hand (tests/servo_actuator_ode.py) at the end.
"""

from __future__ import annotations

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

from landinggear.build import build_fmu  # noqa: E402
from landinggear.harness.backends import run_fmu  # noqa: E402
from landinggear.simulate import simulate  # noqa: E402

G = 9.80665
DROP = "LandingGear.Examples.DropTest"
EFF = "LandingGear.Tests.ShockAbsorbers.EfficiencyRectangle"


@pytest.fixture(scope="module")
def fmus(fmu_of):
    return {m: fmu_of(m) for m in (DROP, EFF)}


def _eq_5_7(sink_speed, n, eta):
    """Seed 000 eq. 5.7: stroke = v^2 / (2 g (eta (n - 1) - 1/3))."""
    return sink_speed**2 / (2 * G * (eta * (n - 1) - 1 / 3))


@pytest.mark.parametrize("fmi_type", [
    "ModelExchange",
    "CoSimulation",  # was 0: a relation on event-only values kept its start value
])
def test_drop_stroke_estimate_eq_5_7_fmu(fmus, fmi_type):
    r = simulate_fmu(str(fmus[DROP]), fmi_type=fmi_type, relative_tolerance=1e-6,
                     output=["strokeEstimate", "loadFactorMax", "efficiency"])
    n, eta = float(r["loadFactorMax"][-1]), float(r["efficiency"][-1])
    assert 0.6 < eta < 0.95 and n > 1.5
    assert float(r["strokeEstimate"][-1]) == pytest.approx(_eq_5_7(3.05, n, eta), rel=1e-3)  # 0.384 m


@pytest.mark.parametrize("fmi_type", [
    pytest.param("ModelExchange", marks=pytest.mark.xfail(strict=True, reason=(
        "fmpy's CVODE steps over the noEvent(max()) kink of the force tracker: forceMax = 1000.115 N"))),
    "CoSimulation",
])
def test_efficiency_rectangle_force_max_fmu(fmus, fmi_type):
    r = simulate_fmu(str(fmus[EFF]), fmi_type=fmi_type, relative_tolerance=1e-6,
                     output=["eff.forceMax", "eff.efficiency"])
    assert float(r["eff.forceMax"].max()) <= 1000.0 * (1 + 1e-5)
    assert float(r["eff.forceMax"][-1]) == pytest.approx(1000.0, rel=1e-5)
    assert float(r["eff.efficiency"][-1]) == pytest.approx(1.0, abs=5e-3)


def test_efficiency_rectangle_force_max_rumoca():
    tr = simulate(EFF, rtol=1e-6, atol=1e-6)
    assert tr["eff.forceMax"].max() <= 1000.0 * (1 + 1e-5)
    assert tr.final("eff.forceMax") == pytest.approx(1000.0, rel=1e-5)


# ---- a non-strict relation on a discrete value at its boundary (Airframe.NoseGear.OscillationMonitor) --
AT_LEAST_MODEL = """
model AtLeast "n counts the crossings of x = 0.1, 0.2, 0.3, 0.4; n >= 3 from the third, n <= 1 until the second"
  Real x(start = 0, fixed = true);
  Integer n(start = 0, fixed = true);
  Boolean three "n >= 3, in an expression with a relation on time (so it is a root relation)";
  Boolean upToOne "n <= 1, likewise";
equation
  der(x) = 1;
  when {x > 0.1, x > 0.2, x > 0.3, x > 0.4} then
    n = pre(n) + 1;
  end when;
  three = n >= 3 and time - 0.05 > 0;
  upToOne = n <= 1 and time - 0.05 > 0;
end AtLeast;
"""


@pytest.fixture(scope="module")
def at_least_fmu(fmu_of):
    src = fmu_of.write("AtLeast", AT_LEAST_MODEL)
    return fmu_of("AtLeast", file=src), src


def _check_at_least(t, n, three, up_to_one, where):
    t, n = np.asarray(t), np.asarray(n)
    three, up_to_one = np.asarray(three, bool), np.asarray(up_to_one, bool)
    late = t > 0.06  # past the relation on time
    for lo, hi, k in ((0.06, 0.1, 0), (0.1, 0.2, 1), (0.2, 0.3, 2), (0.3, 0.4, 3), (0.4, 0.5, 4)):
        inside = (t > lo + 0.005) & (t < hi - 0.005)
        assert inside.any() and np.all(n[inside] == k), f"{where}: n on ({lo}, {hi})"
    assert np.array_equal(three[late], n[late] >= 3), f"{where}: n >= 3 false at n = 3 (t = {t[late & (n == 3) & ~three][:3]})"
    assert np.array_equal(up_to_one[late], n[late] <= 1), f"{where}: n <= 1 false at n = 1"


@pytest.mark.parametrize("fmi_type", ["ModelExchange", "CoSimulation"])
def test_non_strict_relation_on_a_discrete_value_at_its_boundary_fmu(at_least_fmu, fmi_type):
    """Closed form: n = k on (k/10, (k+1)/10), so n >= 3 from t = 0.3 and n <= 1 until t = 0.2. The
    FMUs took every relation that sits exactly on its boundary as false (the generator read rumoca's
    zero domain "NonPositive" of `a >= b`, `a <= b` as strict), so `n >= 3` turned true only at n = 4:
    OscillationMonitor reported oscillating (and the frequency) one half period late in
    NoseGearShimmy and NoseGearShimmyLimitCycle (conform: ratio 500 against rumoca)."""
    r = simulate_fmu(str(at_least_fmu[0]), fmi_type=fmi_type, stop_time=0.5, output_interval=0.001,
                     relative_tolerance=1e-8, output=["n", "three", "upToOne"])
    _check_at_least(r["time"], r["n"], r["three"], r["upToOne"], fmi_type)


def test_non_strict_relation_on_a_discrete_value_at_its_boundary_rumoca(at_least_fmu):
    tr = simulate("AtLeast", file=at_least_fmu[1], stop_time=0.5, dt=0.001)
    _check_at_least(tr.time, tr["n"], tr["three"], tr["upToOne"], "rumoca")


# ---- disagreements that are integration error at the experiment's tolerance (no closed form) -----
# A relay limit cycle has no closed form. (NH90CrashLanding's crash-tube onset was here until the
# strut's orifices moved to Hydraulic.orificeFlow: ME and CS now agree at 1e-6, ratio 0.067.) What
# decides is a convergence study against the converged solution (CS at 1e-10).
#
# GearWalkBraking: from 20.45 s the deceleration law switches the brake near 10 Hz, and the phase of
# the switching, seen in the 40 Hz valve rate actuator.valve.yd, carries each integrator's error at
# the experiment's tolerance 1e-6. Against CS at 1e-10 (yd, 0-21 s): CS at 1e-6 1.9, ME 2.4, rumoca
# 5.8; CS and ME at 1e-6 agree with each other (0.52), rumoca is the farthest and is what conform
# reports (CS-rumoca 7.7, ME-rumoca 8.2 at 20.6 s). At 1e-9 CS 0.0075, ME 0.077, rumoca 0.006: every
# backend converges to the one solution (1e-8: CS 0.12, ME 0.41, rumoca 0.059; ME-CS at 1e-8 0.29).
# (Before SecondOrder's yd got its nominal w, ME was the one out at 1e-6: ME-CS 1.29.)
@pytest.mark.timeout(900)
def test_gear_walk_braking_relay_phase_converges(tmp_path):
    from landinggear import conform as cf

    model, signal, stop = "LandingGear.Examples.GearWalkBraking", "actuator.valve.yd", 21.0
    fmu = str(build_fmu(model, out_dir=tmp_path, compiler="rumoca", opt="-O1"))
    s = cf.run_settings(model)
    assert s["tolerance"] == 1e-6
    grid = cf.common_grid(stop, s["interval"])

    def fmu_run(fmi_type, rtol):
        r = simulate_fmu(fmu, fmi_type=fmi_type, relative_tolerance=rtol, output=[signal],
                         output_interval=s["interval"], stop_time=stop)
        return r["time"], r[signal]

    def rumoca_run(rtol):
        tr = simulate(model, stop_time=stop, dt=s["interval"], rtol=rtol, atol=rtol)  # as conform runs it
        return tr.time, tr[signal]

    def ratio(a, b):
        return cf.compare_signals(signal, *a, *b, grid, 1, cf.Limits()).ratio

    converged = fmu_run("CoSimulation", 1e-10)
    cs, me, ru = fmu_run("CoSimulation", s["tolerance"]), fmu_run("ModelExchange", s["tolerance"]), \
        rumoca_run(s["tolerance"])
    assert ratio(cs, me) < 1.0  # the FMUs agree at the experiment's tolerance
    assert ratio(ru, cs) > 1.0 and ratio(ru, me) > 1.0  # the disagreement conform reports
    assert ratio(ru, converged) > max(ratio(cs, converged), ratio(me, converged))  # rumoca the farthest
    for tight in (fmu_run("CoSimulation", 1e-9), fmu_run("ModelExchange", 1e-9), rumoca_run(1e-9)):
        assert ratio(tight, converged) < 0.25  # gone at 1e-9: integration error, one solution


# GearRetraction: the leg swings into the downlock at 12.56 s with its kinetic energy at a sharp
# peak. At the experiment's tolerance 1e-6 rumoca's simulator is the farthest from the converged
# solution (CS at 1e-8): ratio 1.6 against 0.89 (CS) and 0.14 (ME); at 1e-8 every backend is within
# 0.03 of it. An integration error of rumoca's simulator at the experiment's tolerance.
@pytest.mark.timeout(900)
def test_rumoca_difference_is_integration_error_that_converges(tmp_path):
    from landinggear import conform as cf

    model, signal, stop = "LandingGear.Examples.GearRetraction", "kineticEnergy", 13.0
    fmu = str(build_fmu(model, out_dir=tmp_path, compiler="rumoca", opt="-O1"))
    s = cf.run_settings(model)
    assert s["tolerance"] == 1e-6
    grid = cf.common_grid(stop, s["interval"])

    def fmu_run(fmi_type, rtol):
        r = simulate_fmu(fmu, fmi_type=fmi_type, relative_tolerance=rtol, output=[signal],
                         output_interval=s["interval"], stop_time=stop)
        return r["time"], r[signal]

    def rumoca_run(rtol):
        tr = simulate(model, stop_time=stop, dt=s["interval"], rtol=rtol, atol=rtol)  # as conform runs it
        return tr.time, tr[signal]

    def ratio(a, b):
        return cf.compare_signals(signal, *a, *b, grid, 1, cf.Limits()).ratio

    converged = fmu_run("CoSimulation", 1e-8)
    rumoca_exp, rumoca_tight = rumoca_run(s["tolerance"]), rumoca_run(1e-8)
    assert ratio(rumoca_exp, converged) > 1.0  # the disagreement conform reports
    assert ratio(fmu_run("CoSimulation", s["tolerance"]), converged) < 1.0
    assert ratio(fmu_run("ModelExchange", s["tolerance"]), converged) < 1.0
    assert ratio(rumoca_tight, converged) < 0.25  # gone at 1e-8: integration error



# The landing examples end by terminate() at the event where the speed falls to stopSpeed; the
# output ``stopped = not running`` is true from that event on, so its value at the end of the run
# is true (the event iteration's values are the last: CS gives 1). fmpy's Model Exchange loop
# records the values before the event and leaves on terminateSimulation without those after it,
# and rumoca 0.10.2's simulator ends some runs with its row before the event as well, so those end
# with stopped = 0. An importer that records after the event iteration (tests/me_driver.py) reads
# stopped = true from the same ME FMU at the same instant, and so does the harness's ME run (what
# conform runs: it records the row after a terminating event, tests/test_harness_me_terminate.py).
TERMINATING = ["LandingGear.Examples.PilotBrakingLanding", "LandingGear.Examples.AntiSkidLanding"]


@pytest.mark.timeout(900)
@pytest.mark.parametrize("model", TERMINATING, ids=[m.rsplit(".", 1)[1] for m in TERMINATING])
def test_terminating_event_values_of_the_me_fmu(tmp_path, model):
    from me_driver import simulate_literal

    from landinggear import conform as cf

    fmu = str(build_fmu(model, out_dir=tmp_path, compiler="rumoca", opt="-O1"))
    out = ["stopped", "aircraftSpeed"]
    lit = simulate_literal(fmu, output_interval=0.01, outputs=out)
    cs = simulate_fmu(fmu, fmi_type="CoSimulation", output=out)
    me = simulate_fmu(fmu, fmi_type="ModelExchange", output=out)
    t_stop = float(cs["time"][-1])
    assert 5.0 < t_stop < 60.0  # terminate() before the stop time
    assert lit.time[-1] == pytest.approx(t_stop, abs=1e-4) and me["time"][-1] == pytest.approx(t_stop, abs=1e-4)
    assert lit.values["aircraftSpeed"][-1] == pytest.approx(15 / 3.6, rel=1e-5)  # the event: v = stopSpeed
    assert lit.values["stopped"][-1] == 1.0 and bool(cs["stopped"][-1])  # true after the event
    assert lit.values["stopped"][-2] == 0.0  # ... and not before it
    assert not bool(me["stopped"][-1])  # fmpy's ME loop: the last row is the one before the event
    hm = run_fmu(fmu, model, interface="me", outputs=out)  # the harness's ME run (conform's)
    assert hm.status == "terminated" and hm.end_time == pytest.approx(t_stop, abs=1e-4)
    assert bool(hm.values["stopped"][-1]) and hm.final["stopped"] in (True, 1, 1.0)  # after the event
    st = cf.run_settings(model)  # rumoca as conform runs it: its last row is at the event, before or after it
    tr = simulate(model, stop_time=st["stop_time"], dt=st["interval"], rtol=st["tolerance"], atol=st["tolerance"])
    assert tr.time[-1] == pytest.approx(t_stop, abs=1e-4)
    assert tr["aircraftSpeed"][-1] == pytest.approx(15 / 3.6, rel=1e-4)



BOND_GRAPH = "LandingGear.Examples.AntiSkidLandingBondGraph"


@pytest.mark.timeout(900)
def test_terminating_event_values_of_the_bond_graph_landing(tmp_path):
    """AntiSkidLandingBondGraph ends like AntiSkidLanding, by terminate() at v = stopSpeed
    (7.408 s). The literal ME importer, the harness's ME and CS runs and rumoca's simulator run as
    conform runs it all end with stopped = true, the value after the event (fmpy's own ME loop ends
    with the row before it, which conform's ME run used to report). rumoca writes its rows before
    and after the event 1.3e-13 s apart (conform takes them as one instant:
    tests/test_conform.py::test_event_rows_a_round_off_apart_are_one_instant)."""
    from me_driver import simulate_literal

    from landinggear import conform as cf

    fmu = str(build_fmu(BOND_GRAPH, out_dir=tmp_path, compiler="rumoca", opt="-O1"))
    out = ["stopped", "aircraftSpeed"]
    lit = simulate_literal(fmu, output_interval=0.01, outputs=out)
    t_stop = float(lit.time[-1])
    assert 5.0 < t_stop < 60.0  # terminate() before the stop time
    assert lit.values["aircraftSpeed"][-1] == pytest.approx(15 / 3.6, rel=1e-5)  # the event: v = stopSpeed
    assert lit.values["stopped"][-1] == 1.0 and lit.values["stopped"][-2] == 0.0  # true from the event on
    hm = run_fmu(fmu, BOND_GRAPH, interface="me", outputs=out)  # the harness's ME run (conform's)
    assert hm.status == "terminated" and hm.end_time == pytest.approx(t_stop, abs=1e-4)
    assert bool(hm.values["stopped"][-1])
    hc = run_fmu(fmu, BOND_GRAPH, interface="cs", outputs=out)  # the CS run (conform's)
    assert hc.status == "terminated" and hc.end_time == pytest.approx(t_stop, abs=1e-4)
    assert bool(hc.values["stopped"][-1]) and hc.values["aircraftSpeed"][-1] == pytest.approx(15 / 3.6, rel=1e-5)
    st = cf.run_settings(BOND_GRAPH)
    tr = simulate(BOND_GRAPH, stop_time=st["stop_time"], dt=st["interval"], rtol=st["tolerance"], atol=st["tolerance"])
    assert tr.time[-1] == pytest.approx(t_stop, abs=1e-4)
    assert tr["aircraftSpeed"][-1] == pytest.approx(15 / 3.6, rel=1e-4)
    assert bool(tr["stopped"][-1])  # rumoca's last row here is the one after the event: ME agrees now

# Tests.Hydraulic.ServoActuator: after the release (0.2 s) the chamber vents through the line and the
# valve, the return spring pulls the piston back onto its end stop x = 0, where it bounces (the stop
# relation x < 0 flips at 0.32023, 0.32431, 0.33064, 0.33521 s, ...). A bouncing contact has no
# closed form; what decides is an integration of the same equations that shares nothing with the
# FMU or rumoca (tests/servo_actuator_ode.py: the equations written out by hand, scipy's Radau with
# the three relations as located events; its event times are the FMUs' to 1e-6 s). On it:
# - CS at 1e-10 is 1.3e-4 of conform's limit from it (Radau at 1e-7), so the FMU's equations are the
#   model's;
# - at the experiment's tolerance 1e-6: CS 0.034, fmpy's ME 0.10, the literal ME importer 0.10,
#   rumoca 0.11 (conform: every pair agrees, 0.095 at most).
# fmpy's ME at 1e-6 was 9.96 from it (conform: ME against CS and rumoca 54 on line.p at 0.205 s),
# an integration error at the absolute tolerance the FMU gave: the line's inertance flows had the
# unit nominal, so fmpy's CVODE (atol = rtol*nominal) held them to 1e-6 m3/s against flows of 6e-5
# m3/s, and the line pressure (C*der(p) = q_a - q_b, C = 8.4e-15 m3/Pa) came out 0.5 MPa and 1 ms off
# while the spool crosses its centre. The same ME run converged (1e-7: 0.016, 1e-8: 0.003, 1e-9:
# 4e-4) and the literal ME importer at 1e-6 was at 0.11, so the FMU's event handling was not the
# cause (it was 0.11 until ServoValve3Way's v_x got its nominal w_n: a 503 times looser absolute
# tolerance on the spool velocity tipped it over). Line.q_a/q_b now have the nominal A*1 m/s
# (1.26e-5 m3/s), and fmpy's ME at 1e-6 is at 0.10.
@pytest.mark.timeout(900)
def test_servo_actuator_against_an_independent_integration(tmp_path):
    import servo_actuator_ode as ode
    from me_driver import simulate_literal

    from landinggear import conform as cf

    model, signal, stop = "LandingGear.Tests.Hydraulic.ServoActuator", "actuator.v", 0.4
    fmu = str(build_fmu(model, out_dir=tmp_path, compiler="rumoca"))  # -O2, as conform builds it
    s = cf.run_settings(model)
    assert s["tolerance"] == 1e-6 and s["stop_time"] == stop and s["interval"] == 1e-3
    grid = cf.common_grid(stop, s["interval"])
    t_ref, y_ref, events = ode.simulate(rtol=1e-7, stop_time=stop, interval=s["interval"])
    reference = (t_ref, y_ref[:, ode.V])
    assert [round(t, 4) for t, k, _ in events if k == 0][1:4] == [0.3202, 0.3243, 0.3306]  # the bounces

    def fmu_run(fmi_type, rtol):
        r = simulate_fmu(fmu, fmi_type=fmi_type, relative_tolerance=rtol, output=[signal],
                         output_interval=s["interval"], stop_time=stop)
        return r["time"], r[signal]

    def ratio(a):
        return cf.compare_signals(signal, *a, *reference, grid, 1, cf.Limits()).ratio

    assert ratio(fmu_run("CoSimulation", 1e-10)) < 0.01  # the FMU's equations are the model's
    tr = simulate(model, stop_time=stop, dt=s["interval"], rtol=s["tolerance"], atol=s["tolerance"])  # as conform
    lit = simulate_literal(fmu, stop_time=stop, output_interval=s["interval"], rtol=s["tolerance"], outputs=[signal])
    assert ratio(fmu_run("CoSimulation", s["tolerance"])) < 0.5
    assert ratio(fmu_run("ModelExchange", s["tolerance"])) < 0.5  # was 9.96 with the flows' unit nominal
    assert ratio((lit.time, lit.values[signal])) < 0.5
    assert ratio((tr.time, tr[signal])) < 0.5
    assert ratio(fmu_run("ModelExchange", 1e-9)) < 0.05  # the same solution in ME
