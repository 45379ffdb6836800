/* Tests of the embedded CS solver (lg_solver).  Usage: test_solver CASE|all
 * Each case prints one line "<case> PASS|FAIL <measured numbers>" and the
 * program exits nonzero when any case fails. */
#include "lg_solver.h"
#include "problems.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* integration method of every solver of the run: test_solver CASE [rodas4|ros34pw2|cvode] */
static int test_method = LG_SOLVER_ROS34PW2;
static lg_solver *new_solver(int nx, int nz, lg_rhs_fn f, lg_ind_fn g, void *user, double rtol,
                             double atol) {
    lg_solver *s = lg_solver_new(nx, nz, f, g, user, rtol, atol);
    if (s) lg_solver_set_method(s, test_method);
    return s;
}
#define lg_solver_new new_solver
/* step-count limits are efficiency guards: the order-3 W-method takes about
 * 3-6 times the steps of RODAS4 on these small, cheap problems (4 instead of
 * 6 rhs evaluations per step and a Jacobian only every LG_SOLVER_JAC_AGE
 * steps or after a rejection; W_TOL makes it as accurate as RODAS4) */
#define RODAS (test_method == LG_SOLVER_RODAS4)
/* CVODE (BDF, variable order 1..5) controls the local error at the tolerance as
 * given, the Rosenbrock methods are tuned to be more accurate (ROS34PW2 asks for
 * W_TOL = 1/4 of it): its global errors at the same rtol are 3-10 times larger
 * (oscillator, falling ball, vdp) and it restarts at order 1 after a reset; the
 * accuracy bounds below that say CV are the measured values with a margin. */
#define CV (test_method == LG_SOLVER_CVODE)

static int report(const char *name, int ok, const char *fmt, ...);
#include <stdarg.h>
static int report(const char *name, int ok, const char *fmt, ...) {
    va_list ap;
    printf("%s %s ", name, ok ? "PASS" : "FAIL");
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
    fflush(stdout);
    return ok;
}

static double relerr(double a, double b) { return fabs(a - b) / fabs(b); }

/* ---------------------------------------------------------------------- */
static int t_decay(void) {
    double x = 1.0, t, worst = 0.0;
    int k, ok = 1;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(1, 0, decay_rhs, NULL, NULL, 1e-7, 1e-12);
    lg_solver_reset(s, 0.0, &x);
    for (k = 1; k <= 10; k++) {
        int rc = lg_solver_advance(s, (double)k, &t, &x, NULL);
        double e = relerr(x, exp(-t));
        if (rc != LG_SOLVER_OK || t != (double)k) ok = 0;
        if (e > worst) worst = e;
    }
    lg_solver_get_stats(s, &st);
    ok = ok && worst < 1e-5;
    lg_solver_free(s);
    return report("decay", ok, "max_rel_err=%.3e steps=%ld rhs=%ld", worst, st.n_steps, st.n_rhs);
}

static int t_oscillator(void) {
    double x[2] = {1.0, 0.0}, t, e0 = 0.5, drift, perr;
    const double T = 20.0 * acos(-1.0); /* 10 periods */
    int rc, ok;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(2, 0, osc_rhs, NULL, NULL, 1e-8, 1e-10);
    lg_solver_reset(s, 0.0, x);
    rc = lg_solver_advance(s, T, &t, x, NULL);
    drift = fabs(0.5 * (x[0] * x[0] + x[1] * x[1]) - e0) / e0;
    perr = fabs(x[0] - 1.0) + fabs(x[1]);
    lg_solver_get_stats(s, &st);
    ok = rc == LG_SOLVER_OK && t == T && drift < (CV ? 1e-5 : 1e-6) && perr < 1e-5;
    lg_solver_free(s);
    return report("oscillator", ok, "energy_rel_drift=%.3e state_err=%.3e steps=%ld", drift, perr,
                  st.n_steps);
}

static int t_robertson(void) {
    double y[3] = {1.0, 0.0, 0.0}, t, e[3];
    int rc, ok, i;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(3, 0, rober_rhs, NULL, NULL, 1e-6, 1e-12);
    lg_solver_reset(s, 0.0, y);
    rc = lg_solver_advance(s, 40.0, &t, y, NULL);
    lg_solver_get_stats(s, &st);
    for (i = 0; i < 3; i++) e[i] = relerr(y[i], ROBER_REF[i]);
    ok = rc == LG_SOLVER_OK && e[0] < 1e-4 && e[1] < 1e-4 && e[2] < 1e-4 && st.n_steps < (RODAS ? 300 : 800);
    lg_solver_free(s);
    return report("robertson", ok, "y=(%.7f, %.6e, %.7f) rel_err=(%.1e, %.1e, %.1e) steps=%ld rejected=%ld rhs=%ld",
                  y[0], y[1], y[2], e[0], e[1], e[2], st.n_steps, st.n_rejected, st.n_rhs);
}

static int t_hydraulic(void) {
    double x[2] = {0.0, 0.0}, t, ex[2], lam[2], ep, ev, worst = 0.0;
    long explicit_steps;
    int k, ok = 1;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(2, 0, hyd_rhs, NULL, (void *)&HYD, 1e-6, 1e-6);
    lg_solver_reset(s, 0.0, x);
    for (k = 1; k <= 5; k++) {
        int rc = lg_solver_advance(s, (double)k, &t, x, NULL);
        hyd_exact(&HYD, t, ex, lam);
        ep = relerr(x[0], ex[0]);
        ev = relerr(x[1], ex[1]);
        if (rc != LG_SOLVER_OK) ok = 0;
        if (ep > worst) worst = ep;
        if (ev > worst) worst = ev;
    }
    lg_solver_get_stats(s, &st);
    /* explicit Euler / RK stability bound: h < ~2/|lambda_max| */
    explicit_steps = (long)(5.0 / (2.0 / fabs(lam[0])));
    ok = ok && worst < 1e-4 && st.n_steps < 2000 && explicit_steps > 1000000L;
    lg_solver_free(s);
    return report("hydraulic", ok, "lambda=(%.4g, %.4g) p(5)=%.6g max_rel_err=%.2e steps=%ld "
                  "rhs=%ld explicit_steps>=%ld", lam[0], lam[1], x[0], worst, st.n_steps, st.n_rhs,
                  explicit_steps);
}

static int t_vdp(void) {
    double mu = 1000.0, y[2] = {2.0, 0.0}, t, e0, e1;
    int rc, ok;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(2, 0, vdp_rhs, NULL, &mu, 1e-6, 1e-8);
    lg_solver_reset(s, 0.0, y);
    rc = lg_solver_advance(s, 3000.0, &t, y, NULL);
    lg_solver_get_stats(s, &st);
    e0 = fabs(y[0] - VDP_REF[0]);
    e1 = fabs(y[1] - VDP_REF[1]);
    ok = rc == LG_SOLVER_OK && e0 < 1e-3 && e1 < 1e-5 && st.n_steps < (RODAS ? 5000 : 12000);
    lg_solver_free(s);
    return report("vdp1000", ok, "y(3000)=(%.8f, %.6e) abs_err=(%.1e, %.1e) steps=%ld rejected=%ld rhs=%ld",
                  y[0], y[1], e0, e1, st.n_steps, st.n_rejected, st.n_rhs);
}

static int t_falling_ball(void) {
    double x[2] = {1.0, 0.0}, t, err;
    int dir = 0, rc, ok;
    lg_solver *s = lg_solver_new(2, 1, ball_rhs, ball_ind, NULL, 1e-6, 1e-8);
    lg_solver_reset(s, 0.0, x);
    rc = lg_solver_advance(s, 10.0, &t, x, &dir);
    err = fabs(t - sqrt(2.0 / G_ACC));
    ok = rc == LG_SOLVER_ROOT && err < (CV ? 1e-6 : 1e-9) && dir == -1 && x[0] <= 0.0 && fabs(x[0]) < 1e-8;
    lg_solver_free(s);
    return report("falling_ball", ok, "t_root=%.15f err=%.2e dir=%d h=%.2e", t, err, dir, x[0]);
}

/* several indicators: earliest returned, simultaneous ones together */
static int multi_ind(void *u, double t, const double *x, double *z) {
    (void)u;
    z[0] = x[0];          /* ground: sqrt(2/g) */
    z[1] = x[0] - 0.5;    /* half height: sqrt(1/g) */
    z[2] = t - 10.0;      /* time, much later */
    z[3] = 2.0 * x[0];    /* same root as z[0] */
    z[4] = -x[1] - 2.0;   /* speed reaches 2 m/s: 2/g -- earliest */
    return 0;
}
static int t_multi(void) {
    double x[2] = {1.0, 0.0}, t[3], tt = CV ? 1e-8 : 1e-9;
    int d[3][5], rc[3], ok, i;
    lg_solver *s = lg_solver_new(2, 5, ball_rhs, multi_ind, NULL, 1e-8, 1e-10);
    lg_solver_reset(s, 0.0, x);
    for (i = 0; i < 3; i++) rc[i] = lg_solver_advance(s, 5.0, &t[i], x, d[i]);
    /* order: speed 2 m/s at 2/g, half height at sqrt(1/g), ground (z0, z3 together) at sqrt(2/g) */
    ok = rc[0] == LG_SOLVER_ROOT && fabs(t[0] - 2.0 / G_ACC) < tt && d[0][4] == 1 &&
         d[0][0] == 0 && d[0][1] == 0 && d[0][2] == 0 && d[0][3] == 0;
    ok = ok && rc[1] == LG_SOLVER_ROOT && fabs(t[1] - sqrt(1.0 / G_ACC)) < tt &&
         d[1][1] == -1 && d[1][0] == 0 && d[1][2] == 0 && d[1][3] == 0 && d[1][4] == 0;
    ok = ok && rc[2] == LG_SOLVER_ROOT && fabs(t[2] - sqrt(2.0 / G_ACC)) < tt &&
         d[2][0] == -1 && d[2][3] == -1 && d[2][1] == 0 && d[2][2] == 0 && d[2][4] == 0;
    lg_solver_free(s);
    return report("multi_indicator", ok, "roots t=(%.12f %.12f %.12f) dirs=(%d%d%d%d%d | %d%d%d%d%d | %d%d%d%d%d)",
                  t[0], t[1], t[2], d[0][0], d[0][1], d[0][2], d[0][3], d[0][4], d[1][0], d[1][1],
                  d[1][2], d[1][3], d[1][4], d[2][0], d[2][1], d[2][2], d[2][3], d[2][4]);
}

/* many small communication steps vs one call */
static int t_comm_steps(void) {
    double mu = 5.0, ya[2] = {2.0, 0.0}, yb[2] = {2.0, 0.0}, t = 0.0, diff, diff2;
    int k, ok = 1, rc;
    lg_solver_stats sa, sb, sc;
    lg_solver *a = lg_solver_new(2, 0, vdp_rhs, NULL, &mu, 1e-8, 1e-10);
    lg_solver *b = lg_solver_new(2, 0, vdp_rhs, NULL, &mu, 1e-8, 1e-10);
    lg_solver_reset(a, 0.0, ya);
    lg_solver_reset(b, 0.0, yb);
    rc = lg_solver_advance(a, 10.0, &t, ya, NULL);
    if (rc != LG_SOLVER_OK || t != 10.0) ok = 0;
    for (k = 1; k <= 1000; k++) {
        double tk = k * 0.01;
        rc = lg_solver_advance(b, tk, &t, yb, NULL);
        if (rc != LG_SOLVER_OK || t != tk) ok = 0;
    }
    lg_solver_get_stats(a, &sa);
    lg_solver_get_stats(b, &sb);
    diff = fabs(ya[0] - yb[0]) + fabs(ya[1] - yb[1]);
    ok = ok && diff < 1e-5;
    /* as the FMU does: reset at every communication point (same state) */
    yb[0] = 2.0; yb[1] = 0.0;
    lg_solver_clear_stats(b);
    t = 0.0;
    lg_solver_reset(b, 0.0, yb);
    for (k = 1; k <= 1000; k++) {
        double tk = k * 0.01;
        lg_solver_reset(b, t, yb);
        rc = lg_solver_advance(b, tk, &t, yb, NULL);
        if (rc != LG_SOLVER_OK || t != tk) ok = 0;
    }
    lg_solver_get_stats(b, &sc);
    diff2 = fabs(ya[0] - yb[0]) + fabs(ya[1] - yb[1]);
    /* (CVODE restarts at order 1 at every reset: many more steps; the FMU therefore does not
     * reset it at communication points and changes to a Rosenbrock method for inputs) */
    ok = ok && (CV ? diff2 < 1e-4 && sc.n_steps < 10 * sb.n_steps : diff2 < 1e-5 && sc.n_steps < 2 * sb.n_steps);
    lg_solver_free(a);
    lg_solver_free(b);
    return report("comm_steps", ok, "|one call - 1000 calls|=%.2e, with resets %.2e; steps one=%ld "
                  "many=%ld many+resets=%ld", diff, diff2, sa.n_steps, sb.n_steps, sc.n_steps);
}

/* bouncing ball with restitution 0.8, reset after each impact */
static int t_bouncing(void) {
    const double e = 0.8;
    double x[2] = {1.0, 0.0}, t = 0.0, tex[3], err = 0.0, timp[3] = {0, 0, 0};
    double t1 = sqrt(2.0 / G_ACC), v1 = G_ACC * t1;
    int n = 0, guard = 0, dir, ok;
    lg_solver *s = lg_solver_new(2, 1, ball_rhs, ball_ind, NULL, 1e-8, 1e-10);
    tex[0] = t1;
    tex[1] = t1 + 2.0 * e * v1 / G_ACC;
    tex[2] = tex[1] + 2.0 * e * e * v1 / G_ACC;
    lg_solver_reset(s, 0.0, x);
    while (n < 3 && guard++ < 20) {
        int rc = lg_solver_advance(s, 5.0, &t, x, &dir);
        if (rc != LG_SOLVER_ROOT) break;
        if (dir == -1) { /* impact: reinit v, keep h as it is (like reinit in Modelica) */
            timp[n++] = t;
            x[1] = -e * x[1];
            lg_solver_reset(s, t, x);
        } /* dir == +1: h leaving the ground (harmless event); continue without reset */
    }
    for (dir = 0; dir < 3; dir++) {
        double d = fabs(timp[dir] - tex[dir]);
        if (d > err) err = d;
    }
    ok = n == 3 && err < 1e-8;
    lg_solver_free(s);
    return report("bouncing_ball", ok, "impacts=(%.12f %.12f %.12f) exact=(%.12f %.12f %.12f) max_err=%.2e",
                  timp[0], timp[1], timp[2], tex[0], tex[1], tex[2], err);
}

/* error paths */
static int bad_rhs(void *u, double t, const double *x, double *dx) {
    (void)u;
    dx[0] = -x[0];
    return t > 0.5 ? 7 : 0;
}
static int nan_rhs(void *u, double t, const double *x, double *dx) {
    (void)u; (void)x;
    dx[0] = t > 0.5 ? sqrt(-1.0 - t) : 1.0;
    return 0;
}
static int t_errors(void) {
    double x = 1.0, t = -1.0;
    int rc1, rc2, rc3, rc4, ok;
    char m1[512], m2[512], m3[512];
    lg_solver *s = lg_solver_new(1, 0, bad_rhs, NULL, NULL, 1e-6, 1e-8);
    rc3 = lg_solver_advance(s, 1.0, &t, &x, NULL); /* before reset */
    strcpy(m3, lg_solver_error(s));
    lg_solver_reset(s, 0.0, &x);
    rc1 = lg_solver_advance(s, 1.0, &t, &x, NULL);
    strcpy(m1, lg_solver_error(s));
    lg_solver_free(s);
    s = lg_solver_new(1, 0, nan_rhs, NULL, NULL, 1e-6, 1e-8);
    x = 0.0;
    lg_solver_reset(s, 0.0, &x);
    rc2 = lg_solver_advance(s, 1.0, &t, &x, NULL);
    strcpy(m2, lg_solver_error(s));
    rc4 = lg_solver_advance(s, 0.25, &t, &x, NULL) == LG_SOLVER_ERROR; /* cannot go back in time */
    ok = rc1 == LG_SOLVER_ERROR && strlen(m1) > 10 && strstr(m1, "rhs") != NULL &&
         rc2 == LG_SOLVER_ERROR && strlen(m2) > 10 && rc3 == LG_SOLVER_ERROR && strlen(m3) > 10 && rc4 &&
         lg_solver_new(1, 0, NULL, NULL, NULL, 1e-6, 1e-8) == NULL &&
         lg_solver_new(1, 0, bad_rhs, NULL, NULL, -1.0, 1e-8) == NULL;
    report("errors", ok, "rhs_error=\"%s\" nan=\"%s\" no_reset=\"%s\"", m1, m2, m3);
    lg_solver_free(s);
    return ok;
}

/* rhs failing at trial states only (domain error) is recovered by smaller steps */
static int dom_rhs(void *u, double t, const double *x, double *dx) {
    (void)u; (void)t;
    if (x[0] < 0.0) return 1; /* sqrt domain */
    dx[0] = -1000.0 * sqrt(x[0]);
    return 0;
}
static int t_rhs_recover(void) {
    /* x' = -1000 sqrt(x), x(0)=1: x = (1 - 500 t)^2 until 0.002; stop before */
    double x = 1.0, t, ex;
    int rc, ok;
    lg_solver *s = lg_solver_new(1, 0, dom_rhs, NULL, NULL, 1e-8, 1e-12);
    lg_solver_reset(s, 0.0, &x);
    lg_solver_set_initial_step(s, 1.0);  /* first trial step hits the domain error */
    rc = lg_solver_advance(s, 0.0015, &t, &x, NULL);
    ex = (1.0 - 500.0 * 0.0015) * (1.0 - 500.0 * 0.0015);
    ok = rc == LG_SOLVER_OK && relerr(x, ex) < 1e-5;
    lg_solver_free(s);
    return report("rhs_recover", ok, "rc=%d x=%.10f exact=%.10f", rc, x, ex);
}

/* no continuous states: time-only indicator */
static int time_ind(void *u, double t, const double *x, double *z) {
    (void)u; (void)x;
    z[0] = sin(2.0 * acos(-1.0) * t) - 0.5; /* roots at 1/12, 5/12, ... */
    return 0;
}
static int t_nx0(void) {
    double t1, t2, t3;
    int d = 0, rc1, rc2, rc3, ok;
    lg_solver *s = lg_solver_new(0, 1, NULL, time_ind, NULL, 1e-6, 1e-8);
    lg_solver_reset(s, 0.0, NULL);
    lg_solver_set_max_step(s, 0.1);
    rc1 = lg_solver_advance(s, 1.0, &t1, NULL, &d);
    ok = rc1 == LG_SOLVER_ROOT && fabs(t1 - 1.0 / 12.0) < 1e-10 && d == 1;
    rc2 = lg_solver_advance(s, 1.0, &t2, NULL, &d);
    ok = ok && rc2 == LG_SOLVER_ROOT && fabs(t2 - 5.0 / 12.0) < 1e-10 && d == -1;
    lg_solver_reset(s, 0.5, NULL);
    rc3 = lg_solver_advance(s, 0.75, &t3, NULL, &d);
    ok = ok && rc3 == LG_SOLVER_OK && t3 == 0.75;
    lg_solver_free(s);
    /* nothing at all */
    s = lg_solver_new(0, 0, NULL, NULL, NULL, 1e-6, 1e-8);
    lg_solver_reset(s, 0.0, NULL);
    ok = ok && lg_solver_advance(s, 2.5, &t3, NULL, NULL) == LG_SOLVER_OK && t3 == 2.5;
    lg_solver_free(s);
    return report("nx0", ok, "roots=(%.14f %.14f) then ok at %.3f", t1, t2, t3);
}

/* zero indicator at a restart is not a crossing */
static int t_zero_start(void) {
    double x[2] = {0.0, 3.0}, t;
    int d = 0, rc, ok;
    lg_solver *s = lg_solver_new(2, 1, ball_rhs, ball_ind, NULL, 1e-8, 1e-10);
    lg_solver_reset(s, 0.0, x); /* h = 0 exactly, moving up */
    rc = lg_solver_advance(s, 2.0, &t, x, &d);
    /* the next root is the landing at 2 v / g */
    ok = rc == LG_SOLVER_ROOT && fabs(t - 6.0 / G_ACC) < 1e-9 && d == -1;
    lg_solver_free(s);
    return report("zero_at_start", ok, "rc=%d t=%.12f exact=%.12f dir=%d", rc, t, 6.0 / G_ACC, d);
}

/* two instances interleaved give the same results as each alone (reentrancy) */
static int t_reentrant(void) {
    double mu1 = 1000.0, mu2 = 10.0, a[2] = {2.0, 0.0}, b[2] = {2.0, 0.0};
    double ra[2] = {2.0, 0.0}, rb[2] = {2.0, 0.0}, t;
    int k, ok;
    lg_solver *s1 = lg_solver_new(2, 0, vdp_rhs, NULL, &mu1, 1e-6, 1e-8);
    lg_solver *s2 = lg_solver_new(2, 0, vdp_rhs, NULL, &mu2, 1e-6, 1e-8);
    lg_solver_reset(s1, 0.0, ra);
    lg_solver_reset(s2, 0.0, rb);
    if (CV) {
        /* CVODE's steps end on each t_stop: the reference takes the same calls, one solver
         * after the other, and the interleaved run must agree bit for bit */
        for (k = 1; k <= 100; k++) lg_solver_advance(s1, k * 1.0, &t, ra, NULL);
        for (k = 1; k <= 100; k++) lg_solver_advance(s2, k * 1.0, &t, rb, NULL);
    } else {
        lg_solver_advance(s1, 100.0, &t, ra, NULL);
        lg_solver_advance(s2, 100.0, &t, rb, NULL);
    }
    lg_solver_reset(s1, 0.0, a);
    lg_solver_reset(s2, 0.0, b);
    for (k = 1; k <= 100; k++) {
        lg_solver_advance(s1, k * 1.0, &t, a, NULL);
        lg_solver_advance(s2, k * 1.0, &t, b, NULL);
    }
    ok = CV ? a[0] == ra[0] && a[1] == ra[1] && b[0] == rb[0] && b[1] == rb[1]
            : fabs(a[0] - ra[0]) < 1e-5 && fabs(b[0] - rb[0]) < 1e-5;
    lg_solver_free(s1);
    lg_solver_free(s2);
    return report("reentrant", ok, "diff=(%.1e, %.1e)", fabs(a[0] - ra[0]), fabs(b[0] - rb[0]));
}


/* stiff hybrid: pumped hydraulic volume (beta/V = 1e12) with a relief valve
 * that opens at p = pc (event), then p -> pc + Q/Kv with lambda = -1e6 */
typedef struct { int open; long nrhs; } relief_state;
#define RV_K 1e12
#define RV_Q 1e-4
#define RV_PC 1e7
#define RV_KV 1e-6
static int relief_rhs(void *u, double t, const double *x, double *dx) {
    relief_state *r = (relief_state *)u;
    (void)t;
    r->nrhs++;
    dx[0] = RV_K * (RV_Q - (r->open ? RV_KV * (x[0] - RV_PC) : 0.0));
    return 0;
}
static int relief_ind(void *u, double t, const double *x, double *z) {
    (void)u; (void)t;
    z[0] = x[0] - RV_PC;
    return 0;
}
static int relief_jac(void *u, double t, const double *x, double *J) {
    relief_state *r = (relief_state *)u;
    (void)t; (void)x;
    J[0] = r->open ? -RV_K * RV_KV : 0.0;
    return 0;
}
static int t_relief(void) {
    relief_state r = {0, 0};
    double p = 0.0, t = 0.0, t_open = -1.0, pex, err, ex2;
    int k, rc, dir, ok = 1, use_jac;
    long steps[2] = {0, 0}, rhs[2] = {0, 0};
    double errs[2] = {0, 0};
    for (use_jac = 0; use_jac < 2; use_jac++) {
        lg_solver_stats st;
        lg_solver *s = lg_solver_new(1, 1, relief_rhs, relief_ind, &r, 1e-8, 1e-6);
        if (use_jac) lg_solver_set_jacobian(s, relief_jac);
        r.open = 0;
        r.nrhs = 0;
        p = 0.0;
        lg_solver_reset(s, 0.0, &p);
        for (k = 1; k <= 20; k++) {
            double tk = 0.01 * k;
            while ((rc = lg_solver_advance(s, tk, &t, &p, &dir)) == LG_SOLVER_ROOT) {
                if (dir == 1 && !r.open) { r.open = 1; t_open = t; }
                lg_solver_reset(s, t, &p);
            }
            if (rc != LG_SOLVER_OK) ok = 0;
        }
        pex = RV_PC + RV_Q / RV_KV * (1.0 - exp(-RV_K * RV_KV * (t - 0.1)));
        err = fabs(p - pex);
        ex2 = fabs(t_open - 0.1);
        lg_solver_get_stats(s, &st);
        steps[use_jac] = st.n_steps;
        rhs[use_jac] = r.nrhs;
        errs[use_jac] = err;
        ok = ok && r.open && ex2 < 1e-10 && err < 1.0 && st.n_steps < 300 && st.n_roots == 1;
        lg_solver_free(s);
    }
    ok = ok && rhs[1] < rhs[0];
    return report("relief_valve", ok, "t_open=%.13f p(0.2)-pc=%.6f (exact %.6f) err=(fd %.2e, jac %.2e) "
                  "steps=(fd %ld, jac %ld) rhs=(fd %ld, jac %ld)", t_open, p - RV_PC, RV_Q / RV_KV,
                  errs[0], errs[1], steps[0], steps[1], rhs[0], rhs[1]);
}

/* per-state absolute tolerance: a tiny, fast component is resolved only with its own atol */
static int two_decay_rhs(void *u, double t, const double *x, double *dx) {
    (void)u; (void)t;
    dx[0] = -x[0];
    dx[1] = -10.0 * x[1];
    return 0;
}
static int t_atol_vector(void) {
    double x[2] = {1.0, 1e-6}, t, e_coarse, e_fine, atol[2] = {1e-4, 1e-14};
    lg_solver *s = lg_solver_new(2, 0, two_decay_rhs, NULL, NULL, 1e-4, 1e-4);
    int ok;
    lg_solver_reset(s, 0.0, x);
    lg_solver_advance(s, 1.0, &t, x, NULL);
    e_coarse = relerr(x[1], 1e-6 * exp(-10.0));
    x[0] = 1.0; x[1] = 1e-6;
    lg_solver_set_atol_vector(s, atol);
    lg_solver_reset(s, 0.0, x);
    lg_solver_advance(s, 1.0, &t, x, NULL);
    e_fine = relerr(x[1], 1e-6 * exp(-10.0));
    ok = e_fine < (CV ? 5e-3 : 1e-3) && e_coarse > 10.0 * e_fine;
    lg_solver_free(s);
    return report("atol_vector", ok, "rtol 1e-4, rel_err(x2(1)): scalar atol 1e-4 -> %.2e, atol_2 1e-14 -> %.2e",
                  e_coarse, e_fine);
}

/* targets a few ulps ahead (time events computed with rounding) and t_stop == t */
static int t_tiny_span(void) {
    double x[2] = {1.0, 0.0}, t, t0 = 0.3, t1;
    int rc1, rc2, rc3, ok;
    lg_solver *s = lg_solver_new(2, 1, ball_rhs, ball_ind, NULL, 1e-8, 1e-10);
    lg_solver_reset(s, 0.0, x);
    rc1 = lg_solver_advance(s, t0, &t, x, NULL);
    t1 = nextafter(nextafter(t0, 1.0), 1.0);
    rc2 = lg_solver_advance(s, t1, &t, x, NULL);
    ok = rc1 == LG_SOLVER_OK && rc2 == LG_SOLVER_OK && t == t1;
    rc3 = lg_solver_advance(s, t1, &t, x, NULL);
    ok = ok && rc3 == LG_SOLVER_OK && t == t1 && fabs(x[0] - (1.0 - 0.5 * G_ACC * t1 * t1)) < (CV ? 1e-7 : 1e-9);
    lg_solver_free(s);
    return report("tiny_span", ok, "rc=(%d %d %d) t=%.17g h=%.12f", rc1, rc2, rc3, t, x[0]);
}

/* roots inside steps of a non-polynomial solution: the dense output is accurate */
static int decay_ind(void *u, double t, const double *x, double *z) {
    (void)u; (void)t;
    z[0] = x[0] - 0.5;
    z[1] = x[0] - 0.1;
    return 0;
}
static int t_dense_root(void) {
    double x = 1.0, t[2], e[2], tol[3] = {1e-4, 1e-6, 1e-8}, errs[3];
    int i, j, ok = 1;
    long steps[3];
    for (j = 0; j < 3; j++) {
        lg_solver_stats st;
        lg_solver *s = lg_solver_new(1, 2, decay_rhs, decay_ind, NULL, tol[j], tol[j] * 1e-4);
        x = 1.0;
        lg_solver_reset(s, 0.0, &x);
        for (i = 0; i < 2; i++)
            if (lg_solver_advance(s, 10.0, &t[i], &x, NULL) != LG_SOLVER_ROOT) ok = 0;
        e[0] = fabs(t[0] - log(2.0));
        e[1] = fabs(t[1] - log(10.0));
        errs[j] = e[0] > e[1] ? e[0] : e[1];
        lg_solver_get_stats(s, &st);
        steps[j] = st.n_steps;
        lg_solver_free(s);
        /* error of the located root time follows the tolerance */
        if (errs[j] > 20.0 * tol[j]) ok = 0;
    }
    return report("dense_root", ok, "root time err (ln2, ln10) at rtol 1e-4/1e-6/1e-8: %.1e %.1e %.1e, steps %ld %ld %ld",
                  errs[0], errs[1], errs[2], steps[0], steps[1], steps[2]);
}

/* global error is proportional to the tolerance (method order and controller consistent) */
static int t_tol_proportional(void) {
    double tol[3] = {1e-5, 1e-7, 1e-9}, err[3], mu = 1.0;
    int j, ok;
    for (j = 0; j < 3; j++) {
        double y[2] = {2.0, 0.0}, t, yr[2] = {2.0, 0.0};
        lg_solver *s = lg_solver_new(2, 0, vdp_rhs, NULL, &mu, tol[j], tol[j]);
        lg_solver *r = lg_solver_new(2, 0, vdp_rhs, NULL, &mu, 1e-12, 1e-12);
        lg_solver_reset(s, 0.0, y);
        lg_solver_advance(s, 5.0, &t, y, NULL);
        lg_solver_reset(r, 0.0, yr);
        lg_solver_advance(r, 5.0, &t, yr, NULL);
        err[j] = fabs(y[0] - yr[0]) + fabs(y[1] - yr[1]);
        lg_solver_free(s);
        lg_solver_free(r);
    }
    /* each factor 100 in tolerance gives a factor 20..500 in error (W-method:
     * 20..1500, its error falls faster than the tolerance at loose rtol) */
    {
        double hi = RODAS ? 500.0 : 1500.0, lo = CV ? 5.0 : 20.0; /* (BDF: 7.5 and 98 measured) */
        ok = err[0] / err[1] > lo && err[0] / err[1] < hi && err[1] / err[2] > lo &&
             err[1] / err[2] < hi && err[2] < 1e-7;
    }
    return report("tol_proportional", ok, "vdp(mu=1) err at t=5 for rtol 1e-5/1e-7/1e-9: %.2e %.2e %.2e",
                  err[0], err[1], err[2]);
}

/* hydraulic line of NL volumes (laminar resistances) ending on a piston/mass:
 * tridiagonal Jacobian, stiff (K G = 1e5 1/s) */
#define NL 30
static int line_rhs(void *u, double t, const double *x, double *dx) {
    const double K = 1e12, G = 1e-7, A = 1e-3, m = 5.0, c = 200.0;
    const double ps = t < 0.05 ? 0.0 : 2e6; /* pressure step at the inlet */
    int i;
    (void)u;
    for (i = 0; i < NL; i++) {
        double qin = G * ((i == 0 ? ps : x[i - 1]) - x[i]);
        double qout = i + 1 < NL ? G * (x[i] - x[i + 1]) : A * x[NL];
        dx[i] = K * (qin - qout);
    }
    dx[NL] = (A * x[NL - 1] - c * x[NL]) / m; /* piston velocity */
    return 0;
}
static int t_sparsity(void) {
    unsigned char pat[(NL + 1) * (NL + 1)];
    double xa[NL + 1], xb[NL + 1], t, diff = 0.0;
    int i, j, groups, ok, rca, rcb;
    lg_solver_stats sa, sb;
    lg_solver *a = lg_solver_new(NL + 1, 0, line_rhs, NULL, NULL, 1e-6, 1e-3);
    lg_solver *b = lg_solver_new(NL + 1, 0, line_rhs, NULL, NULL, 1e-6, 1e-3);
    memset(pat, 0, sizeof pat);
    for (i = 0; i <= NL; i++)
        for (j = 0; j <= NL; j++)
            if (abs(i - j) <= 1) pat[i * (NL + 1) + j] = 1;
    groups = lg_solver_set_sparsity(b, pat);
    for (i = 0; i <= NL; i++) xa[i] = xb[i] = 0.0;
    lg_solver_reset(a, 0.0, xa);
    lg_solver_reset(b, 0.0, xb);
    rca = lg_solver_advance(a, 0.05, &t, xa, NULL);
    rcb = lg_solver_advance(b, 0.05, &t, xb, NULL);
    lg_solver_reset(a, 0.05, xa);  /* time event of the inlet step */
    lg_solver_reset(b, 0.05, xb);
    rca |= lg_solver_advance(a, 0.5, &t, xa, NULL);
    rcb |= lg_solver_advance(b, 0.5, &t, xb, NULL);
    lg_solver_get_stats(a, &sa);
    lg_solver_get_stats(b, &sb);
    for (i = 0; i <= NL; i++) {
        double d = fabs(xa[i] - xb[i]) / (fabs(xa[i]) + 1e-3);
        if (d > diff) diff = d;
    }
    /* steady state: Q = ps / (NL/G + c/A^2) = 2e6 / (3e8 + 2e8) = 4e-3 m3/s, v = Q/A = 4 m/s */
    /* same steps and Jacobians; each Jacobian costs NL+1 rhs evaluations dense and
     * 3 grouped: the totals differ by exactly n_jac * (NL + 1 - 3) */
    ok = rca == LG_SOLVER_OK && rcb == LG_SOLVER_OK && groups == 3 && diff < 1e-5 &&
         sa.n_jac == sb.n_jac && sa.n_steps == sb.n_steps &&
         sa.n_rhs - sb.n_rhs == sa.n_jac * (NL + 1 - groups) && fabs(xb[NL] - 4.0) < 1e-4;
    lg_solver_free(a);
    lg_solver_free(b);
    return report("sparsity", ok, "groups=%d max_rel_diff(dense, grouped)=%.1e rhs dense=%ld grouped=%ld "
                  "steps %ld/%ld jacobians %ld/%ld v_piston=%.6f", groups, diff, sa.n_rhs, sb.n_rhs, sa.n_steps, sb.n_steps,
                  sa.n_jac, sb.n_jac, xb[NL]);
}

/* an indicator exactly 0 at the end of a step (time event at a communication
 * point written as an indicator): root there, found without a search */
static int clock_ind(void *u, double t, const double *x, double *z) {
    (void)u; (void)x;
    z[0] = t - 0.5;
    z[1] = x[0] - 0.25; /* decay: ln 4 later */
    return 0;
}
static int t_zero_at_end(void) {
    double x = 1.0, t1, t2, t3;
    int d1[2], d2[2], rc1, rc2, rc3, ok;
    long nind;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(1, 2, decay_rhs, clock_ind, NULL, 1e-8, 1e-12);
    lg_solver_reset(s, 0.0, &x);
    rc1 = lg_solver_advance(s, 0.5, &t1, &x, d1);
    lg_solver_get_stats(s, &st);
    nind = st.n_ind - st.n_steps; /* one call per step; the rest would be a search */
    rc2 = lg_solver_advance(s, 0.5, &t2, &x, d2); /* again: z0 == 0 is now the reference */
    rc3 = lg_solver_advance(s, 2.0, &t3, &x, d2);
    ok = rc1 == LG_SOLVER_ROOT && t1 == 0.5 && d1[0] == 1 && d1[1] == 0 && nind < 4 &&
         rc2 == LG_SOLVER_OK && t2 == 0.5 && rc3 == LG_SOLVER_ROOT &&
         fabs(t3 - log(4.0)) < 1e-7 && d2[1] == -1 && d2[0] == 0;
    lg_solver_free(s);
    return report("zero_at_end", ok, "root at %.17g dir=%d after %ld indicator calls beyond one per step; next root %.10f (ln4 %.10f)",
                  t1, d1[0], nind, t3, log(4.0));
}

/* toy drop test (stiff oleo strut, tyre contact and metering-pin events) vs an
 * independent scipy Radau reference; one run with one advance per 0.1 s and
 * one with the FMU pattern (reset + advance every 1 ms) */
static int drop_run(double dt, int reset_each, double *ev_t, int *nev, double xs[3][5], long *steps) {
    drop_mode md = {0, 0};
    double x[5], t = 0.0, atol[5] = {1e-8, 1e-8, 1e-8, 1e-8, 1e-2};
    int d[2], i, k, n = (int)(1.0 / dt + 0.5), kref = 0, ok = 1;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(5, 2, drop_rhs, drop_ind, &md, 1e-6, 1e-8);
    lg_solver_set_atol_vector(s, atol);
    drop_init(x);
    *nev = 0;
    lg_solver_reset(s, 0.0, x);
    for (k = 1; k <= n; k++) {
        double tk = k == n ? 1.0 : k * dt;
        int rc;
        if (reset_each) lg_solver_reset(s, t, x);
        while ((rc = lg_solver_advance(s, tk, &t, x, d)) == LG_SOLVER_ROOT) {
            for (i = 0; i < 2; i++)
                if (d[i]) {
                    drop_event(&md, i, d[i]);
                    if (*nev < 8) { ev_t[*nev] = t; ev_t[8 + *nev] = i; ev_t[16 + *nev] = d[i]; }
                    (*nev)++;
                }
            lg_solver_reset(s, t, x);
        }
        if (rc != LG_SOLVER_OK) { ok = 0; break; }
        if (kref < 3 && fabs(t - DROP_REF_T[kref]) < 1e-9) {
            for (i = 0; i < 5; i++) xs[kref][i] = x[i];
            kref++;
        }
    }
    lg_solver_get_stats(s, &st);
    *steps = st.n_steps;
    lg_solver_free(s);
    return ok && kref == 3;
}
static int t_drop(void) {
    double ev[2][24], xs[2][3][5], ev_err = 0.0, x_err = 0.0;
    int nev[2], ok = 1, r, i, k;
    long steps[2];
    /* (CVODE: 1 ms calls without resets, as the FMU calls it) */
    ok = drop_run(0.1, 0, ev[0], &nev[0], xs[0], &steps[0]) && drop_run(1e-3, !CV, ev[1], &nev[1], xs[1], &steps[1]);
    for (r = 0; r < 2 && ok; r++) {
        if (nev[r] != 3) { ok = 0; break; }
        for (i = 0; i < 3; i++) {
            ev_err = fmax(ev_err, fabs(ev[r][i] - DROP_EV_T[i]));
            if ((int)ev[r][8 + i] != DROP_EV_I[i] || (int)ev[r][16 + i] != DROP_EV_DIR[i]) ok = 0;
        }
        for (k = 0; k < 3; k++)
            for (i = 0; i < 5; i++)
                x_err = fmax(x_err, fabs(xs[r][k][i] - DROP_REF_X[k][i]) / DROP_SCALE[i]);
    }
    /* errors in units of the scales (1 cm, 1 cm/s, 1 kPa): 1e-3 = 10 um, 10 Pa */
    ok = ok && ev_err < 1e-6 && x_err < (CV ? 1e-2 : 1e-3) && steps[0] < (RODAS ? 2000 : 6000);
    return report("drop_test", ok, "events=%d/%d max_event_time_err=%.1e max_state_err/scale=%.1e "
                  "steps=%ld (0.1 s calls) %ld (1 ms calls with reset) p(1)=%.6e (ref %.6e)",
                  nev[0], nev[1], ev_err, x_err, steps[0], steps[1], xs[0][2][4], DROP_REF_X[2][4]);
}

/* W-method property: fixed steps (h = 1/16, 1/32, 1/64 over [0, 1], forced
 * by max/initial step and a loose tolerance) on a nonlinear non-autonomous
 * problem; the analytic Jacobian callback returns the exact Jacobian (reused
 * over up to LG_SOLVER_JAC_AGE steps, so the matrix differs from step to
 * step and between the runs) or a constant matrix with O(1) errors.
 * ROS34PW2 is of order 3 for any matrix: halving h divides the error at t = 1
 * by 2^3 = 8.  Checked: order log2(e(1/16)/e(1/64))/2 in 2.7..3.3 for both,
 * and with the constant matrix (the same one at all h) each ratio in
 * 6.5..9.5.  Reference: RODAS4 at rtol = atol = 1e-13. */
static int nl_rhs(void *u, double t, const double *y, double *dy) {
    (void)u;
    dy[0] = -y[1] + sin(t) * y[0];
    dy[1] = y[0] - 0.5 * y[1] * y[1] + cos(2.0 * t);
    return 0;
}
static int nl_jac(void *u, double t, const double *y, double *J) {
    if (u && *(const double *)u != 0.0) { /* a constant, wrong matrix */
        J[0] = 0.7; J[1] = -1.3; J[2] = 1.2; J[3] = 1.1;
    } else {
        J[0] = sin(t); J[1] = -1.0; J[2] = 1.0; J[3] = -y[1];
    }
    return 0;
}
static int t_w_order(void) {
    double yref[2] = {1.0, 0.5}, t, err[2][3], ratio[2][2], order[2], wrong[2] = {0.0, 1.0};
    int k, w, ok = test_method == LG_SOLVER_ROS34PW2 ? 1 : -1;
    long jacs[2] = {0, 0}, steps[2] = {0, 0};
    lg_solver *r;
    if (ok < 0) return report("w_order", 1, "(ROS34PW2 only)");
    r = lg_solver_new(2, 0, nl_rhs, NULL, NULL, 1e-13, 1e-13);
    lg_solver_set_method(r, LG_SOLVER_RODAS4);
    lg_solver_reset(r, 0.0, yref);
    lg_solver_advance(r, 1.0, &t, yref, NULL);
    lg_solver_free(r);
    for (w = 0; w < 2; w++) {
        for (k = 0; k < 3; k++) {
            double y[2] = {1.0, 0.5}, h = 0.0625 / (double)(1 << k);
            lg_solver_stats st;
            lg_solver *s = lg_solver_new(2, 0, nl_rhs, NULL, &wrong[w], 1.0, 1.0);
            lg_solver_set_jacobian(s, nl_jac);
            lg_solver_set_max_step(s, h);
            lg_solver_set_initial_step(s, h);
            lg_solver_reset(s, 0.0, y);
            if (lg_solver_advance(s, 1.0, &t, y, NULL) != LG_SOLVER_OK) ok = 0;
            lg_solver_get_stats(s, &st);
            /* exactly 1/h steps, none rejected */
            if (st.n_steps != (long)(16 << k) || st.n_rejected != 0) ok = 0;
            jacs[w] += st.n_jac;
            steps[w] += st.n_steps;
            err[w][k] = hypot(y[0] - yref[0], y[1] - yref[1]);
            lg_solver_free(s);
        }
        for (k = 0; k < 2; k++) {
            ratio[w][k] = err[w][k] / err[w][k + 1];
            if (w == 1 && !(ratio[w][k] > 6.5 && ratio[w][k] < 9.5)) ok = 0;
        }
        order[w] = log2(err[w][0] / err[w][2]) / 2.0;
        if (!(order[w] > 2.7 && order[w] < 3.3)) ok = 0;
        if (jacs[w] * 10 > steps[w]) ok = 0; /* the Jacobian was reused */
    }
    return report("w_order", ok, "err(h=1/16,1/32,1/64) exact J %.2e %.2e %.2e ratios %.2f %.2f order %.2f; "
                  "wrong J %.2e %.2e %.2e ratios %.2f %.2f order %.2f; jacobians/steps %ld/%ld %ld/%ld",
                  err[0][0], err[0][1], err[0][2], ratio[0][0], ratio[0][1], order[0], err[1][0],
                  err[1][1], err[1][2], ratio[1][0], ratio[1][1], order[1], jacs[0], steps[0], jacs[1],
                  steps[1]);
}

/* an event that switches the rhs without moving the state (as the FMUs' mode switches): the
 * decay rate of x0 jumps from K1 = 10 to K2 = 1e4 (J changes by 1000x) when x0 falls to 0.5 at
 * t1 = ln 2 / K1; x1 integrates x0.  Closed form at t > t1: x0 = 0.5 exp(-K2 (t - t1)),
 * x1 = 0.5 / K1 + 0.5 (1 - exp(-K2 (t - t1))) / K2.  The restart after the event keeps the
 * Jacobian of the old mode (CVODE) or refreshes it (lg_solver_refresh_jacobian after the
 * reset, what the FMU does for the Rosenbrock methods): both within the tolerance of the closed
 * form, and of each other; with CVODE the kept one costs no more Jacobians; a snapshot taken
 * after the event restores bit for bit (the replay restarts from the kept Jacobian). */
#define EJ_K1 10.0
#define EJ_K2 1e4
static int ej_rhs(void *u, double t, const double *x, double *dx) {
    double k = *(const int *)u ? EJ_K2 : EJ_K1;
    (void)t;
    dx[0] = -k * x[0];
    dx[1] = x[0];
    return 0;
}
static int ej_ind(void *u, double t, const double *x, double *z) {
    (void)u; (void)t;
    z[0] = x[0] - 0.5;
    return 0;
}
/* integrate to 1 s in steps of 0.01 s (a communication grid), switching the mode at the root;
 * refresh: lg_solver_refresh_jacobian after the reset of the event; snap: a snapshot at 0.2 s
 * is restored at the end and the run from it repeated into xr */
static void ej_run(int refresh, double *x, long *njac, double *xr) {
    int mode = 0, k, dir = 0;
    double tr, *buf = NULL;
    size_t nb = 0;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(2, 1, ej_rhs, ej_ind, &mode, 1e-6, 1e-10);
    x[0] = 1.0; x[1] = 0.0;
    lg_solver_reset(s, 0.0, x);
    for (k = 1; k <= 100; k++) {
        while (lg_solver_advance(s, k * 0.01, &tr, x, &dir) == LG_SOLVER_ROOT) {
            mode = 1;
            lg_solver_reset(s, tr, x);
            if (refresh) lg_solver_refresh_jacobian(s);
        }
        if (k == 20 && xr) {
            nb = lg_solver_state_size(s);
            buf = (double *)malloc(nb * sizeof(double));
            lg_solver_state_get(s, buf);
        }
    }
    lg_solver_get_stats(s, &st);
    *njac = st.n_jac;
    if (xr && buf) {
        if (lg_solver_state_set(s, buf, nb) == 0) {
            for (k = 21; k <= 100; k++) lg_solver_advance(s, k * 0.01, &tr, xr, NULL);
        } else {
            xr[0] = xr[1] = NAN;
        }
    }
    free(buf);
    lg_solver_free(s);
}
static int t_event_jacobian(void) {
    double xa[2], xb[2], xr[2] = {NAN, NAN}, t1 = log(2.0) / EJ_K1, e0, e1, ea, d;
    long ja = 0, jb = 0;
    int ok;
    double x1 = 0.5 / EJ_K1 + 0.5 * (1.0 - exp(-EJ_K2 * (1.0 - t1))) / EJ_K2;
    ej_run(0, xa, &ja, xr);
    ej_run(1, xb, &jb, NULL);
    e0 = fabs(xa[0]);
    e1 = fabs(xa[1] - x1);
    ea = fabs(xb[1] - x1);
    d = fabs(xa[1] - xb[1]);
    ok = e0 < 1e-8 && e1 < 2e-7 && ea < 2e-7 && d < 2e-7 && fabs(xr[1] - xa[1]) < 2e-7;
    /* CVODE: the replay of a restored snapshot is bit for bit, from the kept Jacobian (the
     * Rosenbrock methods evaluate a new one after a restore: within the tolerance) */
    if (CV) ok = ok && ja <= jb && xr[0] == xa[0] && xr[1] == xa[1];
    return report("event_jacobian", ok, "kept: x1 err %.2e (%ld Jacobians), refreshed: err %.2e (%ld), "
                  "difference %.2e, restored run %s", e1, ja, ea, jb, d,
                  xr[0] == xa[0] && xr[1] == xa[1] ? "bit for bit" : "differs");
}

/* Prothero-Robinson, stiff: y' = lam (y - phi) + phi', phi = sin t, lam = -1e6,
 * y(0) = phi(0) + 1: y = sin t + exp(lam t).  rtol 1e-6, atol 1e-8 to t = 10
 * with a communication step of 0.01 (1000 advance calls): |y - sin t| at each
 * call < 1e-6 (rtol * |y|max = 1e-6); the Jacobian is constant, so it is
 * evaluated rarely (< one per 10 steps), and an explicit method would need
 * > 5e6 steps (h < 2/|lam|). */
static int pr_rhs(void *u, double t, const double *y, double *dy) {
    (void)u;
    dy[0] = -1e6 * (y[0] - sin(t)) + cos(t);
    return 0;
}
static int t_prothero(void) {
    double y = 1.0, t = 0.0, worst = 0.0;
    int k, ok = 1;
    lg_solver_stats st;
    lg_solver *s = lg_solver_new(1, 0, pr_rhs, NULL, NULL, 1e-6, 1e-8);
    lg_solver_reset(s, 0.0, &y);
    for (k = 1; k <= 1000; k++) {
        double tk = 0.01 * k, e;
        if (lg_solver_advance(s, tk, &t, &y, NULL) != LG_SOLVER_OK || t != tk) ok = 0;
        e = fabs(y - sin(t) - exp(-1e6 * t));
        if (e > worst) worst = e;
    }
    lg_solver_get_stats(s, &st);
    ok = ok && worst < 1e-6 && st.n_steps < 20000 && (RODAS || st.n_jac * 10 < st.n_steps);
    lg_solver_free(s);
    return report("prothero_robinson", ok, "max|y - exact|=%.2e steps=%ld rejected=%ld jacobians=%ld LU=%ld rhs=%ld",
                  worst, st.n_steps, st.n_rejected, st.n_jac, st.n_lu, st.n_rhs);
}

typedef int (*case_fn)(void);
static const struct { const char *name; case_fn fn; } CASES[] = {
    {"decay", t_decay},           {"oscillator", t_oscillator},
    {"robertson", t_robertson},   {"hydraulic", t_hydraulic},
    {"vdp1000", t_vdp},           {"falling_ball", t_falling_ball},
    {"multi_indicator", t_multi}, {"comm_steps", t_comm_steps},
    {"bouncing_ball", t_bouncing}, {"errors", t_errors},
    {"rhs_recover", t_rhs_recover}, {"nx0", t_nx0},
    {"zero_at_start", t_zero_start}, {"reentrant", t_reentrant},
    {"relief_valve", t_relief},   {"atol_vector", t_atol_vector},
    {"tiny_span", t_tiny_span},   {"dense_root", t_dense_root},
    {"tol_proportional", t_tol_proportional}, {"sparsity", t_sparsity},
    {"zero_at_end", t_zero_at_end}, {"drop_test", t_drop},
    {"w_order", t_w_order},       {"prothero_robinson", t_prothero},
    {"event_jacobian", t_event_jacobian},
};

int main(int argc, char **argv) {
    size_t i, n = sizeof CASES / sizeof CASES[0];
    int failed = 0, ran = 0;
    const char *which = argc > 1 ? argv[1] : "all";
    if (argc > 2 && strcmp(argv[2], "rodas4") == 0) test_method = LG_SOLVER_RODAS4;
#ifdef LG_USE_CVODE
    else if (argc > 2 && strcmp(argv[2], "cvode") == 0) test_method = LG_SOLVER_CVODE;
#endif
    else if (argc > 2 && strcmp(argv[2], "ros34pw2") != 0) {
        fprintf(stderr, "unknown method %s (rodas4 | ros34pw2 | cvode when built with -DLG_USE_CVODE)\n", argv[2]);
        return 2;
    }
    for (i = 0; i < n; i++) {
        if (strcmp(which, "all") == 0 || strcmp(which, CASES[i].name) == 0) {
            ran++;
            if (!CASES[i].fn()) failed++;
        }
    }
    if (strcmp(which, "list") == 0) {
        for (i = 0; i < n; i++) printf("%s\n", CASES[i].name);
        return 0;
    }
    if (!ran) { fprintf(stderr, "unknown case %s\n", which); return 2; }
    return failed ? 1 : 0;
}
