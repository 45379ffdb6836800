/*
 * lg_core.c -- version-independent core of the LandingGear FMU runtime (see lg_runtime.h):
 * the instance, logging, values, and the continuous evaluation.  The model itself is the table
 * LG_MODEL filled in by the generated model.c.
 *
 * Storage: Y = solver vector (continuous states first, then algebraic and output variables),
 * P = parameter vector of rumoca's Solve IR (declared parameters, discrete variables, pre()
 * snapshots, relation memories, clock activations).
 *
 * Continuous evaluation: runtime discrete assignments, then every algebraic block solved by
 * Newton's method (finite-difference Jacobian, partial pivoting, backtracking line search,
 * with a gradient-descent fallback step), then the derivatives.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lg_runtime.h"

/* ------------------------------------------------------------------------------------ */

/* The message is formatted here and handed to the API layer's logger as text (the FMI 2.0 layer
 * doubles '%' for importers that read it as a format). */
void logmsg(inst_t *c, int st, const char *cat, const char *fmt, ...)
{
    char buf[2048];
    va_list ap;
    if (!c->emit || !c->logger) return;
    if (st == LG_OK && !c->logging) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    c->emit(c, st, cat, buf);
}

void *xcalloc(inst_t *c, size_t n, size_t sz)
{
    if (n == 0) n = 1;
    return c->alloc ? c->alloc(n, sz) : calloc(n, sz);
}

void xfree(inst_t *c, void *p)
{
    if (!p) return;
    if (c->dealloc) c->dealloc(p);
    else free(p);
}

/* ---- algebraic blocks ------------------------------------------------------------------ */

/* the unknown v of a block: Y[v], or P[-1 - v] (initial blocks; written: lg_p_write) */
static double *var_ptr(inst_t *c, int v) { return v >= 0 ? &c->Y[v] : lg_p_write(c) + (-1 - v); }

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
int solve_block(inst_t *c, res_prog_fn fn, const int *row_prog, const int *rows, const int *vars, int n)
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
        if (lg_lu_factor(J, n, piv) == 0) {
            lg_lu_solve(J, n, piv, dy);
        } else {
            /* singular Jacobian: small steepest-descent-like perturbation fallback */
            for (j = 0; j < n; j++) dy[j] = -F[j < n ? j : 0] * 1e-3;
        }
        for (; lam > 1e-6; lam *= 0.5) {
            for (j = 0; j < n; j++) *var_ptr(c, vars[j]) = y0[j] + lam * dy[j];
            eval_rows(c, fn, row_prog, rows, n, Fn);
            if (norm_inf(Fn, n) < fn0 || norm_inf(Fn, n) == 0.0) { ok = 1; break; }
        }
        if (ok && norm_inf(Fn, n) > 0.5 * fn0) {
            /* a step that barely lowers the residual: shorter steps while they lower it more.
             * Newton on a square-root law (a turbulent orifice whose flow is given: the port
             * pressure of a servo valve whose spool crosses its centre) overshoots to the mirror
             * point, -(p - p0), and back; each full step lowers the residual a little, so the
             * iteration cycled between +-2e9 Pa (Tests.Hydraulic.ServoActuator, CS with CVODE) */
            double best = norm_inf(Fn, n), lb = lam, l;
            for (l = 0.5 * lam; l > 1e-6; l *= 0.5) {
                double r;
                for (j = 0; j < n; j++) *var_ptr(c, vars[j]) = y0[j] + l * dy[j];
                eval_rows(c, fn, row_prog, rows, n, Fn);
                r = norm_inf(Fn, n);
                if (!(r < best)) break;
                best = r;
                lb = l;
            }
            if (lb != l) {
                for (j = 0; j < n; j++) *var_ptr(c, vars[j]) = y0[j] + lb * dy[j];
                eval_rows(c, fn, row_prog, rows, n, Fn);
            }
            lam = lb;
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
double eval_time(inst_t *c)
{
    if (!c->in_event && c->t >= c->next_time) return nextafter(c->next_time, -INFINITY);
    /* at the instant of the last event (handling it, and the first point of the integration
     * that leaves it) the right limit: p - time < q is true from a time event at p - q on */
    if (c->t == c->t_event) return nextafter(c->t, INFINITY);
    return c->t;
}

/* block b by Newton: on the tear unknowns first and, on failure, on all unknowns of the block
 * (0: solved, -1: c->msg set) */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline)) /* (out of line: compute_block, inlined per block into the loops below, stays small) */
#endif
static int newton_block(inst_t *c, int b)
{
    int o = M->block_off[b], n = M->block_off[b + 1] - o;
    int rc = 1;
    if (M->tear_off[b + 1] > M->tear_off[b]) {
        c->torn_block = b;
        rc = solve_block(c, M->residual_prog, M->row_prog, M->tear_rows + M->tear_rows_off[b],
                         M->tear_vars + M->tear_off[b], M->tear_off[b + 1] - M->tear_off[b]);
        c->torn_block = -1;
    }
    if (rc != 0)
        rc = solve_block(c, M->residual_prog, M->row_prog, M->block_rows + o, M->block_vars + o, n);
    if (rc == 0) return 0;
    snprintf(c->msg, sizeof c->msg, "t=%g: algebraic system (block %d, %d unknowns) %s", c->t, b, n,
             rc == 2 ? "has no finite solution" : "did not converge");
    return -1;
}

/* block b of the continuous equations, as compute_at solves it (0: solved, -1: c->msg set) */
static inline int compute_block(inst_t *c, int b)
{
    if (M->block_explicit[b] >= 0 && M->explicit_prog(M->block_explicit[b], c->t, c->Y, c->P) == 0)
        return 0;
    return newton_block(c, b);
}

/* the continuous equations at c->t: runtime_assign, then every block */
static int compute_at(inst_t *c)
{
    int b;
    M->runtime_assign(c->t, c->Y, lg_p_eval(c));
    for (b = 0; b < M->nblocks; b++) {
        if (M->explicit_run && !c->per_block) {
            /* the explicit blocks from b on in one run: b is then the first one it did not solve */
            b = M->explicit_run(b, c->t, c->Y, c->P);
            if (b >= M->nblocks) break;
            if (newton_block(c, b) != 0) return -1;
        } else if (compute_block(c, b) != 0) {
            return -1;
        }
    }
    return 0;
}

/* What the relations read at c->t: runtime_assign and the blocks of root_blocks
 * (M->nroot_blocks >= 0), not the whole model */
static int compute_root_blocks_at(inst_t *c)
{
    int k, rc = 0;
    M->runtime_assign(c->t, c->Y, lg_p_eval(c));
    for (k = 0; k < M->nroot_blocks && rc == 0; k++) rc = compute_block(c, M->root_blocks[k]);
    return rc;
}

/* fn with c->t at the time the equations see (eval_time), c->t restored after */
static int at_eval_time(inst_t *c, int (*fn)(inst_t *))
{
    double t = c->t;
    int rc;
    c->t = eval_time(c);
    rc = fn(c);
    c->t = t;
    return rc;
}

int compute(inst_t *c)
{
    int rc;
    if (!c->dirty) return 0;
    rc = at_eval_time(c, compute_at);
    if (rc == 0) c->dirty = 0;
    return rc;
}

/* The relations' blocks only (compute_root_blocks_at).  The other algebraics are not brought up
 * to date, so c->dirty stays set (the next compute solves everything).  GearWalkBraking
 * pbmFuzzy: the indicators at the solver's trial points were 21 % of a Co-Simulation run's
 * instructions with the whole model solved for them. */
int compute_roots(inst_t *c)
{
    if (!c->dirty) return 0;
    return at_eval_time(c, compute_root_blocks_at);
}

/* ---- instance ------------------------------------------------------------------------------ */

char *dup_string(inst_t *c, const char *v)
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

void reset_values(inst_t *c)
{
    if (c->S) reset_strings(c);
    memcpy(lg_p_write(c), M->p_start, sizeof(double) * M->np);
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
    /* the Newton scales and the flags a fresh instance starts with: a run after fmi2Reset is
     * bit for bit a fresh instance's (ysc sets the difference steps of the Jacobians) */
    if (c->ysc) memset(c->ysc, 0, sizeof(double) * (size_t)(M->ny + 1));
    c->need_reset = 0;
    c->zmemo_ok = 0;
    c->zmemo_cur = 0;
    {
        int i;
        for (i = 0; i < LG_MAX_CLOCKS; i++) c->clk_last[i] = -INFINITY;
    }
}

inst_t *lg_new_instance(int fmi, const char *name, int type, int logging, void *(*alloc)(size_t, size_t),
                        void (*dealloc)(void *), lg_emit_fn emit, void *env, lg_any_fn logger)
{
    inst_t *c;
    int n;
    c = alloc ? (inst_t *)alloc(1, sizeof(inst_t)) : (inst_t *)calloc(1, sizeof(inst_t));
    if (!c) return NULL;
    memset(c, 0, sizeof *c);
    c->alloc = alloc;
    c->dealloc = dealloc;
    c->emit = emit;
    c->env = env;
    c->logger = logger;
    c->fmi = fmi;
    c->type = type;
    c->logging = logging ? 1 : 0;
    {
        /* LG_EXPLICIT_RUN=0: the explicit blocks solved by one explicit_prog call each, as the
         * generated code of issue 10's filing did (the "before" of bench/RESULTS.md) */
        const char *er = getenv("LG_EXPLICIT_RUN");
        c->per_block = er && er[0] == '0';
    }
    c->name = (char *)xcalloc(c, strlen(name ? name : "") + 1, 1);
    strcpy(c->name, name ? name : "");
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

void lg_free_instance(inst_t *c)
{
    if (!c) return;
    if (c->solver) lg_solver_free(c->solver);
    if (c->zmemo) xfree(c, c->zmemo);
    if (c->cs_dirs) xfree(c, c->cs_dirs);
    if (c->ev_pround) xfree(c, c->ev_pround);
    xfree(c, c->Y); xfree(c, lg_p_write(c)); xfree(c, c->dx); xfree(c, c->xsave); xfree(c, c->z); xfree(c, c->zpre); xfree(c, c->zscale); xfree(c, c->zlast); xfree(c, c->zcross); xfree(c, c->zk); xfree(c, c->zeno);
    xfree(c, c->res); xfree(c, c->work); xfree(c, c->jac); xfree(c, c->piv); xfree(c, c->ijac); xfree(c, c->ipiv); xfree(c, c->iwork); xfree(c, c->dout); xfree(c, c->ysc);
    if (c->S) {
        free_strings(c);
        xfree(c, c->S);
    }
    xfree(c, c->name);
    if (c->dealloc) c->dealloc(c);
    else free(c);
}

int fail(inst_t *c)
{
    c->state = ST_ERROR;
    c->error = 1;
    logmsg(c, LG_ERROR, "logStatusError", "%s", c->msg);
    return LG_ERROR;
}

int check_vr(inst_t *c, unsigned int vr)
{
    if ((int)vr >= M->nvars) {
        snprintf(c->msg, sizeof c->msg, "unknown value reference %u", (unsigned)vr);
        logmsg(c, LG_ERROR, "logStatusError", "%s", c->msg);
        return -1;
    }
    return 0;
}

double get_value(inst_t *c, unsigned int vr)
{
    int k = M->var_kind[vr], i = M->var_index[vr];
    if (k == LG_SLOT_Y) return c->Y[i];
    if (k == LG_SLOT_P) return c->P[i];
    if (k == LG_SLOT_S) return NAN; /* a String (fmi2GetString) */
    M->deriv(eval_time(c), c->Y, c->P, c->dx);
    return c->dx[i];
}

int prepare_get(inst_t *c)
{
    if (c->state == ST_INSTANTIATED || c->state == ST_INIT) {
        /* before initialisation: start values; derived quantities from the start point */
        M->init_update(c->t, c->Y, lg_p_write(c));
        c->dirty = 1;
    }
    if (compute(c)) { logmsg(c, LG_WARNING, "logStatusWarning", "%s", c->msg); return LG_WARNING; }
    return LG_OK;
}

int set_value(inst_t *c, unsigned int vr, double v)
{
    int k, i;
    if (check_vr(c, vr)) return LG_ERROR;
    k = M->var_kind[vr];
    i = M->var_index[vr];
    if (!M->var_settable[vr]) {
        /* a structural parameter (its value is built into the code), a calculated or output variable */
        logmsg(c, LG_ERROR, "logStatusError", "variable '%s' (value reference %u) cannot be set: %s", lg_var_name(vr),
               (unsigned)vr, k == LG_SLOT_P ? "its value is built into this FMU's code (or calculated from other "
               "parameters); build the FMU with the new value" : "it is not an input, parameter or state");
        return LG_ERROR;
    }
    /* (a Y value too changes the version: the memo's key holds the states, not the other
     * values of Y an importer may set) */
    if (k == LG_SLOT_Y) { c->Y[i] = v; lg_values_changed(c); }
    else if (k == LG_SLOT_P) lg_p_set(c, i, v);
    else return LG_ERROR;
    c->dirty = 1;
    c->need_reset = 1;
    return LG_OK;
}

/* String parameters have variability "fixed": settable until initialization ends.  The
 * equations do not read them (rumoca folds String values into the code); an importer sees the
 * value it set. */
int set_string(inst_t *c, unsigned int vr, const char *v)
{
    char *d;
    if (check_vr(c, vr)) return LG_ERROR;
    if (M->var_kind[vr] != LG_SLOT_S || !M->var_settable[vr] ||
        !(c->state == ST_INSTANTIATED || c->state == ST_INIT)) {
        logmsg(c, LG_ERROR, "logStatusError", "value reference %u: not a String parameter that can be set now",
               (unsigned)vr);
        return LG_ERROR;
    }
    d = dup_string(c, v);
    if (!d) return LG_ERROR;
    xfree(c, c->S[M->var_index[vr]]);
    c->S[M->var_index[vr]] = d;
    return LG_OK;
}

const char *state_name(int state)
{
    static const char *names[] = {"Instantiated", "Initialization Mode", "Event Mode", "Continuous-Time Mode",
                                  "Step Mode", "Terminated", "Error"};
    return state >= 0 && state <= ST_ERROR ? names[state] : "unknown";
}

int st_error(inst_t *c, const char *fn, const char *fmt, ...)
{
    char buf[800];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    snprintf(c->msg, sizeof c->msg, "%s: %s", fn, buf);
    logmsg(c, LG_ERROR, "logStatusError", "%s", c->msg);
    return LG_ERROR;
}


/* ---- the API calls both FMI versions share -------------------------------------------------- */

int lg_allowed(inst_t *c, const char *fn, unsigned states, unsigned ifaces)
{
    if (!(ifaces & (c->type == LG_CS ? IF_CS : IF_ME))) {
        logmsg(c, LG_ERROR, "logStatusError", "%s: a %s function, this instance is %s", fn,
               ifaces == IF_ME ? "Model Exchange" : "Co-Simulation",
               c->type == LG_CS ? "Co-Simulation" : "Model Exchange");
        return 0;
    }
    if (!(states & S_(c->state))) {
        /* FMI 2.0 calls the Co-Simulation Step Mode stepComplete */
        const char *st = c->fmi == 2 && c->type == LG_CS && c->state == ST_STEP ? "stepComplete" : state_name(c->state);
        logmsg(c, LG_ERROR, "logStatusError", "%s: not allowed in %s (FMI %d.0 state machine)", fn, st, c->fmi);
        return 0;
    }
    return 1;
}

int lg_not_terminated(inst_t *c, const char *fn)
{
    if (!c->terminate) return 1;
    logmsg(c, LG_ERROR, "logStatusError", "%s: the model called terminate() at t=%.17g (%s): the simulation has "
           "ended; call fmi%dTerminate, fmi%dReset or fmi%dFreeInstance", fn, c->t,
           c->fmi == 2 ? "fmi2Terminated is true" : "terminateSimulation was returned", c->fmi, c->fmi, c->fmi);
    return 0;
}

int lg_enter(inst_t *c, const char *fn, unsigned states, unsigned ifaces, int advances)
{
    return c && lg_allowed(c, fn, states, ifaces) && (!advances || lg_not_terminated(c, fn));
}

int lg_set_debug_logging(inst_t *c, const char *fn, int on)
{
    if (!lg_enter(c, fn, S_ANY, IF_BOTH, 0)) return LG_ERROR;
    c->logging = on ? 1 : 0;
    return LG_OK;
}

int lg_setup_experiment(inst_t *c, const char *fn, int tol_defined, double tol, double start, int stop_defined,
                        double stop)
{
    if (!lg_enter(c, fn, S_(ST_INSTANTIATED), IF_BOTH, 0)) return LG_ERROR;
    if (tol_defined && tol > 0) c->rtol = tol;
    c->t = start;
    c->stop_defined = stop_defined ? 1 : 0;
    c->tstop = stop;
    return LG_OK;
}

int lg_enter_initialization(inst_t *c, const char *fn)
{
    if (!lg_enter(c, fn, S_(ST_INSTANTIATED), IF_BOTH, 0)) return LG_ERROR;
    c->state = ST_INIT;
    return LG_OK;
}

int lg_terminate(inst_t *c, const char *fn)
{
    if (!lg_enter(c, fn, S_(ST_EVENT) | S_(ST_CONT) | S_(ST_STEP), IF_BOTH, 0)) return LG_ERROR;
    c->state = ST_TERMINATED;
    if (c->solver && c->logging) {
        lg_solver_stats st;
        lg_solver_get_stats(c->solver, &st);
        logmsg(c, LG_OK, "logEvents", "solver: %ld steps, %ld rejected, %ld rhs, %ld jacobians, %ld LU, %ld indicator evaluations, %ld roots, %ld resets",
               st.n_steps, st.n_rejected, st.n_rhs, st.n_jac, st.n_lu, st.n_ind, st.n_roots, st.n_resets);
    }
    return LG_OK;
}

int lg_reset(inst_t *c, const char *fn)
{
    if (!lg_enter(c, fn, S_ANY, IF_BOTH, 0)) return LG_ERROR;
    if (c->solver) { lg_solver_free(c->solver); c->solver = NULL; }
    reset_values(c);
    c->rtol = 1e-6;
    c->event_pending = 0;
    return LG_OK;
}

int lg_enter_event_mode(inst_t *c, const char *fn, unsigned states, unsigned ifaces)
{
    if (!lg_enter(c, fn, states, ifaces, 0)) return LG_ERROR;
    if ((ifaces & IF_CS) && c->type == LG_CS && !c->event_mode_used) {
        logmsg(c, LG_ERROR, "logStatusError", "%s: the instance was created with eventModeUsed = false", fn);
        return LG_ERROR;
    }
    if (!lg_not_terminated(c, fn)) return LG_ERROR;
    c->state = ST_EVENT;
    return LG_OK;
}

int lg_update_discrete(inst_t *c, const char *fn, unsigned ifaces, lg_event_info *info)
{
    int xch = 0;
    if (!lg_enter(c, fn, S_(ST_EVENT), ifaces, 1)) return LG_ERROR;
    if (event_iteration(c, &xch)) return fail(c);
    info->need_update = 0;
    info->terminate = c->terminate ? 1 : 0;
    info->nominals_changed = 0;
    /* true also when only a relation or a discrete variable changed: the right-hand side may
     * then be discontinuous, and importers that restart their integrator only on this flag
     * (the literal FMI 2.0 reading) must restart it (tests/me_driver.py is such an importer) */
    info->values_changed = (xch || c->modes_changed) ? 1 : 0;
    info->next_defined = isfinite(c->next_time) ? 1 : 0;
    info->next_time = isfinite(c->next_time) ? c->next_time : 0.0;
    return LG_OK;
}

int lg_enter_continuous_mode(inst_t *c, const char *fn)
{
    if (!lg_enter(c, fn, S_(ST_EVENT), IF_ME, 1)) return LG_ERROR;
    c->state = ST_CONT;
    return LG_OK;
}

int lg_api_completed_step(inst_t *c, const char *fn, int *enter_event, int *terminate)
{
    *enter_event = 0;
    *terminate = 0;
    if (!lg_enter(c, fn, S_(ST_CONT), IF_ME, 1)) return LG_ERROR;
    return lg_completed_step(c, enter_event);
}

int lg_set_time(inst_t *c, const char *fn, double t)
{
    if (!lg_enter(c, fn, S_(ST_EVENT) | S_(ST_CONT), IF_ME, 1)) return LG_ERROR;
    c->t = t;
    c->dirty = 1;
    return LG_OK;
}

/* 0 when n is the model's count `have` of `noun`, else the error logged and -1 */
static int check_count(inst_t *c, const char *fn, const char *what, size_t n, int have, const char *noun)
{
    if ((int)n == have) return 0;
    st_error(c, fn, "%s = %lu, the model has %d %s", what, (unsigned long)n, have, noun);
    return -1;
}

int lg_set_continuous_states(inst_t *c, const char *fn, const char *what, const double *x, size_t nx)
{
    if (!lg_enter(c, fn, S_(ST_CONT), IF_ME, 1)) return LG_ERROR;
    if (check_count(c, fn, what, nx, M->nx, "states")) return LG_ERROR;
    memcpy(c->Y, x, sizeof(double) * nx);
    c->dirty = 1;
    return LG_OK;
}

int lg_get_vector(inst_t *c, const char *fn, int which, const char *what, double *out, size_t n)
{
    int have = which == LG_VEC_INDICATORS ? M->nzx : M->nx;
    if (!lg_enter(c, fn, which == LG_VEC_NOMINALS ? S_ANY : S_MODEL, IF_ME, 0)) return LG_ERROR;
    if (check_count(c, fn, what, n, have, which == LG_VEC_INDICATORS ? "event indicators" : "states")) return LG_ERROR;
    if (n == 0 && which == LG_VEC_INDICATORS) return LG_OK;
    if (which == LG_VEC_STATES) memcpy(out, c->Y, sizeof(double) * n);
    else if (which == LG_VEC_NOMINALS) memcpy(out, M->x_nominal, sizeof(double) * n);
    else {
        if (compute(c)) return fail(c);
        if (which == LG_VEC_DERIVATIVES) M->deriv(eval_time(c), c->Y, c->P, out);
        else {
            M->roots(c->t, c->Y, c->P, c->z);
            export_indicators(c, c->z, out);
        }
    }
    return LG_OK;
}
