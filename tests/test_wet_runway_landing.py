"""Standing water in the anti-skid landing (seed 000 5.14 wired into LandingGear.Examples.AntiSkidLanding):
no extra drag on a dry runway, the zone-1 drag of the four tyres against a hand-worked number, and grip
near zero above the NASA dynamic aquaplaning speed 9*sqrt(p[psi]) kn.

The runs use the example's FMU in Co-Simulation (the enumeration parameter runway is set by name)."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("fmpy")

from landinggear.build import build_fmu  # noqa: E402
from landinggear.run import run  # noqa: E402

MODEL = "LandingGear.Examples.AntiSkidLanding"
RECORD = ["aircraftSpeed", "fluidDrag", "frictionRatio", "innerLeft.wheel.mu", "innerLeft.wheel.gripRatio"]
V_AQUAPLANING = 9 * math.sqrt(1e6 / 6894.757293168) * 1852 / 3600  # 10 bar = 145.04 psi: 55.76 m/s


def _drag_hand(v, depth=0.0127, width=0.17, cd=0.75, rho=1000.0, n_tyres=4):
    """Zone-1 drag: 1/2 rho Cd b h v^2 per tyre (Tyres.WetRunway)."""
    return n_tyres * 0.5 * rho * cd * width * depth * v * v


@pytest.fixture(scope="module")
def fmu(tmp_path_factory):
    return build_fmu(MODEL, out_dir=tmp_path_factory.mktemp("wet_fmu"), compiler="rumoca", opt="-O1")


def _run(fmu, params):
    r = run(MODEL, params, interface="cs", record=RECORD, fmu=fmu)
    assert r.status in ("ok", "terminated"), r.error
    return r, np.asarray(r.time)


def test_dry_runway_no_drag_no_grip_loss(fmu):
    r, _ = _run(fmu, {"runway": "dry"})
    assert np.all(np.asarray(r.values["fluidDrag"]) == 0.0)
    assert np.all(np.asarray(r.values["frictionRatio"]) == 1.0)
    assert r.final["stopTime"] == pytest.approx(7.41, abs=0.01)  # the published dry run, unchanged
    assert r.final["stopDistance"] == pytest.approx(282.1, abs=0.2)


def test_wet_runway_without_water_unchanged(fmu):
    r, _ = _run(fmu, {"runway": "wet"})
    assert np.all(np.asarray(r.values["fluidDrag"]) == 0.0)
    # the default set point 0.14 lies beyond the wet curve's peak (0.1308): the anti-skid holds its limit
    # slipStable = 0.1130 (BrakeHydraulics.AntiSkidBrakeChannel), 9.920 s; holding 0.14 it took 10.450 s
    assert r.final["stopTime"] == pytest.approx(9.920, abs=0.005)


def test_flooded_drag_hand_number(fmu):
    r, t = _run(fmu, {"runway": "wet", "waterDepth": 0.0127})
    assert _drag_hand(61.7) == pytest.approx(12328.6, abs=0.1)  # 4*0.5*1000*0.75*0.17*0.0127*61.7^2 N
    assert r.values["fluidDrag"][0] == pytest.approx(_drag_hand(61.7), rel=1e-9)
    v = np.asarray(r.values["aircraftSpeed"])
    drag = np.asarray(r.values["fluidDrag"])
    for tt in (2.0, 8.0, 15.0):
        i = int(np.argmin(abs(t - tt)))
        assert drag[i] == pytest.approx(_drag_hand(v[i]), rel=1e-9)  # quadratic in the ground speed
    half = _run(fmu, {"runway": "wet", "waterDepth": 0.00635})[0]
    assert half.values["fluidDrag"][0] == pytest.approx(_drag_hand(61.7) / 2, rel=1e-9)  # linear in depth


def test_grip_near_zero_above_aquaplaning(fmu):
    r, t = _run(fmu, {"runway": "wet", "waterDepth": 0.0127})
    v = np.asarray(r.values["aircraftSpeed"])
    ratio = np.asarray(r.values["frictionRatio"])
    above = v > V_AQUAPLANING
    assert above.sum() > 50  # touchdown at 61.7 m/s: aquaplaning for the first seconds
    assert np.all(ratio[above] == pytest.approx(0.05, abs=1e-12))
    mu = np.abs(np.asarray(r.values["innerLeft.wheel.mu"]))
    assert np.all(mu[above] <= 0.05 * 1.1705)  # 5 % of the runway curve, below 5 % of the dry peak (1.1705)
    # below V_P the grip comes back: the hand-worked ratio 1 - 0.95*(1 - (1 - x^2)^2) at x = v/V_P
    below = np.flatnonzero(v < 0.5 * V_AQUAPLANING)[0]
    x = v[below] / V_AQUAPLANING
    assert ratio[below] == pytest.approx(1 - 0.95 * (1 - (1 - x * x) ** 2), rel=1e-6)
    dry_water = _run(fmu, {"runway": "wet"})[0]
    assert r.final["stopTime"] > dry_water.final["stopTime"] + 5  # flooded: much longer stop


def test_standing_water_on_dry_runway_rejected(fmu):
    r = run(MODEL, {"runway": "dry", "waterDepth": 0.01}, interface="cs", fmu=fmu)
    assert r.status == "failed"
    assert "standing water needs runway = wet, got waterDepth = 0.01" in (r.error or "")
