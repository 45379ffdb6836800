/*
 * lg_events.c -- events of the LandingGear FMU runtime (see lg_runtime.h): relations and event
 * indicators, the event iteration, time events and clocks, asserts and terminate(), and the
 * initialisation.
 *
 * Relations are frozen between events (their memory slot in P); the event indicators are the
 * root functions of the relations on continuous values, with hysteresis (see refresh_relations).
 * At an event the runtime iterates to the fixed point of Modelica appendix B: with pre() fixed,
 * sweeps of relations, discrete equations and when-clauses until they agree, then pre(v) := v and
 * the when-condition memories, until nothing changes (event_iteration_body); reinit() is
 * assigned between rounds.  rumoca's per-row pre modes (Solve IR discrete.pre_modes) are not
 * needed by that scheme: the value a when-equation keeps is read from pre()
 * (modelgen._hold_from_pre).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lg_runtime.h"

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

double zeps(inst_t *c, int i) { return 1e-12 * c->zscale[i] + 1e-15; }

static double rel_plain(int i, double z) { return (z < 0.0 || (z == 0.0 && M->rel_dom[i])) ? 1.0 : 0.0; }

/* relation i at the value z is past its switching point while its memory says otherwise: by more
 * than twice its band for a relation with an event indicator (a crossing no indicator root
 * reported, not noise on the boundary), by the plain sign rule for one without */
static int rel_moved(inst_t *c, int i, double z)
{
    int m = M->rel_mem[i];
    double e;
    if (m < 0) return 0;
    if (c->zk[i] < 0) return rel_plain(i, z) != c->P[m];
    e = zeps(c, i);
    return (c->P[m] == 0.0 && z < -2.0 * e) || (c->P[m] != 0.0 && z > 2.0 * e);
}

int relations_moved(inst_t *c)
{
    int i;
    for (i = 0; i < M->nz; i++)
        if (rel_moved(c, i, c->z[i])) return 1;
    return 0;
}

/* the exported indicators h (M->nzx) from the relation values z (M->nz) */
void export_indicators(inst_t *c, const double *z, double *h)
{
    int k;
    for (k = 0; k < M->nzx; k++) {
        int i = M->zmap[k], m = M->rel_mem[i];
        double e = zeps(c, i);
        h[k] = m < 0 ? z[i] : (c->P[m] != 0.0 ? z[i] - e : z[i] + e);
    }
}

/* remember the indicators at the last accepted point (completed step, end of an event) */
void track_signs(inst_t *c, const double *z, int at_event)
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
            lg_p_set(c, m, nv);
            nchg++;
            c->last_rel = i;
            if (c->logging)
                logmsg(c, LG_OK, "logEvents", "t=%.12g: relation %d %s -> %s (z=%g)", c->t, i, M->rel_name[i],
                       nv != 0.0 ? "true" : "false", z);
            if (!init && nv != 0.0 && c->zk[i] >= 0 && zeno_note(c, i)) return -1;
        }
    }
    return nchg;
}

int check_actions(inst_t *c, int asserts_only)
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
            logmsg(c, LG_OK, "logEvents", "terminate() at t=%g: %s", c->t, buf);
        }
    }
    return 0;
}

/* pre(v) := v for every variable pre() reads; the number of values that changed */
static int snapshot_pre(inst_t *c)
{
    int b, n = 0;
    for (b = 0; b < M->npre; b++) {
        double v = M->pre_kind[b] == LG_SLOT_Y ? c->Y[M->pre_src[b]] : c->P[M->pre_src[b]];
        double d = c->P[M->pre_dest[b]];
        if (v != d && !(isnan(v) && isnan(d))) { lg_p_set(c, M->pre_dest[b], v); n++; }
    }
    return n;
}

/* A row committed between the rounds of the event iteration, not inside one: rumoca's
 * when-condition memories (the pre() of a when-condition), and reinit(x, expr) of a state, whose
 * value MLS 8.3.6 assigns "at the end of the current event iteration step ... after all other
 * evaluations of the model and before copying x to pre(x)".  Within a round the state keeps its
 * value, so the relations and when-conditions of the round see the state before the reinit
 * (Tests.Hybrid.StickSlip: the mass sticks on vrel > 0 of the left limit, v := vBelt after). */
static int between_rounds(int k)
{
    return M->disc_internal[k] != 0 || (M->disc_kind[k] == LG_SLOT_Y && M->disc_index[k] < M->nx);
}

/* commit the discrete rows c->dout of one kind (round_end: the rows of between_rounds, or the
 * model's discrete variables); the number of values that changed */
static int commit_rows(inst_t *c, const int *act, int nact, int round_end, int *xchanged, int *last)
{
    int k, n = 0;
    for (k = 0; k < M->ndisc; k++) {
        int ck = M->disc_clock[k], in_y = M->disc_kind[k] == LG_SLOT_Y, j = M->disc_index[k];
        double old, v;
        if (between_rounds(k) != (round_end != 0)) continue;
        if (ck >= 0 && (ck >= nact || !act[ck])) continue;
        old = in_y ? c->Y[j] : c->P[j];
        v = c->dout[k];
        if (v != old && !(isnan(v) && isnan(old))) {
            if (in_y && j < M->nx) *xchanged = 1;
            if (in_y) c->Y[j] = v;
            else lg_p_set(c, j, v);
            n++;
            if (last) *last = k;
        }
    }
    return n;
}

/* Event iteration at c->t; *xchanged set when a continuous state was reinitialised. */
static int event_iteration_body(inst_t *c, int *xchanged, double *pround);

int event_iteration(inst_t *c, int *xchanged)
{
    int rc;
    if (M->hold_p >= 0 && !c->ev_pround) {
        c->ev_pround = (double *)xcalloc(c, (size_t)M->np + 1, sizeof(double));
        if (!c->ev_pround) { snprintf(c->msg, sizeof c->msg, "t=%g: event iteration: out of memory", c->t); return -1; }
    }
    c->in_event = 1;
    c->dirty = 1;
    c->t_event = c->init_mode ? -INFINITY : c->t;
    c->modes_changed = 0;
    rc = event_iteration_body(c, xchanged, M->hold_p >= 0 ? c->ev_pround : NULL);
    if (M->hold_p >= 0) lg_p_set(c, M->hold_p, 0.0);
    lg_values_changed(c); /* (the discrete rows into Y other than the states, too) */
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

/* FNV-1a hash of P: the sweeps of a round are a function of P (the states are fixed within a
 * round and the algebraics are computed from them and P), so a hash seen before in the round is
 * a cycle that no further sweep leaves */
static unsigned long long hash_p(const inst_t *c)
{
    const unsigned char *b = (const unsigned char *)c->P;
    size_t i, n = sizeof(double) * (size_t)M->np;
    unsigned long long h = 1469598103934665603ULL;
    for (i = 0; i < n; i++) { h ^= b[i]; h *= 1099511628211ULL; }
    return h;
}

/* Modelica appendix B: with pre() values fixed, solve the equations of the instant (relations,
 * when-conditions, edge/change/initial/sample, discrete equations), then if any v differs from
 * pre(v) set pre(v) := v and solve again, until nothing changes.  Inner loop: the equations of
 * one round, solved by repeated sweeps until relations and discrete variables are consistent
 * (pre(), the states and rumoca's when-condition memories fixed; a when-equation that does not
 * fire has the value pre(v), modelgen._hold_from_pre, so a branch fired by a value of an earlier
 * sweep is undone when that value settles); outer loop: the reinit values are assigned to the
 * states, then pre(v) := v and the when-condition memories take their values of the round
 * (MLS 8.3.6).
 *
 * A round can have no solution: a when-condition that its own branch makes false
 * (InertiaWithFriction: sticks = not pre(stuck) and pre(dir)*a < 0, and a = 0 once stuck).  Its
 * sweeps then cycle (a value of P seen before in the round); the round is solved again from its
 * start with a branch that fired kept for the rest of the round (P[hold_p] = 1: a when-equation
 * that does not fire keeps v), the reading of rumoca's simulator (and of the runtime before). */
static int event_iteration_body(inst_t *c, int *xchanged, double *pround)
{
    int outer, it, i, first = 1;
    int act[LG_MAX_CLOCKS];
    int nact = M->nclocks < LG_MAX_CLOCKS ? M->nclocks : LG_MAX_CLOCKS;
    unsigned long long seen[MAX_EVENT_ITER];
    *xchanged = 0;
    for (i = 0; i < nact; i++) {
        double tol = 1e-9 * (fabs(c->t) > 1.0 ? fabs(c->t) : 1.0);
        act[i] = clock_ticks(c, i, c->t) && !(c->clk_last[i] >= c->t - tol);
        if (act[i]) c->clk_last[i] = c->t;
        lg_p_set(c, M->clock_act[i], act[i] ? 1.0 : 0.0);
    }
    snapshot_pre(c);
    for (outer = 0;; outer++) {
        int nchg, first_round = first, hold = 0;
        if (outer == MAX_EVENT_ITER) return fixed_point_failure(c, -1, -1, "rounds of pre(v) := v");
        if (pround) memcpy(pround, c->P, sizeof(double) * M->np);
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
            if (pround && !hold) {
                int j, cycle = it + 1 == MAX_EVENT_ITER;
                seen[it] = hash_p(c);
                for (j = 0; j < it && !cycle; j++) cycle = seen[j] == seen[it];
                if (cycle) {
                    /* no solution with pre(v): again from the start of the round, holding */
                    if (c->logging)
                        logmsg(c, LG_OK, "logEvents", "t=%.12g: the equations of round %d have no solution with "
                               "pre() (the sweeps cycle); solved again keeping the when-branches that fire", c->t, outer);
                    memcpy(lg_p_write(c), pround, sizeof(double) * M->np);
                    lg_p_set(c, M->hold_p, 1.0);
                    hold = 1;
                    first = first_round;
                    it = -1;
                    continue;
                }
            }
            if (it + 1 == MAX_EVENT_ITER) return fixed_point_failure(c, nrel ? c->last_rel : -1, lastrow, "sweeps");
        }
        /* assert/terminate conditions see the edges of this round */
        if (check_actions(c, 0)) return -1;
        if (M->ndisc) M->discrete(eval_time(c), c->Y, c->P, c->dout); /* (check_actions used dout) */
        if (hold) lg_p_set(c, M->hold_p, 0.0);
        nchg = commit_rows(c, act, nact, 1, xchanged, NULL); /* reinit and the condition memories, */
        nchg += snapshot_pre(c);                             /* then pre(v) := v (this order) */
        if (nchg) c->modes_changed = 1;
        /* clock ticks last one round: the rows of a clocked partition are evaluated once per
         * tick (with pre() of the tick), then the iteration settles without them */
        for (i = 0; i < nact; i++)
            if (act[i]) { lg_p_set(c, M->clock_act[i], 0.0); act[i] = 0; nchg++; }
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
        logmsg(c, LG_OK, "logEvents", "event at t=%.12g:%s", c->t, buf);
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

/* The surplus rows of an over-determined initial system (MLS 8.6: consistent, or an error):
 * each must vanish, within 1e-8 of the largest |Y| (at least 1), once the initial assignments and
 * blocks are solved. */
static int check_surplus_rows(inst_t *c)
{
    double *r, scale = 1.0;
    int k, bad = -1, which = -1;
    if (!M->ninitchecks) return 0;
    r = (double *)xcalloc(c, (size_t)M->ninitrows + 1, sizeof(double));
    if (!r) return -1;
    for (k = 0; k < M->ny; k++) if (fabs(c->Y[k]) > scale) scale = fabs(c->Y[k]);
    for (k = 0; k < M->ninitchecks && bad < 0; k++) {
        int row = M->init_check_rows[k];
        M->init_residual_prog(M->init_row_prog[row], c->t, c->Y, c->P, r);
        if (!(fabs(r[row]) <= 1e-8 * scale)) { bad = row; which = k; }
    }
    if (bad >= 0)
        snprintf(c->msg, sizeof c->msg, "the initial equations are over-determined and inconsistent: "
                 "the surplus initial equation %s has residual %g at the start",
                 M->init_check_text[which], r[bad]);
    xfree(c, r);
    return bad >= 0 ? -1 : 0;
}

int initialize(inst_t *c)
{
    int b, xch;
    M->init_update(c->t, c->Y, lg_p_write(c));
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
    if (check_surplus_rows(c)) return -1;
    /* when-conditions true at the start do not fire (only initial() does): settle the internal
     * condition memories (rows whose targets are no model variable) to their current values
     * with initial() false first */
    if (M->initial_event_p >= 0) lg_p_set(c, M->initial_event_p, 0.0);
    {
        int it, k;
        for (it = 0; it < MAX_EVENT_ITER; it++) {
            int changed = 0;
            c->dirty = 1;
            if (compute(c)) return -1;
            refresh_relations(c, 1, 0);
            if (M->ndisc) M->discrete(c->t, c->Y, c->P, c->dout);
            for (k = 0; k < M->ndisc; k++) {
                double old;
                if (!M->disc_internal[k] || M->disc_kind[k] != LG_SLOT_P) continue;
                old = c->P[M->disc_index[k]];
                if (c->dout[k] != old && !(isnan(c->dout[k]) && isnan(old))) {
                    lg_p_set(c, M->disc_index[k], c->dout[k]);
                    changed = 1;
                }
            }
            if (!changed) break;
        }
    }
    if (M->initial_event_p >= 0) lg_p_set(c, M->initial_event_p, 1.0);
    c->init_mode = 1;
    if (event_iteration(c, &xch)) { c->init_mode = 0; return -1; }
    if (M->initial_event_p >= 0) {
        lg_p_set(c, M->initial_event_p, 0.0);
        if (event_iteration(c, &xch)) { c->init_mode = 0; return -1; }
    }
    c->init_mode = 0;
    return 0;
}


int lg_completed_step(inst_t *c, int *enterEventMode)
{
    *enterEventMode = 0;
    if (compute(c)) return fail(c);
    if (check_actions(c, 1)) return fail(c);
    if (M->nzx) {
        int k;
        M->roots(c->t, c->Y, c->P, c->z);
        /* a relation that is clearly past its switching point without an indicator root
         * (an importer that missed a sign change) is caught here as a step event */
        for (k = 0; k < M->nzx; k++)
            if (rel_moved(c, M->zmap[k], c->z[M->zmap[k]])) *enterEventMode = 1;
        track_signs(c, c->z, 0);
    }
    return LG_OK;
}
