"""Calls of functions that share a signature (Tyres.Vertical.esduDeflection and esduForce: five
Real inputs, one Real output). rumoca's call sites do not name their callee, so the generator finds
it by its signature; of functions with the same one it takes the function the equation's source
calls by name. The build of Tests.GearWalk.RollingRadius failed ("cannot tell which one is
called"), so `landinggear conform` reported an error for it. When one equation calls two of them
the build still fails, naming them: it never guesses."""

from __future__ import annotations

import math

import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy import simulate_fmu  # noqa: E402

from landinggear.fmu import BuildError  # noqa: E402

TWO_IN_ONE = """model TwoInOne
  function f
    input Real x;
    output Real y;
  algorithm
    y := 2*x;
  end f;
  function g
    input Real x;
    output Real y;
  algorithm
    y := x + 10;
  end g;
  Real a;
  Real b;
  Real c;
equation
  a = f(time);
  b = g(time);
  c = f(time) + g(2*time);
end TwoInOne;
"""


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_rolling_radius_hand_result(fmu_of, fmi_type):
    """The model's documentation: delta = 48543/(2.4*1.08e6*sqrt(0.31*0.86)) + 0.03*0.31 = 0.045571 m;
    5000 N: fhat = 0.028924 < 0.072, delta = 0.31*sqrt(0.028924/20) = 0.011789 m; esduForce inverts it."""
    r = simulate_fmu(str(fmu_of("LandingGear.Tests.GearWalk.RollingRadius")), fmi_type=fmi_type,
                     output=["delta", "deltaSmall", "FBack", "FSmallBack"])
    F = 0.9 * 5500 * 9.80665
    assert r["delta"][-1] == pytest.approx(F / (2.4 * 1.08e6 * math.sqrt(0.31 * 0.86)) + 0.03 * 0.31, rel=1e-4)
    assert r["deltaSmall"][-1] == pytest.approx(0.011789, rel=1e-4)
    assert r["FBack"][-1] == pytest.approx(F, rel=1e-9)
    assert r["FSmallBack"][-1] == pytest.approx(5000, rel=1e-9)


def test_two_functions_of_one_signature_in_one_equation_fail_the_build(fmu_of):
    with pytest.raises(BuildError, match="signature is shared by"):
        fmu_of("TwoInOne", source=TWO_IN_ONE)
