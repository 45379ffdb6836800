"""Over-determined initial systems (MLS 8.6: the surplus equations must be consistent).

rumoca's index reduction can leave initial equations with no unknown (row role
SurplusAlgebraicCheck): Tests.Seed000.LegGeometry ties the leg's angle state to a Position
source whose own initial equations (phi = phi_ref, w = 0) then fix nothing new. The FMU build
used to stop with "implicit initial equations without a solvable unknown set"; the generator now
checks such rows after the initial assignments (fmu/modelgen.py _initial_blocks, runtime
lg_events.c check_surplus_rows): consistent starts run, inconsistent ones fail at initialisation.
Surplus rows next to blocks of initial equations that rumoca solves (``TiedMixed``: TiedStart plus
a state fixed by ``y^3 + y = c``) were skipped unchecked: an inconsistent start ran without a word.

Closed form of LegGeometry (A = (-0.6, -0.1) m, b = 0.3 m, docs of Retraction.Leg):
L = |B - A| = 0.63246, 0.81984, 0.90554 m and h = 0.28460, 0.18112, 0.03313 m at 0, 45, 90 deg;
at 45 deg and 70 m/s the holder carries gravity 150*9.81*1*sin(45) = 1040.5 N.m plus drag
0.5*1.225*70^2*0.4*1.2*0.5 = 720.3 N.m.
"""

from __future__ import annotations

import math

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

LEG = "LandingGear.Tests.Seed000.LegGeometry"

TIED = """
model TiedStart "a mass whose position a critically damped filter prescribes, with start conditions on both"
  parameter Real x0 = 1 "start position of the mass";
  parameter Real r = 1 "reference of the filter (its initial equation: phi = r)";
  parameter Real wf = 10 "filter frequency";
  Real x(start=x0, fixed=true) "position of the mass";
  Real v(start=0, fixed=true) "velocity of the mass";
  Real f "force the filter applies";
  Real phi "filter output";
  Real w "its rate";
initial equation
  phi = r;
  w = 0;
equation
  der(x) = v;
  der(v) = f;
  phi = x;
  w = der(phi);
  der(w) = wf*wf*(r - phi) - 2*wf*w;
end TiedStart;
"""


def _geometry(phi_deg, ax=-0.6, ay=-0.1, b=0.3):
    """(L, h): the rod end B = b (sin phi, -cos phi) on the leg, the anchor A = (ax, ay)."""
    p = math.radians(phi_deg)
    bx, by = b * math.sin(p), -b * math.cos(p)
    length = math.hypot(bx - ax, by - ay)
    return length, b * (-ax * math.cos(p) - ay * math.sin(p)) / length


@pytest.fixture(scope="module")
def leg_fmu(fmu_of):
    return fmu_of(LEG)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("phi_deg,length,arm", [(0, 0.63246, 0.28460), (45, 0.81984, 0.18112),
                                                (90, 0.90554, 0.03313)])
def test_leg_geometry_fmu_follows_the_closed_form(leg_fmu, fmi_type, phi_deg, length, arm):
    assert _geometry(phi_deg) == pytest.approx((length, arm), abs=1e-5)  # the figures worked by hand
    r = simulate_fmu(str(leg_fmu), fmi_type=fmi_type, start_values={"phiDeg": phi_deg},
                     output=["leg.L", "leg.h", "leg.phi", "leg.w", "leg.pivot.tau"])
    assert r["leg.L"][-1] == pytest.approx(length, abs=1e-5)
    assert r["leg.h"][-1] == pytest.approx(arm, abs=1e-5)
    assert r["leg.phi"][-1] == pytest.approx(math.radians(phi_deg), abs=1e-9)  # held
    assert abs(r["leg.w"][-1]) < 1e-9
    if phi_deg == 45:
        torque = 150 * 9.81 * 1.0 * math.sin(math.radians(45)) + 0.5 * 1.225 * 70**2 * 0.4 * 1.2 * 0.5
        assert r["leg.pivot.tau"][-1] == pytest.approx(torque, rel=1e-9)  # 1760.8 N.m


@pytest.fixture(scope="module")
def tied_fmu(fmu_of):
    return fmu_of("TiedStart", source=TIED)


def test_consistent_surplus_start_runs_and_inconsistent_fails(tied_fmu):
    r = simulate_fmu(str(tied_fmu), fmi_type="CoSimulation", stop_time=0.1, output=["x", "phi"])
    assert r["x"][-1] == pytest.approx(1.0, abs=1e-9) and r["phi"][-1] == pytest.approx(1.0, abs=1e-9)
    log = []
    with pytest.raises(Exception):
        simulate_fmu(str(tied_fmu), fmi_type="CoSimulation", start_values={"r": 2.0}, output=["x"],
                     logger=lambda *a: log.append(a[-1].decode() if isinstance(a[-1], bytes) else str(a[-1])))
    assert any("over-determined and inconsistent" in m and "phi = r" in m and "residual -1" in m for m in log), log


MIXED = """
model TiedMixed "TiedStart and a state fixed by a nonlinear initial equation (a block rumoca solves)"
  parameter Real x0 = 1 "start position of the mass";
  parameter Real r = 1 "reference of the filter (its initial equation: phi = r)";
  parameter Real wf = 10 "filter frequency";
  parameter Real c = 10 "y^3 + y at the start";
  Real x(start=x0, fixed=true) "position of the mass";
  Real v(start=0, fixed=true) "velocity of the mass";
  Real f "force the filter applies";
  Real phi "filter output";
  Real w "its rate";
  Real y(start=1) "decaying state, y(0) from y^3 + y = c";
initial equation
  phi = r;
  w = 0;
  y*y*y + y = c;
equation
  der(x) = v;
  der(v) = f;
  phi = x;
  w = der(phi);
  der(w) = wf*wf*(r - phi) - 2*wf*w;
  der(y) = -y;
end TiedMixed;
"""


@pytest.fixture(scope="module")
def mixed_fmu(fmu_of):
    return fmu_of("TiedMixed", source=MIXED)


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_surplus_rows_next_to_a_solved_block(mixed_fmu, fmi_type):
    """The block y^3 + y = 10 gives y(0) = 2 (then y = 2 exp(-t)); the surplus rows phi = r and
    w = 0 hold for r = 1 and are checked: r = 2 fails at initialisation naming phi = r."""
    r = simulate_fmu(str(mixed_fmu), fmi_type=fmi_type, stop_time=0.5, output=["x", "phi", "y"],
                     relative_tolerance=1e-8)
    assert r["y"][0] == pytest.approx(2.0, abs=1e-9)
    assert r["y"][-1] == pytest.approx(2.0 * math.exp(-0.5), rel=1e-5)
    assert r["x"][-1] == pytest.approx(1.0, abs=1e-9) and r["phi"][-1] == pytest.approx(1.0, abs=1e-9)
    log = []
    with pytest.raises(Exception):
        simulate_fmu(str(mixed_fmu), fmi_type=fmi_type, start_values={"r": 2.0}, stop_time=0.5, output=["x"],
                     logger=lambda *a: log.append(a[-1].decode() if isinstance(a[-1], bytes) else str(a[-1])))
    assert any("over-determined and inconsistent" in m and "phi = r" in m and "residual -1" in m for m in log), log
