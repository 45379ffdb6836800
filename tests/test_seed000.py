"""Seed 000 systems (lecture notes 5.13-5.16): sideslip, resultant force, wet runway, braking efficiency.

Every expected number is worked by hand from the seed's equations (see the Documentation of the
verification models in LandingGear.Tests.Seed000).
"""

from __future__ import annotations

import math

import pytest

from landinggear.simulate import SimulationFailed

T = "LandingGear.Tests.Seed000."


# --- 1. sideslip, seed 000 eq. 5.24 and fig. 5.19 -----------------------------------------------

def nu_hand(alpha_deg, mu=0.8, alpha_lin_deg=5.0, f=0.5):
    a, a1 = math.radians(abs(alpha_deg)), math.radians(alpha_lin_deg)
    slope = f * mu / a1
    nu = slope * a if a <= a1 else mu * (1 - (1 - f) * math.exp(-slope * (a - a1) / (mu * (1 - f))))
    return math.copysign(nu, alpha_deg)


@pytest.mark.parametrize("alpha_deg", [1.0, 2.0, 4.0])
def test_sideslip_linear_below_5_deg(sim, alpha_deg):
    tr = sim(T + "SideslipLaw", params={"alphaDeg": alpha_deg})
    slope = 0.5 * 0.8 / math.radians(5)  # 4.5837 per rad: nu(5 deg) = mu/2 (fig. 5.19)
    assert tr.final("side.nu") == pytest.approx(slope * math.radians(alpha_deg), rel=1e-9)
    assert tr.final("side.TS") == pytest.approx(1e4 * slope * math.radians(alpha_deg), rel=1e-9)


def test_sideslip_hand_numbers(sim):
    assert sim(T + "SideslipLaw").final("side.TS") == pytest.approx(1600.0, rel=1e-9)  # 0.16*10 kN
    assert sim(T + "SideslipLaw", params={"alphaDeg": 10.0}).final("side.nu") == pytest.approx(
        0.8 * (1 - 0.5 / math.e), rel=1e-9)  # 0.65285
    assert sim(T + "SideslipLaw", params={"alphaDeg": -10.0}).final("side.nu") == pytest.approx(
        -nu_hand(10.0), rel=1e-9)  # odd in alpha


@pytest.mark.parametrize("alpha_deg", [30.0, 45.0, 60.0])
def test_sideslip_saturates_at_friction_factor(sim, alpha_deg):
    nu = sim(T + "SideslipLaw", params={"alphaDeg": alpha_deg}).final("side.nu")
    assert nu == pytest.approx(nu_hand(alpha_deg), rel=1e-9)
    assert 0.8 * 0.99 < nu < 0.8  # tends to mu from below


def test_sideslip_bad_mu_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"side: mu must be > 0, got -0.5"):
        sim(T + "SideslipBad")


def test_resultant_vector_sum(sim):
    tr = sim(T + "ResultantSum")
    a = math.radians(3)
    tx, ty = 3000 + 400 + 1000 * math.cos(a), 4000 + 1000 * math.sin(a)
    assert tr.final("sum.Tx") == pytest.approx(tx, rel=1e-9)  # 4398.63 N
    assert tr.final("sum.Ty") == pytest.approx(ty, rel=1e-9)  # 4052.34 N
    assert tr.final("sum.T") == pytest.approx(5980.7498, rel=1e-6)


# --- 2. wet runway, seed 000 5.14 ----------------------------------------------------------------

KNOT = 1852 / 3600
V_AQUAPLANING = 9 * math.sqrt(1e6 / 6894.757293168) * KNOT  # Horne & Dreher, NASA TN D-2056: 55.76 m/s


def test_aquaplaning_speed_is_nasa_rule(sim):
    tr = sim(T + "WetRunwayDrag")
    assert tr.final("vAquaplaning") == pytest.approx(V_AQUAPLANING, rel=1e-6)
    assert V_AQUAPLANING == pytest.approx(55.76, abs=0.01)  # 108.39 kn at 145.04 psi


def test_wet_drag_hand_number(sim):
    tr = sim(T + "WetRunwayDrag")
    assert tr.final("wet.TF") == pytest.approx(0.5 * 1000 * 0.75 * 0.3 * 0.0127 * 50**2, rel=1e-9)  # 3571.875 N
    doubled = sim(T + "WetRunwayDrag", params={"h": 0.0254}).final("wet.TF")
    assert doubled == pytest.approx(2 * 3571.875, rel=1e-9)  # linear in depth
    slower = sim(T + "WetRunwayDrag", params={"v0": 25.0}).final("wet.TF")
    assert slower == pytest.approx(3571.875 / 4, rel=1e-9)  # quadratic in speed


def test_dry_runway_no_drag_no_grip_loss(sim):
    tr = sim(T + "WetRunwayDrag", params={"h": 0.0})
    assert tr.final("wet.TF") == 0.0
    assert tr.final("wet.frictionRatio") == pytest.approx(1.0, abs=1e-12)


def test_grip_falls_with_speed(sim):
    half = sim(T + "WetRunwayDrag", params={"v0": V_AQUAPLANING / 2}).final("wet.frictionRatio")
    assert half == pytest.approx(0.05 + 0.95 * 0.75**2, rel=1e-6)  # 0.584375
    slow = sim(T + "WetRunwayDrag", params={"v0": 5.0}).final("wet.frictionRatio")
    assert half < slow < 1.0


@pytest.mark.parametrize("factor", [1.0, 1.2, 1.5])
def test_grip_near_zero_above_aquaplaning(sim, factor):
    tr = sim(T + "WetRunwayDrag", params={"v0": V_AQUAPLANING * factor})
    assert tr.final("wet.frictionRatio") == pytest.approx(0.05, rel=1e-6)
    assert tr.final("wet.mu") == pytest.approx(0.5 * 0.05, rel=1e-6)  # 0.025 of the wet 0.5


def test_wet_runway_bad_depth_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"wet: waterDepth must be >= 0, got -0.01"):
        sim(T + "WetRunwayBad")


# --- 3. braking efficiency (eq. 5.28) and the pilot braking law --------------------------------

def test_braking_efficiency_window(sim):
    tr = sim(T + "BrakingEfficiencyWindow")
    assert tr.at("efficiency.eta", 0.3) == 0.0  # not braking yet
    assert tr.at("efficiency.eta", 1.0) == pytest.approx(375 / 1000, rel=1e-4)
    assert tr.final("efficiency.eta") == pytest.approx(0.5, rel=1e-4)  # 1000 N.s / 2000 N.s
    assert tr.final("efficiency.TMmean") == pytest.approx(1000, rel=1e-4)


def test_pilot_braking_cycle(sim):
    tr = sim(T + "PilotBrakingCycle")
    assert tr.at("pilot.y", 0.9) == 0.0  # reaction delay
    assert tr.at("pilot.y", 1.5) == pytest.approx(5e6, rel=1e-3)
    assert tr.at("pilot.y", 2.05) == pytest.approx(1.05e7, rel=1e-3)  # still applying during perception
    assert tr.at("pilot.y", 2.13) == pytest.approx(1.1e7 - 1e8 * 0.03, rel=2e-3)  # releasing
    assert min(tr["pilot.y"]) >= 0
    assert tr.final("pilot.y") == pytest.approx(8.95e6, rel=2e-3)  # released to 5.5e6, reapplied
    assert tr.final("pilot.releases") == 1


def test_pilot_braking_bad_slip_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"pilot: skidSlip must be in \(0, 1\), got 1.5"):
        sim(T + "PilotBrakingBad")


def _burckhardt(s, c1=1.2801, c2=23.99, c3=0.52):
    return c1 * (1 - math.exp(-c2 * s)) - c3 * s


def test_antiskid_landing_braking_efficiency_near_seed_90_percent(sim):
    tr = sim("LandingGear.Examples.AntiSkidLanding")
    eta = tr.final("brakingEfficiency")
    peak = _burckhardt(math.log(1.2801 * 23.99 / 0.52) / 23.99)  # 1.170 at slip 0.170
    # at most the friction at the mean controlled slip over the peak (the pressure build-up costs some)
    assert eta < _burckhardt(tr.final("slipMean")) / peak  # 0.986
    assert 0.85 < eta < 0.97  # seed 000 5.16: about 90 % with a modern adaptive anti-skid


def test_pilot_braking_landing_against_antiskid(sim):
    pilot = sim("LandingGear.Examples.PilotBrakingLanding")
    eta_pilot = pilot.final("brakingEfficiency")
    eta_abs = sim("LandingGear.Examples.AntiSkidLanding").final("brakingEfficiency")
    assert pilot.final("pedalReleases") >= 3  # the pilot let the wheel lock, felt it and released
    assert max(pilot["slip"]) > 0.9  # no anti-skid: the wheel locks
    # a locked wheel gives mu(1)/mu_max = 0.760/1.170 = 0.65 of the peak; the pilot cycles around it
    assert 0.55 < eta_pilot < 0.75  # seed 000 5.16: 50-60 % for a well trained pilot (ours: 0.67)
    assert eta_pilot < eta_abs - 0.2
    assert pilot.final("stopTime") > 9.0  # anti-skid: 7.41 s


# --- 4. nose-wheel steering, seed 000 fig. 5.8 ---------------------------------------------------

def _steering_rate_closed_form(theta, supply=2.07e7, tank=101325, cd=0.7, a_valve=5e-7, rho=850,
                               area=2e-3, arm=0.1, c_damp=2000, c_spring=2000):
    """Full-open valve rate: w = q/(A r), q = Cd Av sqrt((pS - pT - pL)/rho), pL = (c_d w + c_s theta)/(A r)."""
    k = cd * a_valve / (area * arm * math.sqrt(rho))
    b = k * k * c_damp / (area * arm)
    c0 = k * k * (supply - tank - c_spring * theta / (area * arm))
    return (-b + math.sqrt(b * b + 4 * c0)) / 2


def test_steering_rate_limit_closed_form(sim):
    tr = sim("LandingGear.Examples.NoseGearSteering")
    unloaded = 0.7 * 5e-7 * math.sqrt((2.07e7 - 101325) / 850) / (2e-3 * 0.1)
    assert unloaded == pytest.approx(0.2724, abs=1e-4)  # 15.6 deg/s
    for t in (0.6, 0.8, 1.0):  # on the ramp: valves fully open
        theta = tr.at("steeringAngle", t)
        assert tr.at("steeringRate", t) == pytest.approx(_steering_rate_closed_form(theta), rel=0.01)
    assert tr.final("steeringRateMax") == pytest.approx(_steering_rate_closed_form(0.0), rel=0.05)
    assert tr.final("steeringRateMax") < unloaded


def test_steering_step_response_and_centring(sim):
    tr = sim("LandingGear.Examples.NoseGearSteering")
    assert tr.final("steeringAngleMax") == pytest.approx(math.radians(20), rel=0.01)  # no overshoot past 1 %
    assert 1.1 < tr.final("riseTime") < 1.4  # ramp at ~0.25 rad/s, then the 5-deg proportional band
    assert tr.at("steeringAngle", 3.9) == pytest.approx(math.radians(20), rel=2e-3)
    assert abs(tr.final("steeringAngle")) < math.radians(1)  # off at 4 s: bypass open, centred


def test_steering_angle_limit(sim):
    tr = sim("LandingGear.Examples.NoseGearSteering", stop_time=10,
             params={"commandAngle": math.radians(90), "steeringOffTime": 9.5})
    assert tr.final("steeringAngleMax") == pytest.approx(math.radians(70), abs=math.radians(0.5))


def test_steering_bad_volume_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"actuators: V0 must be > A\*r\*thetaStop"):
        sim(T + "SteeringBadVolume")


# --- 5. extension and retraction, seed 000 5.3 ---------------------------------------------------

def _leg_geometry(phi_deg, ax=-0.6, ay=-0.1, b=0.3):
    p = math.radians(phi_deg)
    bx, by = b * math.sin(p), -b * math.cos(p)
    length = math.hypot(bx - ax, by - ay)
    return length, b * (-ax * math.cos(p) - ay * math.sin(p)) / length


@pytest.mark.parametrize("phi_deg, length, arm", [(0, 0.63246, 0.28460), (45, 0.81984, 0.18112),
                                                   (90, 0.90554, 0.03313)])
def test_leg_linkage_at_three_angles(sim, phi_deg, length, arm):
    tr = sim(T + "LegGeometry", params={"phiDeg": float(phi_deg)})
    assert tr.final("leg.L") == pytest.approx(length, abs=1e-5)  # worked by hand (docs of Retraction.Leg)
    assert tr.final("leg.h") == pytest.approx(arm, abs=1e-5)
    # the lever arm is the derivative of the length (the 1-DOF transmission)
    dl = (_leg_geometry(phi_deg + 1e-4)[0] - _leg_geometry(phi_deg - 1e-4)[0]) / math.radians(2e-4)
    assert tr.final("leg.h") == pytest.approx(dl, rel=1e-6)


def test_leg_holding_torque_gravity_and_drag(sim):
    tr = sim(T + "LegGeometry")
    gravity = 150 * 9.81 * 1.0 * math.sin(math.radians(45))  # 1040.5 N.m
    drag = 0.5 * 1.225 * 70**2 * 0.4 * 1.2 * 0.5  # 720.3 N.m
    assert tr.final("leg.tauGravity") == pytest.approx(-gravity, rel=1e-9)
    assert tr.final("leg.tauDrag") == pytest.approx(-drag, rel=1e-9)
    assert tr.final("leg.pivot.tau") == pytest.approx(gravity + drag, rel=1e-4)


def _elliptic_f(phi, k, n=2000):
    h = phi / n
    f = [1 / math.sqrt(1 - (k * math.sin(i * h)) ** 2) for i in range(n + 1)]
    return h / 3 * (f[0] + f[-1] + 4 * sum(f[1:-1:2]) + 2 * sum(f[2:-1:2]))


def test_free_fall_capture_by_downlock(sim):
    tr = sim(T + "LegFreeFall")
    k = math.sin(math.radians(45))
    phi_c = math.asin(math.sin(math.radians(1)) / k)
    t_hand = math.sqrt(1.0 / 9.81) * (_elliptic_f(math.pi / 2, k) - _elliptic_f(phi_c, k))
    assert t_hand == pytest.approx(0.58408, abs=1e-4)
    assert tr.final("tLocked") == pytest.approx(t_hand, rel=2e-3)
    assert tr.final("wLocked") == pytest.approx(-math.sqrt(2 * 9.81 * math.cos(math.radians(2))), rel=2e-3)
    assert tr.final("downlock.locked")
    assert abs(tr.final("leg.phi")) < 1e-4  # held at the lock angle


def test_latch_bad_tolerance_rejected(sim):
    with pytest.raises(SimulationFailed, match=r"downlock: tolerance must be > 0, got -0.01"):
        sim(T + "LatchBad")
