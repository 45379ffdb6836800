/*
 * lg_cosim.c -- the Co-Simulation step of the LandingGear FMU runtime (see lg_runtime.h): the
 * embedded solver (lg_solver.c) and the communication step with its events.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lg_runtime.h"

static int cs_rhs(void *user, double t, const double *x, double *dx);
static int cs_ind(void *user, double t, const double *x, double *z);

/* The embedded solver of a Co-Simulation instance: tolerances from c->rtol (absolute: rtol
 * times the state nominals), the structural sparsity of the Jacobian from the generator
 * (columns that share no row are perturbed together; LG_DENSE_JACOBIAN=1 in the environment:
 * dense, for diagnosis and benchmarks) and the method. */
lg_solver *new_solver(inst_t *c)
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
            if (c->logging) logmsg(c, LG_OK, "logEvents", "solver: %d Jacobian column groups for %d states", ngroups, M->nx);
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
        /* steps no longer than 1/50 of the experiment (fmpy's Model Exchange loop sets the same
         * CVodeSetMaxStep): the steps run past the communication points (the horizon, below),
         * and after a stretch where the derivatives vanish the BDF step grows tenfold per step;
         * unbounded, one step jumped from a state at rest to where the right-hand side vanishes
         * again and stepped over the whole excursion between (Tests.Hydraulic.ReliefHysteresis:
         * the valve never opened, tests/test_relief_hysteresis.py) */
        if (c->stop_defined && c->tstop > c->t) lg_solver_set_max_step(s, (c->tstop - c->t) / 50.0);
        if (c->logging) logmsg(c, LG_OK, "logEvents", "solver: CVODE (BDF, Jacobian reuse)");
        return s;
    }
#endif
    lg_solver_set_method(s, w ? LG_SOLVER_ROS34PW2 : LG_SOLVER_RODAS4);
    if (c->logging)
        logmsg(c, LG_OK, "logEvents", "solver: %s", w ? "ROS34PW2 (Rosenbrock-W, Jacobian reuse)" : "RODAS4");
    return s;
}

int lg_exit_initialization(inst_t *c)
{
    if (initialize(c)) return fail(c);
    if (c->type == LG_CS) {
        c->solver = new_solver(c);
        if (!c->solver) { snprintf(c->msg, sizeof c->msg, "cannot create the ODE solver"); return fail(c); }
        lg_solver_reset(c->solver, c->t, c->Y);
        c->state = ST_STEP;
    } else {
        c->state = ST_EVENT;
    }
    return LG_OK;
}


/* ---- Co-Simulation ---------------------------------------------------------------------------- */

/* the solver's point (t, x) into the instance: the algebraics and the indicator memo are stale */
static void cs_set_point(inst_t *c, double t, const double *x)
{
    c->t = t;
    memcpy(c->Y, x, sizeof(double) * M->nx);
    c->dirty = 1;
    c->zmemo_cur = 0;
}

static int cs_rhs(void *user, double t, const double *x, double *dx)
{
    inst_t *c = (inst_t *)user;
    cs_set_point(c, t, x);
    if (compute(c)) return 1;
    M->deriv(eval_time(c), c->Y, c->P, dx);
    {
        int i;
        for (i = 0; i < M->nx; i++) if (!isfinite(dx[i])) return 1;
    }
    return 0;
}

/* The relation values at the point of the last indicator evaluation that solved the continuous
 * equations.  The solver asks for the indicators at the communication point twice (at the end of
 * the step that reaches it and, as the reference, at the start of the next DoStep) and DoStep
 * evaluates the outputs there in between: one evaluation of the model serves all three (NH90
 * models: 1500 communication points).  The key is everything the evaluation reads: the time, the
 * time-event state (eval_time), the states and P, the last by its version (c->p_version, changed
 * by every write of P but runtime_assign's and by every set of a Y value: each is a miss; the
 * const P of inst_t and its writers lg_p_set / lg_p_write, lg_runtime.h, make a write that
 * misses it a compile error).  (A copy and a comparison of all of P, 640 values on DropTest,
 * took 7-8 % of its CS run.)  Layout: t, next_time, t_event, in_event, p_version, the states,
 * the relations. */
#define ZMEMO_HEAD 5

static double *zmemo_key(inst_t *c)
{
    if (!c->zmemo) c->zmemo = (double *)xcalloc(c, ZMEMO_HEAD + (size_t)M->nx + (size_t)M->nz + 1, sizeof(double));
    return c->zmemo;
}

static const double *zmemo_z(const inst_t *c) { return c->zmemo + ZMEMO_HEAD + M->nx; }

static int zmemo_hit(inst_t *c, double t, const double *x)
{
    const double *m = c->zmemo;
    return c->zmemo_ok && m && m[0] == t && m[1] == c->next_time && m[2] == c->t_event &&
           m[3] == (double)c->in_event && m[4] == (double)c->p_version &&
           memcmp(m + ZMEMO_HEAD, x, sizeof(double) * M->nx) == 0;
}

/* after compute() and M->roots at (t, c->Y): remember the point and c->z */
static void zmemo_store(inst_t *c, double t)
{
    double *m = zmemo_key(c);
    c->zmemo_ok = 0;
    if (!m) return;
    m[0] = t; m[1] = c->next_time; m[2] = c->t_event; m[3] = (double)c->in_event; m[4] = (double)c->p_version;
    memcpy(m + ZMEMO_HEAD, c->Y, sizeof(double) * M->nx);
    memcpy(m + ZMEMO_HEAD + M->nx, c->z, sizeof(double) * M->nz);
    c->zmemo_ok = 1;
    c->zmemo_cur = 1;
}

static int cs_ind(void *user, double t, const double *x, double *z)
{
    inst_t *c = (inst_t *)user;
    if (!M->roots_states_only && zmemo_hit(c, t, x)) {
        memcpy(c->z, zmemo_z(c), sizeof(double) * M->nz);
        export_indicators(c, c->z, z);
        return 0;
    }
    cs_set_point(c, t, x);
    /* relations on states, time and parameters only: no need to solve the continuous equations
     * (the algebraics stay marked for recomputation) */
    if (M->roots_states_only) {
        M->roots(t, c->Y, c->P, c->z);
    } else if (M->nroot_blocks >= 0) {
        /* only the blocks the relations read: the relations are those of a full evaluation
         * and go into the memo, but Y does not hold the point's other algebraics (zmemo_cur
         * stays 0, c->dirty set) */
        if (compute_roots(c)) return 1;
        M->roots(t, c->Y, c->P, c->z);
        zmemo_store(c, t);
        c->zmemo_cur = 0;
    } else {
        if (compute(c)) return 1;
        M->roots(t, c->Y, c->P, c->z);
        zmemo_store(c, t);
    }
    export_indicators(c, c->z, z);
    return 0;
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
        logmsg(c, LG_OK, "logEvents", "solver: inputs set at every communication step: %s from t=%g",
               w ? "ROS34PW2" : "RODAS4", c->t);
#else
    (void)c;
#endif
}

/* After an event (the solver was just reset): the event may have switched modes, every method
 * evaluates a new Jacobian.  (CVODE could keep the one it has, lg_solver_reset does that unless
 * told otherwise: its modified Newton iteration only converges more slowly with an outdated
 * matrix and CVODE evaluates a new one when it does not converge.  Measured on GearWalkBraking,
 * 1642 events: 2469 -> 830 Jacobians, 10 % fewer rhs evaluations, the same steps; but the brake
 * pads of AntiSkidLandingBondGraph, which touch their gap on a knife edge, then chatter on
 * 'xPatch >= gap' every few microseconds from t = 1.226 s (thousands of events per ms instead of
 * 164 in the run): kept off until such a contact is treated as a sliding mode.) */
static void refresh_after_event(inst_t *c)
{
    lg_solver_refresh_jacobian(c->solver);
}

/* After values were set since the last step and the solver's reset (which evaluated the
 * relations into c->z, through cs_ind, when the model has event indicators): 1 when a relation
 * no longer has the value its memory holds */
static int cs_relations_moved(inst_t *c)
{
    if (M->nz == 0) return 0;
    if (M->nzx == 0) M->roots(eval_time(c), c->Y, c->P, c->z);
    return relations_moved(c);
}

/* FMI 3.0 eventModeUsed + earlyReturn: DoStep returns at the event (c->t), which waits for the
 * importer's Event Mode (fmi3UpdateDiscreteStates); the solver restarts in lg_cs_after_event */
static int defer_event(inst_t *c, double *t_reached, int *event_needed)
{
    c->event_pending = 1;
    *event_needed = 1;
    *t_reached = c->t;
    c->dirty = 1;
    if (compute(c)) return fail(c);
    return LG_OK;
}

int lg_do_step(inst_t *c, double currentCommunicationPoint, double communicationStepSize, double *t_reached,
               int *event_needed)
{
    double tend, *x;
    int *dirs = NULL, nev = 0, at_memo, set = c->need_reset;
    *event_needed = 0;
    *t_reached = c->t;
    if (!c->solver) return LG_ERROR;
    if (c->terminate) return LG_DISCARD;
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
    /* (made once per instance: an allocation per communication step goes through the importer's
     * allocateMemory callback, which for a Python importer is a call into the interpreter) */
    if (M->nzx && !c->cs_dirs) c->cs_dirs = (int *)xcalloc(c, (size_t)M->nzx, sizeof(int));
    if (M->nzx && !c->cs_dirs) { snprintf(c->msg, sizeof c->msg, "out of memory"); return fail(c); }
    dirs = c->cs_dirs;
    at_memo = 0;
    if (set && cs_relations_moved(c)) {
        /* a value set since the last step (a tunable parameter, an input, a state) moved a
         * relation past its switching point: no indicator crosses zero in the step, it is past
         * at its start, so the event is at the communication point (the end of a Model
         * Exchange step finds it the same way, lg_completed_step).  Without this the relation
         * kept its old value to the next event (a parameter k set below x in `der(x) = if x > k
         * ...`: the old branch for ever, tests/test_fmu_p_writes.py) */
        int xch = 0;
        if (c->event_mode_used && c->early_return) return defer_event(c, t_reached, event_needed);
        if (event_iteration(c, &xch)) return fail(c);
        memcpy(x, c->Y, sizeof(double) * M->nx);
        lg_solver_reset(c->solver, c->t, x);
        refresh_after_event(c);
        if (c->terminate) { *t_reached = c->t; return LG_DISCARD; }
    }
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
            return fail(c);
        }
        c->t = tr;
        /* (at the communication point: Y may already hold it, evaluated, see zmemo_hit) */
        at_memo = rc == LG_SOLVER_OK && !time_ev && c->zmemo_cur && !c->dirty && zmemo_hit(c, tr, x);
        if (!at_memo) {
            memcpy(c->Y, x, sizeof(double) * M->nx);
            c->dirty = 1;
            c->zmemo_cur = 0;
        }
        if (rc == LG_SOLVER_OK && !time_ev) break;
        at_memo = 0;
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
        if (c->event_mode_used && c->early_return) return defer_event(c, t_reached, event_needed);
        if (event_iteration(c, &xch)) return fail(c);
        if (++nev > 100000) {
            snprintf(c->msg, sizeof c->msg, "t=%g: more than 100000 events in one communication step (chattering?)", c->t);
            return fail(c);
        }
        memcpy(x, c->Y, sizeof(double) * M->nx);
        lg_solver_reset(c->solver, c->t, x);
        refresh_after_event(c);
        if (c->terminate) { *t_reached = c->t; return LG_DISCARD; }
        if (c->t >= tend - tol) break;
        if (c->early_return) break; /* FMI 3.0 earlyReturnAllowed: the step ends at the event */
    }
    if (M->nz && !M->roots_states_only &&
        (at_memo || (c->zmemo_cur && !c->dirty && zmemo_hit(c, c->t, c->Y)))) {
        /* the last evaluation of the model was at this point (the indicators at the end of the
         * step): the algebraics in Y and the relations are those (at_memo: the loop above found
         * so at the communication point it ended on, nothing evaluated since) */
        memcpy(c->z, zmemo_z(c), sizeof(double) * M->nz);
    } else {
        c->dirty = 1;
        if (M->step_end_lazy)
            /* the relations and the asserts read only states, time and P (with the values
             * runtime_assign computes from those): the algebraics are solved when a value is
             * read (prepare_get), not at every communication point (AntiSkidLanding: 741 of
             * 2778 solutions of its 477 blocks in a run that reads no output before its end);
             * step_end_lazy implies roots_states_only, so no indicator memo is stored */
            M->runtime_assign(eval_time(c), c->Y, lg_p_eval(c));
        else if (compute(c))
            return fail(c);
        if (M->nz) {
            M->roots(c->t, c->Y, c->P, c->z);
            if (!M->roots_states_only) zmemo_store(c, c->t);
        }
    }
    if (check_actions(c, 1)) return fail(c);
    if (M->nz) track_signs(c, c->z, 0);
    *t_reached = c->t;
    return LG_OK;
}

void lg_cs_after_event(inst_t *c)
{
    memcpy(c->xsave, c->Y, sizeof(double) * M->nx);
    lg_solver_reset(c->solver, c->t, c->xsave);
    refresh_after_event(c);
    c->event_pending = 0;
}

