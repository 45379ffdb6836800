/*
 * lg_solver.c -- embedded stiff ODE integrator with root finding for the
 * LandingGear FMI 2.0 Co-Simulation runtime (see lg_solver.h for the API).
 *
 * Why this method
 * ---------------
 * Landing-gear models couple hydraulic volumes (dp/dt = beta/V * sum(Q), with
 * beta ~ 1.5e9 Pa, so eigenvalues of 1e5..1e7 1/s) to slow mechanics (~1 1/s)
 * and are hybrid: they are restarted at every event.  We want
 *   - L-stability (stiff modes damped in one step, no ringing after events),
 *   - a one-step method (restarting after an event costs nothing, no order
 *     ramp-up as in BDF),
 *   - no nonlinear iteration to diverge (robust on the non-smooth right-hand
 *     sides of orifices, contacts, friction),
 *   - a continuous extension for locating events,
 *   - moderate accuracy (rtol 1e-4..1e-8) at low cost for small systems.
 * RODAS4 (E. Hairer, G. Wanner, Solving Ordinary Differential Equations II,
 * Springer 1996, Sect. IV.7; coefficients of their code RODAS, METH=1) meets
 * all of these: 6 stages, order 4 with an embedded order-3 solution (the
 * difference is the last stage increment, so err = k6), stiffly accurate and
 * L-stable, dense output of order 3.  Per step: one Jacobian, one LU of
 * W = I/(gamma h) - J, six linear solves, six rhs evaluations.  Rosenbrock
 * methods need the Jacobian of the current step's starting point; it is
 * reused for all retries of a rejected step (only W is refactorised), which is
 * the reuse this method family allows.
 *
 * The default method is a Rosenbrock-W method (ROS34PW2, Rang & Angermann
 * 2005: 4 stages, order 3 with an embedded order-2 solution, L-stable,
 * stiffly accurate).  A W-method keeps its order with ANY matrix in place of
 * the Jacobian (checked: orders 3/2 with exact, zero and perturbed matrices),
 * so the difference-quotient Jacobian and the LU of W are reused over many
 * steps; accuracy is guarded by the error estimate, stability by refreshing
 * J after every rejected step and after LG_SOLVER_JAC_AGE accepted steps.
 * On the FMUs the right-hand side (with its algebraic solves) is expensive
 * and a difference-quotient Jacobian costs one rhs evaluation per column
 * group; with Newton-solved blocks its quotients are also noisy, which made
 * RODAS4 take small steps: AntiSkidLanding went from 462k rhs evaluations
 * (RODAS4) to ~64k, and it stays about 5x faster after its blocks became
 * exact (the FMU runtime picks the method by Jacobian cost).  Per step: 4 rhs evaluations (the last one, f at the new point, is
 * also the next step's f0 and the end slope of the cubic Hermite dense
 * output), no Jacobian, and an LU only when h changed (growth below 1.2x is
 * not taken, to keep the LU).  RODAS4 stays selectable
 * (lg_solver_set_method).  Both share one step routine (rosenbrock_step) and
 * one table-driven stage routine (rosenbrock_stages).
 *
 * Implementation outline
 * ----------------------
 *  - Stage equations in the form without matrix-vector products:
 *      W k_i = f(t + c_i h, x + sum_j a_ij k_j) + sum_j (c_ij / h) k_j
 *              + h d_i df/dt,      W = I/(gamma h) - J,  gamma = 1/4.
 *  - J by forward differences, column by column, with increments
 *    max(sqrt(eps)|x_j|, minInc * (atol_j + rtol|x_j|)) and
 *    minInc = 1000 |h| eps nx ||f||  (as in CVODE's difference quotient);
 *    a failing perturbed evaluation is retried with the opposite increment.
 *    With a sparsity pattern (lg_solver_set_sparsity) structurally orthogonal
 *    columns are perturbed together (greedy column colouring, Curtis-Powell-
 *    Reid), one rhs evaluation per group.  Or an analytic Jacobian callback.
 *    df/dt by a forward difference that stays before t_stop.
 *  - LU with partial pivoting (row swaps), singular W -> retry with h/4.
 *  - Error: weighted RMS norm of k6 with weights atol_i + rtol max(|x0|,|x1|).
 *  - Step-size control: fac = err^(-1/4) with safety 0.9, limits [1/5, 6],
 *    plus the predictive (Gustafsson) controller on accepted steps as in
 *    Hairer's codes; no increase right after a rejection.
 *  - Initial step: Hairer's estimate (explicit Euler probe) unless set.
 *  - Steps never go past t_stop: a step that would is clipped to end exactly
 *    on t_stop (and when within two steps the remaining interval is split in
 *    halves), the unclipped size is kept for the next call, so small
 *    communication steps do not ruin step-size selection.  Inputs may change
 *    between calls.
 *  - A reset at the current time with the current state (what fmi2DoStep
 *    does at every communication point) keeps the proposed step size; a
 *    reset after a state jump re-estimates it.
 *  - A span of a few ulps of t (a time event computed with rounding) is
 *    crossed by one explicit Euler step instead of failing with underflow.
 *  - An rhs error (or a non-finite derivative) at a trial state is treated as
 *    a rejected step (h/4; after 12 such failures without a clean step in
 *    between, or at step-size underflow, LG_SOLVER_ERROR naming the rhs
 *    failure); at the accepted state it is fatal at once.
 *  - Roots: after each accepted step the indicators at its end are compared
 *    with those at its start; an indicator with a nonzero reference sign
 *    crosses when it takes the opposite sign or becomes 0.  An indicator that
 *    is exactly 0 at a restart is not crossing; its first nonzero value
 *    becomes the reference.  The earliest crossing of all indicators is
 *    located by the Illinois variant of regula falsi on the dense output
 *    (the next trial point is the earliest secant estimate over all crossing
 *    indicators, with the stale endpoint's value halved when one side is kept
 *    twice, and clamped away from the bracket ends), until the bracket is
 *    below ttol = 100 eps (|t| + |h|) (2e-13 s or better for |t| < 10 s).
 *    The right end of the bracket is returned.
 *  - nx == 0: time moves in segments (of the max step, if set) and the
 *    indicators, functions of t only, are checked on each segment.
 */
#include "lg_solver.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- RODAS4 coefficients (Hairer & Wanner, RODAS, METH = 1) ------------ */
#define R_GAMMA 0.25
#define R_C2 0.386
#define R_C3 0.21
#define R_C4 0.63
#define R_D1 0.25
#define R_D2 (-0.1043)
#define R_D3 0.1035
#define R_D4 (-0.3620000000000023e-01)
#define R_A21 1.544
#define R_A31 0.9466785280815826
#define R_A32 0.2557011698983284
#define R_A41 3.314825187068521
#define R_A42 2.896124015972201
#define R_A43 0.9986419139977817
#define R_A51 1.221224509226641
#define R_A52 6.019134481288629
#define R_A53 12.53708332932087
#define R_A54 (-0.6878860361058950)
#define R_C21 (-5.6688)
#define R_C31 (-2.430093356833875)
#define R_C32 (-0.2063599157091915)
#define R_C41 (-0.1073529058151375)
#define R_C42 (-9.594562251023355)
#define R_C43 (-20.47028614809616)
#define R_C51 7.496443313967647
#define R_C52 (-10.24680431464352)
#define R_C53 (-33.99990352819905)
#define R_C54 11.70890893206160
#define R_C61 8.083246795921522
#define R_C62 (-7.981132988064893)
#define R_C63 (-31.52159432874371)
#define R_C64 16.31930543123136
#define R_C65 (-6.058818238834054)
/* dense output: x(t0 + s h) = (1-s) x0 + s (x1 + (1-s) (q1 + s q2)) */
#define R_D21 10.12623508344586
#define R_D22 (-7.487995877610167)
#define R_D23 (-34.80091861555747)
#define R_D24 (-7.992771707568823)
#define R_D25 1.025137723295662
#define R_D31 (-0.6762803392801253)
#define R_D32 6.087714651680015
#define R_D33 16.43084320892478
#define R_D34 24.76722511418386
#define R_D35 (-6.594389125716872)

/* ---- ROS34PW2 coefficients ---------------------------------------------
 * J. Rang, L. Angermann, New Rosenbrock W-methods of order 3 for partial
 * differential algebraic equations of index 1, BIT 45 (2005) 761-787.
 * Classical form: gamma = 0.435866521508459,
 *   alpha21 = 0.871733043016918, alpha31 = 0.844570600153694,
 *   alpha32 = -0.112990642364842, alpha43 = 1 (alpha41 = alpha42 = 0);
 *   gamma21 = -0.871733043016918, gamma31 = -0.903380570130441,
 *   gamma32 = 0.054180672388095, gamma41 = 0.242123807060953,
 *   gamma42 = -1.223250583904515, gamma43 = 0.545260255335102;
 *   b  = (0.242123807060953, -1.223250583904515, 1.545260255335102, gamma),
 *   b^ = (0.378109031458194, -0.096042292212423, 0.5, 0.217933260754230).
 * Below in the form without matrix-vector products (u = Gamma k):
 *   a = alpha Gamma^-1, c = diag(1/gamma) - Gamma^-1, m = b Gamma^-1,
 *   e = (b - b^) Gamma^-1 (computed from the numbers above); stiffly accurate:
 *   m = (a41, a42, a43, 1).  Stage times c_i = sum_j alpha_ij, df/dt weights
 *   gamma_i = sum_j gamma_ij (gamma_4 = 0). */
#define W_GAMMA 0.435866521508459
#define W_A21 2.0
#define W_A31 1.4192173174557632
#define W_A32 (-0.25923221167297006)
#define W_A41 4.1847604823191640
#define W_A42 (-0.28519201735549415)
#define W_A43 2.2942803602790414
#define W_C21 (-4.5885607205580827)
#define W_C31 (-4.1847604823191640)
#define W_C32 0.28519201735549415
#define W_C41 (-6.3681792001283579)
#define W_C42 (-6.7956209444668341)
#define W_C43 2.8700986043310541
#define W_E1 0.27774994764796634
#define W_E2 (-1.4032398951760015)
#define W_E3 1.772630127667552
#define W_E4 0.5
#define W_ALPHA2 0.871733043016918
#define W_ALPHA3 0.731579957788852
#define W_G1 W_GAMMA
#define W_G2 (-W_GAMMA)
#define W_G3 (-0.41333337623388705)
/* keep the step size (and the LU of W) when the controller proposes a growth
 * below this factor */
#define W_KEEP_H 1.2
/* the error test asks for err <= W_TOL * tolerance: an order-3 method at the
 * user's tolerance would be less accurate than RODAS4 was (measured on the
 * cases of tests/solver/test_solver.c); with 1/4 its global errors are at or
 * below those of RODAS4 at the same rtol/atol */
#define W_TOL 0.25

/* ---- controller constants ---------------------------------------------- */
#define SAFE 0.9
#define FAC_MIN 0.2   /* hnew >= FAC_MIN * h */
#define FAC_MAX 6.0   /* hnew <= FAC_MAX * h */
#define MAX_RHS_FAIL 12
#define MAX_REJECT 60

struct lg_solver {
    int nx, nz;
    lg_rhs_fn f;
    lg_ind_fn g;
    lg_jac_fn jac;         /* optional analytic Jacobian */
    unsigned char *pattern;/* optional Jacobian sparsity (nx*nx), NULL: dense */
    int *color;            /* column groups for the difference quotients */
    int ngroups;
    void *user;
    double rtol;
    double *atol;          /* nx */
    double hmax;           /* <= 0: none */
    double hinit_user;     /* <= 0: automatic */
    long max_steps;
    int method;            /* LG_SOLVER_ROS34PW2 | LG_SOLVER_RODAS4 */
    int jac_ok;            /* J, dfdt stored (W-method reuse) */
    int jac_age;           /* accepted steps since J was evaluated */
    int lu_ok;             /* W holds the LU of I/(gamma h_lu) - J */
    double h_lu;
    int f0_ok;             /* f0 = f(t, y) at the front */

    int initialized;
    double t;              /* integration front */
    double *y;             /* state at t */
    int have_interp;       /* the last step [tprev, t] has a dense output */
    double tprev, hlast;
    double *yprev, *q1, *q2;
    double tcur;           /* time of the state last given to the user */
    double hnext;          /* proposed next step (0: estimate) */
    int first_step;        /* no accepted step since reset (for Gustafsson) */
    double h_acc_old, err_acc_old;
    int rhs_fail_streak;   /* rhs failures at trial states without a clean step between */
    int last_rhs_rc;       /* code of the last such failure (0: none) */
    int z_fresh;           /* zcur evaluated by reset, not yet used */

    /* work */
    double *k[6], *yt, *ft, *f0, *dfdt, *ew, *J, *W, *xi;
    int *piv;
    double *zcur, *zlo, *zhi, *zmid;

    lg_solver_stats st;
    int input_restarts;    /* lg_solver_note_input_restart */
    char msg[512];
#ifdef LG_USE_CVODE
    struct lg_cv *cv;      /* LG_SOLVER_CVODE */
#endif
};

/* ---- helpers ------------------------------------------------------------ */

static int finite_d(double v) { return v == v && v - v == 0.0; }
static double dmax(double a, double b) { return a > b ? a : b; }
static double dmin(double a, double b) { return a < b ? a : b; }

static void set_msg(lg_solver *s, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(s->msg, sizeof s->msg, fmt, ap);
    va_end(ap);
    s->msg[sizeof s->msg - 1] = '\0';
}

static int call_f(lg_solver *s, double t, const double *x, double *dx) {
    int i, rc;
    s->st.n_rhs++;
    rc = s->f(s->user, t, x, dx);
    if (rc != 0) return rc;
    for (i = 0; i < s->nx; i++)
        if (!finite_d(dx[i])) return -1000 - i; /* non-finite derivative */
    return 0;
}

/* Difference-quotient Jacobian J (row-major, s->J layout) at (t, y), f0 = f(t, y),
 * by groups of structurally orthogonal columns (without a sparsity pattern every
 * column is its own group): one rhs evaluation per group, increments
 * max(sqrt(eps)|y_j|, minInc/ew_j) with minInc = 1000 |h| eps N ||f||.  A failing
 * perturbed evaluation is retried with the opposite increment (states at a domain
 * boundary, e.g. sqrt(x) at x = 0).  incs: n doubles of scratch.  0 ok, else the
 * rhs code.  Shared by the Rosenbrock methods and the CVODE backend. */
static int dq_jacobian(lg_solver *s, double t, const double *y, const double *f0,
                       const double *ew, double mininc, double *incs, double *J) {
    const double srur = sqrt(DBL_EPSILON);
    int n = s->nx, i, j, gi, rc = 0;
    int ng = (s->pattern && s->ngroups > 0) ? s->ngroups : n;
    for (j = 0; j < n; j++) {
        s->yt[j] = y[j];
        incs[j] = dmax(srur * fabs(y[j]), mininc / ew[j]);
        if (!(incs[j] > 0.0)) incs[j] = srur;
    }
    for (gi = 0; gi < ng; gi++) {
        int pass;
        for (pass = 0; pass < 2; pass++) {
            for (j = 0; j < n; j++) {
                if (ng != n ? s->color[j] != gi : j != gi) continue;
                s->yt[j] = y[j] + (pass == 0 ? incs[j] : -incs[j]);
            }
            rc = call_f(s, t, s->yt, s->ft);
            for (j = 0; j < n; j++) {
                double d;
                if (ng != n ? s->color[j] != gi : j != gi) continue;
                d = s->yt[j] - y[j]; /* exactly representable increment */
                s->yt[j] = y[j];
                if (rc != 0) continue;
                for (i = 0; i < n; i++)
                    J[i * n + j] = (ng != n && !s->pattern[i * n + j]) ? 0.0 : (s->ft[i] - f0[i]) / d;
            }
            if (rc == 0) break;
        }
        if (rc != 0) return rc;
    }
    return 0;
}


/* text for an rhs return code */
static const char *rc_text(int rc, char *buf, size_t n) {
    if (rc <= -1000) snprintf(buf, n, "non-finite derivative dx[%d]", -1000 - rc);
    else snprintf(buf, n, "error code %d", rc);
    buf[n - 1] = '\0';
    return buf;
}

static int call_g(lg_solver *s, double t, const double *x, double *z) {
    if (s->nz <= 0) return 0;
    s->st.n_ind++;
    return s->g(s->user, t, x, z);
}

/* weights 1/(atol_i + rtol*max(|a_i|,|b_i|)) into ew */
static void weights(lg_solver *s, const double *a, const double *b) {
    int i;
    for (i = 0; i < s->nx; i++) {
        double m = fabs(a[i]);
        if (b && fabs(b[i]) > m) m = fabs(b[i]);
        s->ew[i] = 1.0 / (s->atol[i] + s->rtol * m);
    }
}

static double wrms(const lg_solver *s, const double *v) {
    int i;
    double sum = 0.0;
    if (s->nx == 0) return 0.0;
    for (i = 0; i < s->nx; i++) {
        double e = v[i] * s->ew[i];
        sum += e * e;
    }
    return sqrt(sum / s->nx);
}

/* LU with partial pivoting, in place, row-major n x n; 0 ok, 1 singular */
static int lu_factor(double *a, int n, int *piv) {
    int i, j, k;
    for (k = 0; k < n; k++) {
        int p = k;
        double amax = fabs(a[k * n + k]);
        for (i = k + 1; i < n; i++) {
            double v = fabs(a[i * n + k]);
            if (v > amax) { amax = v; p = i; }
        }
        piv[k] = p;
        if (amax == 0.0 || !finite_d(amax)) return 1;
        if (p != k)
            for (j = 0; j < n; j++) {
                double tmp = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = tmp;
            }
        {
            double inv = 1.0 / a[k * n + k];
            for (i = k + 1; i < n; i++) {
                double l = a[i * n + k] * inv;
                a[i * n + k] = l;
                if (l != 0.0)
                    for (j = k + 1; j < n; j++) a[i * n + j] -= l * a[k * n + j];
            }
        }
    }
    return 0;
}

#ifdef LG_USE_CVODE
/* lu_factor for a matrix whose nonzeros lie in a known structure (nzc: n ints of scratch): cb holds per column j the
 * rows that may be nonzero (W 64-bit words per column, a superset of the nonzeros: the pattern
 * of J and the diagonal), and the factorization keeps it one (the rows an update fills are
 * added).  The pivot search and the multipliers visit only those rows, in increasing order, so
 * the pivots, and every nonzero value of the factors, are those of lu_factor (the rows it skips
 * hold exact zeros: their multiplier is 0 and their update subtracts 0).  On return cb holds
 * the structure of L and U (row swaps included). */
static int ctz64(uint64_t b) { /* b != 0: the index of its lowest set bit */
#if defined(__GNUC__) || defined(__clang__)
    return __builtin_ctzll(b);
#else
    int i = 0;
    while (!(b & 1)) { b >>= 1; i++; }
    return i;
#endif
}

static int lu_factor_cols(double *a, int n, int *piv, uint64_t *cb, int W, int *nzc) {
    int i, j, k;
    for (k = 0; k < n; k++) {
        const uint64_t *ck = cb + (size_t)k * W;
        int p = k, w;
        double amax = fabs(a[k * n + k]);
        for (w = (k + 1) / 64; w < W; w++) {
            uint64_t bits = ck[w];
            if (w == (k + 1) / 64) bits &= ~(uint64_t)0 << ((k + 1) % 64);
            while (bits) {
                double v;
                i = w * 64 + ctz64(bits);
                bits &= bits - 1;
                v = fabs(a[i * n + k]);
                if (v > amax) { amax = v; p = i; }
            }
        }
        piv[k] = p;
        if (amax == 0.0 || !finite_d(amax)) return 1;
        if (p != k) {
            uint64_t mk = (uint64_t)1 << (k % 64), mp = (uint64_t)1 << (p % 64);
            int wk = k / 64, wp = p / 64;
            for (j = 0; j < n; j++) {
                double tmp = a[k * n + j];
                a[k * n + j] = a[p * n + j];
                a[p * n + j] = tmp;
            }
            for (j = 0; j < n; j++) {
                uint64_t *cj = cb + (size_t)j * W;
                if (!(cj[wk] & mk) != !(cj[wp] & mp)) { cj[wk] ^= mk; cj[wp] ^= mp; }
            }
        }
        {
            double inv = 1.0 / a[k * n + k];
            const double *rk = a + (size_t)k * n;
            int m = 0, q;
            for (j = k + 1; j < n; j++)
                if (rk[j] != 0.0) nzc[m++] = j;
            for (w = (k + 1) / 64; w < W; w++) {
                uint64_t bits = ck[w];
                if (w == (k + 1) / 64) bits &= ~(uint64_t)0 << ((k + 1) % 64);
                while (bits) {
                    double *ri, l;
                    i = w * 64 + ctz64(bits);
                    bits &= bits - 1;
                    ri = a + (size_t)i * n;
                    l = ri[k] * inv;
                    ri[k] = l;
                    if (l != 0.0)
                        for (q = 0; q < m; q++) {
                            ri[nzc[q]] -= l * rk[nzc[q]];
                            cb[(size_t)nzc[q] * W + i / 64] |= (uint64_t)1 << (i % 64);
                        }
                }
            }
        }
    }
    return 0;
}
#endif

static void lu_solve(const double *a, int n, const int *piv, double *b) {
    int i, j;
    for (i = 0; i < n; i++) {
        int p = piv[i];
        if (p != i) { double tmp = b[i]; b[i] = b[p]; b[p] = tmp; }
    }
    for (i = 1; i < n; i++) {
        double sum = b[i];
        for (j = 0; j < i; j++) sum -= a[i * n + j] * b[j];
        b[i] = sum;
    }
    for (i = n - 1; i >= 0; i--) {
        double sum = b[i];
        for (j = i + 1; j < n; j++) sum -= a[i * n + j] * b[j];
        b[i] = sum / a[i * n + i];
    }
}

#ifdef LG_USE_CVODE
static int cv_on(const lg_solver *s);
static void cv_interp(const lg_solver *s, double t, double *out);
#endif

/* state at time t within [tprev, t_front] into out */
static void interp(const lg_solver *s, double t, double *out) {
    int i;
    if (!s->have_interp || t >= s->t) {
        for (i = 0; i < s->nx; i++) out[i] = s->y[i];
        return;
    }
    if (t <= s->tprev) {
        for (i = 0; i < s->nx; i++) out[i] = s->yprev[i];
        return;
    }
#ifdef LG_USE_CVODE
    if (cv_on(s)) { cv_interp(s, t, out); return; }
#endif
    {
        double th = (t - s->tprev) / s->hlast, th1 = 1.0 - th;
        for (i = 0; i < s->nx; i++)
            out[i] = th1 * s->yprev[i] +
                     th * (s->y[i] + th1 * (s->q1[i] + th * s->q2[i]));
    }
}

/* ---- creation ----------------------------------------------------------- */

static double *alloc_d(int n) {
    return (double *)calloc((size_t)(n > 0 ? n : 1), sizeof(double));
}

/* ---- SUNDIALS CVODE (LG_SOLVER_CVODE, compiled with -DLG_USE_CVODE) ------
 * CVODE (Hindmarsh et al., ACM TOMS 31 (2005) 363; BSD-3-Clause) integrates
 * with variable-order (1..5), variable-step BDF in Nordsieck form, modified
 * Newton iterations and a Jacobian and LU of I - gamma J reused over many
 * steps (refreshed on convergence trouble, after 20 steps (LU) / 51 steps
 * (Jacobian), or when gamma changed by more than 30 %).  This is the solver
 * OpenModelica's Co-Simulation FMUs embed.  What this section adds:
 *  - the Jacobian by the same column-grouped difference quotients as the
 *    Rosenbrock methods (one rhs evaluation per group of structurally
 *    orthogonal columns, CVODE's increments), or the analytic callback;
 *  - the lg_solver API on top: steps never pass t_stop (CVodeSetStopTime),
 *    CVODE's root finding (Illinois, bracket 100 eps (|t| + |h|), the right
 *    end returned, as in check_roots below), an rhs failure at a trial state as a recoverable
 *    error (CVODE retries with a smaller step), statistics accumulated over
 *    the restarts;
 *  - a restart (lg_solver_reset) is CVodeReInit: order 1 and a new step-size
 *    estimate; the Jacobian of the run before is kept for the first Newton
 *    iteration (a new one when that iteration does not converge, as CVODE
 *    does with any outdated Jacobian, or after lg_solver_refresh_jacobian);
 *  - a snapshot that reproduces the continuation bit for bit without
 *    CVODE's internals (which its API does not expose): the restart point
 *    and the t_stop of every advance call since it.  Restoring one replays
 *    those calls from the restart point (lazily, at the next advance call,
 *    so that the caller has restored its own model state first); a
 *    restart, which every event makes, empties the list.  The cost of a
 *    restore is the integration since the last restart.
 *  - nx == 0 keeps the code below (time in segments, indicators of t). */
#ifdef LG_USE_CVODE
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#define CV_SNAP_TAG (-2.0)
/* CVODE is given CV_TOL times the tolerances, as ROS34PW2 asks for W_TOL of them: at the
 * tolerance itself its global errors were 3-10 times those of the Rosenbrock methods (the
 * cases of tests/solver/test_solver.c, bouncing ball and stick-slip FMUs against rumoca at
 * 1e-9); 1/4 costs 20 % more steps on AntiSkidLanding (1320 -> 1619) */
#define CV_TOL 0.25
#define CV_SNAP_SCALARS 8

struct lg_cv {
    SUNContext ctx;
    void *mem;
    N_Vector y, tmp, ewt, atol;
    SUNMatrix A;
    SUNLinearSolver LS;
    int created;            /* CVodeInit done */
    int pending;            /* replay the log at the next advance */
    int replaying;
    double t0;              /* restart point */
    double *x0;
    double *log;            /* (t_stop, horizon) of each advance since the restart */
    long nlog, caplog;
    long base_steps, base_rej, base_lu; /* counters of CVODE before its last ReInit */
    double horizon;         /* lg_solver_set_horizon (NaN: none) */
    double t_fail;          /* time of the last rhs failure */
    int jvalid;             /* s->J holds a Jacobian of this run */
    int reuse_j;            /* the first setup after the restart keeps s->J */
    double *J0;             /* s->J at the restart (the snapshot replays from it) */
    int j0valid;            /* J0 holds a Jacobian: the restart reuses it */
    int dky_ok;             /* tmp holds the state at dky_t from the current polynomial */
    double dky_t;
};


/* The linear solver behind CVODE: I - gamma J of these models is sparse (a few nonzeros
 * per row), so its LU is computed by lu_factor above (partial pivoting; it skips zero
 * multipliers, so its cost follows the fill, not n^3) and the factors are kept in
 * compressed rows: a solve costs the nonzeros of L and U, not n^2.  (SUNDIALS' dense
 * solver spent 70 % of AntiSkidLanding's CS time in its O(n^3) factorisation and O(n^2)
 * solves with 64 states.) */
typedef struct {
    int n;
    double *lu;            /* row-major LU (lu_factor) */
    int *piv;
    int *lp, *up;          /* row starts (n + 1) of L (strictly lower) and U (upper, diagonal first) */
    int *li, *ui;          /* column indices */
    double *lv, *uv;       /* values (the diagonal of U stored as its inverse) */
    long last;
    /* the structure of I - gamma J when J has the solver's sparsity pattern (cv_linsys):
     * per column the rows of the pattern and the diagonal (cb0, W words a column; cb: the
     * copy lu_factor_cols fills in), and the pattern's entries by rows (jp row starts, jc
     * columns); NULL: dense */
    uint64_t *cb0, *cb;
    int W, *jp, *jc;
    int *iw;               /* 2 n ints of scratch */
    const unsigned char *from; /* the pattern cb0 was built from */
    int structured;        /* this setup: cv_linsys wrote I - gamma J from the structure */
} lg_ls;

static SUNLinearSolver_Type lg_ls_type(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_DIRECT; }
static SUNLinearSolver_ID lg_ls_id(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_CUSTOM; }
static int lg_ls_init(SUNLinearSolver S) { ((lg_ls *)S->content)->last = 0; return SUNLS_SUCCESS; }
static sunindextype lg_ls_lastflag(SUNLinearSolver S) { return (sunindextype)((lg_ls *)S->content)->last; }

/* (L->lu holds I - gamma J, row-major, written by cv_linsys: A is a 1 x 1 placeholder) */
static int lg_ls_setup(SUNLinearSolver S, SUNMatrix A) {
    lg_ls *L = (lg_ls *)S->content;
    int n = L->n, i, j, nl = 0, nu = 0;
    int rc;
    (void)A;
    if (L->structured) {
        memcpy(L->cb, L->cb0, (size_t)n * (size_t)L->W * sizeof(uint64_t));
        rc = lu_factor_cols(L->lu, n, L->piv, L->cb, L->W, L->iw);
    } else {
        rc = lu_factor(L->lu, n, L->piv);
    }
    if (rc) { L->last = 1; return SUNLS_LUFACT_FAIL; }
    if (L->structured) {
        /* the compressed rows from the structure lu_factor_cols left in cb: by columns in
         * increasing order, so each row lists its columns in increasing order as below */
        int *cl = L->iw, *cu = L->iw + n, w, W = L->W;
        for (i = 0; i < n; i++) cl[i] = cu[i] = 0;
        for (j = 0; j < n; j++)
            for (w = 0; w < W; w++) {
                uint64_t bits = L->cb[(size_t)j * W + w];
                while (bits) {
                    i = w * 64 + ctz64(bits);
                    bits &= bits - 1;
                    if (i != j && L->lu[(size_t)i * n + j] != 0.0) { if (i > j) cl[i]++; else cu[i]++; }
                }
            }
        for (i = 0; i < n; i++) {
            L->lp[i] = nl; nl += cl[i]; cl[i] = L->lp[i];
            L->up[i] = nu; L->ui[nu] = i; L->uv[nu] = 1.0 / L->lu[(size_t)i * n + i];
            nu += 1 + cu[i]; cu[i] = L->up[i] + 1;
        }
        for (j = 0; j < n; j++)
            for (w = 0; w < W; w++) {
                uint64_t bits = L->cb[(size_t)j * W + w];
                while (bits) {
                    double v;
                    i = w * 64 + ctz64(bits);
                    bits &= bits - 1;
                    v = L->lu[(size_t)i * n + j];
                    if (i == j || v == 0.0) continue;
                    if (i > j) { L->li[cl[i]] = j; L->lv[cl[i]++] = v; }
                    else { L->ui[cu[i]] = j; L->uv[cu[i]++] = v; }
                }
            }
        L->lp[n] = nl;
        L->up[n] = nu;
        L->last = 0;
        return SUNLS_SUCCESS;
    }
    for (i = 0; i < n; i++) {
        const double *row = L->lu + (size_t)i * n;
        L->lp[i] = nl;
        for (j = 0; j < i; j++)
            if (row[j] != 0.0) { L->li[nl] = j; L->lv[nl++] = row[j]; }
        L->up[i] = nu;
        L->ui[nu] = i; L->uv[nu++] = 1.0 / row[i];
        for (j = i + 1; j < n; j++)
            if (row[j] != 0.0) { L->ui[nu] = j; L->uv[nu++] = row[j]; }
    }
    L->lp[n] = nl;
    L->up[n] = nu;
    L->last = 0;
    return SUNLS_SUCCESS;
}

static int lg_ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector xv, N_Vector bv, realtype tol) {
    lg_ls *L = (lg_ls *)S->content;
    int n = L->n, i, k;
    double *x = N_VGetArrayPointer(xv);
    (void)A; (void)tol;
    if (xv != bv) memcpy(x, N_VGetArrayPointer(bv), (size_t)n * sizeof(double));
    for (i = 0; i < n; i++) {
        int p = L->piv[i];
        if (p != i) { double tmp = x[i]; x[i] = x[p]; x[p] = tmp; }
    }
    for (i = 1; i < n; i++) {
        double sum = x[i];
        for (k = L->lp[i]; k < L->lp[i + 1]; k++) sum -= L->lv[k] * x[L->li[k]];
        x[i] = sum;
    }
    for (i = n - 1; i >= 0; i--) {
        double sum = x[i];
        for (k = L->up[i] + 1; k < L->up[i + 1]; k++) sum -= L->uv[k] * x[L->ui[k]];
        x[i] = sum * L->uv[L->up[i]];
    }
    L->last = 0;
    return SUNLS_SUCCESS;
}

static int lg_ls_free(SUNLinearSolver S) {
    lg_ls *L;
    if (!S) return SUNLS_SUCCESS;
    L = (lg_ls *)S->content;
    if (L) {
        free(L->lu); free(L->piv); free(L->lp); free(L->up);
        free(L->li); free(L->ui); free(L->lv); free(L->uv);
        free(L->cb0); free(L->cb); free(L->jp); free(L->jc); free(L->iw);
        free(L);
    }
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

static SUNLinearSolver lg_ls_new(int n, SUNContext ctx) {
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    lg_ls *L;
    size_t nn = (size_t)n * (size_t)n;
    if (!S) return NULL;
    S->ops->gettype = lg_ls_type;
    S->ops->getid = lg_ls_id;
    S->ops->initialize = lg_ls_init;
    S->ops->setup = lg_ls_setup;
    S->ops->solve = lg_ls_solve;
    S->ops->lastflag = lg_ls_lastflag;
    S->ops->free = lg_ls_free;
    L = (lg_ls *)calloc(1, sizeof *L);
    S->content = L;
    if (!L) { lg_ls_free(S); return NULL; }
    L->n = n;
    L->lu = (double *)malloc(nn * sizeof(double));
    L->lv = (double *)malloc(nn * sizeof(double));
    L->uv = (double *)malloc(nn * sizeof(double));
    L->li = (int *)malloc(nn * sizeof(int));
    L->ui = (int *)malloc(nn * sizeof(int));
    L->piv = (int *)malloc((size_t)n * sizeof(int));
    L->lp = (int *)malloc(((size_t)n + 1) * sizeof(int));
    L->up = (int *)malloc(((size_t)n + 1) * sizeof(int));
    if (!L->lu || !L->lv || !L->uv || !L->li || !L->ui || !L->piv || !L->lp || !L->up) {
        lg_ls_free(S);
        return NULL;
    }
    return S;
}

/* The serial vector operations CVODE spends its time in, as our own loops.  Debian's
 * libsundials_cvode.a (6.4.1) is compiled without optimisation (every loop index and pointer
 * goes through the stack): on DropTestMonolithic (4 states) its N_VLinearSum alone was 31 % of
 * the CS run's instructions (callgrind), 118 instructions for a sum of 4 elements.  Each
 * operation below does the arithmetic of the serial vector's operation (and, for the fused
 * ones, of CVODE's fallback when they are off, which the serial vector has by default) in the
 * same order with the same special cases, so the results are the same to the bit: z = a x + b y
 * is a (x + y) when a == b and a (x - y) when a == -b (neither +-1), and a x + b y otherwise
 * (a coefficient +-1 multiplies exactly). */
#define LV_N(v) ((int)NV_LENGTH_S(v))
#define LV_D(v) NV_DATA_S(v)

static void lv_linearsum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
    const double *xd = LV_D(x), *yd = LV_D(y);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    int unit = a == 1.0 || a == -1.0 || b == 1.0 || b == -1.0;
    if (!unit && a == b)
        for (i = 0; i < n; i++) zd[i] = a * (xd[i] + yd[i]);
    else if (!unit && a == -b)
        for (i = 0; i < n; i++) zd[i] = a * (xd[i] - yd[i]);
    else
        for (i = 0; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}

static void lv_const(realtype c, N_Vector z) {
    double *zd = LV_D(z);
    int i, n = LV_N(z);
    for (i = 0; i < n; i++) zd[i] = c;
}

static void lv_prod(N_Vector x, N_Vector y, N_Vector z) {
    const double *xd = LV_D(x), *yd = LV_D(y);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) zd[i] = xd[i] * yd[i];
}

static void lv_div(N_Vector x, N_Vector y, N_Vector z) {
    const double *xd = LV_D(x), *yd = LV_D(y);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) zd[i] = xd[i] / yd[i];
}

static void lv_scale(realtype c, N_Vector x, N_Vector z) {
    const double *xd = LV_D(x);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) zd[i] = c * xd[i];
}

static void lv_abs(N_Vector x, N_Vector z) {
    const double *xd = LV_D(x);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) zd[i] = fabs(xd[i]);
}

static void lv_inv(N_Vector x, N_Vector z) {
    const double *xd = LV_D(x);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) zd[i] = 1.0 / xd[i];
}

static void lv_addconst(N_Vector x, realtype b, N_Vector z) {
    const double *xd = LV_D(x);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) zd[i] = xd[i] + b;
}

static realtype lv_wsqrsum(N_Vector x, N_Vector w) {
    const double *xd = LV_D(x), *wd = LV_D(w);
    double sum = 0.0;
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) {
        double p = xd[i] * wd[i];
        sum += p * p;
    }
    return sum;
}

static realtype lv_wrmsnorm(N_Vector x, N_Vector w) {
    double q = lv_wsqrsum(x, w) / (double)LV_N(x);
    return q <= 0.0 ? 0.0 : sqrt(q);
}

static realtype lv_maxnorm(N_Vector x) {
    const double *xd = LV_D(x);
    double m = 0.0;
    int i, n = LV_N(x);
    for (i = 0; i < n; i++)
        if (fabs(xd[i]) > m) m = fabs(xd[i]);
    return m;
}

static realtype lv_min(N_Vector x) {
    const double *xd = LV_D(x);
    double m = xd[0];
    int i, n = LV_N(x);
    for (i = 1; i < n; i++)
        if (xd[i] < m) m = xd[i];
    return m;
}

static void lv_compare(realtype c, N_Vector x, N_Vector z) {
    const double *xd = LV_D(x);
    double *zd = LV_D(z);
    int i, n = LV_N(x);
    for (i = 0; i < n; i++) zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0;
}

/* z = sum c[k] X[k], as the fallback: z = c[0] X[0], then z += c[k] X[k] vector by vector
 * (the same result also when z is one of the X[k]) */
static int lv_linearcombination(int nv, realtype *c, N_Vector *X, N_Vector z) {
    double *zd = LV_D(z);
    int i, k, n = LV_N(z);
    const double *xd = LV_D(X[0]);
    for (i = 0; i < n; i++) zd[i] = c[0] * xd[i];
    for (k = 1; k < nv; k++) {
        xd = LV_D(X[k]);
        for (i = 0; i < n; i++) zd[i] = c[k] * xd[i] + zd[i];
    }
    return 0;
}

/* Z[k] = a[k] x + Y[k] */
static int lv_scaleaddmulti(int nv, realtype *a, N_Vector x, N_Vector *Y, N_Vector *Z) {
    const double *xd = LV_D(x);
    int i, k, n = LV_N(x);
    for (k = 0; k < nv; k++) {
        const double *yd = LV_D(Y[k]);
        double *zd = LV_D(Z[k]);
        for (i = 0; i < n; i++) zd[i] = a[k] * xd[i] + yd[i];
    }
    return 0;
}

/* on a vector CVODE clones its own from (the clones copy the operations) */
static void lv_install(N_Vector v) {
    N_Vector_Ops o = v->ops;
    o->nvlinearsum = lv_linearsum;
    o->nvconst = lv_const;
    o->nvprod = lv_prod;
    o->nvdiv = lv_div;
    o->nvscale = lv_scale;
    o->nvabs = lv_abs;
    o->nvinv = lv_inv;
    o->nvaddconst = lv_addconst;
    o->nvwrmsnorm = lv_wrmsnorm;
    o->nvwsqrsumlocal = lv_wsqrsum;
    o->nvmaxnorm = lv_maxnorm;
    o->nvmaxnormlocal = lv_maxnorm;
    o->nvmin = lv_min;
    o->nvminlocal = lv_min;
    o->nvcompare = lv_compare;
    o->nvlinearcombination = lv_linearcombination;
    o->nvscaleaddmulti = lv_scaleaddmulti;
}

static int check_roots(lg_solver *s, double tb, double *x, int *root_dir);
static int ind_at(lg_solver *s, double t, double *z);

static int cv_on(const lg_solver *s) { return s->method == LG_SOLVER_CVODE && s->cv && s->nx > 0; }

static int cv_rhs(realtype t, N_Vector y, N_Vector yd, void *ud) {
    lg_solver *s = (lg_solver *)ud;
    int rc = call_f(s, t, N_VGetArrayPointer(y), N_VGetArrayPointer(yd));
    if (rc != 0) {
        /* recoverable: CVODE retries with a smaller step.  Unless the front does not get past
         * the failures (a region where the rhs fails ahead: CVODE would creep toward it in
         * ever smaller steps): then fatal after MAX_REJECT failures. */
        s->last_rhs_rc = rc;
        s->cv->t_fail = t;
        return ++s->rhs_fail_streak > MAX_REJECT ? -1 : 1;
    }
    if (s->rhs_fail_streak > 0) {
        realtype tn = t;
        CVodeGetCurrentTime(s->cv->mem, &tn);
        if (tn > s->cv->t_fail) s->rhs_fail_streak = 0;
    }
    return 0;
}

static void cv_err(int code, const char *module, const char *function, char *msg, void *ud) {
    lg_solver *s = (lg_solver *)ud;
    (void)module;
    if (code < 0) set_msg(s, "CVODE %s: %s", function, msg);
}

/* difference-quotient Jacobian by column groups (CVODE's increments:
 * max(sqrt(eps)|y_j|, minInc/ewt_j), minInc = 1000 |h| eps N ||f||), or the
 * analytic callback, into s->J (row-major); a failing perturbed evaluation is
 * retried with the opposite increment */
static int cv_jac(lg_solver *s, realtype t, N_Vector yv, N_Vector fy, N_Vector t1) {
    const double *y = N_VGetArrayPointer(yv), *f0 = N_VGetArrayPointer(fy);
    int n = s->nx, i;
    double h = 0.0, fnorm, mininc;
    s->st.n_jac++;
    if (s->jac) {
        if (s->jac(s->user, t, y, s->J) != 0) return 1;
        for (i = 0; i < n * n; i++)
            if (!finite_d(s->J[i])) return 1; /* the callback's values are checked */
        return 0;
    }
    CVodeGetCurrentStep(s->cv->mem, &h);
    CVodeGetErrWeights(s->cv->mem, t1);
    fnorm = N_VWrmsNorm(fy, t1);
    mininc = (fnorm != 0.0) ? 1000.0 * fabs(h) * DBL_EPSILON * n * fnorm : 1.0;
    return dq_jacobian(s, t, y, f0, N_VGetArrayPointer(t1), mininc, s->xi, s->J) != 0 ? 1 : 0;
}

/* 1 when J has the solver's sparsity pattern (difference quotients by column groups, which
 * store zeros outside it; not the analytic callback), with the structure of lu_factor_cols
 * built (once, for that pattern); 0: the dense factorization */
static int lg_ls_structure(lg_ls *L, const lg_solver *s) {
    int n = s->nx, i, j, q = 0;
    if (!s->pattern || s->ngroups <= 0 || s->ngroups == n || s->jac) return 0;
    if (L->cb0 && L->from == s->pattern) return 1;
    free(L->cb0); free(L->cb); free(L->jp); free(L->jc); free(L->iw);
    L->from = NULL;
    L->W = (n + 63) / 64;
    L->cb0 = (uint64_t *)calloc((size_t)n * (size_t)L->W, sizeof(uint64_t));
    L->cb = (uint64_t *)calloc((size_t)n * (size_t)L->W, sizeof(uint64_t));
    L->jp = (int *)malloc(((size_t)n + 1) * sizeof(int));
    L->jc = (int *)malloc((size_t)n * (size_t)n * sizeof(int));
    L->iw = (int *)malloc(2 * (size_t)n * sizeof(int));
    if (!L->cb0 || !L->cb || !L->jp || !L->jc || !L->iw) {
        free(L->cb0); free(L->cb); free(L->jp); free(L->jc); free(L->iw);
        L->cb0 = L->cb = NULL; L->jp = L->jc = L->iw = NULL;
        return 0;
    }
    for (i = 0; i < n; i++) {
        L->jp[i] = q;
        for (j = 0; j < n; j++)
            if (s->pattern[(size_t)i * n + j] || i == j) {
                L->jc[q++] = j;
                L->cb0[(size_t)j * L->W + i / 64] |= (uint64_t)1 << (i % 64);
            }
    }
    L->jp[n] = q;
    L->from = s->pattern;
    return 1;
}

/* CVODE's linear system I - gamma J (CVodeSetLinSysFn): the Jacobian kept in s->J between
 * refreshes (jok: CVODE's reuse rules) and I - gamma J written row-major straight into the
 * buffer lg_ls_setup factors.  The same values as CVODE's own linear system function, without
 * its copies of two dense n x n matrices per setup (saved J -> A, A -> the row-major buffer:
 * on AntiSkidLanding, 64 states, about a sixth of the solver's time) */
static int cv_linsys(realtype t, N_Vector yv, N_Vector fy, SUNMatrix A, booleantype jok,
                     booleantype *jcur, realtype gamma, void *ud, N_Vector t1, N_Vector t2, N_Vector t3) {
    lg_solver *s = (lg_solver *)ud;
    lg_ls *L = (lg_ls *)s->cv->LS->content;
    int n = s->nx, i;
    size_t k, nn = (size_t)n * (size_t)n;
    (void)A; (void)t2; (void)t3;
    if (!jok && s->cv->reuse_j && s->cv->jvalid) {
        /* the first setup after a restart (CVODE asks for a new Jacobian there): the kept one.
         * *jcur = false tells CVODE it is not current: a Newton iteration that does not
         * converge calls this again with jok false and gets a new one, without a smaller step */
        *jcur = SUNFALSE;
    } else if (!jok) {
        if (cv_jac(s, t, yv, fy, t1) != 0) return 1;
        s->cv->jvalid = 1;
        *jcur = SUNTRUE;
    } else {
        *jcur = SUNFALSE;
    }
    s->cv->reuse_j = 0;
    L->structured = lg_ls_structure(L, s);
    if (L->structured) {
        /* J is zero outside its pattern (dq_jacobian with column groups): I - gamma J from the
         * pattern's entries */
        int q;
        memset(L->lu, 0, nn * sizeof(double));
        for (i = 0; i < n; i++)
            for (q = L->jp[i]; q < L->jp[i + 1]; q++) {
                k = (size_t)i * n + (size_t)L->jc[q];
                L->lu[k] = -gamma * s->J[k];
            }
    } else {
        for (k = 0; k < nn; k++) L->lu[k] = -gamma * s->J[k];
    }
    for (i = 0; i < n; i++) L->lu[(size_t)i * n + i] += 1.0;
    return 0;
}

static void cv_free(lg_solver *s) {
    struct lg_cv *cv = s->cv;
    if (!cv) return;
    if (cv->mem) CVodeFree(&cv->mem);
    if (cv->LS) SUNLinSolFree(cv->LS);
    if (cv->A) SUNMatDestroy(cv->A);
    if (cv->y) N_VDestroy(cv->y);
    if (cv->tmp) N_VDestroy(cv->tmp);
    if (cv->ewt) N_VDestroy(cv->ewt);
    if (cv->atol) N_VDestroy(cv->atol);
    if (cv->ctx) SUNContext_Free(&cv->ctx);
    free(cv->x0); free(cv->J0); free(cv->log);
    free(cv);
    s->cv = NULL;
}

static int cv_alloc(lg_solver *s) {
    struct lg_cv *cv;
    int n = s->nx;
    if (s->cv) return 0;
    if (n <= 0) return 0; /* nx == 0: time segments below, no CVODE */
    cv = (struct lg_cv *)calloc(1, sizeof *cv);
    if (!cv) return -1;
    s->cv = cv;
    if (SUNContext_Create(NULL, &cv->ctx) != 0) { cv_free(s); return -1; }
    cv->y = N_VNew_Serial(n, cv->ctx);
    cv->tmp = N_VNew_Serial(n, cv->ctx);
    cv->ewt = N_VNew_Serial(n, cv->ctx);
    cv->atol = N_VNew_Serial(n, cv->ctx);
    cv->x0 = alloc_d(n);
    cv->J0 = alloc_d(n * n);
    cv->horizon = NAN;
    cv->mem = CVodeCreate(CV_BDF, cv->ctx);
    if (!cv->y || !cv->tmp || !cv->ewt || !cv->atol || !cv->x0 || !cv->J0 || !cv->mem) {
        cv_free(s);
        return -1;
    }
    if (!getenv("LG_CVODE_SERIAL_OPS")) { /* (set: SUNDIALS' own operations, for comparison) */
        lv_install(cv->y);
        lv_install(cv->tmp);
        lv_install(cv->ewt);
        lv_install(cv->atol);
    }
    return 0;
}

/* create (first time) or restart CVODE at (t, x), with the current settings */
static int cv_restart(lg_solver *s, double t, const double *x) {
    struct lg_cv *cv = s->cv;
    int i, n = s->nx, flag;
    double *yv = N_VGetArrayPointer(cv->y), *av = N_VGetArrayPointer(cv->atol);
    for (i = 0; i < n; i++) { yv[i] = x ? x[i] : 0.0; av[i] = s->atol[i]; }
    cv->dky_ok = 0;
    if (!cv->created) {
        flag = CVodeInit(cv->mem, cv_rhs, t, cv->y);
        if (flag == CV_SUCCESS) flag = CVodeSetUserData(cv->mem, s);
        if (flag == CV_SUCCESS) flag = CVodeSetErrHandlerFn(cv->mem, cv_err, s);
        if (flag == CV_SUCCESS) {
            cv->A = SUNDenseMatrix(1, 1, cv->ctx); /* a placeholder: cv_linsys writes the LU buffer */
            cv->LS = cv->A ? lg_ls_new(n, cv->ctx) : NULL;
            flag = cv->LS ? CVodeSetLinearSolver(cv->mem, cv->LS, cv->A) : -1;
        }
        if (flag == CV_SUCCESS) flag = CVodeSetLinSysFn(cv->mem, cv_linsys);
        if (flag != CV_SUCCESS) {
            if (!s->msg[0]) set_msg(s, "CVODE could not be set up (flag %d)", flag);
            return -1;
        }
        cv->created = 1;
    } else {
        long v = 0;
        CVodeGetNumSteps(cv->mem, &v); cv->base_steps += v;
        CVodeGetNumErrTestFails(cv->mem, &v); cv->base_rej += v;
        CVodeGetNumNonlinSolvConvFails(cv->mem, &v); cv->base_rej += v;
        CVodeGetNumLinSolvSetups(cv->mem, &v); cv->base_lu += v;
        flag = CVodeReInit(cv->mem, t, cv->y);
        if (flag != CV_SUCCESS) return -1;
    }
    N_VScale(CV_TOL, cv->atol, cv->atol);
    CVodeSVtolerances(cv->mem, CV_TOL * s->rtol, cv->atol);
    CVodeSetMaxStep(cv->mem, s->hmax > 0.0 ? s->hmax : 0.0);
    CVodeSetInitStep(cv->mem, s->hinit_user > 0.0 ? s->hinit_user : 0.0);
    cv->reuse_j = cv->j0valid;
    CVodeSetMaxNumSteps(cv->mem, s->max_steps);
    /* the right-hand sides are non-smooth (orifices, friction, tables): more error-test and
     * convergence failures per step than CVODE's 7 and 10 before giving up (AntiSkidLanding
     * with slip set point 0.10 stopped at t = 5.85 s with h = 5e-6 after 7) */
    CVodeSetMaxErrTestFails(cv->mem, MAX_REJECT);
    CVodeSetMaxConvFails(cv->mem, MAX_REJECT);
    return 0;
}

static void cv_reset(lg_solver *s, double t, const double *x) {
    struct lg_cv *cv = s->cv;
    int i;
    /* the Jacobian of the last run carries over a restart at the current time (an event, an
     * input change: see cv_linsys), not a restart elsewhere; the snapshot keeps it, so that a
     * replay starts from the same matrix */
    if (!cv->replaying) cv->j0valid = cv->jvalid && s->initialized && t == s->tcur;
    s->st.n_resets++;
    s->msg[0] = '\0';
    s->last_rhs_rc = 0;
    s->rhs_fail_streak = 0;
    s->initialized = 0;
    cv->pending = 0;
    cv->nlog = 0;
    cv->t0 = t;
    if (cv->j0valid && !cv->replaying) memcpy(cv->J0, s->J, (size_t)s->nx * (size_t)s->nx * sizeof(double));
    for (i = 0; i < s->nx; i++) { cv->x0[i] = x ? x[i] : 0.0; s->y[i] = cv->x0[i]; }
    s->tcur = t;
    s->t = t;
    s->tprev = t;
    s->have_interp = 0;
    s->z_fresh = 0;
    if (cv_restart(s, t, cv->x0) != 0) return;
    if (s->nz > 0) {
        if (call_g(s, t, s->y, s->zcur) != 0) {
            set_msg(s, "event indicator evaluation failed at t=%.17g (reset)", t);
            return;
        }
        s->z_fresh = 1;
    }
    s->initialized = 1;
}

/* state at t within the last step [tprev, t] from CVODE's interpolating polynomial.  The last
 * one is kept until the next step or restart: a communication point inside a step is
 * interpolated for its indicators (check_roots) and again as the state the advance returns
 * (DropTest: 11 % of the CS run's instructions in CVodeGetDky, half of them repeats) */
static void cv_interp(const lg_solver *s, double t, double *out) {
    struct lg_cv *cv = s->cv;
    if (!(cv->dky_ok && cv->dky_t == t)) {
        if (CVodeGetDky(cv->mem, t, 0, cv->tmp) != CV_SUCCESS) {
            memcpy(out, s->y, (size_t)s->nx * sizeof(double));
            return;
        }
        cv->dky_ok = 1;
        cv->dky_t = t;
    }
    memcpy(out, N_VGetArrayPointer(cv->tmp), (size_t)s->nx * sizeof(double));
}

/* one advance call on CVODE (no log): CVODE steps (CV_ONE_STEP, up to horizon when it lies
 * beyond t_stop, else to t_stop) and the roots of each step by check_roots on CVODE's
 * interpolating polynomial, the same root finding and indicator rules as the Rosenbrock
 * methods (a zero reference, the right end of the bracket) */
static int cv_advance_raw(lg_solver *s, double t_stop, double horizon, double *x, int *root_dir) {
    struct lg_cv *cv = s->cv;
    long steps = 0;
    int i, rc;
    if (root_dir)
        for (i = 0; i < s->nz; i++) root_dir[i] = 0;
    if (s->nz > 0 && !s->z_fresh && ind_at(s, s->tcur, s->zcur)) return LG_SOLVER_ERROR;
    s->z_fresh = 0;
    for (;;) {
        long nst = 0;
        if (s->tcur >= t_stop) {
            if (x) interp(s, t_stop, x);
            s->tcur = t_stop;
            return LG_SOLVER_OK;
        }
        if (s->tcur < s->t) {
            rc = check_roots(s, s->t < t_stop ? s->t : t_stop, x, root_dir);
            if (rc != LG_SOLVER_OK) return rc;
            continue;
        }
        if (++steps > s->max_steps) {
            set_msg(s, "too many steps (%ld) in one advance call at t=%.17g", s->max_steps, s->t);
            return LG_SOLVER_ERROR;
        }
        memcpy(s->yprev, s->y, (size_t)s->nx * sizeof(double));
        s->tprev = s->t;
        CVodeGetNumSteps(cv->mem, &nst);
        if (nst == 0 && t_stop - s->t <= 64.0 * DBL_EPSILON * dmax(fabs(s->t), 1e-3)) {
            /* a sliver below any step CVODE takes (a time event a few ulps after a
             * restart): one explicit Euler step, then a restart there (a replay repeats it) */
            rc = call_f(s, s->t, s->y, s->ft);
            if (rc != 0) {
                char b[64];
                set_msg(s, "rhs failed at t=%.17g (%s)", s->t, rc_text(rc, b, sizeof b));
                return LG_SOLVER_ERROR;
            }
            for (i = 0; i < s->nx; i++) s->y[i] += (t_stop - s->t) * s->ft[i];
            s->t = t_stop;
            s->have_interp = 0;
            s->st.n_steps++;
            if (cv_restart(s, t_stop, s->y) != 0) return LG_SOLVER_ERROR;
        } else {
            realtype tret = s->t, tlim = horizon > t_stop ? horizon : t_stop;
            int flag;
            CVodeSetStopTime(cv->mem, tlim > DBL_MAX ? DBL_MAX : tlim);
            cv->dky_ok = 0;
            /* (tout = t_stop: CVODE's first step after a restart is estimated for it) */
            flag = CVode(cv->mem, t_stop, cv->y, &tret, CV_ONE_STEP);
            if (flag < 0) {
                if (s->last_rhs_rc) {
                    char b[64], m[sizeof s->msg];
                    memcpy(m, s->msg, sizeof m);
                    set_msg(s, "rhs failed near t=%.17g (%s): %s", (double)tret, rc_text(s->last_rhs_rc, b, sizeof b), m);
                } else if (!s->msg[0]) {
                    set_msg(s, "CVODE failed (flag %d) at t=%.17g", flag, (double)tret);
                }
                return LG_SOLVER_ERROR;
            }
            memcpy(s->y, N_VGetArrayPointer(cv->y), (size_t)s->nx * sizeof(double));
            s->t = tret;
            s->have_interp = 1;
        }
    }
}

/* re-run the advance calls since the restart of a restored snapshot */
static int cv_replay(lg_solver *s) {
    struct lg_cv *cv = s->cv;
    long k, n = cv->nlog;
    double tcur = s->tcur;
    cv->jvalid = cv->j0valid;
    if (cv->j0valid) memcpy(s->J, cv->J0, (size_t)s->nx * (size_t)s->nx * sizeof(double));
    cv->replaying = 1;
    cv_reset(s, cv->t0, cv->x0); /* (empties the log: its entries stay in the array) */
    if (!s->initialized) { cv->replaying = 0; return LG_SOLVER_ERROR; }
    cv->nlog = n;
    for (k = 0; k < n; k++) {
        int rc = cv_advance_raw(s, cv->log[2 * k], cv->log[2 * k + 1], NULL, NULL);
        if (rc == LG_SOLVER_ERROR) { cv->replaying = 0; return rc; }
    }
    cv->replaying = 0;
    if (s->tcur != tcur) {
        set_msg(s, "restored solver state: the replay reached t=%.17g, not %.17g", s->tcur, tcur);
        return LG_SOLVER_ERROR;
    }
    return LG_SOLVER_OK;
}

static int cv_advance(lg_solver *s, double t_stop, double *t_reached, double *x, int *root_dir) {
    struct lg_cv *cv = s->cv;
    int rc;
    s->msg[0] = '\0';
    s->last_rhs_rc = 0;
    if (cv->pending && cv_replay(s) != LG_SOLVER_OK) return LG_SOLVER_ERROR;
    if (cv->nlog == cv->caplog) {
        long cap = cv->caplog ? 2 * cv->caplog : 64;
        double *nl = (double *)realloc(cv->log, 2 * (size_t)cap * sizeof(double));
        if (!nl) { set_msg(s, "out of memory"); return LG_SOLVER_ERROR; }
        cv->log = nl;
        cv->caplog = cap;
    }
    cv->log[2 * cv->nlog] = t_stop;
    cv->log[2 * cv->nlog + 1] = cv->horizon;
    cv->nlog++;
    rc = cv_advance_raw(s, t_stop, cv->horizon, x, root_dir);
    if (rc != LG_SOLVER_ERROR && t_reached) *t_reached = s->tcur;
    return rc;
}

static void cv_stats(const lg_solver *s, lg_solver_stats *st) {
    struct lg_cv *cv = s->cv;
    long v = 0;
    double h = 0.0;
    if (!cv->created) return;
    CVodeGetNumSteps(cv->mem, &v); st->n_steps += cv->base_steps + v;
    CVodeGetNumErrTestFails(cv->mem, &v); st->n_rejected += cv->base_rej + v;
    CVodeGetNumNonlinSolvConvFails(cv->mem, &v); st->n_rejected += v;
    CVodeGetNumLinSolvSetups(cv->mem, &v); st->n_lu += cv->base_lu + v;
    if (CVodeGetLastStep(cv->mem, &h) == CV_SUCCESS) st->h_last = h;
    if (CVodeGetCurrentStep(cv->mem, &h) == CV_SUCCESS) st->h_next = h;
}

static size_t cv_state_size(const lg_solver *s) {
    return (size_t)CV_SNAP_SCALARS + 2 * (size_t)s->nx + 2 * (size_t)s->cv->nlog +
           (s->cv->j0valid ? (size_t)s->nx * (size_t)s->nx : 0);
}

static void cv_state_get(const lg_solver *s, double *b) {
    struct lg_cv *cv = s->cv;
    *b++ = (double)s->nx;
    *b++ = (double)s->nz;
    *b++ = CV_SNAP_TAG;
    *b++ = (double)s->initialized;
    *b++ = s->tcur;
    *b++ = cv->t0;
    *b++ = (double)cv->nlog;
    *b++ = (double)cv->j0valid;
    memcpy(b, cv->x0, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(b, s->y, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(b, cv->log, 2 * (size_t)cv->nlog * sizeof(double)); b += 2 * cv->nlog;
    if (cv->j0valid) memcpy(b, cv->J0, (size_t)s->nx * (size_t)s->nx * sizeof(double));
}

static int cv_state_set(lg_solver *s, const double *b, size_t n) {
    struct lg_cv *cv = s->cv;
    long nlog;
    int j0;
    size_t nn = (size_t)s->nx * (size_t)s->nx;
    if (n < (size_t)CV_SNAP_SCALARS + 2 * (size_t)s->nx) return -1;
    if (b[0] != (double)s->nx || b[1] != (double)s->nz || b[2] != CV_SNAP_TAG) return -1;
    nlog = (long)b[6];
    j0 = b[7] != 0.0;
    if (nlog < 0 || n != (size_t)CV_SNAP_SCALARS + 2 * (size_t)s->nx + 2 * (size_t)nlog + (j0 ? nn : 0)) return -1;
    if (nlog > cv->caplog) {
        double *nl = (double *)realloc(cv->log, 2 * (size_t)nlog * sizeof(double));
        if (!nl) return -1;
        cv->log = nl;
        cv->caplog = nlog;
    }
    s->initialized = (int)b[3];
    s->tcur = b[4];
    s->t = s->tcur;
    cv->t0 = b[5];
    cv->nlog = nlog;
    b += CV_SNAP_SCALARS;
    memcpy(cv->x0, b, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(s->y, b, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(cv->log, b, 2 * (size_t)nlog * sizeof(double)); b += 2 * nlog;
    cv->j0valid = j0;
    if (j0) memcpy(cv->J0, b, nn * sizeof(double));
    cv->dky_ok = 0;
    cv->pending = s->initialized;
    s->msg[0] = '\0';
    return 0;
}
#endif /* LG_USE_CVODE */

lg_solver *lg_solver_new(int nx, int nz, lg_rhs_fn f, lg_ind_fn g, void *user,
                         double rtol, double atol) {
    lg_solver *s;
    int i, ok = 1;
    if (nx < 0 || nz < 0 || (nx > 0 && !f) || (nz > 0 && !g)) return NULL;
    if (!(rtol > 0.0) || !(atol > 0.0)) return NULL;
    s = (lg_solver *)calloc(1, sizeof *s);
    if (!s) return NULL;
    s->nx = nx;
    s->nz = nz;
    s->f = f;
    s->g = g;
    s->user = user;
    s->rtol = rtol;
    s->hmax = 0.0;
    s->hinit_user = 0.0;
    s->max_steps = 200000L;
    s->method = LG_SOLVER_ROS34PW2;
#define AL(p, n) do { (p) = alloc_d(n); if (!(p)) ok = 0; } while (0)
    AL(s->atol, nx);
    AL(s->y, nx);
    AL(s->yprev, nx);
    AL(s->q1, nx);
    AL(s->q2, nx);
    for (i = 0; i < 6; i++) AL(s->k[i], nx);
    AL(s->yt, nx);
    AL(s->ft, nx);
    AL(s->f0, nx);
    AL(s->dfdt, nx);
    AL(s->ew, nx);
    AL(s->xi, nx);
    AL(s->J, nx * nx);
    AL(s->W, nx * nx);
    AL(s->zcur, nz);
    AL(s->zlo, nz);
    AL(s->zhi, nz);
    AL(s->zmid, nz);
#undef AL
    s->piv = (int *)calloc((size_t)(nx > 0 ? nx : 1), sizeof(int));
    if (!s->piv) ok = 0;
    if (!ok) { lg_solver_free(s); return NULL; }
    for (i = 0; i < nx; i++) s->atol[i] = atol;
    s->msg[0] = '\0';
    return s;
}

void lg_solver_free(lg_solver *s) {
    int i;
    if (!s) return;
    free(s->atol); free(s->y); free(s->yprev); free(s->q1); free(s->q2);
    for (i = 0; i < 6; i++) free(s->k[i]);
    free(s->yt); free(s->ft); free(s->f0); free(s->dfdt); free(s->ew);
    free(s->xi); free(s->J); free(s->W); free(s->piv);
    free(s->pattern); free(s->color);
    free(s->zcur); free(s->zlo); free(s->zhi); free(s->zmid);
#ifdef LG_USE_CVODE
    cv_free(s);
#endif
    free(s);
}

const char *lg_solver_error(const lg_solver *s) { return s ? s->msg : "null solver"; }

void lg_solver_get_stats(const lg_solver *s, lg_solver_stats *st) {
    if (s && st) *st = s->st;
#ifdef LG_USE_CVODE
    if (s && st && cv_on(s)) cv_stats(s, st);
#endif
}

void lg_solver_clear_stats(lg_solver *s) {
    if (s) memset(&s->st, 0, sizeof s->st);
}

void lg_solver_set_max_step(lg_solver *s, double h) { if (s) s->hmax = h > 0.0 ? h : 0.0; }
void lg_solver_set_initial_step(lg_solver *s, double h) { if (s) s->hinit_user = h > 0.0 ? h : 0.0; }
void lg_solver_set_max_steps(lg_solver *s, long n) { if (s) s->max_steps = n > 0 ? n : 200000L; }

void lg_solver_set_atol_vector(lg_solver *s, const double *atol) {
    int i;
    if (!s || !atol) return;
    for (i = 0; i < s->nx; i++)
        if (atol[i] > 0.0) s->atol[i] = atol[i];
}

void lg_solver_set_tolerances(lg_solver *s, double rtol, double atol) {
    int i;
    if (!s) return;
    if (rtol > 0.0) s->rtol = rtol;
    if (atol > 0.0)
        for (i = 0; i < s->nx; i++) s->atol[i] = atol;
}

double lg_solver_get_time(const lg_solver *s) { return s ? s->tcur : 0.0; }

void lg_solver_set_jacobian(lg_solver *s, lg_jac_fn jac) {
    if (!s) return;
    s->jac = jac;
    s->jac_ok = 0;
    s->lu_ok = 0;
}

int lg_solver_set_method(lg_solver *s, int method) {
#ifdef LG_USE_CVODE
    if (s && method == LG_SOLVER_CVODE) {
        if (cv_alloc(s) != 0) return -1;
        if (s->method != method && s->cv) s->initialized = 0; /* needs a reset */
        s->method = method;
        return 0;
    }
#endif
    if (!s || (method != LG_SOLVER_ROS34PW2 && method != LG_SOLVER_RODAS4)) return -1;
    if (method != s->method) {
        s->method = method;
        s->jac_ok = 0;
        s->lu_ok = 0;
        s->f0_ok = 0;
        s->hnext = 0.0; /* the step size of the other method's controller */
        s->first_step = 1;
    }
    return 0;
}

int lg_solver_get_method(const lg_solver *s) { return s ? s->method : -1; }

int lg_solver_note_input_restart(lg_solver *s) { return s ? ++s->input_restarts : 0; }

void lg_solver_set_horizon(lg_solver *s, double t_horizon) {
#ifdef LG_USE_CVODE
    if (s && s->cv) s->cv->horizon = t_horizon;
#else
    (void)s; (void)t_horizon;
#endif
}

void lg_solver_refresh_jacobian(lg_solver *s) {
    if (!s) return;
    s->jac_ok = 0;
    s->lu_ok = 0;
#ifdef LG_USE_CVODE
    if (s->cv) {
        s->cv->jvalid = 0; /* (also for the restart that was just made) */
        s->cv->reuse_j = 0;
        s->cv->j0valid = 0;
    }
#endif
}

int lg_solver_set_sparsity(lg_solver *s, const unsigned char *pattern) {
    int n, i, j, k, c;
    if (!s) return -1;
    n = s->nx;
    free(s->pattern);
    free(s->color);
    s->pattern = NULL;
    s->color = NULL;
    s->ngroups = 0;
    if (!pattern || n == 0) return 0;
    s->pattern = (unsigned char *)malloc((size_t)n * (size_t)n);
    s->color = (int *)malloc((size_t)n * sizeof(int));
    if (!s->pattern || !s->color) {
        free(s->pattern); free(s->color);
        s->pattern = NULL; s->color = NULL;
        return -1;
    }
    s->jac_ok = 0;
    s->lu_ok = 0;
    for (i = 0; i < n * n; i++) s->pattern[i] = pattern[i] ? 1 : 0;
    for (i = 0; i < n; i++) s->pattern[i * n + i] = 1; /* keep the diagonal */
    /* greedy colouring: column j joins the first group none of whose columns
     * has a nonzero in a row where column j has one */
    for (j = 0; j < n; j++) {
        for (c = 0;; c++) {
            int clash = 0;
            for (k = 0; k < j && !clash; k++) {
                if (s->color[k] != c) continue;
                for (i = 0; i < n; i++)
                    if (s->pattern[i * n + j] && s->pattern[i * n + k]) { clash = 1; break; }
            }
            if (!clash) break;
        }
        s->color[j] = c;
        if (c + 1 > s->ngroups) s->ngroups = c + 1;
    }
    return s->ngroups;
}

/* ---- reset -------------------------------------------------------------- */

void lg_solver_reset(lg_solver *s, double t, const double *x) {
    int i, same = 0;
    if (!s) return;
#ifdef LG_USE_CVODE
    if (cv_on(s)) { cv_reset(s, t, x); return; }
#endif
    s->st.n_resets++;
    /* A restart at the current time with the current state (e.g. at every
     * communication point, or an event that only switched a mode) keeps the
     * proposed step size: the first step is then checked by the error test
     * like any other.  After a state jump the step size is estimated anew. */
    if (s->initialized && t == s->tcur && s->hnext > 0.0) {
        same = 1;
        interp(s, t, s->xi);
        for (i = 0; i < s->nx; i++)
            if (!x || x[i] != s->xi[i]) { same = 0; break; }
    }
    s->t = t;
    s->tcur = t;
    s->tprev = t;
    s->have_interp = 0;
    for (i = 0; i < s->nx; i++) s->y[i] = x ? x[i] : 0.0;
    /* the stored Jacobian stays after a reset at the same point (the W-method
     * keeps its order with any Jacobian; inputs may have changed); f(t, y) is
     * evaluated anew */
    s->f0_ok = 0;
    if (!same) {
        s->jac_ok = 0;
        s->lu_ok = 0;
        s->hnext = 0.0;
        s->first_step = 1;
        s->h_acc_old = 0.0;
        s->err_acc_old = 1.0;
    }
    s->rhs_fail_streak = 0;
    s->last_rhs_rc = 0;
    s->msg[0] = '\0';
    s->initialized = 1;
    s->z_fresh = 0;
    if (s->nz > 0) {
        if (call_g(s, t, s->y, s->zcur) != 0) {
            set_msg(s, "event indicator evaluation failed at t=%.17g (reset)", t);
            s->initialized = 0;
        } else {
            s->z_fresh = 1;
        }
    }
}

/* ---- step --------------------------------------------------------------- */

/* initial step estimate (Hairer & Wanner, order 4); f0 holds f(t, y) */
static double initial_step(lg_solver *s, double span) {
    int i;
    double d0, d1, d2, h0, h1, h;
    weights(s, s->y, NULL);
    d0 = wrms(s, s->y);
    d1 = wrms(s, s->f0);
    if (d0 < 1e-5 || d1 < 1e-5) h0 = 1e-6;
    else h0 = 0.01 * d0 / d1;
    if (s->hmax > 0.0) h0 = dmin(h0, s->hmax);
    if (span > 0.0) h0 = dmin(h0, span);
    for (i = 0; i < s->nx; i++) s->yt[i] = s->y[i] + h0 * s->f0[i];
    if (call_f(s, s->t + h0, s->yt, s->ft) != 0) return h0 * 1e-2;
    for (i = 0; i < s->nx; i++) s->ft[i] -= s->f0[i];
    d2 = wrms(s, s->ft) / h0;
    if (dmax(d1, d2) <= 1e-15) h1 = dmax(1e-6, h0 * 1e-3);
    else h1 = pow(0.01 / dmax(d1, d2), 0.2);
    h = dmin(100.0 * h0, h1);
    if (s->hmax > 0.0) h = dmin(h, s->hmax);
    return h;
}

/* Jacobian J = df/dx at (t, y) with f0 = f(t, y), and df/dt. 0 ok.
 * A failing perturbed evaluation is retried with the opposite increment
 * (states at a domain boundary, e.g. sqrt(x) at x = 0). */
static int jacobian(lg_solver *s, double h, double span) {
    const double srur = sqrt(DBL_EPSILON);
    int n = s->nx, i, rc = 0;
    double fnorm, mininc, dt;
    s->st.n_jac++;
    weights(s, s->y, NULL);
    if (s->jac) {
        rc = s->jac(s->user, s->t, s->y, s->J);
        if (rc != 0) return rc;
        for (i = 0; i < n * n; i++)
            if (!finite_d(s->J[i])) return -1000 - i / (n > 0 ? n : 1);
    } else {
        fnorm = wrms(s, s->f0);
        mininc = (fnorm != 0.0) ? 1000.0 * fabs(h) * DBL_EPSILON * n * fnorm : 1.0;
        /* s->k[5] is scratch here: the stages are computed later */
        rc = dq_jacobian(s, s->t, s->y, s->f0, s->ew, mininc, s->k[5], s->J);
        if (rc != 0) return rc;
    }
    /* forward in time and not beyond t_stop (time events sit there) */
    dt = srur * dmax(fabs(s->t), 1.0);
    if (span > 0.0 && dt > 0.5 * span) dt = 0.5 * span;
    {
        int pass;
        for (pass = 0; pass < 2; pass++) {
            double t2 = pass == 0 ? s->t + dt : s->t - dt;
            double d = t2 - s->t;
            rc = call_f(s, t2, s->y, s->ft);
            if (rc == 0) {
                for (i = 0; i < n; i++) s->dfdt[i] = (s->ft[i] - s->f0[i]) / d;
                break;
            }
        }
        if (rc != 0) return rc;
    }
    return 0;
}

/* A Rosenbrock (or W-) method in the usual form (Hairer & Wanner IV.7): stage i solves
 *   (I/(gamma h) - J) k_i = f(t + alpha_i h, y + sum_j a_ij k_j) + gam_i h df/dt + sum_j c_ij k_j / h
 * a and c are lower triangular (row-major, ns x ns); alpha_i = 1 means the end point tnew. */
typedef struct {
    int ns;
    const double *alpha, *gam, *a, *c;
} rtableau;

static const double RODAS4_ALPHA[6] = {0.0, R_C2, R_C3, R_C4, 1.0, 1.0};
static const double RODAS4_GAM[6] = {R_D1, R_D2, R_D3, R_D4, 0.0, 0.0};
static const double RODAS4_A[36] = {
    0, 0, 0, 0, 0, 0,
    R_A21, 0, 0, 0, 0, 0,
    R_A31, R_A32, 0, 0, 0, 0,
    R_A41, R_A42, R_A43, 0, 0, 0,
    R_A51, R_A52, R_A53, R_A54, 0, 0,
    R_A51, R_A52, R_A53, R_A54, 1.0, 0};
static const double RODAS4_C[36] = {
    0, 0, 0, 0, 0, 0,
    R_C21, 0, 0, 0, 0, 0,
    R_C31, R_C32, 0, 0, 0, 0,
    R_C41, R_C42, R_C43, 0, 0, 0,
    R_C51, R_C52, R_C53, R_C54, 0, 0,
    R_C61, R_C62, R_C63, R_C64, R_C65, 0};

static const double W_ALPHA[4] = {0.0, W_ALPHA2, W_ALPHA3, 1.0};
static const double W_GAMS[4] = {W_G1, W_G2, W_G3, 0.0};
static const double W_AT[16] = {
    0, 0, 0, 0,
    W_A21, 0, 0, 0,
    W_A31, W_A32, 0, 0,
    W_A41, W_A42, W_A43, 0};
static const double W_CT[16] = {
    0, 0, 0, 0,
    W_C21, 0, 0, 0,
    W_C31, W_C32, 0, 0,
    W_C41, W_C42, W_C43, 0};

/* The stages k[0..ns-1] of a step of size h from (t, y) with f0 = f(t, y) and the LU of
 * W = I/(gamma h) - J in s->W; yt ends at the last stage point.  0 ok, else the rhs code. */
static int rosenbrock_stages(lg_solver *s, const rtableau *T, double h, double tnew) {
    const int n = s->nx;
    int st, j, i, rc;
    for (st = 0; st < T->ns; st++) {
        const double *a = T->a + st * T->ns, *c = T->c + st * T->ns;
        double *k = s->k[st];
        const double *f = s->f0;
        if (st > 0) {
            for (i = 0; i < n; i++) {
                double v = s->y[i];
                for (j = 0; j < st; j++) v += a[j] * s->k[j][i];
                s->yt[i] = v;
            }
            rc = call_f(s, T->alpha[st] == 1.0 ? tnew : s->t + T->alpha[st] * h, s->yt, s->ft);
            if (rc != 0) return rc;
            f = s->ft;
        }
        for (i = 0; i < n; i++) {
            double v = 0.0;
            for (j = 0; j < st; j++) v += c[j] * s->k[j][i];
            k[i] = f[i] + h * T->gam[st] * s->dfdt[i] + v / h;
        }
        lu_solve(s->W, n, s->piv, k);
    }
    return 0;
}

/* One accepted step from (t, y) toward t_stop.
 *  RODAS4: a new Jacobian at the start of every step (the method needs the exact one for its
 *    order); error = the last stage increment; dense output of order 3 from the stages.
 *  ROS34PW2 (W-method): the stored Jacobian and LU are reused while they serve (a new Jacobian
 *    after a rejection with an old one, or after LG_SOLVER_JAC_AGE accepted steps); error =
 *    order 3 - order 2 solution; cubic Hermite dense output, and f0 = f(t_new, y_new) is kept for
 *    the next step.
 * On success the front moves to the new time. */
static int rosenbrock_step(lg_solver *s, double t_stop, long *attempts) {
    const int w = s->method != LG_SOLVER_RODAS4;
    const rtableau tab = w ? (rtableau){4, W_ALPHA, W_GAMS, W_AT, W_CT}
                           : (rtableau){6, RODAS4_ALPHA, RODAS4_GAM, RODAS4_A, RODAS4_C};
    const double gamma = w ? W_GAMMA : R_GAMMA, expo = w ? 1.0 / 3.0 : 0.25;
    const int n = s->nx;
    int i, rc, rhs_fail = 0, reject_count = 0, rejected = 0;
    double h, hwant, err, tnew;
    double **k = s->k, *ev = s->k[4], *f1 = s->k[5];
    double span = t_stop - s->t;
    char buf[64];

    if (!(w && s->f0_ok)) {
        rc = call_f(s, s->t, s->y, s->f0);
        if (rc != 0) {
            set_msg(s, "rhs evaluation failed (%s) at the accepted state t=%.17g",
                    rc_text(rc, buf, sizeof buf), s->t);
            return LG_SOLVER_ERROR;
        }
        s->f0_ok = w; /* RODAS4 leaves f0 behind (its stages overwrite nothing it needs) */
    }
    if (s->hnext <= 0.0)
        s->hnext = s->hinit_user > 0.0 ? s->hinit_user : initial_step(s, span);
    hwant = s->hnext;
    if (s->hmax > 0.0) hwant = dmin(hwant, s->hmax);
    if (!w) s->jac_ok = 0;

    for (;;) {
        int clipped = 0;
        double hmin = 16.0 * DBL_EPSILON * dmax(fabs(s->t), 1e-3);
        if (!s->jac_ok) {
            rc = jacobian(s, hwant, span);
            if (rc != 0) {
                set_msg(s, "%s evaluation failed (%s) at t=%.17g", s->jac ? "Jacobian" : "rhs (Jacobian)",
                        rc_text(rc, buf, sizeof buf), s->t);
                return LG_SOLVER_ERROR;
            }
            s->jac_ok = 1;
            s->jac_age = 0;
            s->lu_ok = 0;
        }
        if (++(*attempts) > s->max_steps) {
            set_msg(s, "too many steps (%ld) in one advance call at t=%.17g", s->max_steps, s->t);
            return LG_SOLVER_ERROR;
        }
        h = hwant;
        if (h >= span) { h = span; clipped = 1; }
        else if (2.0 * h > span) { h = 0.5 * span; clipped = 1; }
        tnew = clipped && h == span ? t_stop : s->t + h;
        if (h < hmin) {
            if (s->last_rhs_rc != 0)
                set_msg(s, "rhs evaluation failed (%s) at trial states beyond t=%.17g: "
                           "step size underflow (h=%.3g)", rc_text(s->last_rhs_rc, buf, sizeof buf),
                        s->t, h);
            else
                set_msg(s, "step size underflow (h=%.3g) at t=%.17g", h, s->t);
            return LG_SOLVER_ERROR;
        }

        /* W = I/(gamma h) - J, factorised only when h or J changed */
        if (!s->lu_ok || h != s->h_lu) {
            double dg = 1.0 / (gamma * h);
            for (i = 0; i < n * n; i++) s->W[i] = -s->J[i];
            for (i = 0; i < n; i++) s->W[i * n + i] += dg;
            s->st.n_lu++;
            s->lu_ok = 0;
            if (lu_factor(s->W, n, s->piv) != 0) {
                s->st.n_rejected++;
                if (++reject_count > MAX_REJECT) {
                    set_msg(s, "iteration matrix singular at t=%.17g", s->t);
                    return LG_SOLVER_ERROR;
                }
                if (s->jac_age > 0) s->jac_ok = 0;
                hwant = 0.25 * h;
                rejected = 1;
                continue;
            }
            s->lu_ok = 1;
            s->h_lu = h;
        }

        rc = rosenbrock_stages(s, &tab, h, tnew);
        if (rc != 0) goto rhs_failed;

        /* x1 = last stage point + last increment (both methods are stiffly accurate) */
        if (w) {
            for (i = 0; i < n; i++) {
                s->xi[i] = s->yt[i] + k[3][i];
                ev[i] = W_E1 * k[0][i] + W_E2 * k[1][i] + W_E3 * k[2][i] + W_E4 * k[3][i];
            }
            weights(s, s->y, s->xi);
            err = wrms(s, ev) / W_TOL;
        } else {
            for (i = 0; i < n; i++) s->xi[i] = s->yt[i] + k[5][i];
            weights(s, s->y, s->xi);
            err = wrms(s, k[5]);
        }
        if (!finite_d(err)) {
            s->st.n_rejected++;
            if (++reject_count > MAX_REJECT) {
                set_msg(s, "non-finite solution, too many step failures at t=%.17g", s->t);
                return LG_SOLVER_ERROR;
            }
            if (s->jac_age > 0) s->jac_ok = 0;
            hwant = 0.25 * h;
            rejected = 1;
            continue;
        }

        {
            double fac = pow(err, expo) / SAFE; /* h_new = h / fac */
            fac = dmax(1.0 / FAC_MAX, dmin(1.0 / FAC_MIN, fac));
            if (err <= 1.0) {
                double hnew, hl = tnew - s->t;
                if (w) {
                    /* f at the new point: the Hermite dense output and the next step's f0 */
                    rc = call_f(s, tnew, s->xi, f1);
                    if (rc != 0) goto rhs_failed;
                }
                if (!s->first_step && s->h_acc_old > 0.0) {
                    double facp = (s->h_acc_old / h) * pow(err * err / s->err_acc_old, expo) / SAFE;
                    facp = dmax(1.0 / FAC_MAX, dmin(1.0 / FAC_MIN, facp));
                    if (facp > fac) fac = facp;
                }
                hnew = h / fac;
                if (rejected && hnew > h) hnew = h;
                /* a step clipped to t_stop keeps the step size it would have
                 * had, as far as its error allows (without the growth limit) */
                if (clipped && !rejected && hnew < hwant) {
                    double hok = err > 0.0 ? SAFE * h * pow(err, -expo) : hwant;
                    hnew = dmax(hnew, dmin(hwant, hok));
                }
                /* W-method: a small growth is not worth a new LU */
                if (w && !clipped && hnew > h && hnew < W_KEEP_H * h) hnew = h;
                if (s->hmax > 0.0) hnew = dmin(hnew, s->hmax);
                s->first_step = 0;
                s->h_acc_old = h;
                s->err_acc_old = dmax(1e-2, err);
                /* accept; dense output x(t0 + th hl) = (1-th) y0 + th y1 + th (1-th) (q1 + th q2) */
                for (i = 0; i < n; i++) {
                    s->yprev[i] = s->y[i];
                    if (w) {
                        double d = s->xi[i] - s->y[i];
                        s->q1[i] = hl * s->f0[i] - d;
                        s->q2[i] = 2.0 * d - hl * (s->f0[i] + f1[i]);
                        s->f0[i] = f1[i];
                    } else {
                        s->q1[i] = R_D21 * k[0][i] + R_D22 * k[1][i] + R_D23 * k[2][i] +
                                   R_D24 * k[3][i] + R_D25 * k[4][i];
                        s->q2[i] = R_D31 * k[0][i] + R_D32 * k[1][i] + R_D33 * k[2][i] +
                                   R_D34 * k[3][i] + R_D35 * k[4][i];
                    }
                    s->y[i] = s->xi[i];
                }
                s->f0_ok = w;
                s->tprev = s->t;
                s->t = tnew;
                s->hlast = tnew - s->tprev;
                s->have_interp = 1;
                s->hnext = hnew;
                if (w && ++s->jac_age >= LG_SOLVER_JAC_AGE) s->jac_ok = 0;
                if (!w) s->jac_ok = 0;
                if (rhs_fail == 0) { s->rhs_fail_streak = 0; s->last_rhs_rc = 0; }
                s->st.n_steps++;
                s->st.h_last = s->hlast;
                s->st.h_next = hnew;
                return LG_SOLVER_OK;
            }
            s->st.n_rejected++;
            if (++reject_count > MAX_REJECT) {
                set_msg(s, "too many error test failures (h=%.3g) at t=%.17g", h, s->t);
                return LG_SOLVER_ERROR;
            }
            /* a rejection with an old Jacobian: evaluate it anew before shrinking further */
            hwant = h / fac;
            if (s->jac_age > 0) s->jac_ok = 0;
            rejected = 1;
            continue;
        }

    rhs_failed:
        s->st.n_rejected++;
        rhs_fail++;
        s->last_rhs_rc = rc;
        if (++s->rhs_fail_streak > MAX_RHS_FAIL) {
            set_msg(s, "rhs evaluation failed (%s) %d times near t=%.17g "
                       "(last trial step h=%.3g)", rc_text(rc, buf, sizeof buf),
                    s->rhs_fail_streak, s->t, h);
            return LG_SOLVER_ERROR;
        }
        hwant = 0.25 * h;
        rejected = 1;
    }
}

/* explicit Euler over a span of a few ulps of t (no Jacobian, no error test) */
static int micro_step(lg_solver *s, double t_stop) {
    int i, rc;
    char buf[64];
    rc = call_f(s, s->t, s->y, s->f0);
    if (rc != 0) {
        set_msg(s, "rhs evaluation failed (%s) at the accepted state t=%.17g",
                rc_text(rc, buf, sizeof buf), s->t);
        return LG_SOLVER_ERROR;
    }
    for (i = 0; i < s->nx; i++) {
        s->yprev[i] = s->y[i];
        s->q1[i] = 0.0;
        s->q2[i] = 0.0;
        s->y[i] += (t_stop - s->t) * s->f0[i];
    }
    s->f0_ok = 0;
    s->tprev = s->t;
    s->t = t_stop;
    s->hlast = t_stop - s->tprev;
    s->have_interp = 1;
    s->st.n_steps++;
    return LG_SOLVER_OK;
}

/* ---- roots -------------------------------------------------------------- */

static int sgn(double v) { return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0); }

/* indicator crossing between a (reference, earlier) and b (later): it
 * changes sign strictly, or it becomes exactly 0 */
static int crosses(double a, double b) {
    int sa = sgn(a);
    return sa != 0 && sgn(b) != sa;
}
static int strict_change(double a, double b) {
    int sa = sgn(a);
    return sa != 0 && sgn(b) == -sa;
}
static int becomes_zero(double a, double b) { return a != 0.0 && b == 0.0; }

static int ind_at(lg_solver *s, double t, double *z) {
    int i;
    interp(s, t, s->xi);
    if (call_g(s, t, s->xi, z) != 0) {
        set_msg(s, "event indicator evaluation failed at t=%.17g", t);
        return LG_SOLVER_ERROR;
    }
    for (i = 0; i < s->nz; i++)
        if (!finite_d(z[i])) {
            set_msg(s, "event indicator z[%d] is not finite at t=%.17g", i, t);
            return LG_SOLVER_ERROR;
        }
    return 0;
}

/* Check (tcur, tb] for crossings relative to zcur.  Returns LG_SOLVER_OK (no
 * crossing: tcur = tb, zcur = z(tb)), LG_SOLVER_ROOT (tcur = root, x, dirs
 * filled) or LG_SOLVER_ERROR. */
static int check_roots(lg_solver *s, double tb, double *x, int *root_dir) {
    int i, any = 0, nz = s->nz;
    double tlo, thi, ttol;
    int side = 0, sideprev = -1;
    double alpha = 1.0;
    if (nz == 0) { s->tcur = tb; return LG_SOLVER_OK; }
    if (ind_at(s, tb, s->zhi)) return LG_SOLVER_ERROR;
    for (i = 0; i < nz; i++)
        if (crosses(s->zcur[i], s->zhi[i])) { any = 1; break; }
    if (!any) {
        for (i = 0; i < nz; i++) {
            /* a zero reference is replaced by the first nonzero value */
            s->zcur[i] = s->zhi[i];
        }
        s->tcur = tb;
        return LG_SOLVER_OK;
    }
    /* locate the earliest crossing in [tlo, thi]: strict sign changes are
     * bracketed; an indicator met exactly at 0 ends the search there */
    tlo = s->tcur;
    thi = tb;
    memcpy(s->zlo, s->zcur, (size_t)nz * sizeof(double));
    ttol = 100.0 * DBL_EPSILON * (fabs(tb) + fabs(tb - s->tcur));
    if (ttol < 1e-300) ttol = 1e-300;
    any = 0;
    for (i = 0; i < nz; i++)
        if (strict_change(s->zlo[i], s->zhi[i])) { any = 1; break; }
    while (any && thi - tlo > ttol) {
        double tmid = thi, w = thi - tlo;
        int found = 0, zero = 0;
        if (sideprev == side) alpha = (side == 2) ? alpha * 2.0 : alpha * 0.5;
        else alpha = 1.0;
        /* earliest secant estimate among strictly changing indicators */
        for (i = 0; i < nz; i++) {
            if (!strict_change(s->zlo[i], s->zhi[i])) continue;
            {
                double gl = alpha * s->zlo[i], gh = s->zhi[i];
                double tc = thi - w * gh / (gh - gl);
                if (tc < tmid) tmid = tc;
            }
        }
        /* keep the trial point away from the ends */
        if (tmid - tlo < 0.5 * ttol) {
            double frac = w / ttol;
            tmid = tlo + (frac > 5.0 ? 0.1 : 0.5 / frac) * w;
        }
        if (thi - tmid < 0.5 * ttol) {
            double frac = w / ttol;
            tmid = thi - (frac > 5.0 ? 0.1 : 0.5 / frac) * w;
        }
        if (!(tmid > tlo && tmid < thi)) tmid = 0.5 * (tlo + thi);
        if (!(tmid > tlo && tmid < thi)) break; /* no representable midpoint */
        if (ind_at(s, tmid, s->zmid)) return LG_SOLVER_ERROR;
        for (i = 0; i < nz; i++) {
            if (strict_change(s->zlo[i], s->zmid[i])) found = 1;
            else if (becomes_zero(s->zlo[i], s->zmid[i])) zero = 1;
        }
        sideprev = side;
        if (found || zero) {
            thi = tmid;
            memcpy(s->zhi, s->zmid, (size_t)nz * sizeof(double));
            side = 1;
            if (!found) break; /* exactly on a root */
        } else {
            tlo = tmid;
            memcpy(s->zlo, s->zmid, (size_t)nz * sizeof(double));
            side = 2;
        }
    }
    if (root_dir)
        for (i = 0; i < nz; i++)
            root_dir[i] = crosses(s->zlo[i], s->zhi[i]) ? (s->zlo[i] < 0.0 ? 1 : -1) : 0;
    s->tcur = thi;
    memcpy(s->zcur, s->zhi, (size_t)nz * sizeof(double));
    interp(s, thi, x ? x : s->xi);
    s->st.n_roots++;
    return LG_SOLVER_ROOT;
}

/* ---- advance ------------------------------------------------------------ */

int lg_solver_advance(lg_solver *s, double t_stop, double *t_reached, double *x,
                      int *root_dir) {
    long attempts = 0;
    int i, rc;
    if (!s) return LG_SOLVER_ERROR;
    if (root_dir)
        for (i = 0; i < s->nz; i++) root_dir[i] = 0;
    if (!s->initialized) {
        if (!s->msg[0]) set_msg(s, "lg_solver_advance called before lg_solver_reset");
        return LG_SOLVER_ERROR;
    }
    if (!finite_d(t_stop) || t_stop < s->tcur) {
        set_msg(s, "t_stop=%.17g is before the current time %.17g", t_stop, s->tcur);
        return LG_SOLVER_ERROR;
    }
#ifdef LG_USE_CVODE
    if (cv_on(s)) return cv_advance(s, t_stop, t_reached, x, root_dir);
#endif
    s->msg[0] = '\0';
    /* reference indicator values at the current time (inputs may have changed) */
    if (s->nz > 0 && !s->z_fresh) {
        /* a zero value stays a zero reference (not a crossing) until it moves */
        if (ind_at(s, s->tcur, s->zcur)) return LG_SOLVER_ERROR;
    }
    s->z_fresh = 0;
    /* inputs may have changed since the last call: f(t, y) is evaluated anew */
    s->f0_ok = 0;
    for (;;) {
        double tb;
        if (s->tcur >= t_stop) {
            if (x) interp(s, t_stop, x);
            if (t_reached) *t_reached = t_stop;
            return LG_SOLVER_OK;
        }
        if (s->tcur < s->t) {
            /* left-over part of the last step (after a root) */
            tb = dmin(s->t, t_stop);
            rc = check_roots(s, tb, x, root_dir);
            if (rc == LG_SOLVER_ROOT) { if (t_reached) *t_reached = s->tcur; return rc; }
            if (rc != LG_SOLVER_OK) return rc;
            continue;
        }
        if (s->nx == 0) {
            if (++attempts > s->max_steps) {
                set_msg(s, "too many steps (%ld) in one advance call at t=%.17g", s->max_steps, s->t);
                return LG_SOLVER_ERROR;
            }
            tb = t_stop;
            if (s->hmax > 0.0 && s->t + s->hmax < t_stop) tb = s->t + s->hmax;
            s->tprev = s->t;
            s->t = tb;
            s->hlast = tb - s->tprev;
            s->have_interp = 0;
            s->st.n_steps++;
        } else if (t_stop - s->t <= 64.0 * DBL_EPSILON * dmax(fabs(s->t), 1e-3)) {
            /* a sliver below any meaningful step (e.g. a time event a few ulps
             * ahead): one explicit Euler step, linear interpolation */
            rc = micro_step(s, t_stop);
            if (rc != LG_SOLVER_OK) return rc;
        } else {
            rc = rosenbrock_step(s, t_stop, &attempts);
            if (rc != LG_SOLVER_OK) return rc;
        }
        rc = check_roots(s, s->t, x, root_dir);
        if (rc == LG_SOLVER_ROOT) { if (t_reached) *t_reached = s->tcur; return rc; }
        if (rc != LG_SOLVER_OK) return rc;
    }
}

/* ---- state snapshot ----------------------------------------------------- */

#define SNAP_SCALARS 17

size_t lg_solver_state_size(const lg_solver *s) {
    if (!s) return 0;
#ifdef LG_USE_CVODE
    if (cv_on(s)) return cv_state_size(s);
#endif
    return (size_t)SNAP_SCALARS + 4 * (size_t)s->nx + (size_t)s->nz;
}

void lg_solver_state_get(const lg_solver *s, double *buf) {
    double *b = buf;
    if (!s || !buf) return;
#ifdef LG_USE_CVODE
    if (cv_on(s)) { cv_state_get(s, buf); return; }
#endif
    *b++ = (double)s->nx;
    *b++ = (double)s->nz;
    *b++ = (double)s->initialized;
    *b++ = s->t;
    *b++ = (double)s->have_interp;
    *b++ = s->tprev;
    *b++ = s->hlast;
    *b++ = s->tcur;
    *b++ = s->hnext;
    *b++ = (double)s->first_step;
    *b++ = s->h_acc_old;
    *b++ = s->err_acc_old;
    *b++ = (double)s->rhs_fail_streak;
    *b++ = (double)s->last_rhs_rc;
    *b++ = (double)s->z_fresh;
    *b++ = (double)s->method; /* (was reserved: 0) */
    *b++ = 0.0; /* reserved */
    memcpy(b, s->y, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(b, s->yprev, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(b, s->q1, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(b, s->q2, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(b, s->zcur, (size_t)s->nz * sizeof(double));
}

int lg_solver_state_set(lg_solver *s, const double *buf, size_t n) {
    const double *b = buf;
#ifdef LG_USE_CVODE
    /* the snapshot says which method took it (CVODE's carries a tag) */
    if (s && buf && n > 2 && s->cv && s->nx > 0) {
        if (buf[2] == CV_SNAP_TAG) {
            s->method = LG_SOLVER_CVODE;
            return cv_state_set(s, buf, n);
        }
        if (s->method == LG_SOLVER_CVODE)
            s->method = buf[15] == (double)LG_SOLVER_RODAS4 ? LG_SOLVER_RODAS4 : LG_SOLVER_ROS34PW2;
    }
#endif
    if (!s || !buf || n != lg_solver_state_size(s)) return -1;
    if (b[0] != (double)s->nx || b[1] != (double)s->nz) return -1;
    b += 2;
    s->initialized = (int)*b++;
    s->t = *b++;
    s->have_interp = (int)*b++;
    s->tprev = *b++;
    s->hlast = *b++;
    s->tcur = *b++;
    s->hnext = *b++;
    s->first_step = (int)*b++;
    s->h_acc_old = *b++;
    s->err_acc_old = *b++;
    s->rhs_fail_streak = (int)*b++;
    s->last_rhs_rc = (int)*b++;
    s->z_fresh = (int)*b++;
    b += 2;
    memcpy(s->y, b, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(s->yprev, b, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(s->q1, b, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(s->q2, b, (size_t)s->nx * sizeof(double)); b += s->nx;
    memcpy(s->zcur, b, (size_t)s->nz * sizeof(double));
    s->msg[0] = '\0';
    return 0;
}

/* the LU routines for the rest of the runtime (lg_solver.h) */
int lg_lu_factor(double *a, int n, int *piv) { return lu_factor(a, n, piv); }
void lg_lu_solve(const double *a, int n, const int *piv, double *b) { lu_solve(a, n, piv, b); }
