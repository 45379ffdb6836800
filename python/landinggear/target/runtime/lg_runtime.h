/*
 * lg_runtime.h -- internal interface of the LandingGear FMU runtime (not an FMI header).
 *
 * The runtime is split the way the FMI Reference FMUs are laid out: a version-independent core
 * that knows the model table LG_MODEL (lg_model.h) but no FMI type, and one thin API layer per FMI
 * version that translates the FMI calls, checks the state machine and converts the types:
 *
 *   lg_core.c    instance (allocation, reset, logging), values get/set, algebraic blocks
 *                (Newton on the torn and plain blocks) and the evaluation time
 *   lg_events.c  relations and event indicators, the event iteration (Modelica appendix B),
 *                time events and clocks, initialisation, asserts and terminate()
 *   lg_cosim.c   the Co-Simulation step: embedded solver set-up (lg_solver.c) and the
 *                communication step with its event handling (early return, event mode)
 *   lg_state.c   FMU state: get / set / free / serialise / deserialise
 *   lg_deriv.c   directional and adjoint derivatives
 *   lg_fmi2.c    the FMI 2.0 API (fmi2Functions.h)
 *   lg_fmi3.c    the FMI 3.0 API (fmi3Functions.h)
 *
 * An FMU is built from model.c, the core files, lg_solver.c and ONE of the API layers.
 * Statuses are the common values of fmi2Status and fmi3Status (OK, Warning, Discard, Error, Fatal
 * are 0..4 in both).  Every symbol here is hidden: only the fmi2* / fmi3* functions are exported.
 */
#ifndef LG_RUNTIME_H
#define LG_RUNTIME_H
#include <stddef.h>

#include "lg_model.h"
#include "lg_solver.h"

#if defined(__GNUC__) && !defined(_WIN32)
#define LG_INTERNAL __attribute__((visibility("hidden")))
#else
#define LG_INTERNAL
#endif

#define M (&LG_MODEL)
#define MAX_EVENT_ITER 100

/* statuses (the values of fmi2Status and fmi3Status) */
enum { LG_OK = 0, LG_WARNING = 1, LG_DISCARD = 2, LG_ERROR = 3, LG_FATAL = 4 };
/* interface of an instance (the values of fmi2Type) */
enum { LG_ME = 0, LG_CS = 1 };
/* states of the FMI state machines (FMI 2.0: stepComplete is ST_STEP; stepFailed is ST_STEP with
 * terminate set; FMI 3.0 adds ConfigurationMode, not supported).  Stored in FMU states: append. */
enum { ST_INSTANTIATED, ST_INIT, ST_EVENT, ST_CONT, ST_STEP, ST_TERMINATED, ST_ERROR };

/* sets of states (one bit per ST_ state) in which an API function may be called */
#define S_(s) (1u << (s))
#define S_ANY (S_(ST_INSTANTIATED) | S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT) | S_(ST_STEP) | S_(ST_TERMINATED) | S_(ST_ERROR))
#define S_READ (S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT) | S_(ST_STEP) | S_(ST_TERMINATED) | S_(ST_ERROR))
#define S_MODEL (S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT) | S_(ST_TERMINATED) | S_(ST_ERROR))
#define S_SET_ME (S_(ST_INSTANTIATED) | S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT))
#define S_SET_CS (S_(ST_INSTANTIATED) | S_(ST_INIT) | S_(ST_STEP))
#define S_SET (S_SET_ME | S_SET_CS)
/* the interfaces an API function belongs to */
#define IF_ME 1u
#define IF_CS 2u
#define IF_BOTH 3u

struct lg_inst;
/* the API layer's logger: text is the final message (not a format) */
typedef void (*lg_emit_fn)(struct lg_inst *c, int status, const char *category, const char *text);
/* any function pointer (ISO C converts function pointers only among themselves) */
typedef void (*lg_any_fn)(void);

typedef struct lg_inst {
    void *(*alloc)(size_t n, size_t size);   /* calloc-like; the importer's (FMI 2.0) or calloc */
    void (*dealloc)(void *p);
    lg_emit_fn emit;    /* the API layer's logger */
    void *env;          /* importer's environment pointer (componentEnvironment / instanceEnvironment) */
    lg_any_fn logger;   /* importer's logger callback (the API layer knows its type) */
    char *name;
    int type;           /* LG_ME / LG_CS */
    int fmi;            /* FMI version of the API layer (2 or 3): the wording of its messages */
    int logging;
    int state;
    double t;
    double *Y, *dx, *z, *zpre, *res, *work, *dout, *jac, *xsave;
    const double *P;    /* read-only: every write goes through lg_p_set / lg_p_write / lg_p_eval below */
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
    double clk_last[LG_MAX_CLOCKS];
    double *zscale, *zlast;
    int init_mode;
    int refresh_in_rows;
    int need_reset;
    double *iwork, *ijac;
    int *ipiv;
    int *zcross;
    int in_event;       /* the event iteration is running (relations on time take their new value) */
    int torn_block;     /* block whose tear unknowns solve_block is solving (-1: none) */
    int per_block;      /* LG_EXPLICIT_RUN=0 at instantiation: explicit blocks one explicit_prog call each (benchmarks) */
    double t_event;     /* time of the last event after initialization (-inf: none) */
    double *ysc;        /* per Y entry: largest |value| on a converged Newton solution */
    int *zk;            /* per relation: its event indicator (-1: a discrete-time relation, none) */
    double *zeno;       /* per relation: time it last became true, the interval before, run length */
    int modes_changed;  /* the last event iteration changed a relation or a discrete variable */
    int last_rel;       /* the relation that changed last (messages) */
    char **S;           /* values of the String parameters and constants (M->nstr) */
    lg_solver *solver;
    /* CS: the point (t, next_time, t_event, in_event, states, P) of the last indicator evaluation
     * that solved the continuous equations, and its relation values (lg_cosim.c); NULL until used */
    double *zmemo;
    int zmemo_ok;
    /* the version of P and of the other values the memo's key does not hold (a settable Y value
     * that is not a state): changed by lg_values_changed only, which the writers of P below
     * call (setters, events, initialization, FMU state restore, directional derivatives,
     * reset); not by runtime_assign (lg_p_eval).  Part of the memo's key in place of a copy of
     * all of P */
    unsigned long p_version;
    int zmemo_cur;      /* Y holds the algebraics of that point (no evaluation elsewhere since) */
    int *cs_dirs;       /* CS: the crossing directions of lg_solver_advance (M->nzx), made at the first DoStep */
    double *ev_pround;  /* the event iteration's copy of P at the start of a round (M->np; models with
                         * M->hold_p >= 0), made at the first event iteration */
    /* Co-Simulation options (FMI 3.0 fmi3InstantiateCoSimulation; FMI 2.0: both 0) */
    int event_mode_used;     /* the importer handles events in Event Mode */
    int early_return;        /* fmi3DoStep may return before the end of the step */
    int event_pending;       /* CS: a located event waits for Event Mode (event_mode_used) */
    char msg[1024];
} inst_t;

/* ---- writes of P -----------------------------------------------------------------------------
 * The CS indicator memo (lg_cosim.c) is keyed by c->p_version instead of a copy of P, so a write
 * of P that did not change the version would make it return stale relations without a message.
 * inst_t.P is therefore const: `c->P[i] = v` does not compile, and neither do memcpy(c->P, ...),
 * `double *p = c->P` or passing c->P to a function that writes it (a generated init_update or
 * runtime_assign, whose P is `double *`): the pragma below makes a discarded const an error.
 * Every write goes through one of these three, the only places that cast the const away
 * (tests/test_fmu_p_writes.py checks that and that the three are used as documented):
 *   lg_p_set(c, i, v)  P[i] = v, the version changed
 *   lg_p_write(c)      P writable for a bulk write (memcpy, a loop, a pointer into P, the
 *                      generated init_update), the version changed; the pointer is for the
 *                      writes that follow at once (no indicator evaluation between them)
 *   lg_p_eval(c)       P writable for the generated runtime_assign ONLY, the version unchanged:
 *                      its slots are a function of t, Y and the rest of P, recomputed at every
 *                      evaluation (compute_at, compute_root_blocks_at, the end of a CS step)
 * The generated code (model.c, lg_model.h) never sees inst_t: of its functions only init_update
 * and runtime_assign take a writable P, and the runtime calls them with lg_p_write and
 * lg_p_eval. */
#if defined(__clang__)
#pragma clang diagnostic error "-Wincompatible-pointer-types-discards-qualifiers"
#elif defined(__GNUC__) && !defined(__cplusplus)
#pragma GCC diagnostic error "-Wdiscarded-qualifiers"
#endif

/* a value the memo's key does not hold changed (P, or a settable Y value that is no state) */
static inline void lg_values_changed(inst_t *c) { c->p_version++; }
static inline void lg_p_set(inst_t *c, int i, double v)
{
    ((double *)c->P)[i] = v;
    lg_values_changed(c);
}
static inline double *lg_p_write(inst_t *c)
{
    lg_values_changed(c);
    return (double *)c->P;
}
static inline double *lg_p_eval(inst_t *c) { return (double *)c->P; }

/* ---- lg_core.c ----------------------------------------------------------------------------- */
LG_INTERNAL void logmsg(inst_t *c, int st, const char *cat, const char *fmt, ...);
LG_INTERNAL void *xcalloc(inst_t *c, size_t n, size_t sz);
LG_INTERNAL void xfree(inst_t *c, void *p);
LG_INTERNAL int compute(inst_t *c);
LG_INTERNAL int compute_roots(inst_t *c);
LG_INTERNAL double eval_time(inst_t *c);
typedef void (*res_prog_fn)(int, double, const double *, const double *, double *);
LG_INTERNAL int solve_block(inst_t *c, res_prog_fn fn, const int *row_prog, const int *rows, const int *vars, int n);
/* a new instance with the start values (NULL: out of memory) */
LG_INTERNAL inst_t *lg_new_instance(int fmi, const char *name, int type, int logging, void *(*alloc)(size_t, size_t),
                                    void (*dealloc)(void *), lg_emit_fn emit, void *env, lg_any_fn logger);
LG_INTERNAL void lg_free_instance(inst_t *c);
LG_INTERNAL void reset_values(inst_t *c);
LG_INTERNAL char *dup_string(inst_t *c, const char *v);
LG_INTERNAL int fail(inst_t *c);   /* logs c->msg, the instance enters the error state: LG_ERROR */
LG_INTERNAL int st_error(inst_t *c, const char *fn, const char *fmt, ...); /* "fn: message", LG_ERROR */
LG_INTERNAL int check_vr(inst_t *c, unsigned int vr);
LG_INTERNAL double get_value(inst_t *c, unsigned int vr);
LG_INTERNAL int prepare_get(inst_t *c);
LG_INTERNAL int set_value(inst_t *c, unsigned int vr, double v);
LG_INTERNAL int set_string(inst_t *c, unsigned int vr, const char *v);
LG_INTERNAL const char *state_name(int state);

/* ---- lg_core.c: the API calls both FMI versions share ---------------------------------------
 * Each takes the instance (NULL: LG_ERROR), the API function's name for messages, checks the
 * state machine and returns an LG_ status; the API layers only convert types. */
/* 1 when fn may be called in the current state and interface, else the reason logged and 0 */
LG_INTERNAL int lg_allowed(inst_t *c, const char *fn, unsigned states, unsigned ifaces);
/* 1 unless the model called terminate() (then the reason logged and 0): calls that advance time */
LG_INTERNAL int lg_not_terminated(inst_t *c, const char *fn);
/* lg_allowed and, for calls that advance the simulation, lg_not_terminated */
LG_INTERNAL int lg_enter(inst_t *c, const char *fn, unsigned states, unsigned ifaces, int advances);
LG_INTERNAL int lg_set_debug_logging(inst_t *c, const char *fn, int on);
LG_INTERNAL int lg_setup_experiment(inst_t *c, const char *fn, int tol_defined, double tol, double start,
                                    int stop_defined, double stop);
LG_INTERNAL int lg_enter_initialization(inst_t *c, const char *fn);
LG_INTERNAL int lg_terminate(inst_t *c, const char *fn);
LG_INTERNAL int lg_reset(inst_t *c, const char *fn);
/* Event Mode from the given states; a CS instance (when ifaces has IF_CS) needs eventModeUsed */
LG_INTERNAL int lg_enter_event_mode(inst_t *c, const char *fn, unsigned states, unsigned ifaces);
typedef struct {
    int need_update, terminate, nominals_changed, values_changed, next_defined;
    double next_time;
} lg_event_info;
/* fmi2NewDiscreteStates / fmi3UpdateDiscreteStates: the event iteration */
LG_INTERNAL int lg_update_discrete(inst_t *c, const char *fn, unsigned ifaces, lg_event_info *info);
LG_INTERNAL int lg_enter_continuous_mode(inst_t *c, const char *fn);
LG_INTERNAL int lg_api_completed_step(inst_t *c, const char *fn, int *enter_event, int *terminate);
LG_INTERNAL int lg_set_time(inst_t *c, const char *fn, double t);
/* Model Exchange vectors; what: the name of the count argument in messages */
LG_INTERNAL int lg_set_continuous_states(inst_t *c, const char *fn, const char *what, const double *x, size_t nx);
enum { LG_VEC_STATES, LG_VEC_DERIVATIVES, LG_VEC_INDICATORS, LG_VEC_NOMINALS };
/* the vector `which` into out[n] (n: the count argument `what`, checked against the model) */
LG_INTERNAL int lg_get_vector(inst_t *c, const char *fn, int which, const char *what, double *out, size_t n);

/* ---- lg_events.c --------------------------------------------------------------------------- */
LG_INTERNAL double zeps(inst_t *c, int i);
LG_INTERNAL void export_indicators(inst_t *c, const double *z, double *h);
LG_INTERNAL void track_signs(inst_t *c, const double *z, int at_event);
LG_INTERNAL int check_actions(inst_t *c, int asserts_only);
LG_INTERNAL int event_iteration(inst_t *c, int *xchanged);
/* 1 when a relation's memory disagrees with its value in c->z (a relation with an event
 * indicator: beyond twice its band), i.e. a value set since the last event moved it */
LG_INTERNAL int relations_moved(inst_t *c);
LG_INTERNAL int initialize(inst_t *c);
/* ME: after an accepted integrator step; *enter_event set for a missed indicator crossing */
LG_INTERNAL int lg_completed_step(inst_t *c, int *enter_event);

/* ---- lg_cosim.c ---------------------------------------------------------------------------- */
LG_INTERNAL lg_solver *new_solver(inst_t *c);
LG_INTERNAL int lg_exit_initialization(inst_t *c);  /* initial equations; CS: the solver */
/* one communication step from t0 of length h; *t_reached: the time reached (earlier than t0 + h
 * when the model terminated or, with c->early_return, at an event); *event_needed: an event
 * waits for Event Mode (c->event_mode_used).  LG_OK, LG_DISCARD (the model terminated) or
 * LG_ERROR. */
LG_INTERNAL int lg_do_step(inst_t *c, double t0, double h, double *t_reached, int *event_needed);
/* CS with event mode: the solver restarts after the importer's Event Mode */
LG_INTERNAL void lg_cs_after_event(inst_t *c);

/* ---- lg_state.c ---------------------------------------------------------------------------- */
LG_INTERNAL int lg_get_state(inst_t *c, const char *fn, void **state);
LG_INTERNAL int lg_set_state(inst_t *c, const char *fn, void *state);
LG_INTERNAL int lg_free_state(inst_t *c, const char *fn, void **state);
LG_INTERNAL int lg_state_size(inst_t *c, const char *fn, void *state, size_t *size);
LG_INTERNAL int lg_serialize_state(inst_t *c, const char *fn, void *state, unsigned char *buf, size_t size);
LG_INTERNAL int lg_deserialize_state(inst_t *c, const char *fn, const unsigned char *buf, size_t size, void **state);

/* ---- lg_deriv.c ---------------------------------------------------------------------------- */
/* sensitivity = J seed (directional), or J^T seed (adjoint: seed over the unknowns,
 * sensitivity over the knowns), J = d(unknowns)/d(knowns) */
LG_INTERNAL int lg_directional(inst_t *c, const char *fn, const unsigned int *unknowns, size_t nu,
                               const unsigned int *knowns, size_t nk, const double *seed, double *sens);
LG_INTERNAL int lg_adjoint(inst_t *c, const char *fn, const unsigned int *unknowns, size_t nu,
                           const unsigned int *knowns, size_t nk, const double *seed, double *sens);

/* The six FMU state functions of an API layer: FMI 2.0 and 3.0 differ only in their names and
 * types (STATUS, the instance type INST, the state type STATE, BYTE), so one definition serves
 * both; each layer names its functions in one LG_FMU_STATE_API(...) line. */
#define LG_FMU_STATE_API(STATUS, INST, STATE, BYTE, GET, SET, FREE, SIZE, SER, DESER)                       \
    STATUS GET(INST inst, STATE *s) { return (STATUS)lg_get_state((inst_t *)inst, #GET, s); }                 \
    STATUS SET(INST inst, STATE s) { return (STATUS)lg_set_state((inst_t *)inst, #SET, s); }                  \
    STATUS FREE(INST inst, STATE *s) { return (STATUS)lg_free_state((inst_t *)inst, #FREE, s); }              \
    STATUS SIZE(INST inst, STATE s, size_t *n) { return (STATUS)lg_state_size((inst_t *)inst, #SIZE, s, n); } \
    STATUS SER(INST inst, STATE s, BYTE buf[], size_t n)                                                    \
    {                                                                                                       \
        return (STATUS)lg_serialize_state((inst_t *)inst, #SER, s, (unsigned char *)buf, n);                \
    }                                                                                                       \
    STATUS DESER(INST inst, const BYTE buf[], size_t n, STATE *s)                                           \
    {                                                                                                       \
        return (STATUS)lg_deserialize_state((inst_t *)inst, #DESER, (const unsigned char *)buf, n, s);      \
    }

/* The Model Exchange functions from Continuous-Time Mode to the nominals, for both versions: the
 * same calls but for names and types (STATUS, INST, REAL, BOOL with its B_TRUE and B_FALSE, NX and NZ
 * the names of the count arguments in messages). */
#define LG_ME_API(STATUS, INST, REAL, BOOL, B_TRUE, B_FALSE, NX, NZ, ENTER_CT, COMPLETED, SET_TIME, SET_X, GET_DX,  \
                  GET_Z, GET_X, GET_NOMINALS)                                                               \
    STATUS ENTER_CT(INST inst) { return (STATUS)lg_enter_continuous_mode((inst_t *)inst, #ENTER_CT); }        \
    STATUS COMPLETED(INST inst, BOOL noSetPrior, BOOL *enterEventMode, BOOL *terminateSimulation)             \
    {                                                                                                       \
        int ev, term, st = lg_api_completed_step((inst_t *)inst, #COMPLETED, &ev, &term);                    \
        (void)noSetPrior;                                                                                   \
        if (st == LG_ERROR || st == LG_FATAL) return (STATUS)st;                                            \
        *enterEventMode = ev ? B_TRUE : B_FALSE;                                                            \
        *terminateSimulation = term ? B_TRUE : B_FALSE;                                                     \
        return (STATUS)st;                                                                                  \
    }                                                                                                       \
    STATUS SET_TIME(INST inst, REAL time) { return (STATUS)lg_set_time((inst_t *)inst, #SET_TIME, time); }    \
    STATUS SET_X(INST inst, const REAL x[], size_t n)                                                       \
    {                                                                                                       \
        return (STATUS)lg_set_continuous_states((inst_t *)inst, #SET_X, NX, x, n);                          \
    }                                                                                                       \
    STATUS GET_DX(INST inst, REAL v[], size_t n) { return (STATUS)lg_get_vector((inst_t *)inst, #GET_DX, LG_VEC_DERIVATIVES, NX, v, n); } \
    STATUS GET_Z(INST inst, REAL v[], size_t n) { return (STATUS)lg_get_vector((inst_t *)inst, #GET_Z, LG_VEC_INDICATORS, NZ, v, n); } \
    STATUS GET_X(INST inst, REAL v[], size_t n) { return (STATUS)lg_get_vector((inst_t *)inst, #GET_X, LG_VEC_STATES, NX, v, n); } \
    STATUS GET_NOMINALS(INST inst, REAL v[], size_t n) { return (STATUS)lg_get_vector((inst_t *)inst, #GET_NOMINALS, LG_VEC_NOMINALS, NX, v, n); }

#endif
