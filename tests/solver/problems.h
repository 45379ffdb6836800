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

#endif
