"""Closed forms that decide the conformance disagreements of library models outside Tests.Hybrid
(`landinggear conform`, python/landinggear/data/conform_explained.toml).

- Examples.DropTest: ``strokeEstimate`` is seed 000 eq. 5.7 evaluated with the drop's own load
  factor and efficiency, 0.384 m; the CS FMU gives 0 (its ``if eta*(n - 1) - 1/3 > 1e-3`` relation
  on values that change only at events keeps the value it had at the start; issue 9).
- Tests.ShockAbsorbers.EfficiencyRectangle: the force tracker ``der(forceHeld) =
  noEvent(max(F - forceHeld, 0))/T`` approaches F = 1000 N from below and never passes it
  (forceHeld = F (1 - exp(-t/T))). fmpy's CVODE (Model Exchange) steps over the kink at F and
  leaves it 0.115 N above, where the rate is zero: an integration error of the importer at
  rtol 1e-6, not of the FMU's equations (CS and rumoca stay within 3e-6 relative).
"""

from __future__ import annotations

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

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
