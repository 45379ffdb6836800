/* Test problems shared by test_solver.c and bench_solver.c (header-only). */
#ifndef LG_SOLVER_PROBLEMS_H
#define LG_SOLVER_PROBLEMS_H

#include <math.h>

#define G_ACC 9.81

/* x' = -x */
static int decay_rhs(void *u, double t, const double *x, double *dx) {
    (void)u; (void)t;
    dx[0] = -x[0];
    return 0;
}

/* x'' = -x */
static int osc_rhs(void *u, double t, const double *x, double *dx) {
    (void)u; (void)t;
    dx[0] = x[1];
    dx[1] = -x[0];
    return 0;
}

/* Robertson chemical kinetics */
static int rober_rhs(void *u, double t, const double *y, double *dy) {
    (void)u; (void)t;
    dy[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    dy[2] = 3e7 * y[1] * y[1];
    dy[1] = -dy[0] - dy[2];
    return 0;
}
static const double ROBER_REF[3] = {0.7158270687193772, 9.185534764557769e-6, 0.2841637457458430};

/* Stiff linear hydraulic-like system: pressure p in a volume (beta/V = 1e12)
 * fed by a flow source Qs, with leakage G p, driving a piston (area A) on a
 * damped mass m, c:  p' = K (Qs - G p - A v),  v' = (A p - c v) / m.
 * Eigenvalues ~ -1e6 and ~ -1.1 1/s. */
typedef struct { double K, Qs, G, A, m, c; } hyd_par;
static const hyd_par HYD = {1e12, 1.1, 1e-6, 1e-2, 1000.0, 1000.0};
static int hyd_rhs(void *u, double t, const double *x, double *dx) {
    const hyd_par *p = (const hyd_par *)u;
    (void)t;
    dx[0] = p->K * (p->Qs - p->G * x[0] - p->A * x[1]);
    dx[1] = (p->A * x[0] - p->c * x[1]) / p->m;
    return 0;
}
/* closed form from x(0) = 0: x(t) = xe + expm(M t) (x0 - xe) */
static void hyd_exact(const hyd_par *p, double t, double *x, double *lam_out) {
    double a = -p->K * p->G, b = -p->K * p->A, c = p->A / p->m, d = -p->c / p->m;
    double tr = a + d, det = a * d - b * c;
    double disc = sqrt(tr * tr / 4.0 - det);
    double l1 = tr / 2.0 - disc, l2 = det / l1;
    /* equilibrium: M xe = -bvec, bvec = (K Qs, 0) */
    double pe = p->Qs / (p->G + p->A * p->A / p->c), ve = p->A * pe / p->c;
    double e1 = exp(l1 * t), e2 = exp(l2 * t);
    double d0 = -pe, d1 = -ve; /* x0 - xe */
    /* expm = (e1 (M - l2 I) - e2 (M - l1 I)) / (l1 - l2) */
    double m00 = (e1 * (a - l2) - e2 * (a - l1)) / (l1 - l2);
    double m01 = (e1 * b - e2 * b) / (l1 - l2);
    double m10 = (e1 * c - e2 * c) / (l1 - l2);
    double m11 = (e1 * (d - l2) - e2 * (d - l1)) / (l1 - l2);
    x[0] = pe + m00 * d0 + m01 * d1;
    x[1] = ve + m10 * d0 + m11 * d1;
    if (lam_out) { lam_out[0] = l1; lam_out[1] = l2; }
}

/* van der Pol, mu = 1000: y1' = y2, y2' = mu (1 - y1^2) y2 - y1 */
static int vdp_rhs(void *u, double t, const double *y, double *dy) {
    double mu = *(const double *)u;
    (void)t;
    dy[0] = y[1];
    dy[1] = mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
    return 0;
}
/* y(3000) from y(0) = (2, 0), mu = 1000 (scipy Radau/LSODA, tol 1e-12) */
static const double VDP_REF[2] = {-1.5106069367599941, 0.0011783800006990792};

/* falling ball: x = (h, v) */
static int ball_rhs(void *u, double t, const double *x, double *dx) {
    (void)u; (void)t;
    dx[0] = x[1];
    dx[1] = -G_ACC;
    return 0;
}
static int ball_ind(void *u, double t, const double *x, double *z) {
    (void)u; (void)t;
    z[0] = x[0];
    return 0;
}

/* Toy drop test (stiff and hybrid, like the landing-gear models): airframe
 * mass M at z (velocity w) on an oleo strut of length d = z - y over the
 * wheel mass m at y (velocity u), tyre spring/damper in contact (y < 0).
 * States x = (z, w, y, u, p): p is the oil pressure in the chamber of volume
 * V = V0 + A (d - d0) (bulk modulus beta); oil flows through an orifice
 * (regularised square-root law) to the gas spring at p_g(d) (polytropic).
 * Modes: contact (1) or airborne (0), switched by the indicator z0 = y;
 * metering pin (orifice area halved) while the stroke exceeds 0.15 m,
 * indicator z1 = d - (d0 - 0.15).
 * Same equations in tests/solver/make_refs.py (scipy reference). */
typedef struct { int contact, pin; } drop_mode;
#define DROP_M 2000.0
#define DROP_m 100.0
#define DROP_A 0.01
#define DROP_BETA 1.5e9
#define DROP_V0 3e-3
#define DROP_VG0 3e-3
#define DROP_D0 0.5
#define DROP_KO 1e-5
#define DROP_PREG 1e3
#define DROP_KT 5e5
#define DROP_CT 500.0
static double drop_pg(double d) {
    double p0 = DROP_M * G_ACC / DROP_A;
    return p0 * pow(DROP_VG0 / (DROP_VG0 + DROP_A * (d - DROP_D0)), 1.3);
}
static int drop_rhs(void *u, double t, const double *x, double *dx) {
    const drop_mode *md = (const drop_mode *)u;
    double d = x[0] - x[2], dd = x[1] - x[3];
    double V = DROP_V0 + DROP_A * (d - DROP_D0);
    double dp = x[4] - drop_pg(d);
    double Q = (md->pin ? 0.5 : 1.0) * DROP_KO * dp / sqrt(fabs(dp) + DROP_PREG);
    double Ft = md->contact ? -DROP_KT * x[2] - DROP_CT * x[3] : 0.0;
    (void)t;
    if (V <= 0.0) return 1;
    dx[0] = x[1];
    dx[1] = x[4] * DROP_A / DROP_M - G_ACC;
    dx[2] = x[3];
    dx[3] = (-x[4] * DROP_A + Ft) / DROP_m - G_ACC;
    dx[4] = DROP_BETA / V * (-DROP_A * dd - Q);
    return 0;
}
static int drop_ind(void *u, double t, const double *x, double *z) {
    (void)u; (void)t;
    z[0] = x[2];
    z[1] = x[0] - x[2] - (DROP_D0 - 0.15);
    return 0;
}
/* apply the event of indicator i with direction dir */
static void drop_event(drop_mode *md, int i, int dir) {
    if (i == 0) md->contact = dir < 0;
    else md->pin = dir < 0;
}
/* initial state: wheel 5 mm above the ground, both masses sinking at 3 m/s,
 * strut at d0 + 5 mm with the static pressure */
static void drop_init(double *x) {
    x[0] = DROP_D0 + 0.005; x[1] = -3.0; x[2] = 0.005; x[3] = -3.0; x[4] = drop_pg(DROP_D0);
}

/* scipy Radau, rtol 1e-12, events as terminal events (tests/solver/make_refs.py) */
static const double DROP_EV_T[3] = {0.0015814678940285357, 0.119893646853702, 0.2676076964280311};
static const int DROP_EV_I[3] = {0, 1, 1};
static const int DROP_EV_DIR[3] = {-1, -1, 1};
static const double DROP_REF_T[3] = {0.1, 0.5, 1.0};
static const double DROP_REF_X[3][5] = {
    {0.24492167119419778, -1.6897027618934743, -0.13497127088018954, -0.036705946551551676, 6545838.750303372},
    {0.6001374911955213, 0.5795248875611174, -0.016210650504018532, -0.173194866614178, 710374.107292013},
    {0.44353344005914924, -0.589388011489932, -0.048202645297088835, -0.06115223786395476, 2313957.352549831}};
/* error scale per state: 1 cm, 1 cm/s, 1 cm, 1 cm/s, 1 kPa */
static const double DROP_SCALE[5] = {0.01, 0.01, 0.01, 0.01, 1e3};

#endif
