"""AntiSkidLanding as a Model Exchange FMU under fmpy's CVODE, away from the published point (issue 9).

The servo valve's spool velocity (BrakeHydraulics.ServoValve.vx) had the unit nominal, so fmpy's CVODE
(atol = rtol*nominal) held it to 1e-6 strokes/s while the spool position was held to 1e-6 strokes: a
tolerance w_n = 314 times tighter than that of the position. In the slip loop the wheel speed's own
tolerance moves the valve command (kp*R/v = 0.1 per rad/s) by more than that; the spool velocity alone
then decided the error test, and after a rejected long step (0.27 s) in the smooth part of the run
CVODE failed it seven times ("error test failed repeatedly or with |h| = hmin"): the eight points below
all stopped between 4.9 and 8.5 s. With the nominal w_n every one runs to the stop speed.
"""

from __future__ import annotations

import math

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import read_model_description  # noqa: E402

from landinggear.run import run  # noqa: E402

EX = "LandingGear.Examples.AntiSkidLanding"
W_N = 2 * 3.14159265358979 * 50  # ServoValve.w_n default (50 Hz), passed down by AntiSkidBrakeChannel

# Each failed in ME through the harness (landinggear run / robust) before the fix, at the t given.
KNIFE_EDGE_POINTS = [
    ({"aircraftMass": 17400.0, "slipSetpoint": 0.11499999999999999}, 4.995),
    ({"aircraftMass": 16621.850274571167, "slipSetpoint": 0.09940353141723626,
      "touchdownSpeed": 63.915424245491934, "runway": "wet"}, 6.90),  # make robust, run 18
    ({"aircraftMass": 16175.695852103609, "slipSetpoint": 0.06364152091949654,
      "touchdownSpeed": 64.13930191311246, "runway": "wet"}, None),
    ({"aircraftMass": 15671.374503009985, "slipSetpoint": 0.10419382021668973,
      "touchdownSpeed": 61.794005735584165, "runway": "dry"}, None),
    ({"aircraftMass": 14098.965044250379, "slipSetpoint": 0.10565677969593629,
      "touchdownSpeed": 68.18909159538595, "runway": "dry"}, None),
    ({"aircraftMass": 12912.374131283985, "slipSetpoint": 0.12151169471465895,
      "touchdownSpeed": 58.091874576956315, "runway": "dry"}, None),
    ({"aircraftMass": 17122.707014541116, "slipSetpoint": 0.09741977424125825,
      "touchdownSpeed": 58.46652897945151, "runway": "wet"}, 6.76),
    ({"aircraftMass": 14448.888603195519, "slipSetpoint": 0.07608500366965977,
      "touchdownSpeed": 58.062259728942585, "runway": "wet"}, 8.49),
]


@pytest.fixture(scope="module")
def fmu(fmu_of):
    return str(fmu_of(EX))


def test_spool_velocity_nominal_is_position_scale_times_w_n(fmu):
    """The state nominals the importer takes its absolute tolerances from: spool position 1 (a full
    stroke), spool velocity w_n (a full stroke in 1/w_n), for each of the four valves."""
    md = read_model_description(fmu)
    nominal = {d.variable.derivative.name: float(d.variable.derivative.nominal or 1.0) for d in md.derivatives}
    wheels = ("innerLeft", "innerRight", "outerLeft", "outerRight")
    for w in wheels:
        assert nominal[f"{w}.valve.x"] == 1.0
        assert nominal[f"{w}.valve.vx"] == pytest.approx(W_N, rel=1e-12)
        assert nominal[f"{w}.valve.vx"] / nominal[f"{w}.valve.x"] == pytest.approx(2 * math.pi * 50, rel=1e-9)


@pytest.mark.parametrize("params, failed_at", KNIFE_EDGE_POINTS,
                         ids=[f"{p.get('runway', 'dry')}-{p['aircraftMass']:.0f}-{p['slipSetpoint']:.4f}"
                              for p, _ in KNIFE_EDGE_POINTS])
def test_me_runs_to_the_stop_speed(fmu, params, failed_at):
    res = run(None, params, interface="me", fmu=fmu)
    assert res.status == "terminated", f"{params}: {res.error}"
    # the run ends by terminate() at 15 km/h, with the stop time of a landing (seed 001: 7.6 s dry)
    assert res.final["finalSpeed"] == pytest.approx(15 / 3.6, rel=1e-3)
    assert 6.0 < res.final["stopTime"] < 13.0
    if failed_at is not None:
        assert res.final["stopTime"] > failed_at
