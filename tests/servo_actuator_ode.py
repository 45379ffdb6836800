"""Tests.Hydraulic.ServoActuator written out by hand and integrated by scipy (a test utility).

An integration of the model's equations that shares nothing with the FMU or rumoca: the equations
are read off the Modelica classes (Hydraulic.Components.ServoValve3Way, Line, SingleActingActuator,
Hydraulic.orificeFlow, the sources, OilProperties' defaults) and integrated by scipy's Radau with
the three relations of the actuator as located events:

- states: spool position and velocity, the line's two inertance flows and its pressure, piston
  travel, velocity and chamber pressure;
- the valve's service-port pressure solves the flow balance of its two lands
  (line.q_a = q_PA - q_AT, strictly decreasing in the pressure: a bracketed root);
- the end stop ``x < 0``, the stroke end ``x > stroke`` and the contact ``delta > 0`` switch the
  right-hand side at their zero crossings (each crossing ends an integration, the relation
  flips, the integration restarts); the ``max(0, ...)`` inside the stop and contact forces are
  kinks without an event, as in the model;
- the command steps from +1 to -1 at t = 0.2 s (a restart there).

The absolute tolerances are rtol times each state's own scale (flows 1e-4 m3/s, travel 1e-3 m, ...).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

PI = 3.14159265358979
RHO, BETA, NU = 850.0, 1.5e9, 1.4e-5                      # OilProperties defaults
P_SUPPLY, P_TANK, P_AMB = 101325.0 + 3e6, 101325.0, 101325.0
A_MAX, A_LEAK, W_N, ZETA, CD, LAMBDA_CRIT = 2e-6, 1e-10, 2 * PI * 80, 0.7, 0.7, 1000.0
LINE_L, LINE_D = 1.0, 0.004
LINE_A = PI * LINE_D**2 / 4
LINE_V, LINE_R, LINE_I = LINE_A * LINE_L, 128 * RHO * NU * LINE_L / (PI * LINE_D**4), RHO * LINE_L / LINE_A
A_P, V_DEAD, STROKE, F_PRELOAD, K_SPRING, M_PISTON, D_PISTON, GAP = 1e-3, 1e-5, 0.02, 500.0, 1e4, 0.1, 200.0, 0.005
C_CONTACT, D_CONTACT, C_STOP, D_STOP = 1e7, 1e4, 1e8, 1e4
T_RELEASE = 0.2
SCALES = np.array([1.0, W_N, 1e-4, 1e-4, 1e6, 1e-3, 1e-2, 1e6])
X, V = 5, 6  # indices of the piston travel and velocity


def orifice_flow(dp: float, area: float) -> float:
    """Hydraulic.orificeFlow with dpTransition = 0 (the transition from lambda_crit)."""
    dh = math.sqrt(4 * max(area, 1e-14) / PI)
    dp_tr = RHO / 2 * (LAMBDA_CRIT * NU / dh) ** 2
    return CD * max(area, 0.0) * math.sqrt(2 / RHO) * dp / (dp * dp + dp_tr * dp_tr) ** 0.25


def service_port_pressure(spool: float, q_line: float) -> float:
    """The pressure at port A where the lands pass the line's inlet flow: q_PA - q_AT = q_line."""
    a_pa = A_MAX * min(1.0, max(0.0, spool)) + A_LEAK
    a_at = A_MAX * min(1.0, max(0.0, -spool)) + A_LEAK

    def surplus(p):
        return orifice_flow(P_SUPPLY - p, a_pa) - orifice_flow(p - P_TANK, a_at) - q_line

    lo, hi = P_TANK - 1e6, P_SUPPLY + 1e6
    while surplus(lo) < 0:
        lo -= 10 * (hi - lo)
    while surplus(hi) > 0:
        hi += 10 * (hi - lo)
    return brentq(surplus, lo, hi, xtol=1e-9, rtol=1e-15, maxiter=200)


def piston_forces(x: float, v: float, below: bool, above: bool, contact: bool) -> tuple[float, float]:
    """End-stop force and contact force of SingleActingActuator (the wall at flange.s = 0)."""
    if below:
        f_stop = max(0.0, -C_STOP * x - D_STOP * v)
    elif above:
        f_stop = min(0.0, -C_STOP * (x - STROKE) - D_STOP * v)
    else:
        f_stop = 0.0
    f_contact = max(0.0, C_CONTACT * (x - GAP) + D_CONTACT * v) if contact else 0.0
    return f_stop, f_contact


def derivatives(t, y, command, modes):
    spool, spool_rate, q_a, q_b, p_line, x, v, p = y
    p_port = service_port_pressure(spool, q_a)
    u = min(1.0, max(-1.0, command))
    f_stop, f_contact = piston_forces(x, v, *modes)
    return [spool_rate,
            W_N * W_N * (u - spool) - 2 * ZETA * W_N * spool_rate,
            (p_port - p_line - LINE_R / 2 * q_a) / (LINE_I / 2),
            (p_line - p - LINE_R / 2 * q_b) / (LINE_I / 2),
            (q_a - q_b) * BETA / LINE_V,
            v,
            ((p - P_AMB) * A_P - (F_PRELOAD + K_SPRING * x) + f_stop - f_contact - D_PISTON * v) / M_PISTON,
            (q_b - A_P * v) * BETA / (V_DEAD + A_P * x)]


def _crossings(modes):
    """Event functions of x < 0, x > stroke, delta > 0, each looking for the crossing that flips it."""
    def stop(t, y, *args):
        return y[X]

    def stroke_end(t, y, *args):
        return y[X] - STROKE

    def contact(t, y, *args):
        return y[X] - GAP

    for fn, on, rising_turns_on in ((stop, modes[0], False), (stroke_end, modes[1], True), (contact, modes[2], True)):
        fn.terminal = True
        fn.direction = (-1 if on else 1) if rising_turns_on else (1 if on else -1)
    return [stop, stroke_end, contact]


def simulate(rtol: float = 1e-7, stop_time: float = 0.4, interval: float = 1e-3):
    """(grid, states on the grid (len(grid) x 8), events [(t, relation 0..2, new value)])."""
    # at rest, ambient pressures, spool at the command +1; the spring pushes the piston into its
    # stop at once (x < 0 from t = 0+)
    y = np.array([1.0, 0.0, 0.0, 0.0, P_AMB, 0.0, 0.0, P_AMB])
    modes = [True, False, False]
    grid = np.arange(0.0, stop_time + interval / 2, interval)
    out = np.full((len(grid), len(y)), np.nan)
    events, t = [], 0.0
    while t < stop_time - 1e-15:
        before = t < T_RELEASE - 1e-15
        t_end = T_RELEASE if before else stop_time
        sol = solve_ivp(derivatives, (t, t_end), y, method="Radau", rtol=rtol, atol=rtol * SCALES,
                        dense_output=True, events=_crossings(modes), args=(1.0 if before else -1.0, tuple(modes)),
                        first_step=1e-9)
        if sol.status < 0:
            raise RuntimeError(f"Radau failed at t={sol.t[-1]}: {sol.message}")
        t_new = sol.t[-1]
        on_grid = (grid >= t - 1e-15) & (grid <= t_new + 1e-15)
        out[on_grid] = sol.sol(grid[on_grid]).T
        y = sol.y[:, -1].copy()
        if sol.status == 1:
            for k, hits in enumerate(sol.t_events):
                if len(hits) and hits[0] == t_new:
                    modes[k] = not modes[k]
                    events.append((float(t_new), k, modes[k]))
        t = t_new
    return grid, out, events
