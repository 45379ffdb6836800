/*
 * lg_fmi2.c -- generic FMI 2.0 Model Exchange + Co-Simulation runtime of the LandingGear
 * rumoca target.  The model itself is the table LG_MODEL filled in by the generated model.c.
 *
 * Storage: Y = solver vector (continuous states first, then algebraic and output variables),
 * P = parameter vector of rumoca's Solve IR (declared parameters, discrete variables, pre()
 * snapshots, relation memories, clock activations).
 *
 * Continuous evaluation: runtime discrete assignments, then every algebraic block solved by
 * Newton's method (finite-difference Jacobian, partial pivoting, backtracking line search,
 * with a gradient-descent fallback step), then the derivatives.
 *
 * Relations are frozen between events (their memory slot in P); the event indicators are the
 * root functions of the relations on continuous values, with hysteresis (see refresh_relations).
 * At an event the runtime iterates to the fixed point of Modelica appendix B: with pre() fixed,
 * sweeps of relations, discrete equations and when-clauses until they agree, then pre(v) := v and
 * the when-condition memories, until nothing changes (event_iteration_body).  rumoca's per-row
 * pre modes (lg_disc_mode) are not needed by that scheme.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "lg_model.h"
#include "lg_solver.h"

#define M (&LG_MODEL)
#define MAX_EVENT_ITER 100

enum { ST_INSTANTIATED, ST_INIT, ST_EVENT, ST_CONT, ST_STEP, ST_TERMINATED, ST_ERROR };

typedef struct {
    fmi2CallbackFunctions cb;
    char *name;
    fmi2Type type;
    int logging;
    int state;
    double t;
    double *Y, *P, *dx, *z, *zpre, *res, *work, *dout, *jac, *xsave;
    double *ystart, *pstart;
    int *piv;
    int dirty;          /* algebraics need recomputing */
    int terminate;
    int error;
    double next_time;   /* next time event (INFINITY if none) */
    double rtol;
    double tstop;
    int stop_defined;
    int nclk_active;
    double clk_last[64];
    double *zscale, *zlast;
    int init_mode;
    int refresh_in_rows;
    int need_reset;
    double *iwork, *ijac;
    int *ipiv;
    int *zcross;
    int in_event;       /* the event iteration is running (relations on time take their new value) */
    int torn_block;     /* block whose tear unknowns solve_block is solving (-1: none) */
    double t_event;     /* time of the last event after initialization (-inf: none) */
    double *ysc;        /* per Y entry: largest |value| on a converged Newton solution */
    int *zk;            /* per relation: its event indicator (-1: a discrete-time relation, none) */
    double *zeno;       /* per relation: time it last became true, the interval before, run length */
    int modes_changed;  /* the last event iteration changed a relation or a discrete variable */
    int last_rel;       /* the relation that changed last (messages) */
    char **S;           /* values of the String parameters and constants (M->nstr) */
    lg_solver *solver;
    char msg[1024];
} inst_t;

/* ------------------------------------------------------------------------------------ */

/* The message goes to the importer's logger already formatted, as the format string with no
 * arguments ('%' doubled): importers that cannot read variadic arguments (Python ctypes
 * loggers) get the text, C importers that format it get the same text. */
static void logmsg(inst_t *c, fmi2Status st, const char *cat, const char *fmt, ...)
{
    char buf[2048], esc[4096];
    size_t i, j = 0;
    va_list ap;
    if (!c->cb.logger) return;
    if (st == fmi2OK && !c->logging) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    for (i = 0; buf[i] && j + 2 < sizeof esc; i++) {
        if (buf[i] == '%') esc[j++] = '%';
        esc[j++] = buf[i];
    }
    esc[j] = 0;
    c->cb.logger(c->cb.componentEnvironment, c->name, st, cat, esc);
}

static void *xcalloc(inst_t *c, size_t n, size_t sz)
{
    if (n == 0) n = 1;
    return c->cb.allocateMemory ? c->cb.allocateMemory(n, sz) : calloc(n, sz);
}

static void xfree(inst_t *c, void *p)
{
    if (!p) return;
    if (c->cb.freeMemory) c->cb.freeMemory(p);
    else free(p);
}

/* ---- dense linear algebra ------------------------------------------------------------ */

static int lu_solve(int n, double *A, double *b, int *piv)
{
    int i, j, k;
    for (k = 0; k < n; k++) {
        int p = k;
        double mx = fabs(A[k * n + k]);
        for (i = k + 1; i < n; i++)
            if (fabs(A[i * n + k]) > mx) { mx = fabs(A[i * n + k]); p = i; }
        if (mx == 0.0 || !isfinite(mx)) return -1;
        piv[k] = p;
        if (p != k) {
            for (j = 0; j < n; j++) { double tmp = A[k * n + j]; A[k * n + j] = A[p * n + j]; A[p * n + j] = tmp; }
            { double tmp = b[k]; b[k] = b[p]; b[p] = tmp; }
        }
        for (i = k + 1; i < n; i++) {
            double f = A[i * n + k] / A[k * n + k];
            if (f == 0.0) continue;
            for (j = k + 1; j < n; j++) A[i * n + j] -= f * A[k * n + j];
            b[i] -= f * b[k];
        }
    }
    for (i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (j = i + 1; j < n; j++) s -= A[i * n + j] * b[j];
        b[i] = s / A[i * n + i];
    }
    return 0;
}

/* ---- algebraic blocks ------------------------------------------------------------------ */

typedef void (*res_prog_fn)(int, double, const double *, const double *, double *);

static double *var_ptr(inst_t *c, int v) { return v >= 0 ? &c->Y[v] : &c->P[-1 - v]; }

static int compute(inst_t *c);

static void eval_rows(inst_t *c, res_prog_fn fn, const int *row_prog, const int *rows, int n, double *F)
{
    int i;
    if (c->refresh_in_rows) {
        /* initial equations: the algebraic variables follow the unknowns being solved for */
        int bad;
        c->refresh_in_rows = 0;
        c->dirty = 1;
        bad = compute(c);
        c->refresh_in_rows = 1;
        if (bad) { for (i = 0; i < n; i++) F[i] = NAN; return; }
    }
    if (c->torn_block >= 0) {
        /* the causal steps of a torn block follow the tear unknowns, in order, exactly */
        int b = c->torn_block, k;
        for (k = M->tear_causal_off[b]; k < M->tear_causal_off[b + 1]; k++)
            if (M->explicit_prog(M->tear_causal[k], c->t, c->Y, c->P) != 0) {
                for (i = 0; i < n; i++) F[i] = NAN;
                return;
            }
    }
    for (i = 0; i < n; i++) {
        int r = rows[i];
        int pr = row_prog[r];
        c->res[r] = 0.0;
        if (pr >= 0) fn(pr, c->t, c->Y, c->P, c->res);
    }
    for (i = 0; i < n; i++) F[i] = c->res[rows[i]];
}

static double norm_inf(const double *v, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        double a = fabs(v[i]);
        if (!(a <= m)) m = isnan(a) ? INFINITY : a;
    }
    return m;
}

/* Solve F(y_vars) = 0 for one block by Newton; 0 on success, 1 no convergence, 2 not finite.
 *
 * Finite-difference Jacobian: the step of an unknown is 1e-7 of the larger of its value and of
 * the largest value it has had on a converged solution (ysc), so an unknown that is a small
 * difference of large efforts (p = 2e7 Pa, dp near 0) is not stepped by 1e-12, a change its
 * residual cannot show against the rounding of its 2e7 terms.  A column that still does not
 * change is retried with steps 1e3, 1e6 and 1e9 times larger.  Converged when the Newton step is
 * below 1e-9 relative, or below the resolution of the difference quotient while the residual
 * cannot be decreased further (the rounding floor of the residual). */
static int solve_block(inst_t *c, res_prog_fn fn, const int *row_prog, const int *rows, const int *vars, int n)
{
    double *W = c->refresh_in_rows ? c->iwork : c->work;
    double *F = W, *Fn = W + n, *dy = W + 2 * n, *y0 = W + 3 * n, *hs = W + 4 * n;
    double *J = c->refresh_in_rows ? c->ijac : c->jac;
    int *piv = c->refresh_in_rows ? c->ipiv : c->piv;
    int it, i, j;
    eval_rows(c, fn, row_prog, rows, n, F);
    if (norm_inf(F, n) == 0.0) return 0;
    for (it = 0; it < 60; it++) {
        double fn0 = norm_inf(F, n), lam = 1.0, stepmax = 0.0;
        int ok = 0, resolved = 1;
        for (j = 0; j < n; j++) {
            double *y = var_ptr(c, vars[j]);
            double yj = *y, mag = fabs(yj);
            double h;
            int tries;
            if (vars[j] >= 0 && c->ysc[vars[j]] > mag) mag = c->ysc[vars[j]];
            h = 1e-7 * (mag > 1e-5 ? mag : 1e-5);
            for (tries = 0;; tries++) {
                int moved = 0;
                *y = yj + h;
                eval_rows(c, fn, row_prog, rows, n, Fn);
                *y = yj;
                for (i = 0; i < n; i++) {
                    J[i * n + j] = (Fn[i] - F[i]) / h;
                    if (Fn[i] != F[i]) moved = 1;
                }
                if (moved || tries == 3) break;
                h *= 1e3;
            }
            hs[j] = h;
        }
        for (i = 0; i < n; i++) dy[i] = -F[i];
        for (j = 0; j < n; j++) y0[j] = *var_ptr(c, vars[j]);
        if (lu_solve(n, J, dy, piv) != 0) {
            /* singular Jacobian: small steepest-descent-like perturbation fallback */
            for (j = 0; j < n; j++) dy[j] = -F[j < n ? j : 0] * 1e-3;
        }
        for (; lam > 1e-6; lam *= 0.5) {
            for (j = 0; j < n; j++) *var_ptr(c, vars[j]) = y0[j] + lam * dy[j];
            eval_rows(c, fn, row_prog, rows, n, Fn);
            if (norm_inf(Fn, n) < fn0 || norm_inf(Fn, n) == 0.0) { ok = 1; break; }
        }
        for (j = 0; j < n; j++)
            if (!(fabs(dy[j]) <= 10.0 * hs[j])) resolved = 0;
        if (!ok && resolved && isfinite(fn0)) {
            /* the full step is within the resolution of the Jacobian and cannot lower the
             * residual: y0 is the solution to rounding */
            for (j = 0; j < n; j++) *var_ptr(c, vars[j]) = y0[j];
            eval_rows(c, fn, row_prog, rows, n, F);
            goto converged;
        }
        if (!ok) {
            /* no decrease: take the full Newton step anyway (may leave a local plateau) */
            for (j = 0; j < n; j++) *var_ptr(c, vars[j]) = y0[j] + dy[j];
            eval_rows(c, fn, row_prog, rows, n, Fn);
            lam = 1.0;
        }
        memcpy(F, Fn, sizeof(double) * n);
        for (j = 0; j < n; j++) {
            double s = fabs(lam * dy[j]) / (fabs(y0[j]) + 1e-9);
            if (s > stepmax) stepmax = s;
        }
        if (norm_inf(F, n) == 0.0 || (stepmax < 1e-11 && isfinite(norm_inf(F, n)))) goto converged;
        if (stepmax < 1e-9 && it > 0 && isfinite(norm_inf(F, n))) goto converged;
    }
    return isfinite(norm_inf(F, n)) ? 1 : 2;
converged:
    for (j = 0; j < n; j++)
        if (vars[j] >= 0 && fabs(c->Y[vars[j]]) > c->ysc[vars[j]]) c->ysc[vars[j]] = fabs(c->Y[vars[j]]);
    return 0;
}

/* The time the continuous equations see.  Relations on time (time >= tOn, k*time >= p) have
 * no memory in the model: evaluated live at the instant of a pending time event they would
 * already give their value after the event.  Until the event is handled (event mode / the
 * event iteration of DoStep) the model is evaluated at the left limit, the largest double below
 * the event time, so the step that ends at the event integrates the old right-hand side (an
 * importer's trial point beyond a pending time event sees that left limit too). */
static double eval_time(inst_t *c)
{
    if (!c->in_event && c->t >= c->next_time) return nextafter(c->next_time, -INFINITY);
    /* at the instant of the last event (handling it, and the first point of the integration
     * that leaves it) the right limit: p - time < q is true from a time event at p - q on */
    if (c->t == c->t_event) return nextafter(c->t, INFINITY);
    return c->t;
}

static int compute_at(inst_t *c)
{
    int b;
    M->runtime_assign(c->t, c->Y, c->P);
    for (b = 0; b < M->nblocks; b++) {
        int o = M->block_off[b], n = M->block_off[b + 1] - o;
        int rc;
        if (M->block_explicit[b] >= 0 && M->explicit_prog(M->block_explicit[b], c->t, c->Y, c->P) == 0)
            continue;
        rc = 1;
        if (M->tear_off[b + 1] > M->tear_off[b]) {
            /* Newton on the tear unknowns; on failure, on all unknowns of the block */
            c->torn_block = b;
            rc = solve_block(c, M->residual_prog, M->row_prog, M->tear_rows + M->tear_rows_off[b],
                             M->tear_vars + M->tear_off[b], M->tear_off[b + 1] - M->tear_off[b]);
            c->torn_block = -1;
        }
        if (rc != 0)
            rc = solve_block(c, M->residual_prog, M->row_prog, M->block_rows + o, M->block_vars + o, n);
        if (rc == 2) {
            snprintf(c->msg, sizeof c->msg, "t=%g: algebraic system (block %d, %d unknowns) has no finite solution", c->t, b, n);
            return -1;
        }
        if (rc == 1) {
            snprintf(c->msg, sizeof c->msg, "t=%g: algebraic system (block %d, %d unknowns) did not converge", c->t, b, n);
            return -1;
        }
    }
    return 0;
}

static int compute(inst_t *c)
{
    double t = c->t;
    int rc;
    if (!c->dirty) return 0;
    c->t = eval_time(c);
    rc = compute_at(c);
    c->t = t;
    if (rc == 0) c->dirty = 0;
    return rc;
}

/* ---- events ------------------------------------------------------------------------------ */

static double next_time_event(inst_t *c, double t)
{
    double nt = INFINITY, tol = 1e-12 * (fabs(t) > 1.0 ? fabs(t) : 1.0);
    int i;
    for (i = 0; i < M->ntimeev; i++)
        if (M->time_events[i] > t + tol) { if (M->time_events[i] < nt) nt = M->time_events[i]; break; }
    if (M->ndyntime > 0) {
        M->dyn_time(t, c->Y, c->P, c->dout);
        for (i = 0; i < M->ndyntime; i++)
            if (c->dout[i] > t + tol && c->dout[i] < nt) nt = c->dout[i];
    }
    for (i = 0; i < M->nclocks; i++) {
        double per, ph, k, tk;
        M->clock_sched(i, c->P, &per, &ph);
        if (!(per > 0)) continue;
        k = ceil((t + tol - ph) / per);
        if (k < 0) k = 0;
        tk = ph + k * per;
        if (tk <= t + tol) tk += per;
        if (tk < nt) nt = tk;
    }
    return nt;
}

static int clock_ticks(inst_t *c, int i, double t)
{
    double per, ph, k;
    double tol = 1e-9 * (fabs(t) > 1.0 ? fabs(t) : 1.0);
    M->clock_sched(i, c->P, &per, &ph);
    if (!(per > 0) || t < ph - tol) return 0;
    k = floor((t - ph) / per + 0.5);
    return fabs(ph + k * per - t) <= tol;
}

/* Relations and event indicators.
 *
 * Each relation has a memory in P (relation true <=> memory 1) and a root function z (relation
 * true <=> z < 0, or z <= 0 for the Negative domain).  Between events the memories are frozen.
 *
 * A relation on parameters and discrete variables only changes at events: it has no event
 * indicator and is evaluated, with the plain sign rule, at initialization and in every round of
 * an event iteration (so it is never stale).
 *
 * A relation on continuous values is an event indicator with hysteresis: the FMU exports
 *     h = z + eps   while the relation is false (it becomes true where z falls below -eps),
 *     h = z - eps   while it is true            (it becomes false where z rises above +eps),
 * eps = 1e-12 (largest |z| seen) + 1e-15, above the rounding noise of z (about 1e-16 of its
 * terms).  The switching point is off zero by eps, so an indicator is never left at zero after
 * its event (it jumps by 2 eps away from zero when the memory flips), and a quantity resting on the boundary (a stroke rate of 1e-17 m/s at the end of
 * compression) cannot fire an event at every step.  The error of the switching point is eps.
 * At an event every relation takes the plain sign rule of its current z (within the band the
 * value of a relation that rests on its boundary is immaterial; between events only a crossing
 * of the band changes it), except that a crossing the CS solver reported decides.  The floor
 * is absolute (not 1e-10 (1 + |z|)): a guard such as F*s > 1e-12 must not stay true at F*s < 0. */

static double zeps(inst_t *c, int i) { return 1e-12 * c->zscale[i] + 1e-15; }

static double rel_plain(int i, double z) { return (z < 0.0 || (z == 0.0 && M->rel_dom[i])) ? 1.0 : 0.0; }

/* the exported indicators h (M->nzx) from the relation values z (M->nz) */
static void export_indicators(inst_t *c, const double *z, double *h)
{
    int k;
    for (k = 0; k < M->nzx; k++) {
        int i = M->zmap[k], m = M->rel_mem[i];
        double e = zeps(c, i);
        h[k] = m < 0 ? z[i] : (c->P[m] != 0.0 ? z[i] - e : z[i] + e);
    }
}

/* remember the indicators at the last accepted point (completed step, end of an event) */
static void track_signs(inst_t *c, const double *z, int at_event)
{
    int k;
    for (k = 0; k < M->nzx; k++) {
        int i = M->zmap[k];
        double a = fabs(z[i]);
        if (!isfinite(a)) continue;
        if (a > c->zscale[i]) c->zscale[i] = a;
        c->zlast[i] = z[i];
        if (at_event) c->zcross[i] = 0;
    }
}

/* Zeno detection: a relation that becomes true again and again at intervals that shrink
 * geometrically (each below 0.8 of the one before, 6 times in a row) has events that
 * accumulate at a finite time: past it the model has no solution.  Fails with the relation.
 * (A bouncing ball with restitution e has the ratio e: e >= 0.8 is not flagged.) */
#define ZENO_RUNS 6
#define ZENO_RATIO 0.8
static int zeno_note(inst_t *c, int i)
{
    double *zt = c->zeno + 3 * i, dt = c->t - zt[0];
    if (isfinite(zt[0]) && dt < ZENO_RATIO * zt[1]) zt[2] += 1.0;
    else zt[2] = 0.0;
    if (zt[2] >= ZENO_RUNS) {
        double q = dt / zt[1];
        snprintf(c->msg, sizeof c->msg,
                 "t=%.9g: Zeno behaviour: relation %s became true %d times in a row at intervals shrinking "
                 "geometrically (last %.3g s, ratio %.3g); its events accumulate at t = %.9g, past which the "
                 "model has no solution", c->t, M->rel_name[i], ZENO_RUNS + 1, dt, q, c->t + dt * q / (1.0 - q));
        return -1;
    }
    zt[1] = dt;
    zt[0] = c->t;
    return 0;
}

/* Relation memories from the relation values at c->t (right limit at an event).  init: plain
 * sign rule for all (initialization); first: the first evaluation of an event (crossings the CS
 * solver reported decide).  Returns the number of memories that changed, -1 on Zeno. */
static int refresh_relations(inst_t *c, int init, int first)
{
    int i, nchg = 0;
    if (M->nz == 0) return 0;
    M->roots(eval_time(c), c->Y, c->P, c->z);
    for (i = 0; i < M->nz; i++) {
        int m = M->rel_mem[i];
        double z = c->z[i], old, nv;
        if (m < 0) continue;
        old = c->P[m];
        nv = rel_plain(i, z);
        if (!init && first && c->zk[i] >= 0 && c->zcross[i]) nv = c->zcross[i] < 0 ? 1.0 : 0.0;
        if (nv != old) {
            c->P[m] = nv;
            nchg++;
            c->last_rel = i;
            if (c->logging)
                logmsg(c, fmi2OK, "logEvents", "t=%.12g: relation %d %s -> %s (z=%g)", c->t, i, M->rel_name[i],
                       nv != 0.0 ? "true" : "false", z);
            if (!init && nv != 0.0 && c->zk[i] >= 0 && zeno_note(c, i)) return -1;
        }
    }
    return nchg;
}

static int check_actions(inst_t *c, int asserts_only)
{
    int i;
    if (M->nact == 0) return 0;
    M->action_cond(c->t, c->Y, c->P, c->dout);
    for (i = 0; i < M->nact; i++) {
        if (c->dout[i] == 0.0 || isnan(c->dout[i])) continue;
        if (M->action_kind[i] == 0) {
            char buf[900];
            M->action_msg(i, c->t, c->Y, c->P, buf, sizeof buf);
            snprintf(c->msg, sizeof c->msg, "Modelica assert failed at t=%g: %s", c->t, buf);
            return -1;
        } else if (!asserts_only && !c->terminate) {
            char buf[900];
            M->action_msg(i, c->t, c->Y, c->P, buf, sizeof buf);
            c->terminate = 1;
            logmsg(c, fmi2OK, "logEvents", "terminate() at t=%g: %s", c->t, buf);
        }
    }
    return 0;
}

/* pre(v) := v for every variable pre() reads; the number of values that changed */
static int snapshot_pre(inst_t *c)
{
    int b, n = 0;
    for (b = 0; b < M->npre; b++) {
        double v = M->pre_kind[b] == 0 ? c->Y[M->pre_src[b]] : c->P[M->pre_src[b]];
        double *d = &c->P[M->pre_dest[b]];
        if (v != *d && !(isnan(v) && isnan(*d))) { *d = v; n++; }
    }
    return n;
}

/* commit the discrete rows c->dout of one kind (internal: rumoca's when-condition memories, or
 * the model's discrete variables); the number of values that changed */
static int commit_rows(inst_t *c, const int *act, int nact, int internal, int *xchanged, int *last)
{
    int k, n = 0;
    for (k = 0; k < M->ndisc; k++) {
        int ck = M->disc_clock[k];
        double *dst, v;
        if ((M->disc_internal[k] != 0) != (internal != 0)) continue;
        if (ck >= 0 && (ck >= nact || !act[ck])) continue;
        dst = M->disc_kind[k] == 0 ? &c->Y[M->disc_index[k]] : &c->P[M->disc_index[k]];
        v = c->dout[k];
        if (v != *dst && !(isnan(v) && isnan(*dst))) {
            if (M->disc_kind[k] == 0 && M->disc_index[k] < M->nx) *xchanged = 1;
            *dst = v;
            n++;
            if (last) *last = k;
        }
    }
    return n;
}

/* Event iteration at c->t; *xchanged set when a continuous state was reinitialised. */
static int event_iteration_body(inst_t *c, int *xchanged);

static int event_iteration(inst_t *c, int *xchanged)
{
    int rc;
    c->in_event = 1;
    c->dirty = 1;
    c->t_event = c->init_mode ? -INFINITY : c->t;
    c->modes_changed = 0;
    rc = event_iteration_body(c, xchanged);
    c->in_event = 0;
    c->dirty = 1;
    return rc;
}

static int fixed_point_failure(inst_t *c, int lastrel, int lastrow, const char *what)
{
    if (lastrel >= 0)
        snprintf(c->msg, sizeof c->msg, "t=%g: event iteration did not converge after %d %s: relation %s keeps changing",
                 c->t, MAX_EVENT_ITER, what, M->rel_name[lastrel]);
    else
        snprintf(c->msg, sizeof c->msg, "t=%g: event iteration did not converge after %d %s: discrete equation %d "
                 "(P[%d]) keeps changing", c->t, MAX_EVENT_ITER, what, lastrow, lastrow >= 0 ? M->disc_index[lastrow] : -1);
    return -1;
}

/* Modelica appendix B: with pre() values fixed, solve the equations of the instant (relations,
 * when-conditions, edge/change/initial/sample, discrete equations), then if any v differs from
 * pre(v) set pre(v) := v and solve again, until nothing changes.  Inner loop: the equations of
 * one round, solved by repeated sweeps until relations and discrete variables are consistent
 * (pre() and rumoca's when-condition memories fixed); outer loop: pre(v) := v and the
 * when-condition memories take their values of the round. */
static int event_iteration_body(inst_t *c, int *xchanged)
{
    int outer, it, i, first = 1;
    int act[64];
    int nact = M->nclocks < 64 ? M->nclocks : 64;
    *xchanged = 0;
    for (i = 0; i < nact; i++) {
        double tol = 1e-9 * (fabs(c->t) > 1.0 ? fabs(c->t) : 1.0);
        act[i] = clock_ticks(c, i, c->t) && !(c->clk_last[i] >= c->t - tol);
        if (act[i]) c->clk_last[i] = c->t;
        c->P[M->clock_act[i]] = act[i] ? 1.0 : 0.0;
    }
    snapshot_pre(c);
    for (outer = 0;; outer++) {
        int nchg;
        if (outer == MAX_EVENT_ITER) return fixed_point_failure(c, -1, -1, "rounds of pre(v) := v");
        for (it = 0;; it++) {
            int nrel, nrow, lastrow = -1;
            c->dirty = 1;
            if (compute(c)) return -1;
            nrel = refresh_relations(c, c->init_mode, first);
            if (nrel < 0) return -1;
            first = 0;
            c->dirty = 1;
            if (compute(c)) return -1;
            if (M->ndisc) M->discrete(eval_time(c), c->Y, c->P, c->dout);
            nrow = commit_rows(c, act, nact, 0, xchanged, &lastrow);
            c->dirty = 1;
            if (nrel == 0 && nrow == 0) break;
            c->modes_changed = 1;
            if (it + 1 == MAX_EVENT_ITER) return fixed_point_failure(c, nrel ? c->last_rel : -1, lastrow, "sweeps");
        }
        /* assert/terminate conditions see the edges of this round */
        if (check_actions(c, 0)) return -1;
        if (M->ndisc) M->discrete(eval_time(c), c->Y, c->P, c->dout); /* (check_actions used dout) */
        nchg = commit_rows(c, act, nact, 1, xchanged, NULL) + snapshot_pre(c);
        if (nchg) c->modes_changed = 1;
        /* clock ticks last one round: the rows of a clocked partition are evaluated once per
         * tick (with pre() of the tick), then the iteration settles without them */
        for (i = 0; i < nact; i++)
            if (act[i]) { c->P[M->clock_act[i]] = 0.0; act[i] = 0; nchg++; }
        if (nchg == 0) break;
    }
    c->dirty = 1;
    if (compute(c)) return -1;
    if (check_actions(c, 1)) return -1;
    if (c->logging && M->nz) {
        int j;
        char buf[512];
        size_t pos = 0;
        M->roots(c->t, c->Y, c->P, c->z);
        for (j = 0; j < M->nz && pos < sizeof buf - 40; j++)
            pos += (size_t)snprintf(buf + pos, sizeof buf - pos, " z%d=%.3g(%s)", j, c->z[j],
                                    M->rel_mem[j] >= 0 && c->P[M->rel_mem[j]] != 0.0 ? "true" : "false");
        logmsg(c, fmi2OK, "logEvents", "event at t=%.12g:%s", c->t, buf);
    }
    if (M->nz) {
        M->roots(c->t, c->Y, c->P, c->z);
        memcpy(c->zpre, c->z, sizeof(double) * M->nz);
        track_signs(c, c->z, 1);
    }
    c->next_time = next_time_event(c, c->t);
    return 0;
}

/* ---- initialization ------------------------------------------------------------------------ */

static int initialize(inst_t *c)
{
    int b, xch;
    M->init_update(c->t, c->Y, c->P);
    c->dirty = 1;
    if (compute(c)) return -1;
    for (b = 0; b < M->niblocks; b++) {
        int o = M->iblock_off[b], n = M->iblock_off[b + 1] - o;
        int rc;
        c->refresh_in_rows = 1;
        rc = solve_block(c, M->init_residual_prog, M->init_row_prog, M->iblock_rows + o, M->iblock_vars + o, n);
        c->refresh_in_rows = 0;
        if (rc) {
            snprintf(c->msg, sizeof c->msg, "initial equations (block %d, %d unknowns) could not be solved", b, n);
            return -1;
        }
        c->dirty = 1;
        if (compute(c)) return -1;
    }
    /* when-conditions true at the start do not fire (only initial() does): settle the internal
     * condition memories (rows whose targets are no model variable) to their current values
     * with initial() false first */
    if (M->initial_event_p >= 0) c->P[M->initial_event_p] = 0.0;
    {
        int it, k;
        for (it = 0; it < MAX_EVENT_ITER; it++) {
            int changed = 0;
            c->dirty = 1;
            if (compute(c)) return -1;
            refresh_relations(c, 1, 0);
            if (M->ndisc) M->discrete(c->t, c->Y, c->P, c->dout);
            for (k = 0; k < M->ndisc; k++) {
                double *dst;
                if (!M->disc_internal[k] || M->disc_kind[k] != 1) continue;
                dst = &c->P[M->disc_index[k]];
                if (c->dout[k] != *dst && !(isnan(c->dout[k]) && isnan(*dst))) { *dst = c->dout[k]; changed = 1; }
            }
            if (!changed) break;
        }
    }
    if (M->initial_event_p >= 0) c->P[M->initial_event_p] = 1.0;
    c->init_mode = 1;
    if (event_iteration(c, &xch)) { c->init_mode = 0; return -1; }
    if (M->initial_event_p >= 0) {
        c->P[M->initial_event_p] = 0.0;
        if (event_iteration(c, &xch)) { c->init_mode = 0; return -1; }
    }
    c->init_mode = 0;
    return 0;
}

/* ---- FMI 2.0 common ------------------------------------------------------------------------ */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String cats[])
{
    inst_t *c = (inst_t *)comp;
    (void)n; (void)cats;
    if (!c) return fmi2Error;
    c->logging = on ? 1 : 0;
    return fmi2OK;
}

static char *dup_string(inst_t *c, const char *v)
{
    char *d = (char *)xcalloc(c, strlen(v ? v : "") + 1, 1);
    if (d) strcpy(d, v ? v : "");
    return d;
}

static void free_strings(inst_t *c)
{
    int i;
    for (i = 0; i < M->nstr; i++) {
        if (c->S[i]) xfree(c, c->S[i]);
        c->S[i] = NULL;
    }
}

static void reset_strings(inst_t *c)
{
    int i;
    free_strings(c);
    for (i = 0; i < M->nstr; i++) c->S[i] = dup_string(c, M->str_start[i]);
}

static void reset_values(inst_t *c)
{
    if (c->S) reset_strings(c);
    memcpy(c->P, M->p_start, sizeof(double) * M->np);
    memcpy(c->Y, M->y_start, sizeof(double) * M->ny);
    c->t = 0.0;
    c->dirty = 1;
    c->terminate = 0;
    c->error = 0;
    c->next_time = INFINITY;
    c->t_event = -INFINITY;
    c->state = ST_INSTANTIATED;
    if (c->zcross) memset(c->zcross, 0, sizeof(int) * (size_t)(M->nz + 1));
    if (c->zlast) memset(c->zlast, 0, sizeof(double) * (size_t)(M->nz + 1));
    if (c->zscale) memset(c->zscale, 0, sizeof(double) * (size_t)(M->nz + 1));
    if (c->zeno) memset(c->zeno, 0, sizeof(double) * (size_t)(3 * M->nz + 1));
    {
        int i;
        for (i = 0; i < 64; i++) c->clk_last[i] = -INFINITY;
    }
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid,
                              fmi2String resourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    inst_t *c;
    int n;
    (void)guid; (void)resourceLocation; (void)visible;
    if (!functions) return NULL;
    c = functions->allocateMemory ? (inst_t *)functions->allocateMemory(1, sizeof(inst_t)) : (inst_t *)calloc(1, sizeof(inst_t));
    if (!c) return NULL;
    memset(c, 0, sizeof *c);
    c->cb = *functions;
    c->type = fmuType;
    c->logging = loggingOn ? 1 : 0;
    c->name = (char *)xcalloc(c, strlen(instanceName ? instanceName : "") + 1, 1);
    strcpy(c->name, instanceName ? instanceName : "");
    n = M->ny > M->nx ? M->ny : M->nx;
    c->Y = (double *)xcalloc(c, (size_t)M->ny + 1, sizeof(double));
    c->P = (double *)xcalloc(c, (size_t)M->np + 1, sizeof(double));
    c->dx = (double *)xcalloc(c, (size_t)M->nx + 1, sizeof(double));
    c->xsave = (double *)xcalloc(c, (size_t)M->nx + 1, sizeof(double));
    c->z = (double *)xcalloc(c, (size_t)M->nz + 1, sizeof(double));
    c->zpre = (double *)xcalloc(c, (size_t)M->nz + 1, sizeof(double));
    c->zscale = (double *)xcalloc(c, (size_t)M->nz + 1, sizeof(double));
    c->zlast = (double *)xcalloc(c, (size_t)M->nz + 1, sizeof(double));
    c->zcross = (int *)xcalloc(c, (size_t)M->nz + 1, sizeof(int));
    c->zk = (int *)xcalloc(c, (size_t)M->nz + 1, sizeof(int));
    c->zeno = (double *)xcalloc(c, 3 * (size_t)M->nz + 1, sizeof(double));
    {
        int i;
        for (i = 0; i < M->nz; i++) c->zk[i] = -1;
        for (i = 0; i < M->nzx; i++) c->zk[M->zmap[i]] = i;
    }
    {
        int nr = M->ny > M->ninitrows ? M->ny : M->ninitrows;
        c->res = (double *)xcalloc(c, (size_t)nr + 1, sizeof(double));
    }
    c->work = (double *)xcalloc(c, 5 * (size_t)n + 5 + 5 * (size_t)M->ninitrows, sizeof(double));
    c->ysc = (double *)xcalloc(c, (size_t)M->ny + 1, sizeof(double));
    c->S = (char **)xcalloc(c, (size_t)M->nstr + 1, sizeof(char *));
    {
        int nb = 1, b;
        for (b = 0; b < M->nblocks; b++) if (M->block_off[b + 1] - M->block_off[b] > nb) nb = M->block_off[b + 1] - M->block_off[b];
        for (b = 0; b < M->niblocks; b++) if (M->iblock_off[b + 1] - M->iblock_off[b] > nb) nb = M->iblock_off[b + 1] - M->iblock_off[b];
        c->jac = (double *)xcalloc(c, (size_t)nb * nb, sizeof(double));
        c->piv = (int *)xcalloc(c, (size_t)nb, sizeof(int));
        c->ijac = (double *)xcalloc(c, (size_t)nb * nb, sizeof(double));
        c->ipiv = (int *)xcalloc(c, (size_t)nb, sizeof(int));
        c->iwork = (double *)xcalloc(c, 5 * (size_t)nb + 5, sizeof(double));
    }
    {
        int nd = M->ndisc;
        if (M->nact > nd) nd = M->nact;
        if (M->ndyntime > nd) nd = M->ndyntime;
        c->dout = (double *)xcalloc(c, (size_t)nd + 1, sizeof(double));
    }
    c->rtol = 1e-6;
    c->torn_block = -1;
    reset_values(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return;
    if (c->solver) lg_solver_free(c->solver);
    xfree(c, c->Y); xfree(c, c->P); xfree(c, c->dx); xfree(c, c->xsave); xfree(c, c->z); xfree(c, c->zpre); xfree(c, c->zscale); xfree(c, c->zlast); xfree(c, c->zcross); xfree(c, c->zk); xfree(c, c->zeno);
    xfree(c, c->res); xfree(c, c->work); xfree(c, c->jac); xfree(c, c->piv); xfree(c, c->ijac); xfree(c, c->ipiv); xfree(c, c->iwork); xfree(c, c->dout); xfree(c, c->ysc);
    if (c->S) {
        free_strings(c);
        xfree(c, c->S);
    }
    xfree(c, c->name);
    if (c->cb.freeMemory) c->cb.freeMemory(c);
    else free(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if (toleranceDefined && tolerance > 0) c->rtol = tolerance;
    c->t = startTime;
    c->stop_defined = stopTimeDefined;
    c->tstop = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    c->state = ST_INIT;
    return fmi2OK;
}

static fmi2Status fail(inst_t *c)
{
    c->state = ST_ERROR;
    c->error = 1;
    logmsg(c, fmi2Error, "logStatusError", "%s", c->msg);
    return fmi2Error;
}

static int cs_rhs(void *user, double t, const double *x, double *dx);
static int cs_ind(void *user, double t, const double *x, double *z);

/* The embedded solver of a Co-Simulation instance: tolerances from c->rtol (absolute: rtol
 * times the state nominals), the structural sparsity of the Jacobian from the generator
 * (columns that share no row are perturbed together; LG_DENSE_JACOBIAN=1 in the environment:
 * dense, for diagnosis and benchmarks) and the method. */
static lg_solver *new_solver(inst_t *c)
{
    lg_solver *s = lg_solver_new(M->nx, M->nzx, cs_rhs, M->nzx ? cs_ind : NULL, c, c->rtol, c->rtol * 1e-2);
    int ngroups = M->nx; /* rhs evaluations per difference-quotient Jacobian */
    const char *meth = getenv("LG_CS_METHOD");
    int i, w;
    if (!s) return NULL;
    if (M->nx) {
        double *at = (double *)xcalloc(c, (size_t)M->nx + 1, sizeof(double));
        if (!at) { lg_solver_free(s); return NULL; }
        for (i = 0; i < M->nx; i++) at[i] = c->rtol * M->x_nominal[i];
        lg_solver_set_atol_vector(s, at);
        xfree(c, at);
    }
    if (M->jac_pattern && M->nx > 1) {
        const char *dense = getenv("LG_DENSE_JACOBIAN");
        if (!(dense && dense[0] == '1')) {
            ngroups = lg_solver_set_sparsity(s, M->jac_pattern);
            if (c->logging) logmsg(c, fmi2OK, "logEvents", "solver: %d Jacobian column groups for %d states", ngroups, M->nx);
        }
    }
    /* method: RODAS4 (order 4) needs the exact Jacobian of every step; the Rosenbrock-W
     * method ROS34PW2 (order 3, any matrix keeps its order) reuses one over many steps.
     * When a Jacobian costs 5 or more rhs evaluations, its reuse wins (measured on the
     * examples, CS run time RODAS4 / ROS34PW2: AntiSkidLanding 4.5 / 0.82 s, DropTest
     * 0.29 / 0.04 s, NH90HardLanding 0.14 / 0.10 s; GearWalkBraking 0.72 / 1.42 s is the
     * exception: smooth, where the higher order takes longer steps); small systems keep
     * RODAS4.  LG_CS_METHOD=rodas4 or ros34pw2 in the environment overrides the choice. */
    w = ngroups >= 5;
    if (meth && strcmp(meth, "rodas4") == 0) w = 0;
    else if (meth && strcmp(meth, "ros34pw2") == 0) w = 1;
    else if (meth && strcmp(meth, "rosenbrock") == 0) meth = "ros34pw2"; /* the choice by cost above */
#ifdef LG_USE_CVODE
    /* built with SUNDIALS CVODE (the default build): CVODE's BDF with Jacobian and LU reuse
     * beats both Rosenbrock methods on every example (bench/RESULTS.md); LG_CS_METHOD=rodas4
     * or ros34pw2 selects a Rosenbrock method, rosenbrock the one chosen by Jacobian cost as
     * above, cvode (or nothing) CVODE */
    if (!(meth && (strcmp(meth, "rodas4") == 0 || strcmp(meth, "ros34pw2") == 0)) &&
        lg_solver_set_method(s, LG_SOLVER_CVODE) == 0) {
        if (c->logging) logmsg(c, fmi2OK, "logEvents", "solver: CVODE (BDF, Jacobian reuse)");
        return s;
    }
#endif
    lg_solver_set_method(s, w ? LG_SOLVER_ROS34PW2 : LG_SOLVER_RODAS4);
    if (c->logging)
        logmsg(c, fmi2OK, "logEvents", "solver: %s", w ? "ROS34PW2 (Rosenbrock-W, Jacobian reuse)" : "RODAS4");
    return s;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if (initialize(c)) return fail(c);
    if (c->type == fmi2CoSimulation) {
        c->solver = new_solver(c);
        if (!c->solver) { snprintf(c->msg, sizeof c->msg, "cannot create the ODE solver"); return fail(c); }
        lg_solver_reset(c->solver, c->t, c->Y);
        c->state = ST_STEP;
    } else {
        c->state = ST_EVENT;
    }
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    c->state = ST_TERMINATED;
    if (c->solver && c->logging) {
        lg_solver_stats st;
        lg_solver_get_stats(c->solver, &st);
        logmsg(c, fmi2OK, "logEvents", "solver: %ld steps, %ld rejected, %ld rhs, %ld jacobians, %ld LU, %ld indicator evaluations, %ld roots, %ld resets",
               st.n_steps, st.n_rejected, st.n_rhs, st.n_jac, st.n_lu, st.n_ind, st.n_roots, st.n_resets);
    }
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if (c->solver) { lg_solver_free(c->solver); c->solver = NULL; }
    reset_values(c);
    c->rtol = 1e-6;
    return fmi2OK;
}

static int check_vr(inst_t *c, fmi2ValueReference vr)
{
    if ((int)vr >= M->nvars) {
        snprintf(c->msg, sizeof c->msg, "unknown value reference %u", (unsigned)vr);
        logmsg(c, fmi2Error, "logStatusError", "%s", c->msg);
        return -1;
    }
    return 0;
}

static double get_value(inst_t *c, fmi2ValueReference vr)
{
    int k = M->var_kind[vr], i = M->var_index[vr];
    if (k == 0) return c->Y[i];
    if (k == 1) return c->P[i];
    if (k == 3) return NAN; /* a String (fmi2GetString) */
    M->deriv(eval_time(c), c->Y, c->P, c->dx);
    return c->dx[i];
}

static fmi2Status prepare_get(inst_t *c)
{
    if (c->state == ST_INSTANTIATED || c->state == ST_INIT) {
        /* before initialisation: start values; derived quantities from the start point */
        M->init_update(c->t, c->Y, c->P);
        c->dirty = 1;
    }
    if (compute(c)) { logmsg(c, fmi2Warning, "logStatusWarning", "%s", c->msg); return fmi2Warning; }
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    fmi2Status st;
    if (!c) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    st = prepare_get(c);
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        value[i] = get_value(c, vr[i]);
    }
    return st;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    fmi2Status st;
    if (!c) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    st = prepare_get(c);
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        value[i] = (fmi2Integer)floor(get_value(c, vr[i]) + 0.5);
    }
    return st;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    fmi2Status st;
    if (!c) return fmi2Error;
    if (nvr == 0) return fmi2OK;
    st = prepare_get(c);
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        value[i] = get_value(c, vr[i]) != 0.0 ? fmi2True : fmi2False;
    }
    return st;
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    if (!c) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        if (M->var_kind[vr[i]] != 3) {
            logmsg(c, fmi2Error, "logStatusError", "value reference %u is not a String", (unsigned)vr[i]);
            return fmi2Error;
        }
        value[i] = c->S[M->var_index[vr[i]]];
    }
    return fmi2OK;
}

static fmi2Status set_value(inst_t *c, fmi2ValueReference vr, double v)
{
    int k, i;
    if (check_vr(c, vr)) return fmi2Error;
    k = M->var_kind[vr];
    i = M->var_index[vr];
    if (!M->var_settable[vr]) {
        /* a structural parameter (its value is built into the code), a calculated or output variable */
        logmsg(c, fmi2Error, "logStatusError", "variable '%s' (value reference %u) cannot be set: %s", lg_var_name(vr),
               (unsigned)vr, k == 1 ? "its value is built into this FMU's code (or calculated from other parameters); "
               "build the FMU with the new value" : "it is not an input, parameter or state");
        return fmi2Error;
    }
    if (k == 0) c->Y[i] = v;
    else if (k == 1) c->P[i] = v;
    else return fmi2Error;
    c->dirty = 1;
    c->need_reset = 1;
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    if (!c) return fmi2Error;
    for (i = 0; i < nvr; i++) if (set_value(c, vr[i], value[i]) != fmi2OK) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    if (!c) return fmi2Error;
    for (i = 0; i < nvr; i++) if (set_value(c, vr[i], (double)value[i]) != fmi2OK) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    if (!c) return fmi2Error;
    for (i = 0; i < nvr; i++) if (set_value(c, vr[i], value[i] ? 1.0 : 0.0) != fmi2OK) return fmi2Error;
    return fmi2OK;
}

/* String parameters have variability "fixed": settable until initialization ends.  The
 * equations do not read them (rumoca folds String values into the code); an importer sees the
 * value it set. */
fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    inst_t *c = (inst_t *)comp;
    size_t i;
    if (!c) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        char *d;
        if (check_vr(c, vr[i])) return fmi2Error;
        if (M->var_kind[vr[i]] != 3 || !M->var_settable[vr[i]] ||
            !(c->state == ST_INSTANTIATED || c->state == ST_INIT)) {
            logmsg(c, fmi2Error, "logStatusError", "value reference %u: not a String parameter that can be set now",
                   (unsigned)vr[i]);
            return fmi2Error;
        }
        d = dup_string(c, value[i]);
        if (!d) return fmi2Error;
        xfree(c, c->S[M->var_index[vr[i]]]);
        c->S[M->var_index[vr[i]]] = d;
    }
    return fmi2OK;
}

/* ---- FMU state: get / set / free / serialize ------------------------------------------------
 *
 * An FMUstate is one allocation: a small box followed by the serialized image of the instance,
 * so serializing is a copy and deserializing a check plus a copy.  Image (native byte order):
 *   header  magic "LGFMI2S", format version, byte-order mark, total size, fingerprint of the
 *           model structure (FNV-1a of name, sizes, variable and relation tables), the sizes,
 *           FMU type (ME/CS), model name, size of the solver snapshot;
 *   body    mode and flags (dirty, terminate, error, stop_defined, nclk_active, init_mode,
 *           need_reset), t, next time event, rtol, tstop, clk_last[64], Y (states, algebraics,
 *           inputs), P (parameters, discrete variables, pre() snapshots, relation memories, clock
 *           activations), the indicator tracking z, zpre, zscale, zlast, zcross, zeno;
 *   solver  for Co-Simulation after initialization: the embedded solver's snapshot
 *           (lg_solver_state_get; Rosenbrock: front, dense output of the last step, step-size
 *           controller, indicator references; CVODE: its last restart point and the advance
 *           calls since, replayed on restore), so a restored CS instance continues bit for bit
 *           as the original did (no solver restart, which would change the step sequence).
 * Everything else in inst_t is scratch (rebuilt on every evaluation) or a setting of the
 * instance (callbacks, name, logging).  A field added to inst_t that carries information from
 * one call to the next must be added to st_body. */

#define ST_VERSION 2u
#define ST_BOM 0x01020304u
#define ST_TAG 0x4c47464d55535431ull

typedef struct {
    char magic[8];
    unsigned int version, bom;
    unsigned long long total, fingerprint;
    int nx, ny, np, nz, nclocks, nvars, fmu_type, solver_n;
    char model[128];
} st_header;

typedef struct {
    unsigned long long tag;
    size_t n;           /* bytes of the image that follows */
} st_box;

static unsigned char *st_image(st_box *b) { return (unsigned char *)(b + 1); }

static unsigned long long st_fnv(unsigned long long h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    if (!p) return h;
    for (i = 0; i < n; i++) { h ^= b[i]; h *= 1099511628211ull; }
    return h;
}

static unsigned long long st_fingerprint(void)
{
    unsigned long long h = 1469598103934665603ull;
    int sz[13];
    sz[0] = M->nx; sz[1] = M->ny; sz[2] = M->np; sz[3] = M->nz; sz[4] = M->ndisc; sz[5] = M->nact;
    sz[6] = M->nblocks; sz[7] = M->niblocks; sz[8] = M->npre; sz[9] = M->ntimeev; sz[10] = M->ndyntime;
    sz[11] = M->nclocks; sz[12] = M->nvars;
    h = st_fnv(h, M->name, strlen(M->name));
    h = st_fnv(h, sz, sizeof sz);
    if (M->nvars > 0) {
        h = st_fnv(h, M->var_kind, sizeof(int) * (size_t)M->nvars);
        h = st_fnv(h, M->var_index, sizeof(int) * (size_t)M->nvars);
        h = st_fnv(h, M->var_type, sizeof(int) * (size_t)M->nvars);
    }
    if (M->nz > 0) h = st_fnv(h, M->rel_mem, sizeof(int) * (size_t)M->nz);
    if (M->npre > 0) h = st_fnv(h, M->pre_dest, sizeof(int) * (size_t)M->npre);
    return h;
}

/* read (load) or write the body; with b->p == NULL only count the bytes */
typedef struct { unsigned char *p; size_t n; } st_buf;

static void st_io(st_buf *b, void *v, size_t n, int load)
{
    if (n == 0) return;
    if (b->p) {
        if (load) memcpy(v, b->p + b->n, n);
        else memcpy(b->p + b->n, v, n);
    }
    b->n += n;
}

static void st_body(inst_t *c, st_buf *b, int load)
{
    int fl[10];
    double sc[5];
    size_t nz = (size_t)M->nz;
    fl[0] = c->state; fl[1] = c->dirty; fl[2] = c->terminate; fl[3] = c->error; fl[4] = c->stop_defined;
    fl[5] = c->nclk_active; fl[6] = c->init_mode; fl[7] = c->need_reset; fl[8] = c->refresh_in_rows; fl[9] = 0;
    sc[0] = c->t; sc[1] = c->next_time; sc[2] = c->rtol; sc[3] = c->tstop; sc[4] = c->t_event;
    st_io(b, fl, sizeof fl, load);
    st_io(b, sc, sizeof sc, load);
    st_io(b, c->clk_last, sizeof c->clk_last, load);
    st_io(b, c->Y, sizeof(double) * (size_t)M->ny, load);
    st_io(b, c->P, sizeof(double) * (size_t)M->np, load);
    st_io(b, c->z, sizeof(double) * nz, load);
    st_io(b, c->zpre, sizeof(double) * nz, load);
    st_io(b, c->zscale, sizeof(double) * nz, load);
    st_io(b, c->zlast, sizeof(double) * nz, load);
    st_io(b, c->zcross, sizeof(int) * nz, load);
    st_io(b, c->zeno, sizeof(double) * 3 * nz, load);
    st_io(b, c->ysc, sizeof(double) * (size_t)M->ny, load);
    if (load && b->p) {
        c->state = fl[0]; c->dirty = fl[1]; c->terminate = fl[2]; c->error = fl[3]; c->stop_defined = fl[4];
        c->nclk_active = fl[5]; c->init_mode = fl[6]; c->need_reset = fl[7]; c->refresh_in_rows = fl[8];
        c->t = sc[0]; c->next_time = sc[1]; c->rtol = sc[2]; c->tstop = sc[3]; c->t_event = sc[4];
    }
}

static size_t st_body_size(inst_t *c)
{
    st_buf b = {NULL, 0};
    st_body(c, &b, 0);
    return b.n;
}

static void st_fill_header(inst_t *c, st_header *h, size_t total, int solver_n)
{
    memset(h, 0, sizeof *h);
    memcpy(h->magic, "LGFMI2S", 8);
    h->version = ST_VERSION;
    h->bom = ST_BOM;
    h->total = (unsigned long long)total;
    h->fingerprint = st_fingerprint();
    h->nx = M->nx; h->ny = M->ny; h->np = M->np; h->nz = M->nz; h->nclocks = M->nclocks; h->nvars = M->nvars;
    h->fmu_type = (int)c->type;
    h->solver_n = solver_n;
    strncpy(h->model, M->name, sizeof h->model - 1);
}

static fmi2Status st_error(inst_t *c, const char *fn, const char *fmt, ...)
{
    char buf[800];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    snprintf(c->msg, sizeof c->msg, "%s: %s", fn, buf);
    logmsg(c, fmi2Error, "logStatusError", "%s", c->msg);
    return fmi2Error;
}

/* 0 when image (n bytes) is an FMU state of this model and FMU type, else -1 with the reason logged */
static int st_check(inst_t *c, const char *fn, const unsigned char *img, size_t n, st_header *h)
{
    char name[sizeof h->model + 1];
    if (!img || n < sizeof *h) {
        st_error(c, fn, "%lu bytes are no FMU state of this FMU (too short for the header)", (unsigned long)n);
        return -1;
    }
    memcpy(h, img, sizeof *h);
    if (memcmp(h->magic, "LGFMI2S", 8) != 0) {
        st_error(c, fn, "the data is no FMU state of a LandingGear rumoca-target FMU (bad magic)");
        return -1;
    }
    if (h->bom != ST_BOM) {
        st_error(c, fn, "the FMU state was serialized on a platform of another byte order");
        return -1;
    }
    if (h->version != ST_VERSION) {
        st_error(c, fn, "FMU state format version %u, this FMU reads version %u", h->version, ST_VERSION);
        return -1;
    }
    memcpy(name, h->model, sizeof h->model);
    name[sizeof h->model] = 0;
    if (h->fingerprint != st_fingerprint() || h->nx != M->nx || h->ny != M->ny || h->np != M->np ||
        h->nz != M->nz || h->nclocks != M->nclocks || h->nvars != M->nvars || strcmp(name, M->name) != 0) {
        st_error(c, fn, "the FMU state belongs to another model: '%s' (%d states, %d variables, %d indicators), "
                 "this FMU is '%s' (%d states, %d variables, %d indicators)",
                 name, h->nx, h->nvars, h->nz, M->name, M->nx, M->nvars, M->nz);
        return -1;
    }
    if (h->fmu_type != (int)c->type) {
        st_error(c, fn, "the FMU state was taken of a %s instance, this instance is %s",
                 h->fmu_type == fmi2CoSimulation ? "Co-Simulation" : "Model Exchange",
                 c->type == fmi2CoSimulation ? "Co-Simulation" : "Model Exchange");
        return -1;
    }
    if (h->solver_n < 0 || h->total != (unsigned long long)n ||
        n != sizeof *h + st_body_size(c) + sizeof(double) * (size_t)h->solver_n) {
        st_error(c, fn, "FMU state of %lu bytes is truncated or corrupt (header says %llu)", (unsigned long)n, h->total);
        return -1;
    }
    return 0;
}

static st_box *st_alloc(inst_t *c, size_t n)
{
    st_box *b = (st_box *)xcalloc(c, sizeof(st_box) + n, 1);
    if (!b) return NULL;
    b->tag = ST_TAG;
    b->n = n;
    return b;
}

static int st_valid_box(const st_box *b) { return b && b->tag == ST_TAG; }

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *FMUstate)
{
    inst_t *c = (inst_t *)comp;
    st_box *box;
    st_header h;
    st_buf b;
    int sn = c && c->solver ? (int)lg_solver_state_size(c->solver) : 0;
    size_t n;
    if (!c) return fmi2Error;
    if (!FMUstate) return st_error(c, "fmi2GetFMUstate", "FMUstate pointer is NULL");
    n = sizeof h + st_body_size(c) + sizeof(double) * (size_t)sn;
    box = (st_box *)*FMUstate;
    if (st_valid_box(box) && box->n != n) { box->tag = 0; xfree(c, box); box = NULL; }
    if (!st_valid_box(box)) box = st_alloc(c, n);   /* NULL on entry: a new state */
    if (!box) return st_error(c, "fmi2GetFMUstate", "out of memory (%lu bytes)", (unsigned long)n);
    st_fill_header(c, &h, n, sn);
    memcpy(st_image(box), &h, sizeof h);
    b.p = st_image(box) + sizeof h;
    b.n = 0;
    st_body(c, &b, 0);
    if (sn) {
        /* through an aligned buffer: the image offset need not be a multiple of 8 */
        double *snap = (double *)xcalloc(c, (size_t)sn, sizeof(double));
        if (!snap) { box->tag = 0; xfree(c, box); *FMUstate = NULL; return st_error(c, "fmi2GetFMUstate", "out of memory"); }
        lg_solver_state_get(c->solver, snap);
        memcpy(b.p + b.n, snap, sizeof(double) * (size_t)sn);
        xfree(c, snap);
    }
    *FMUstate = box;
    return fmi2OK;
}

static fmi2Status st_apply(inst_t *c, const char *fn, const unsigned char *img, size_t n)
{
    st_header h;
    st_buf b;
    double rtol_now = c->rtol, *snap = NULL;
    if (st_check(c, fn, img, n, &h)) return fmi2Error;
    if (h.solver_n > 0) {
        /* the solver snapshot is copied out first: img may not be aligned for doubles */
        snap = (double *)xcalloc(c, (size_t)h.solver_n, sizeof(double));
        if (!snap) return st_error(c, fn, "out of memory");
        memcpy(snap, img + sizeof h + st_body_size(c), sizeof(double) * (size_t)h.solver_n);
    }
    b.p = (unsigned char *)img + sizeof h;
    b.n = 0;
    st_body(c, &b, 1);
    if (h.solver_n > 0) {
        if (c->solver && (c->rtol != rtol_now || lg_solver_state_size(c->solver) != (size_t)h.solver_n)) {
            lg_solver_free(c->solver);
            c->solver = NULL;
        }
        if (!c->solver) c->solver = new_solver(c);
        if (!c->solver || lg_solver_state_set(c->solver, snap, (size_t)h.solver_n) != 0) {
            xfree(c, snap);
            snprintf(c->msg, sizeof c->msg, "%s: cannot restore the ODE solver of the FMU state", fn);
            return fail(c);
        }
        xfree(c, snap);
    } else if (c->solver) {
        /* a state taken before the end of initialization: fmi2ExitInitializationMode creates the
         * solver again */
        if (c->state == ST_INSTANTIATED || c->state == ST_INIT) {
            lg_solver_free(c->solver);
            c->solver = NULL;
        } else {
            lg_solver_reset(c->solver, c->t, c->Y);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate FMUstate)
{
    inst_t *c = (inst_t *)comp;
    st_box *box = (st_box *)FMUstate;
    if (!c) return fmi2Error;
    if (!st_valid_box(box)) return st_error(c, "fmi2SetFMUstate", "not an FMUstate of this FMU (NULL or freed)");
    return st_apply(c, "fmi2SetFMUstate", st_image(box), box->n);
}

fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *FMUstate)
{
    inst_t *c = (inst_t *)comp;
    st_box *box;
    if (!c) return fmi2Error;
    if (!FMUstate || !*FMUstate) return fmi2OK;   /* NULL: ignored */
    box = (st_box *)*FMUstate;
    if (!st_valid_box(box)) return st_error(c, "fmi2FreeFMUstate", "not an FMUstate of this FMU");
    box->tag = 0;
    xfree(c, box);
    *FMUstate = NULL;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate FMUstate, size_t *size)
{
    inst_t *c = (inst_t *)comp;
    st_box *box = (st_box *)FMUstate;
    if (!c) return fmi2Error;
    if (!st_valid_box(box) || !size) return st_error(c, "fmi2SerializedFMUstateSize", "not an FMUstate of this FMU");
    *size = box->n;
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    inst_t *c = (inst_t *)comp;
    st_box *box = (st_box *)FMUstate;
    if (!c) return fmi2Error;
    if (!st_valid_box(box)) return st_error(c, "fmi2SerializeFMUstate", "not an FMUstate of this FMU");
    if (!serializedState || size < box->n)
        return st_error(c, "fmi2SerializeFMUstate", "buffer of %lu bytes, the FMU state needs %lu",
                        (unsigned long)size, (unsigned long)box->n);
    memcpy(serializedState, st_image(box), box->n);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    inst_t *c = (inst_t *)comp;
    st_header h;
    st_box *box;
    if (!c) return fmi2Error;
    if (!FMUstate) return st_error(c, "fmi2DeSerializeFMUstate", "FMUstate pointer is NULL");
    if (st_check(c, "fmi2DeSerializeFMUstate", (const unsigned char *)serializedState, size, &h)) return fmi2Error;
    /* always a new copy (*FMUstate on entry is not read: importers may pass anything) */
    box = st_alloc(c, size);
    if (!box) return st_error(c, "fmi2DeSerializeFMUstate", "out of memory (%lu bytes)", (unsigned long)size);
    memcpy(st_image(box), serializedState, size);
    *FMUstate = box;
    return fmi2OK;
}

/* ---- directional derivatives ---------------------------------------------------------------
 *
 * dvUnknown = J dvKnown with J = d(unknowns)/d(knowns).  Unknowns: any Real variable (state
 * derivatives, outputs, algebraics, states); knowns: continuous states and settable variables
 * (inputs; parameters too, but their dependent parameters are not recomputed).  Central
 * differences along the direction dvKnown on the runtime's compute path (runtime assignments,
 * explicit and Newton blocks, derivatives), extrapolated to step zero (Ridders' method: a
 * Richardson tableau over steps shrinking by DD_CON, per unknown the entry with the smallest
 * error estimate, stopped when the error grows).  A single difference with a step set by the
 * state nominal was 8 % off where the scale of a state is far below its nominal (DropTest's gas
 * volume: tests/test_linearize.py).  The first step makes each perturbed known move by
 * cbrt(eps) max(|value|, nominal), and the steps shrink from there (a larger first step leaves
 * the region where a regularised law is smooth, e.g. an orifice's laminar range); where a step cannot be evaluated (a domain boundary) the
 * tableau restarts at a smaller one, and where no central difference works a one-sided one is
 * used.  Relations stay frozen (event mode semantics).  The instance is restored exactly
 * afterwards (Y, P, time, dirty flag): nothing observable changes. */

#define DD_LEVELS 14
#define DD_CON 2.0

static int dd_known_ok(fmi2ValueReference vr)
{
    int k = M->var_kind[vr], i = M->var_index[vr];
    if (k == 0 && i < M->nx) return 1;
    return (k == 0 || k == 1) && M->var_settable[vr];
}

static double *dd_ptr(inst_t *c, fmi2ValueReference vr)
{
    return M->var_kind[vr] == 0 ? &c->Y[M->var_index[vr]] : &c->P[M->var_index[vr]];
}

/* the unknowns at base + s*dvKnown into f; 0 when the model evaluates to finite values */
static int dd_eval(inst_t *c, const double *Ybase, const double *Pbase, const fmi2ValueReference *kn, size_t nk,
                   const fmi2Real *dv, double s, const fmi2ValueReference *un, size_t nu, double *f)
{
    size_t i, j;
    memcpy(c->Y, Ybase, sizeof(double) * (size_t)M->ny);
    memcpy(c->P, Pbase, sizeof(double) * (size_t)M->np);
    for (j = 0; j < nk; j++) *dd_ptr(c, kn[j]) += s * dv[j];
    c->dirty = 1;
    if (compute(c)) return 1;
    for (i = 0; i < nu; i++) {
        f[i] = get_value(c, un[i]);
        if (!isfinite(f[i])) return 1;
    }
    return 0;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    static const char *fn = "fmi2GetDirectionalDerivative";
    inst_t *c = (inst_t *)comp;
    size_t i, j, ny = (size_t)M->ny, np = (size_t)M->np, nu = nUnknown;
    double *Ysave, *Psave, *Ybase, *Pbase, *fp, *fm, *f0, *tab, *prev, *err, *best, h = INFINITY;
    double tsave;
    int dirty_save, level, depth = 0, have_best = 0, done_all;
    unsigned char *stop;
    fmi2Status st = fmi2OK;
    if (!c) return fmi2Error;
    if (nUnknown == 0) return fmi2OK;
    for (i = 0; i < nUnknown; i++) {
        if (check_vr(c, vUnknown_ref[i])) return fmi2Error;
        if (M->var_type[vUnknown_ref[i]] != 0)
            return st_error(c, fn, "unknown with value reference %u is not a Real variable", (unsigned)vUnknown_ref[i]);
    }
    for (j = 0; j < nKnown; j++) {
        if (check_vr(c, vKnown_ref[j])) return fmi2Error;
        if (!dd_known_ok(vKnown_ref[j]) || M->var_type[vKnown_ref[j]] != 0)
            return st_error(c, fn, "known with value reference %u is neither a continuous state nor a Real input/parameter",
                            (unsigned)vKnown_ref[j]);
    }
    Ysave = (double *)xcalloc(c, 2 * (ny + np) + (6 + 2 * DD_LEVELS) * nu + 2, sizeof(double));
    stop = (unsigned char *)xcalloc(c, nu, 1);
    if (!Ysave || !stop) { xfree(c, Ysave); xfree(c, stop); return st_error(c, fn, "out of memory"); }
    Psave = Ysave + ny;
    Ybase = Psave + np;
    Pbase = Ybase + ny;
    fp = Pbase + np;
    fm = fp + nu;
    f0 = fm + nu;
    err = f0 + nu;
    best = err + nu;
    tab = best + nu;                 /* this level's tableau row, DD_LEVELS entries per unknown */
    prev = tab + DD_LEVELS * nu;     /* the previous level's row */
    memcpy(Ysave, c->Y, sizeof(double) * ny);
    memcpy(Psave, c->P, sizeof(double) * np);
    tsave = c->t;
    dirty_save = c->dirty;
    /* base point: the values a fmi2GetReal would see now */
    if (c->state == ST_INSTANTIATED || c->state == ST_INIT) {
        M->init_update(c->t, c->Y, c->P);
        c->dirty = 1;
    }
    if (compute(c)) { st = st_error(c, fn, "%s", c->msg); goto done; }
    memcpy(Ybase, c->Y, sizeof(double) * ny);
    memcpy(Pbase, c->P, sizeof(double) * np);
    for (j = 0; j < nKnown; j++) {
        fmi2ValueReference vr = vKnown_ref[j];
        double x = *dd_ptr(c, vr), nom = 1.0, sc;
        if (dvKnown[j] == 0.0) continue;
        if (!isfinite(dvKnown[j])) { st = st_error(c, fn, "dvKnown[%lu] is not finite", (unsigned long)j); goto done; }
        if (M->var_kind[vr] == 0 && M->var_index[vr] < M->nx && M->x_nominal[M->var_index[vr]] > 0)
            nom = M->x_nominal[M->var_index[vr]];
        sc = fabs(x) > nom ? fabs(x) : nom;
        sc = 6.0554544523933429e-6 * sc / fabs(dvKnown[j]); /* cbrt(DBL_EPSILON) */
        if (sc < h) h = sc;
    }
    if (!isfinite(h)) {
        for (i = 0; i < nu; i++) dvUnknown[i] = 0.0;
        goto done;
    }
    for (i = 0; i < nu; i++) { err[i] = INFINITY; best[i] = NAN; }
    for (level = 0; level < DD_LEVELS; level++, h /= DD_CON) {
        int k;
        if (dd_eval(c, Ybase, Pbase, vKnown_ref, nKnown, dvKnown, h, vUnknown_ref, nu, fp) ||
            dd_eval(c, Ybase, Pbase, vKnown_ref, nKnown, dvKnown, -h, vUnknown_ref, nu, fm)) {
            depth = 0; /* a step that cannot be evaluated: restart the tableau at smaller steps */
            continue;
        }
        for (i = 0; i < nu; i++) {
            double *row = tab + i * DD_LEVELS, *up = prev + i * DD_LEVELS, fac = DD_CON * DD_CON;
            row[0] = (fp[i] - fm[i]) / (2.0 * h);
            if (depth == 0 && !have_best) best[i] = row[0];
            for (k = 1; k <= depth && k < DD_LEVELS; k++) {
                double e;
                row[k] = (row[k - 1] * fac - up[k - 1]) / (fac - 1.0);
                fac *= DD_CON * DD_CON;
                e = fmax(fabs(row[k] - row[k - 1]), fabs(row[k] - up[k - 1]));
                if (!stop[i] && e <= err[i]) { err[i] = e; best[i] = row[k]; }
            }
            /* the error of the highest order grows: smaller steps only add rounding */
            if (depth > 0 && depth < DD_LEVELS && fabs(row[depth] - up[depth - 1]) >= 2.0 * err[i]) stop[i] = 1;
        }
        have_best = 1;
        memcpy(prev, tab, sizeof(double) * DD_LEVELS * nu);
        depth++;
        for (done_all = 1, i = 0; i < nu; i++) if (!stop[i]) done_all = 0;
        if (done_all) break;
    }
    if (!have_best) {
        /* no central difference at any step: one-sided from the base point at the smallest one */
        double sgn = 1.0;
        if (dd_eval(c, Ybase, Pbase, vKnown_ref, nKnown, dvKnown, 0.0, vUnknown_ref, nu, f0)) {
            st = st_error(c, fn, "%s", c->msg); goto done;
        }
        h *= DD_CON;
        if (dd_eval(c, Ybase, Pbase, vKnown_ref, nKnown, dvKnown, h, vUnknown_ref, nu, fp)) {
            sgn = -1.0;
            if (dd_eval(c, Ybase, Pbase, vKnown_ref, nKnown, dvKnown, -h, vUnknown_ref, nu, fp)) {
                st = st_error(c, fn, "the model cannot be evaluated near the current point: %s", c->msg); goto done;
            }
        }
        for (i = 0; i < nu; i++) dvUnknown[i] = sgn * (fp[i] - f0[i]) / h;
    } else {
        for (i = 0; i < nu; i++) dvUnknown[i] = best[i];
    }
done:
    memcpy(c->Y, Ysave, sizeof(double) * ny);
    memcpy(c->P, Psave, sizeof(double) * np);
    c->t = tsave;
    c->dirty = dirty_save;
    xfree(c, Ysave);
    xfree(c, stop);
    return st;
}

/* ---- Model Exchange -------------------------------------------------------------------------- */

fmi2Status fmi2EnterEventMode(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    c->state = ST_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info)
{
    inst_t *c = (inst_t *)comp;
    int xch = 0;
    if (!c) return fmi2Error;
    if (event_iteration(c, &xch)) return fail(c);
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = c->terminate ? fmi2True : fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    /* true also when only a relation or a discrete variable changed: the right-hand side may
     * then be discontinuous, and importers that restart their integrator only on this flag
     * (the literal FMI 2.0 reading) must restart it (tests/me_driver.py is such an importer) */
    info->valuesOfContinuousStatesChanged = (xch || c->modes_changed) ? fmi2True : fmi2False;
    info->nextEventTimeDefined = isfinite(c->next_time) ? fmi2True : fmi2False;
    info->nextEventTime = isfinite(c->next_time) ? c->next_time : 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    c->state = ST_CONT;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component comp, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    inst_t *c = (inst_t *)comp;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!c) return fmi2Error;
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    if (compute(c)) return fail(c);
    if (check_actions(c, 1)) return fail(c);
    if (M->nzx) {
        int k;
        M->roots(c->t, c->Y, c->P, c->z);
        /* a relation that is clearly past its switching point without an indicator root
         * (an importer that missed a sign change) is caught here as a step event */
        for (k = 0; k < M->nzx; k++) {
            int i = M->zmap[k], m = M->rel_mem[i];
            double e = zeps(c, i);
            if (m >= 0 && ((c->P[m] == 0.0 && c->z[i] < -2.0 * e) || (c->P[m] != 0.0 && c->z[i] > 2.0 * e)))
                *enterEventMode = fmi2True;
        }
        track_signs(c, c->z, 0);
    }
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real time)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    c->t = time;
    c->dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t nx)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if ((int)nx != M->nx) return fmi2Error;
    memcpy(c->Y, x, sizeof(double) * nx);
    c->dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real dx[], size_t nx)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if ((int)nx != M->nx) return fmi2Error;
    if (compute(c)) return fail(c);
    M->deriv(eval_time(c), c->Y, c->P, dx);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real z[], size_t nz)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if ((int)nz != M->nzx) return fmi2Error;
    if (nz == 0) return fmi2OK;
    if (compute(c)) return fail(c);
    M->roots(c->t, c->Y, c->P, c->z);
    export_indicators(c, c->z, z);
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t nx)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if ((int)nx != M->nx) return fmi2Error;
    memcpy(x, c->Y, sizeof(double) * nx);
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x_nominal[], size_t nx)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if ((int)nx != M->nx) return fmi2Error;
    memcpy(x_nominal, M->x_nominal, sizeof(double) * nx);
    return fmi2OK;
}

/* ---- Co-Simulation ---------------------------------------------------------------------------- */

static int cs_rhs(void *user, double t, const double *x, double *dx)
{
    inst_t *c = (inst_t *)user;
    c->t = t;
    memcpy(c->Y, x, sizeof(double) * M->nx);
    c->dirty = 1;
    if (compute(c)) return 1;
    M->deriv(eval_time(c), c->Y, c->P, dx);
    {
        int i;
        for (i = 0; i < M->nx; i++) if (!isfinite(dx[i])) return 1;
    }
    return 0;
}

static int cs_ind(void *user, double t, const double *x, double *z)
{
    inst_t *c = (inst_t *)user;
    c->t = t;
    memcpy(c->Y, x, sizeof(double) * M->nx);
    c->dirty = 1;
    if (compute(c)) return 1;
    M->roots(t, c->Y, c->P, c->z);
    export_indicators(c, c->z, z);
    return 0;
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)c; (void)vr; (void)nvr; (void)order; (void)value;
    return fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)c; (void)vr; (void)nvr; (void)order; (void)value;
    return fmi2Error;
}

/* Inputs set between communication steps restart the solver.  CVODE restarts at order 1 with a
 * new step-size estimate (measured on a toy drop test with a restart every 1 ms: 6x the steps and
 * 80x the error of a run without restarts), a one-step Rosenbrock method restarts for free: after
 * the third such restart (a master that feeds inputs at every step) the instance changes to the
 * Rosenbrock method for the rest of the run. */
static void cs_input_restart(inst_t *c)
{
#ifdef LG_USE_CVODE
    int ngroups, w;
    const char *meth = getenv("LG_CS_METHOD");
    if (lg_solver_get_method(c->solver) != LG_SOLVER_CVODE || (meth && strcmp(meth, "cvode") == 0)) return;
    if (lg_solver_note_input_restart(c->solver) < 3) return;
    ngroups = M->jac_pattern && M->nx > 1 ? lg_solver_set_sparsity(c->solver, M->jac_pattern) : M->nx;
    w = ngroups >= 5;
    lg_solver_set_method(c->solver, w ? LG_SOLVER_ROS34PW2 : LG_SOLVER_RODAS4);
    if (c->logging)
        logmsg(c, fmi2OK, "logEvents", "solver: inputs set at every communication step: %s from t=%g",
               w ? "ROS34PW2" : "RODAS4", c->t);
#else
    (void)c;
#endif
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentCommunicationPoint)
{
    inst_t *c = (inst_t *)comp;
    double tend, *x;
    int *dirs = NULL, nev = 0;
    (void)noSetFMUStatePriorToCurrentCommunicationPoint;
    if (!c || !c->solver) return fmi2Error;
    if (c->terminate) return fmi2Discard;
    tend = currentCommunicationPoint + communicationStepSize;
    x = c->xsave;
    memcpy(x, c->Y, sizeof(double) * M->nx);
    /* restart only when inputs/parameters were set or the master moved the time */
    if (c->need_reset || fabs(lg_solver_get_time(c->solver) - currentCommunicationPoint) >
                             1e-12 * (fabs(currentCommunicationPoint) > 1 ? fabs(currentCommunicationPoint) : 1)) {
        if (c->need_reset) cs_input_restart(c);
        lg_solver_reset(c->solver, currentCommunicationPoint, x);
        c->need_reset = 0;
    }
    c->t = currentCommunicationPoint;
    if (M->nzx) dirs = (int *)xcalloc(c, (size_t)M->nzx, sizeof(int));
    for (;;) {
        double tr = c->t, target = tend;
        int rc, xch = 0, time_ev = 0;
        double tol = 1e-12 * (fabs(tend) > 1 ? fabs(tend) : 1);
        if (c->next_time <= tend + tol) { target = c->next_time; time_ev = 1; }
        if (target < c->t) target = c->t;
        /* toward the communication point the steps may run on to the next time event or the
         * stop time (CVODE: the state at tend from its dense output, its front stays ahead; an
         * input set before the next step restarts the solver from that state) */
        {
            double horizon = c->next_time;
            if (c->stop_defined && c->tstop < horizon) horizon = c->tstop;
            lg_solver_set_horizon(c->solver, time_ev ? NAN : horizon);
        }
        rc = lg_solver_advance(c->solver, target, &tr, x, dirs);
        if (rc < 0) {
            snprintf(c->msg, sizeof c->msg, "t=%g: ODE solver failed: %s", tr, lg_solver_error(c->solver));
            xfree(c, dirs);
            return fail(c);
        }
        c->t = tr;
        memcpy(c->Y, x, sizeof(double) * M->nx);
        c->dirty = 1;
        if (rc == LG_SOLVER_OK && !time_ev) break;
        if (rc == LG_SOLVER_OK && time_ev) c->t = target;
        if (rc == LG_SOLVER_ROOT && dirs) {
            int j, real = 0;
            /* the indicators have hysteresis (export_indicators): a root is a real crossing */
            for (j = 0; j < M->nzx; j++) {
                c->zcross[M->zmap[j]] = dirs[j]; /* +1: - to +, -1: + to - */
                if (dirs[j]) real = 1;
            }
            if (!real && !time_ev) {
                if (c->t >= tend - tol) break;
                continue;
            }
        }
        if (event_iteration(c, &xch)) { xfree(c, dirs); return fail(c); }
        if (++nev > 100000) {
            snprintf(c->msg, sizeof c->msg, "t=%g: more than 100000 events in one communication step (chattering?)", c->t);
            xfree(c, dirs);
            return fail(c);
        }
        memcpy(x, c->Y, sizeof(double) * M->nx);
        lg_solver_reset(c->solver, c->t, x);
        lg_solver_refresh_jacobian(c->solver); /* the event may have switched modes */
        if (c->terminate) { xfree(c, dirs); return fmi2Discard; }
        if (c->t >= tend - tol) break;
    }
    xfree(c, dirs);
    c->dirty = 1;
    if (compute(c)) return fail(c);
    if (check_actions(c, 1)) return fail(c);
    if (M->nz) {
        M->roots(c->t, c->Y, c->P, c->z);
        track_signs(c, c->z, 0);
    }
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }

static fmi2Status status_common(inst_t *c, const fmi2StatusKind s, int *terminated, double *t)
{
    if (!c) return fmi2Error;
    if (terminated) *terminated = c->terminate;
    if (t) *t = c->t;
    (void)s;
    return fmi2OK;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    (void)s;
    if (!c) return fmi2Error;
    *value = fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    double t;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    status_common((inst_t *)c, s, NULL, &t);
    *value = t;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    int term;
    if (s != fmi2Terminated) return fmi2Discard;
    status_common((inst_t *)c, s, &term, NULL);
    *value = term ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)c; (void)s; (void)value;
    return fmi2Discard;
}
