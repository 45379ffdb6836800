/*
 * lg_solver.h -- embedded stiff ODE integrator with root finding for the
 * LandingGear FMI 2.0 Co-Simulation runtime.
 *
 * Self-contained C99 (libm only), reentrant: all state lives in the lg_solver
 * object, so any number of FMU instances may integrate in one process (also
 * from different threads, one thread per object).
 *
 * Method: ROS34PW2 (Rang & Angermann), a 4-stage L-stable, stiffly accurate
 * Rosenbrock-W method of order 3 (embedded order 2) that reuses its
 * finite-difference Jacobian and LU over many steps, with a cubic Hermite
 * dense output (default); or RODAS4 (Hairer & Wanner), a 6-stage L-stable,
 * stiffly accurate Rosenbrock method of order 4 with an embedded order-3
 * error estimate, a dense output of order 3 and a Jacobian every step (see
 * lg_solver_set_method).  LU with partial pivoting; event location by
 * Illinois on the dense output.  Compiled with -DLG_USE_CVODE and linked with
 * SUNDIALS CVODE: also LG_SOLVER_CVODE (variable-order BDF, Jacobian and LU
 * reuse; the FMUs' Co-Simulation default), with the same root finding.  See the
 * comment blocks in lg_solver.c for the rationale and details.
 *
 * Typical use (one communication step of fmi2DoStep):
 *
 *     lg_solver *s = lg_solver_new(nx, nz, rhs, ind, comp, rtol, atol);
 *     lg_solver_reset(s, t0, x0);
 *     for (;;) {
 *         int rc = lg_solver_advance(s, t_comm_end, &t, x, dirs);
 *         if (rc == LG_SOLVER_OK) break;                  // t == t_comm_end
 *         if (rc == LG_SOLVER_ERROR) fail(lg_solver_error(s));
 *         // LG_SOLVER_ROOT: handle the event at t, then restart:
 *         lg_solver_reset(s, t, x_after_event);
 *     }
 */
#ifndef LG_SOLVER_H
#define LG_SOLVER_H

#ifdef __cplusplus
extern "C" {
#endif

#define LG_SOLVER_OK 0
#define LG_SOLVER_ROOT 1
#define LG_SOLVER_ERROR (-1)

/* dx = f(t, x); return 0 when ok, nonzero on error (the solver first retries
 * with a smaller step when the failing evaluation was at a trial state, and
 * gives LG_SOLVER_ERROR when it cannot recover). */
typedef int (*lg_rhs_fn)(void *user, double t, const double *x, double *dx);
/* event indicators z[0..nz-1] at (t, x); return 0 when ok, nonzero on error. */
typedef int (*lg_ind_fn)(void *user, double t, const double *x, double *z);

typedef struct lg_solver lg_solver;

/* Create a solver for nx >= 0 states and nz >= 0 indicators (g may be NULL
 * when nz == 0).  rtol > 0, atol > 0 (scalar; see lg_solver_set_atol_vector).
 * Returns NULL on invalid arguments or out of memory. */
lg_solver *lg_solver_new(int nx, int nz, lg_rhs_fn f, lg_ind_fn g, void *user,
                         double rtol, double atol);

/* (Re)start from (t, x): discards step history, re-evaluates the indicators;
 * an indicator exactly 0 at this point is not a crossing (its first nonzero
 * value becomes the reference sign).  x may be NULL when nx == 0.
 * When t and x equal the current time and state (a restart at a
 * communication point, or an event that changed no state), the proposed step
 * size is kept; otherwise the initial step is estimated anew. */
void lg_solver_reset(lg_solver *s, double t, const double *x);

/* Integrate from the current time toward t_stop (>= current time).
 * LG_SOLVER_OK:    *t_reached == t_stop exactly, x = state there.  The solver
 *                  never integrates past t_stop (steps are clipped), so inputs
 *                  may change between calls.
 * LG_SOLVER_ROOT:  some z_i changed sign (or became 0) first at *t_reached;
 *                  the root (on the dense output) is bracketed to
 *                  100 eps (|t| + |h|), about 4e-14 s at t = 1 s and 2e-11 s at
 *                  t = 1000 s, and *t_reached is the right end of the bracket, i.e. the
 *                  indicator already has its new sign (or is 0) there.
 *                  x = state at *t_reached; root_dir[i] = +1 (z_i went - to
 *                  +/0), -1 (+ to -/0), 0 (no crossing).  Calling advance
 *                  again without reset continues from *t_reached.
 * LG_SOLVER_ERROR: message via lg_solver_error.
 * root_dir may be NULL. */
int lg_solver_advance(lg_solver *s, double t_stop, double *t_reached, double *x,
                      int *root_dir);

/* Last error message ("" when none). */
const char *lg_solver_error(const lg_solver *s);

void lg_solver_free(lg_solver *s);

/* ---- additions (optional settings and statistics) ---------------------- */

/* Statistics accumulated since lg_solver_new (resets do not clear them). */
typedef struct lg_solver_stats {
    long n_steps;      /* accepted steps */
    long n_rejected;   /* rejected step attempts (error test, rhs failure, singular W) */
    long n_rhs;        /* rhs evaluations (including the Jacobian's) */
    long n_jac;        /* Jacobian evaluations (difference quotients or callback) */
    long n_lu;         /* LU factorisations */
    long n_ind;        /* indicator evaluations */
    long n_roots;      /* LG_SOLVER_ROOT returns */
    long n_resets;     /* lg_solver_reset calls */
    double h_last;     /* last accepted step size */
    double h_next;     /* proposed next step size */
} lg_solver_stats;

void lg_solver_get_stats(const lg_solver *s, lg_solver_stats *st);
void lg_solver_clear_stats(lg_solver *s);

/* Upper bound on the step size (default: unbounded).  Also the segment length
 * used to scan indicators when nx == 0.  h <= 0 removes the bound. */
void lg_solver_set_max_step(lg_solver *s, double h);
/* Initial step after each reset (default <= 0: automatic estimate). */
void lg_solver_set_initial_step(lg_solver *s, double h);
/* Maximum number of step attempts per lg_solver_advance call (default 2e5). */
void lg_solver_set_max_steps(lg_solver *s, long n);
/* Per-state absolute tolerances (copied; entries <= 0 keep their value);
 * overrides the scalar atol. */
void lg_solver_set_atol_vector(lg_solver *s, const double *atol);
/* Relative and scalar absolute tolerance. */
void lg_solver_set_tolerances(lg_solver *s, double rtol, double atol);
/* Optional analytic Jacobian: J[i*nx + j] = d f_i / d x_j (row-major) at
 * (t, x); return 0 when ok.  NULL (default): forward differences. */
typedef int (*lg_jac_fn)(void *user, double t, const double *x, double *J);
void lg_solver_set_jacobian(lg_solver *s, lg_jac_fn jac);
/* Optional structural sparsity of df/dx for the difference quotients:
 * pattern[i*nx + j] != 0 where f_i may depend on x_j (copied; the diagonal is
 * always included).  Columns that share no row are perturbed together, so a
 * Jacobian costs one rhs evaluation per group instead of one per state.
 * An entry missing from the pattern is taken as 0: give a superset.
 * Returns the number of groups (0 for NULL: dense again), -1 on failure. */
int lg_solver_set_sparsity(lg_solver *s, const unsigned char *pattern);
/* Integration method.
 * LG_SOLVER_ROS34PW2 (default): Rang & Angermann's 4-stage L-stable, stiffly
 *   accurate Rosenbrock-W method of order 3 (embedded order 2), which keeps
 *   its order with any approximation of the Jacobian: the difference-quotient
 *   Jacobian and the LU of W are reused over many steps (refreshed after a
 *   rejected step, after LG_SOLVER_JAC_AGE steps, and after a reset to a new
 *   state or lg_solver_refresh_jacobian); dense output: cubic Hermite.
 * LG_SOLVER_RODAS4: RODAS4 (order 4, a new Jacobian every step).
 * Returns 0, or -1 for an unknown method (the method is then unchanged).
 * Takes effect at the next step. */
#define LG_SOLVER_ROS34PW2 0
#define LG_SOLVER_RODAS4 1
/* LG_SOLVER_CVODE (only when lg_solver.c is compiled with -DLG_USE_CVODE and
 *   linked with SUNDIALS CVODE >= 6; otherwise set_method returns -1):
 *   CVODE's variable-order BDF with modified Newton and a Jacobian and LU
 *   reused over many steps, the Jacobian by the grouped difference quotients
 *   above (or the callback).  A reset is a CVODE restart (order 1; the
 *   Jacobian of the run before serves the first Newton iteration, a new one
 *   is evaluated when it does not converge or after
 *   lg_solver_refresh_jacobian).  The snapshot holds the restart point and the t_stop of every
 *   advance call since; restoring it replays them at the next advance call
 *   (bit for bit; its cost is the integration since the last reset).  With
 *   nx == 0 the method changes nothing.  Takes effect at the next reset. */
#define LG_SOLVER_CVODE 2
#define LG_SOLVER_JAC_AGE 30
int lg_solver_set_method(lg_solver *s, int method);
/* Steps of the following advance calls may go past t_stop up to t_horizon
 * (the state at t_stop then comes from the dense output; the front stays
 * ahead for the next call).  For when the right-hand side beyond t_stop is
 * the same function (no input change or time event before t_horizon), or the
 * caller resets at t_stop after changing it.  NaN or <= t_stop: none (the
 * default: steps end on t_stop).  Used by LG_SOLVER_CVODE only; the Rosenbrock
 * methods always end their steps on t_stop. */
void lg_solver_set_horizon(lg_solver *s, double t_horizon);
/* The current method (LG_SOLVER_*). */
int lg_solver_get_method(const lg_solver *s);
/* Counts the resets the caller makes because its inputs changed (not events);
 * returns the count so far (a policy hook: CVODE restarts cost the order
 * ramp-up, the Rosenbrock methods restart for free). */
int lg_solver_note_input_restart(lg_solver *s);
/* Forget the stored Jacobian: the next step evaluates a new one (call after
 * the right-hand side changed its form, e.g. an event switched a mode
 * without changing the state; for the Rosenbrock methods a reset to a new
 * state does this itself; CVODE keeps its Jacobian over resets unless this
 * is called after the reset). */
void lg_solver_refresh_jacobian(lg_solver *s);
/* Current time (time of the state last returned / reset). */
double lg_solver_get_time(const lg_solver *s);

/* ---- state snapshot (fmi2GetFMUstate / fmi2SetFMUstate) ----------------- */

/* A snapshot of everything lg_solver_advance continues from: integration
 * front and state, dense output of the last step, current time, proposed step
 * size and controller history, indicator references, failure streak.  Not in
 * it: settings (tolerances, max step, sparsity, Jacobian callback) and the
 * statistics.  Restoring a snapshot reproduces the continuation bit for bit.
 * lg_solver_state_size: number of doubles of a snapshot of s.
 * lg_solver_state_get: writes lg_solver_state_size(s) doubles to buf.
 * lg_solver_state_set: restores a snapshot of n doubles; -1 (nothing changed)
 * when it was taken of a solver with other nx / nz or n does not match. */
#include <stddef.h>
size_t lg_solver_state_size(const lg_solver *s);
void lg_solver_state_get(const lg_solver *s, double *buf);
int lg_solver_state_set(lg_solver *s, const double *buf, size_t n);

/* ---- dense LU (the one LU routine of the runtime: W of the Rosenbrock methods and CVODE's
 * linear solver here, the Newton steps of the algebraic blocks in lg_core.c) ------------------ */

/* LU with partial pivoting of the row-major n x n matrix a, in place (unit lower triangle below
 * the diagonal, U on and above); piv[k]: the row swapped with row k.  0 ok, 1 singular or not
 * finite. */
int lg_lu_factor(double *a, int n, int *piv);
/* Solve (LU) x = b for a factor of lg_lu_factor; b is overwritten with x. */
void lg_lu_solve(const double *a, int n, const int *piv, double *b);

#ifdef __cplusplus
}
#endif
#endif /* LG_SOLVER_H */
