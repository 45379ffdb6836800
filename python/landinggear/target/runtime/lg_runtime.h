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
    int zmemo_cur;      /* Y holds the algebraics of that point (no evaluation elsewhere since) */
    /* Co-Simulation options (FMI 3.0 fmi3InstantiateCoSimulation; FMI 2.0: both 0) */
    int event_mode_used;     /* the importer handles events in Event Mode */
    int early_return;        /* fmi3DoStep may return before the end of the step */
    int event_pending;       /* CS: a located event waits for Event Mode (event_mode_used) */
    char msg[1024];
} inst_t;

/* ---- lg_core.c ----------------------------------------------------------------------------- */
LG_INTERNAL void logmsg(inst_t *c, int st, const char *cat, const char *fmt, ...);
LG_INTERNAL void *xcalloc(inst_t *c, size_t n, size_t sz);
LG_INTERNAL void xfree(inst_t *c, void *p);
LG_INTERNAL int compute(inst_t *c);
LG_INTERNAL double eval_time(inst_t *c);
typedef void (*res_prog_fn)(int, double, const double *, const double *, double *);
LG_INTERNAL int solve_block(inst_t *c, res_prog_fn fn, const int *row_prog, const int *rows, const int *vars, int n);
/* a new instance with the start values (NULL: out of memory) */
LG_INTERNAL inst_t *lg_new_instance(const char *name, int type, int logging, void *(*alloc)(size_t, size_t),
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

/* ---- lg_events.c --------------------------------------------------------------------------- */
LG_INTERNAL double zeps(inst_t *c, int i);
LG_INTERNAL void export_indicators(inst_t *c, const double *z, double *h);
LG_INTERNAL void track_signs(inst_t *c, const double *z, int at_event);
LG_INTERNAL int check_actions(inst_t *c, int asserts_only);
LG_INTERNAL int event_iteration(inst_t *c, int *xchanged);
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

#endif
