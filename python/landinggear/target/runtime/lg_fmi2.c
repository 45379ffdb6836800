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
 * root functions of the relations (relation true <=> indicator < 0).  At an event the runtime
 * snapshots pre(), refreshes the relation memories, evaluates all discrete equations and
 * when-clauses (Jacobi sweep), commits, and repeats until nothing changes.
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
    lg_solver *solver;
    char msg[1024];
} inst_t;

/* ------------------------------------------------------------------------------------ */

static void logmsg(inst_t *c, fmi2Status st, const char *cat, const char *fmt, ...)
{
    char buf[2048];
    va_list ap;
    if (!c->cb.logger) return;
    if (st == fmi2OK && !c->logging) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    c->cb.logger(c->cb.componentEnvironment, c->name, st, cat, "%s", buf);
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

/* Solve F(y_vars) = 0 for one block; 0 on success. */
static int solve_block(inst_t *c, res_prog_fn fn, const int *row_prog, const int *rows, const int *vars, int n)
{
    double *W = c->refresh_in_rows ? c->iwork : c->work;
    double *F = W, *Fn = W + n, *dy = W + 2 * n, *y0 = W + 3 * n;
    double *J = c->refresh_in_rows ? c->ijac : c->jac;
    int *piv = c->refresh_in_rows ? c->ipiv : c->piv;
    int it, i, j;
    eval_rows(c, fn, row_prog, rows, n, F);
    if (norm_inf(F, n) == 0.0) return 0;
    for (it = 0; it < 60; it++) {
        double fn0 = norm_inf(F, n), lam = 1.0, stepmax = 0.0;
        int ok = 0;
        for (j = 0; j < n; j++) {
            double *y = var_ptr(c, vars[j]);
            double yj = *y;
            double h = 1e-7 * (fabs(yj) > 1e-5 ? fabs(yj) : 1e-5);
            *y = yj + h;
            eval_rows(c, fn, row_prog, rows, n, Fn);
            *y = yj;
            for (i = 0; i < n; i++) J[i * n + j] = (Fn[i] - F[i]) / h;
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
        if (norm_inf(F, n) == 0.0 || (stepmax < 1e-11 && isfinite(norm_inf(F, n)))) return 0;
        if (stepmax < 1e-9 && it > 0 && isfinite(norm_inf(F, n))) return 0;
    }
    return isfinite(norm_inf(F, n)) ? 1 : 2;
}

static int compute(inst_t *c)
{
    int b;
    if (!c->dirty) return 0;
    M->runtime_assign(c->t, c->Y, c->P);
    for (b = 0; b < M->nblocks; b++) {
        int o = M->block_off[b], n = M->block_off[b + 1] - o;
        int rc;
        if (M->block_explicit[b] >= 0) {
            M->explicit_prog(M->block_explicit[b], c->t, c->Y, c->P);
            continue;
        }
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
    c->dirty = 0;
    return 0;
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

static double zeps(inst_t *c, int i) { return 1e-10 * (1.0 + c->zscale[i]); }

/* remember the indicators at the last accepted point (completed step, end of an event) */
static void track_signs(inst_t *c, const double *z, int at_event)
{
    int i;
    for (i = 0; i < M->nz; i++) {
        double a = fabs(z[i]);
        if (!isfinite(a)) continue;
        if (a > c->zscale[i]) c->zscale[i] = a;
        /* at the end of an event: always; at an accepted step only when clearly off zero (an
         * integrator may report the step that ends on a root before it enters event mode) */
        if (at_event || a > zeps(c, i)) c->zlast[i] = z[i];
        if (at_event) c->zcross[i] = 0;
    }
}

/* Relation memories from the indicators (relation true <=> z < 0).  Outside the numerical band
 * around zero the sign decides.  Inside it (a root located on either side of zero):
 *   mode 0 (first pass of an event): an indicator that was clearly on one side at the last
 *          accepted point, or that the CS solver saw cross, takes the side it crosses to;
 *          otherwise the memory is kept (repeated event calls at the same point);
 *   mode 1 (later passes): plain sign rule when a state was reinitialised, else kept;
 *   mode 2 (initialization): plain sign rule. */
static void refresh_relations(inst_t *c, int mode)
{
    int i;
    if (M->nz == 0) return;
    M->roots(c->t, c->Y, c->P, c->z);
    for (i = 0; i < M->nz; i++) {
        int m = M->rel_mem[i];
        double z = c->z[i], eps = zeps(c, i);
        double plain = (z < 0.0 || (z == 0.0 && M->rel_dom[i])) ? 1.0 : 0.0;
        if (m < 0) continue;
        if (fabs(z) > eps || mode == 2) { c->P[m] = plain; continue; }
        if (mode == 0) {
            int dir = c->zcross[i];
            if (!dir && fabs(c->zlast[i]) > eps) dir = c->zlast[i] > 0 ? -1 : 1;
            if (dir) c->P[m] = dir < 0 ? 1.0 : 0.0;
        } else if (mode == 3) {
            c->P[m] = plain;
        }
        if (c->logging)
            logmsg(c, fmi2OK, "logEvents", "relation %d in band at t=%.12g: z=%g zlast=%g mode %d -> %g", i, c->t, z, c->zlast[i], mode, c->P[m]);
    }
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

static int pre_is_entry(int b)
{
    /* pre() follows the iteration only for FollowCurrent rows; EventEntry and Fixed rows (and
     * variables no discrete row writes) keep the value snapshot at event entry */
    int k;
    for (k = 0; k < M->ndisc; k++)
        if (M->disc_kind[k] == M->pre_kind[b] && M->disc_index[k] == M->pre_src[b])
            return M->disc_mode[k] != 2;
    return 1;
}

static void snapshot_pre(inst_t *c, int entry)
{
    int b;
    for (b = 0; b < M->npre; b++) {
        if (!entry && pre_is_entry(b)) continue;
        c->P[M->pre_dest[b]] = M->pre_kind[b] == 0 ? c->Y[M->pre_src[b]] : c->P[M->pre_src[b]];
    }
}

/* Event iteration at c->t; *xchanged set when a continuous state was reinitialised. */
static int event_iteration(inst_t *c, int *xchanged)
{
    int it, k, pass, i;
    int act[64];
    int nact = M->nclocks < 64 ? M->nclocks : 64;
    *xchanged = 0;
    for (i = 0; i < nact; i++) {
        double tol = 1e-9 * (fabs(c->t) > 1.0 ? fabs(c->t) : 1.0);
        act[i] = clock_ticks(c, i, c->t) && !(c->clk_last[i] >= c->t - tol);
        if (act[i]) c->clk_last[i] = c->t;
        c->P[M->clock_act[i]] = act[i] ? 1.0 : 0.0;
    }
    for (pass = 0; pass < 2; pass++) {
        snapshot_pre(c, 1);
        for (it = 0; it < MAX_EVENT_ITER; it++) {
            int changed = 0;
            c->dirty = 1;
            if (compute(c)) return -1;
            refresh_relations(c, c->init_mode ? 2 : (it == 0 && pass == 0 ? 0 : (*xchanged ? 3 : 1)));
            c->dirty = 1;
            if (compute(c)) return -1;
            /* assert/terminate conditions see the edges of this pass (before the commit) */
            if (check_actions(c, 0)) return -1;
            if (M->ndisc) M->discrete(c->t, c->Y, c->P, c->dout);
            for (k = 0; k < M->ndisc; k++) {
                int ck = M->disc_clock[k];
                if (ck >= 0 && (ck >= nact || !act[ck])) continue;
                {
                double *dst = M->disc_kind[k] == 0 ? &c->Y[M->disc_index[k]] : &c->P[M->disc_index[k]];
                double v = c->dout[k];
                if (v != *dst && !(isnan(v) && isnan(*dst))) {
                    if (M->disc_kind[k] == 0 && M->disc_index[k] < M->nx) *xchanged = 1;
                    *dst = v;
                    changed = 1;
                }
                }
            }
            c->dirty = 1;
            if (!changed) break;
            snapshot_pre(c, 0);
        }
        if (it == MAX_EVENT_ITER) {
            snprintf(c->msg, sizeof c->msg, "t=%g: event iteration did not converge after %d passes", c->t, MAX_EVENT_ITER);
            return -1;
        }
        /* clock ticks last one instant: deactivate and settle once more */
        {
            int any = 0;
            for (i = 0; i < nact; i++)
                if (act[i]) { c->P[M->clock_act[i]] = 0.0; any = 1; }
            if (!any) break;
            for (i = 0; i < nact; i++) act[i] = 0;
        }
    }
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
    if (M->initial_event_p >= 0) c->P[M->initial_event_p] = 1.0;
    /* when-conditions true at the start do not fire: settle the internal condition memories
     * (rows whose targets are no model variable) to their current values first */
    {
        int it, k;
        for (it = 0; it < MAX_EVENT_ITER; it++) {
            int changed = 0;
            c->dirty = 1;
            if (compute(c)) return -1;
            refresh_relations(c, 2);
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

static void reset_values(inst_t *c)
{
    memcpy(c->P, M->p_start, sizeof(double) * M->np);
    memcpy(c->Y, M->y_start, sizeof(double) * M->ny);
    c->t = 0.0;
    c->dirty = 1;
    c->terminate = 0;
    c->error = 0;
    c->next_time = INFINITY;
    c->state = ST_INSTANTIATED;
    if (c->zcross) memset(c->zcross, 0, sizeof(int) * (size_t)(M->nz + 1));
    if (c->zlast) memset(c->zlast, 0, sizeof(double) * (size_t)(M->nz + 1));
    if (c->zscale) memset(c->zscale, 0, sizeof(double) * (size_t)(M->nz + 1));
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
    {
        int nr = M->ny > M->ninitrows ? M->ny : M->ninitrows;
        c->res = (double *)xcalloc(c, (size_t)nr + 1, sizeof(double));
    }
    c->work = (double *)xcalloc(c, 4 * (size_t)n + 4 + 4 * (size_t)M->ninitrows, sizeof(double));
    {
        int nb = 1, b;
        for (b = 0; b < M->nblocks; b++) if (M->block_off[b + 1] - M->block_off[b] > nb) nb = M->block_off[b + 1] - M->block_off[b];
        for (b = 0; b < M->niblocks; b++) if (M->iblock_off[b + 1] - M->iblock_off[b] > nb) nb = M->iblock_off[b + 1] - M->iblock_off[b];
        c->jac = (double *)xcalloc(c, (size_t)nb * nb, sizeof(double));
        c->piv = (int *)xcalloc(c, (size_t)nb, sizeof(int));
        c->ijac = (double *)xcalloc(c, (size_t)nb * nb, sizeof(double));
        c->ipiv = (int *)xcalloc(c, (size_t)nb, sizeof(int));
        c->iwork = (double *)xcalloc(c, 4 * (size_t)nb + 4, sizeof(double));
    }
    {
        int nd = M->ndisc;
        if (M->nact > nd) nd = M->nact;
        if (M->ndyntime > nd) nd = M->ndyntime;
        c->dout = (double *)xcalloc(c, (size_t)nd + 1, sizeof(double));
    }
    c->rtol = 1e-6;
    reset_values(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return;
    if (c->solver) lg_solver_free(c->solver);
    xfree(c, c->Y); xfree(c, c->P); xfree(c, c->dx); xfree(c, c->xsave); xfree(c, c->z); xfree(c, c->zpre); xfree(c, c->zscale); xfree(c, c->zlast); xfree(c, c->zcross);
    xfree(c, c->res); xfree(c, c->work); xfree(c, c->jac); xfree(c, c->piv); xfree(c, c->ijac); xfree(c, c->ipiv); xfree(c, c->iwork); xfree(c, c->dout);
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

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if (initialize(c)) return fail(c);
    if (c->type == fmi2CoSimulation) {
        double atol = c->rtol * 1e-2;
        c->solver = lg_solver_new(M->nx, M->nz, cs_rhs, M->nz ? cs_ind : NULL, c, c->rtol, atol);
        if (!c->solver) { snprintf(c->msg, sizeof c->msg, "cannot create the ODE solver"); return fail(c); }
        {
            double *at = (double *)xcalloc(c, (size_t)M->nx + 1, sizeof(double));
            int i;
            for (i = 0; i < M->nx; i++) at[i] = c->rtol * M->x_nominal[i];
            if (M->nx) lg_solver_set_atol_vector(c->solver, at);
            xfree(c, at);
        }
        /* structural sparsity of the Jacobian from the generator: columns that share no row
         * are perturbed together (LG_DENSE_JACOBIAN=1 in the environment: dense, for
         * diagnosis and benchmarks) */
        if (M->jac_pattern && M->nx > 1) {
            const char *dense = getenv("LG_DENSE_JACOBIAN");
            if (!(dense && dense[0] == '1')) {
                int ng = lg_solver_set_sparsity(c->solver, M->jac_pattern);
                if (c->logging) logmsg(c, fmi2OK, "logEvents", "solver: %d Jacobian column groups for %d states", ng, M->nx);
            }
        }
        /* method: with algebraic blocks solved by Newton inside the rhs, the difference-quotient
         * Jacobian carries the Newton tolerance as noise; RODAS4 (which needs the exact Jacobian
         * for its order) then takes many small steps, the Rosenbrock-W method ROS34PW2 (any
         * Jacobian keeps its order) does not and reuses the Jacobian over many steps.  Without
         * implicit blocks RODAS4 (order 4) is as cheap and more accurate.  LG_CS_METHOD=rodas4 or
         * ros34pw2 in the environment overrides the choice (diagnosis, benchmarks). */
        {
            const char *meth = getenv("LG_CS_METHOD");
            int b, implicit = 0;
            for (b = 0; b < M->nblocks; b++)
                if (M->block_explicit[b] < 0) { implicit = 1; break; }
            if (meth && strcmp(meth, "rodas4") == 0) implicit = 0;
            else if (meth && strcmp(meth, "ros34pw2") == 0) implicit = 1;
            lg_solver_set_method(c->solver, implicit ? LG_SOLVER_ROS34PW2 : LG_SOLVER_RODAS4);
            if (c->logging)
                logmsg(c, fmi2OK, "logEvents", "solver: %s", implicit ? "ROS34PW2 (Rosenbrock-W, Jacobian reuse)" : "RODAS4");
        }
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
    M->deriv(c->t, c->Y, c->P, c->dx);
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
    (void)comp; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

static fmi2Status set_value(inst_t *c, fmi2ValueReference vr, double v)
{
    int k, i;
    if (check_vr(c, vr)) return fmi2Error;
    k = M->var_kind[vr];
    i = M->var_index[vr];
    if (!M->var_settable[vr]) {
        logmsg(c, fmi2Warning, "logStatusWarning", "variable with value reference %u cannot be set", (unsigned)vr);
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

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    (void)comp; (void)vr; (void)value;
    return nvr == 0 ? fmi2OK : fmi2Error;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { (void)c; (void)s; (void)n; return fmi2Error; }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) { (void)c; (void)b; (void)n; (void)s; return fmi2Error; }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[])
{
    (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    return fmi2Error;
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
    info->valuesOfContinuousStatesChanged = xch ? fmi2True : fmi2False;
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
    if (M->nz) {
        int i;
        M->roots(c->t, c->Y, c->P, c->z);
        /* a relation whose indicator left zero without a sign change (e.g. exactly 0 at the
         * start, which integrators do not report as a root) is caught here as a step event */
        for (i = 0; i < M->nz; i++) {
            int m = M->rel_mem[i];
            if (m >= 0 && fabs(c->z[i]) > zeps(c, i) && ((c->z[i] < 0.0) != (c->P[m] != 0.0)))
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
    M->deriv(c->t, c->Y, c->P, dx);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real z[], size_t nz)
{
    inst_t *c = (inst_t *)comp;
    if (!c) return fmi2Error;
    if ((int)nz != M->nz) return fmi2Error;
    if (nz == 0) return fmi2OK;
    if (compute(c)) return fail(c);
    M->roots(c->t, c->Y, c->P, z);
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
    M->deriv(t, c->Y, c->P, dx);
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
    M->roots(t, c->Y, c->P, z);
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
        lg_solver_reset(c->solver, currentCommunicationPoint, x);
        c->need_reset = 0;
    }
    c->t = currentCommunicationPoint;
    if (M->nz) dirs = (int *)xcalloc(c, (size_t)M->nz, sizeof(int));
    for (;;) {
        double tr = c->t, target = tend;
        int rc, xch = 0, time_ev = 0;
        double tol = 1e-12 * (fabs(tend) > 1 ? fabs(tend) : 1);
        if (c->next_time <= tend + tol) { target = c->next_time; time_ev = 1; }
        if (target < c->t) target = c->t;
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
            M->roots(c->t, c->Y, c->P, c->z);
            for (j = 0; j < M->nz; j++) {
                /* an indicator that only moves inside the band around zero (e.g. from -1e-13
                 * to 0 right after the event that put it there) has not crossed */
                if (dirs[j] && fabs(c->z[j]) <= zeps(c, j) && fabs(c->zlast[j]) <= zeps(c, j)) dirs[j] = 0;
                c->zcross[j] = dirs[j]; /* +1: - to +, -1: + to - */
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
