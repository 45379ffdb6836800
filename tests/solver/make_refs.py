"""Reference solutions for tests/solver/test_solver.c, computed with scipy (independent of lg_solver).

Run: .venv/bin/python tests/solver/make_refs.py   (prints the C constants pasted into problems.h)
"""

import numpy as np
from scipy.integrate import solve_ivp

G = 9.81


def vdp():
    mu = 1000.0
    f = lambda t, y: [y[1], mu * (1 - y[0] ** 2) * y[1] - y[0]]
    jac = lambda t, y: [[0, 1], [-2 * mu * y[0] * y[1] - 1, mu * (1 - y[0] ** 2)]]
    r = solve_ivp(f, (0, 3000), [2, 0], method="Radau", jac=jac, rtol=1e-12, atol=1e-12)
    print("VDP_REF", repr(list(r.y[:, -1])))


# toy drop test: same equations as drop_rhs in problems.h
M, m, A, BETA, V0, VG0, D0, KO, PREG, KT, CT = 2000.0, 100.0, 0.01, 1.5e9, 3e-3, 3e-3, 0.5, 1e-5, 1e3, 5e5, 500.0


def pg(d):
    return M * G / A * (VG0 / (VG0 + A * (d - D0))) ** 1.3


def drop_rhs(t, x, contact, pin):
    z, w, y, u, p = x
    d, dd = z - y, w - u
    V = V0 + A * (d - D0)
    dp = p - pg(d)
    Q = (0.5 if pin else 1.0) * KO * dp / np.sqrt(abs(dp) + PREG)
    Ft = -KT * y - CT * u if contact else 0.0
    return [w, p * A / M - G, u, (-p * A + Ft) / m - G, BETA / V * (-A * dd - Q)]


def drop():
    x = np.array([D0 + 0.005, -3.0, 0.005, -3.0, pg(D0)])
    contact, pin = 0, 0
    t0, events, out = 0.0, [], {}
    grid = [round(0.1 * k, 10) for k in range(1, 11)]
    while True:
        ev0 = lambda t, x, c, p: x[2]
        ev1 = lambda t, x, c, p: x[0] - x[2] - (D0 - 0.15)
        ev0.terminal = ev1.terminal = True
        ev0.direction = 1 if contact else -1   # the crossing that changes the mode
        ev1.direction = 1 if pin else -1
        r = solve_ivp(drop_rhs, (t0, 1.0), x, method="Radau", args=(contact, pin), rtol=1e-12,
                      atol=[1e-14, 1e-14, 1e-14, 1e-14, 1e-6], events=[ev0, ev1], dense_output=True)
        assert r.success, r.message
        t1 = r.t[-1]
        for g in grid:
            if t0 < g <= t1:
                out[g] = r.sol(g)
        if r.status != 1:
            break
        i = 0 if len(r.t_events[0]) else 1
        te = r.t_events[i][0]
        events.append((te, i, ev0.direction if i == 0 else ev1.direction))
        if i == 0:
            contact = 1 - contact
        else:
            pin = 1 - pin
        t0, x = te, r.y_events[i][0]
    print("DROP_EVENTS", [(repr(e[0]), e[1], e[2]) for e in events])
    for k in (0.1, 0.5, 1.0):
        print("DROP_X(%g)" % k, repr([float(v) for v in out[round(k, 10)]]))


if __name__ == "__main__":
    vdp()
    drop()
