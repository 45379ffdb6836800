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
 * difference along the direction dvKnown on the runtime's compute path (runtime assignments,
 * explicit and Newton blocks, derivatives): the step h makes each perturbed known move by at most
 * cbrt(eps) * max(|value|, nominal) (nominal: the state's nominal, else 1); when one side fails
 * (domain boundary) a one-sided difference.  Relations stay frozen (event mode semantics).  The
 * instance is restored exactly afterwards (Y, P, time, dirty flag): nothing observable changes. */

static int dd_known_ok(unsigned int vr)
{
    int k = M->var_kind[vr], i = M->var_index[vr];
    if (k == LG_SLOT_Y && i < M->nx) return 1;
    return (k == LG_SLOT_Y || k == LG_SLOT_P) && M->var_settable[vr];
}

static double *dd_ptr(inst_t *c, unsigned int vr)
{
    return M->var_kind[vr] == LG_SLOT_Y ? &c->Y[M->var_index[vr]] : &c->P[M->var_index[vr]];
}

int lg_directional(inst_t *c, const char *fn, const unsigned int *vUnknown_ref, size_t nUnknown,
                   const unsigned int *vKnown_ref, size_t nKnown, const double *dvKnown, double *dvUnknown)
{
    size_t i, j, ny = (size_t)M->ny, np = (size_t)M->np;
    double *Ysave, *Psave, *Ybase, *Pbase, *fp, *fm, h = INFINITY;
    double tsave;
    int dirty_save, okp = 0, okm = 0, side;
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
    Ysave = (double *)xcalloc(c, 2 * (ny + np) + 2 * nUnknown + 2, sizeof(double));
    if (!Ysave) return st_error(c, fn, "out of memory");
    Psave = Ysave + ny;
    Ybase = Psave + np;
    Pbase = Ybase + ny;
    fp = Pbase + np;
    fm = fp + nUnknown + 1;
    memcpy(Ysave, c->Y, sizeof(double) * ny);
    memcpy(Psave, c->P, sizeof(double) * np);
    tsave = c->t;
    dirty_save = c->dirty;
    /* base point: the values a get of the value would see now */
    if (c->state == ST_INSTANTIATED || c->state == ST_INIT) {
        M->init_update(c->t, c->Y, c->P);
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
        for (i = 0; i < nUnknown; i++) dvUnknown[i] = 0.0;
        goto done;
    }
    for (side = 1; side >= -1; side -= 2) {
        double *f = side > 0 ? fp : fm;
        int bad;
        memcpy(c->Y, Ybase, sizeof(double) * ny);
        memcpy(c->P, Pbase, sizeof(double) * np);
        for (j = 0; j < nKnown; j++) *dd_ptr(c, vKnown_ref[j]) += side * h * dvKnown[j];
        c->dirty = 1;
        bad = compute(c);
        for (i = 0; !bad && i < nUnknown; i++) {
            f[i] = get_value(c, vUnknown_ref[i]);
            if (!isfinite(f[i])) bad = 1;
        }
        if (side > 0) okp = !bad;
        else okm = !bad;
    }
    if (!okp || !okm) {
        /* one-sided difference from the base point */
        double *f = okp ? fp : fm, sgn = okp ? 1.0 : -1.0;
        if (!okp && !okm) { st = st_error(c, fn, "the model cannot be evaluated near the current point: %s", c->msg); goto done; }
        memcpy(c->Y, Ybase, sizeof(double) * ny);
        memcpy(c->P, Pbase, sizeof(double) * np);
        c->dirty = 1;
        if (compute(c)) { st = st_error(c, fn, "%s", c->msg); goto done; }
        for (i = 0; i < nUnknown; i++) dvUnknown[i] = sgn * (f[i] - get_value(c, vUnknown_ref[i])) / h;
    } else {
        for (i = 0; i < nUnknown; i++) dvUnknown[i] = (fp[i] - fm[i]) / (2.0 * h);
    }
done:
    memcpy(c->Y, Ysave, sizeof(double) * ny);
    memcpy(c->P, Psave, sizeof(double) * np);
    c->t = tsave;
    c->dirty = dirty_save;
    xfree(c, Ysave);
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
