"""The damping of Hydraulic.Components.Line's modes is the Hagen-Poiseuille resistance of the lumped
line: the eigenvalues of Tests.Hydraulic.ServoActuator at rest (valve open A->T, piston on its stop)
from the FMU's Jacobian against the same network assembled by hand from R, I, C of the line, the
valve land's laminar conductance and the actuator chamber."""

from __future__ import annotations

import math

import numpy as np
import pytest

from landinggear.linearize import linearize

SERVO = "LandingGear.Tests.Hydraulic.ServoActuator"
RHO, NU, BETA = 850.0, 1.4e-5, 1.5e9


def line_rlc(length=1.0, d=0.004):
    """R = 128*rho*nu*L/(pi*D^4), I = rho*L/A, C = A*L/beta (Line's documentation)."""
    a = math.pi * d**2 / 4
    return 128 * RHO * NU * length / (math.pi * d**4), RHO * length / a, a * length / BETA


def valve_conductance(a_max=2e-6, a_leak=1e-10, cd=0.7, lambda_crit=1000.0):
    """d q/d dp of orificeFlow at dp = 0: Cd*A*sqrt(2/rho)/sqrt(dp_tr), dp_tr = rho/2*(lambda_crit*nu/Dh)^2."""
    a = a_max + a_leak
    dh = math.sqrt(4 * a / math.pi)
    dp_tr = RHO / 2 * (lambda_crit * NU / dh) ** 2
    return cd * a * math.sqrt(2 / RHO) / math.sqrt(dp_tr)


def network_eigenvalues():
    """States p (line), q_a, q_b, p_c (chamber), x, v (piston on its stop, c_stop = 1e8, d_stop = 1e4)."""
    r, i_, c = line_rlc()
    g = valve_conductance()
    a_p, c_a, m = 1e-3, 1e-5 / BETA, 0.1
    k, d = 1e4 + 1e8, 200.0 + 1e4
    a = np.zeros((6, 6))
    a[0, 1], a[0, 2] = 1 / c, -1 / c
    a[1, 0], a[1, 1] = -2 / i_, -2 / i_ * (r / 2 + 1 / g)  # valve land in series with port_a's half
    a[2, 0], a[2, 2], a[2, 3] = 2 / i_, -r / i_, -2 / i_
    a[3, 2], a[3, 5] = 1 / c_a, -a_p / c_a
    a[4, 5] = 1.0
    a[5, 3], a[5, 4], a[5, 5] = a_p / m, -k / m, -d / m
    return np.linalg.eigvals(a)


def test_line_mode_damping_is_the_laminar_line_resistance(fmu_of):
    res = linearize(SERVO, fmu=str(fmu_of(SERVO)), at=0.39)
    fmu_osc = [e for e in res.eigenvalues if e.imag > 1.0]
    hand_osc = [e for e in network_eigenvalues() if e.imag > 1.0]
    assert len(hand_osc) == 2
    for lam in hand_osc:
        near = min(fmu_osc, key=lambda e: abs(e - lam))
        assert abs(near - lam) <= 2e-3 * abs(lam), (lam, near)
    zetas = sorted(-e.real / abs(e) for e in hand_osc)
    assert zetas == pytest.approx([0.0220, 0.0670], abs=5e-4)  # 452 Hz and 140 Hz
    r, i_, c = line_rlc()
    # the line alone, closed at port_b: zeta = R/4*sqrt(2*C/I) = 0.0075 at 299 Hz (Line's documentation)
    assert r / 4 * math.sqrt(2 * c / i_) == pytest.approx(0.00745, abs=5e-5)
