"""Anti-skid set point beyond the runway's friction peak (issue 9: AntiSkidLandingBondGraph dry/wet
failed the 10 x median rule of `make robust` in ME at 15.1).

Past the peak of the tyre's mu-slip curve more slip gives less friction, so the wheel's slip dynamics
are unstable there (seed 000 section 5.15). With the wet runway's peak at slip 0.1308, the set point
0.149 of the sweep's slow run put seed 001's proportional loop into a limit cycle between slip 0.06
and 0.28 for the whole stop, the valve at full opening half of each period (14672 CVODE steps in
10.4 s against 794 for a set point of 0.062). SlipController now holds min(slipSetpoint, slipMax), and
the brake channels set slipMax = slipStable of their own tyre curve (AntiSkidBrakeChannel: the slip
where d(mu)/d(slip) has fallen to 1 % of its value at zero slip; closed forms below).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

H = "LandingGear.Tests.BrakeHydraulics."
INTERFACES = ("CoSimulation", "ModelExchange")
WET = (0.857, 33.822, 0.347)  # Burckhardt c1, c2, c3 of the wet runway (seed 001 eq. 2)
FRACTION = 0.01  # the brake channels' slopeFraction


def burckhardt(s: float, c1: float, c2: float, c3: float) -> float:
    return c1 * (1 - math.exp(-c2 * s)) - c3 * s


def burckhardt_peak(c1: float, c2: float, c3: float) -> float:
    """d(mu)/ds = c1*c2*exp(-c2*s) - c3 = 0."""
    return math.log(c1 * c2 / c3) / c2


def burckhardt_stable(c1: float, c2: float, c3: float, f: float = FRACTION) -> float:
    """c1*c2*exp(-c2*s) - c3 = f*(c1*c2 - c3)."""
    return math.log(c1 * c2 / (c3 + f * (c1 * c2 - c3))) / c2


def test_wet_peak_and_limit_closed_form():
    s_peak = burckhardt_peak(*WET)
    assert s_peak == pytest.approx(0.130839, abs=1e-6)
    s_hold = burckhardt_stable(*WET)
    assert s_hold == pytest.approx(0.113047, abs=1e-6)
    # the friction given up at the limit: 0.29 % of the peak, the slope 1 % of the initial one
    assert 1 - burckhardt(s_hold, *WET) / burckhardt(s_peak, *WET) == pytest.approx(2.862e-3, rel=1e-3)
    c1, c2, c3 = WET
    assert c1 * c2 * math.exp(-c2 * s_hold) - c3 == pytest.approx(FRACTION * (c1 * c2 - c3), rel=1e-12)


@pytest.fixture(scope="module")
def limit_fmu(fmu_of):
    return str(fmu_of(H + "SlipControllerLimit"))


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_controller_holds_slip_max(limit_fmu, fmi_type):
    """Set point 0.2 above slipMax 0.15, slip 0.1 held: y = kp*(0.15 - 0.1) = 0.5, not the 1 of 0.2."""
    res = simulate_fmu(limit_fmu, fmi_type=fmi_type, output=["controller.y", "controller.slipTarget"])
    assert res["controller.slipTarget"][-1] == pytest.approx(0.15, rel=1e-12)
    assert res["controller.y"][-1] == pytest.approx(10 * (0.15 - 0.1), rel=1e-9)


def test_controller_rejects_bad_slip_max(limit_fmu):
    messages = []
    with pytest.raises(Exception, match="ExitInitializationMode"):
        simulate_fmu(limit_fmu, fmi_type="CoSimulation", start_values={"controller.slipMax": 0.0},
                     logger=lambda env, name, status, category, message: messages.append(message))
    assert any(b"controller: slipMax must be in (0, 1], got 0" in m for m in messages), messages


@pytest.fixture(scope="module")
def peak_fmu(fmu_of):
    return str(fmu_of(H + "SlipPeakWet"))


def _run_peak(fmu, fmi_type, **start):
    return simulate_fmu(fmu, fmi_type=fmi_type, start_values=start, output_interval=0.002, timeout=60,
                        output=["ch.slip", "ch.controller.y", "ch.controller.slipTarget", "mu", "nReversal",
                                "slipStableExpected", "ch.slipStable"])


def _window(res, name, a, b):
    t = res["time"]
    return res[name][(t >= a) & (t <= b)]


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_set_point_beyond_peak_settles_below_peak(peak_fmu, fmi_type):
    """One wet channel at 40 m/s, set point 0.149 > peak 0.1308: the slip settles at slipStable 0.11305.

    Before (set point held at 0.149 where d(mu)/ds < 0): a limit cycle of slip 0.054-0.289 with 9-10
    reversals of the valve command a second from 1 s to 4 s, slip 0.26 at 4 s, the valve at -1 or +1
    in every period. Now the slip ends within 2e-4 of 0.113047 (the proportional loop's error y/kp)."""
    res = _run_peak(peak_fmu, fmi_type)
    s_peak, target = burckhardt_peak(*WET), burckhardt_stable(*WET)
    assert res["ch.slipStable"][-1] == pytest.approx(target, rel=1e-9)
    assert res["slipStableExpected"][-1] == pytest.approx(target, rel=1e-12)
    assert res["ch.controller.slipTarget"][-1] == pytest.approx(target, rel=1e-9)
    assert res["time"][-1] == pytest.approx(4.0)
    assert res["ch.slip"][-1] == pytest.approx(target, abs=2e-4)
    late = _window(res, "ch.slip", 3.0, 4.0)
    assert late.max() - late.min() < 2e-3  # settled (before: 0.235)
    assert late.max() < s_peak  # on the stable side of the peak
    assert res["mu"][-1] == pytest.approx(burckhardt(target, *WET), rel=1e-3)
    # the valve never goes to its full opening once settled (before: at -1 or +1 in every period)
    assert np.abs(_window(res, "ch.controller.y", 2.0, 4.0)).max() < 0.5
    assert res["nReversal"][-1] - _window(res, "nReversal", 0.0, 2.0)[-1] <= 10  # before: 19


@pytest.mark.parametrize("fmi_type", INTERFACES)
def test_set_point_below_peak_unchanged(peak_fmu, fmi_type):
    """A set point on the stable side (0.1) is held as it is: the limit does not act."""
    res = _run_peak(peak_fmu, fmi_type, slipSetpoint=0.1)
    assert res["ch.controller.slipTarget"][-1] == pytest.approx(0.1, rel=1e-12)
    assert res["ch.slip"][-1] == pytest.approx(0.1, abs=1e-3)


BURCKHARDT = {1: (1.2801, 23.99, 0.52), 2: (0.857, 33.822, 0.347), 3: (0.1946, 94.129, 0.0646), 4: (0.05, 306.39, 0.0)}
MAGIC = {1: (14.0326, 1.5344), 2: (8.2098, 2.0192), 3: (26.44, 1.558), 4: (7.201788, 2.0875)}  # B, C (E = 0)


def expected_slip_peak(law: int, runway: int) -> float:
    """Burckhardt: ln(c1*c2/c3)/c2 (none, 1, on ice: c3 = 0); magic formula: C*atan(B*s) = pi/2."""
    if law == 1:
        c1, c2, c3 = BURCKHARDT[runway]
        return burckhardt_peak(c1, c2, c3) if c3 > 0 else 1.0
    b, c = MAGIC[runway]
    return math.tan(math.pi / (2 * c)) / b


def exact_slip_stable(law: int, runway: int) -> float:
    """The root of d(mu)/ds = FRACTION*d(mu)/ds(0) on the rising branch, by bisection."""
    if law == 1:
        c1, c2, c3 = BURCKHARDT[runway]
        slope = lambda s: c1 * c2 * math.exp(-c2 * s) - c3  # noqa: E731
    else:
        b, c = MAGIC[runway]
        slope = lambda s: c * b * math.cos(c * math.atan(b * s)) / (1 + (b * s) ** 2)  # noqa: E731
    target = FRACTION * slope(0.0)
    lo, hi = 0.0, min(1.0, expected_slip_peak(law, runway))
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if slope(mid) > target else (lo, mid)
    return 0.5 * (lo + hi)


@pytest.mark.parametrize("law", [1, 2], ids=["burckhardt", "magicFormula"])
@pytest.mark.parametrize("runway", [1, 2, 3, 4], ids=["dry", "wet", "snow", "ice"])
def test_friction_curve_peak_and_stable_slip(sim, law, runway):
    """FrictionCurve.slipPeak and slipStable against their closed forms; the curve (slip ramp 0..0.3
    in steps of 3e-4, rumoca's simulator) is highest at the sample next to slipPeak; slipStable is the
    root of the slope condition (exact for Burckhardt, within 0.4 % below it for the magic formula)
    and on the rising branch."""
    res = sim("LandingGear.Tests.Tyres.FrictionPeak", params={"law": law, "runway": runway})
    s_peak = expected_slip_peak(law, runway)
    assert res.final("slipPeak") == pytest.approx(s_peak, rel=1e-9)
    table = {(1, 1): (0.1700, 0.1509), (1, 2): (0.1308, 0.1130), (1, 3): (0.0600, 0.0457), (1, 4): (1.0, 0.0150),
             (2, 1): (0.1170, 0.1109), (2, 2): (0.1200, 0.1177), (2, 3): (0.0600, 0.0571), (2, 4): (0.1300, 0.1277)}
    assert (s_peak, res.final("slipStable")) == pytest.approx(table[law, runway], abs=1e-4)
    exact = exact_slip_stable(law, runway)
    if law == 1:
        assert res.final("slipStable") == pytest.approx(exact, rel=1e-9)
    else:
        assert exact * (1 - 4e-3) < res.final("slipStable") <= exact
    assert res.final("slipStable") < s_peak
    slip, mu = res["slip"], res["curve.y"]
    if s_peak < 0.3:
        assert abs(slip[np.argmax(mu)] - s_peak) <= 3e-4 + 1e-9
    else:  # ice: saturating, within 1 % of c1 at slipStable
        assert np.interp(res.final("slipStable"), slip, mu) == pytest.approx(0.99 * 0.05, rel=1e-4)  # linear interpolation on the ramp
