/*
 * lg_deriv.c -- directional and adjoint derivatives of the LandingGear FMU runtime (see
 * lg_runtime.h).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lg_runtime.h"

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

static int dd_known_ok(unsigned int vr)
{
    int k = M->var_kind[vr], i = M->var_index[vr];
    if (k == LG_SLOT_Y && i < M->nx) return 1;
    return (k == LG_SLOT_Y || k == LG_SLOT_P) && M->var_settable[vr];
}

/* the known vr, to be perturbed (a P slot: lg_p_write) */
static double *dd_ptr(inst_t *c, unsigned int vr)
{
    return M->var_kind[vr] == LG_SLOT_Y ? &c->Y[M->var_index[vr]] : lg_p_write(c) + M->var_index[vr];
}

/* the unknowns at base + s*dvKnown into f; 0 when the model evaluates to finite values */
static int dd_eval(inst_t *c, const double *Ybase, const double *Pbase, const unsigned int *kn, size_t nk,
                   const double *dv, double s, const unsigned int *un, size_t nu, double *f)
{
    size_t i, j;
    memcpy(c->Y, Ybase, sizeof(double) * (size_t)M->ny);
    memcpy(lg_p_write(c), Pbase, sizeof(double) * (size_t)M->np);
    for (j = 0; j < nk; j++) *dd_ptr(c, kn[j]) += s * dv[j];
    c->dirty = 1;
    if (compute(c)) return 1;
    for (i = 0; i < nu; i++) {
        f[i] = get_value(c, un[i]);
        if (!isfinite(f[i])) return 1;
    }
    return 0;
}

int lg_directional(inst_t *c, const char *fn, const unsigned int *vUnknown_ref, size_t nUnknown,
                   const unsigned int *vKnown_ref, size_t nKnown, const double *dvKnown, double *dvUnknown)
{
    size_t i, j, ny = (size_t)M->ny, np = (size_t)M->np, nu = nUnknown;
    double *Ysave, *Psave, *Ybase, *Pbase, *fp, *fm, *f0, *tab, *prev, *err, *best, h = INFINITY;
    double tsave;
    int dirty_save, level, depth = 0, have_best = 0, done_all;
    unsigned char *stop;
    int st = LG_OK;
    if (nUnknown == 0) return LG_OK;
    for (i = 0; i < nUnknown; i++) {
        if (check_vr(c, vUnknown_ref[i])) return LG_ERROR;
        if (M->var_type[vUnknown_ref[i]] != 0)
            return st_error(c, fn, "unknown with value reference %u is not a Real variable", (unsigned)vUnknown_ref[i]);
    }
    for (j = 0; j < nKnown; j++) {
        if (check_vr(c, vKnown_ref[j])) return LG_ERROR;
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
    /* base point: the values a get of the value would see now */
    if (c->state == ST_INSTANTIATED || c->state == ST_INIT) {
        M->init_update(c->t, c->Y, lg_p_write(c));
        c->dirty = 1;
    }
    if (compute(c)) { st = st_error(c, fn, "%s", c->msg); goto done; }
    memcpy(Ybase, c->Y, sizeof(double) * ny);
    memcpy(Pbase, c->P, sizeof(double) * np);
    for (j = 0; j < nKnown; j++) {
        unsigned int vr = vKnown_ref[j];
        double x = *dd_ptr(c, vr), nom = 1.0, sc;
        if (dvKnown[j] == 0.0) continue;
        if (!isfinite(dvKnown[j])) { st = st_error(c, fn, "dvKnown[%lu] is not finite", (unsigned long)j); goto done; }
        if (M->var_kind[vr] == LG_SLOT_Y && M->var_index[vr] < M->nx && M->x_nominal[M->var_index[vr]] > 0)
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
    memcpy(lg_p_write(c), Psave, sizeof(double) * np);
    c->t = tsave;
    c->dirty = dirty_save;
    xfree(c, Ysave);
    xfree(c, stop);
    return st;
}



/* Adjoint derivative: sensitivity[j] = sum_i seed[i] d(unknown i)/d(known j), one directional
 * derivative per known (a unit seed), so the same differences as above (FMI 3.0
 * fmi3GetAdjointDerivative; seed over the unknowns, sensitivity over the knowns). */
int lg_adjoint(inst_t *c, const char *fn, const unsigned int *unknowns, size_t nu,
               const unsigned int *knowns, size_t nk, const double *seed, double *sens)
{
    double *e, *col;
    size_t i, j;
    int st = LG_OK;
    if (nk == 0) return LG_OK;
    e = (double *)xcalloc(c, nk + nu + 2, sizeof(double));
    if (!e) return st_error(c, fn, "out of memory");
    col = e + nk + 1;
    for (j = 0; j < nk; j++) {
        int rc;
        sens[j] = 0.0;
        if (nu == 0) continue;
        e[j] = 1.0;
        rc = lg_directional(c, fn, unknowns, nu, knowns, nk, e, col);
        e[j] = 0.0;
        if (rc > LG_WARNING) { st = rc; break; }
        if (rc > st) st = rc;
        for (i = 0; i < nu; i++) sens[j] += seed[i] * col[i];
    }
    xfree(c, e);
    return st;
}
