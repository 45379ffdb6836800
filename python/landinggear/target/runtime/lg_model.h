/* LandingGear FMI 2.0 runtime: the table a generated model.c fills in.
 *
 * This header is the whole contract between the generator (landinggear/fmu/modelgen.py) and the
 * runtime (lg_fmi2.c, lg_solver.c): model.c defines one `const lg_model LG_MODEL` with designated
 * initialisers, the runtime reads nothing else of it. The generator reads enum lg_slot_kind and
 * LG_MAX_CLOCKS from this file, so they are written here only.
 *
 * Value storage of an instance: Y[ny] holds the states (Y[0..nx-1]), the algebraic variables and
 * the Real inputs; P[np] the parameters, discrete variables, pre() snapshots, relation memories and
 * clock activations. Index arrays below are 0-based into Y or P. */
#ifndef LG_MODEL_H
#define LG_MODEL_H
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

/* Where a value lives (var_kind; disc_kind and pre_kind use Y and P only). The generator's
 * variable kinds "Y", "P", "D", "S" are these letters (modelgen.SLOT). */
typedef enum lg_slot_kind {
    LG_SLOT_Y = 0, /* Y[index] */
    LG_SLOT_P = 1, /* P[index] */
    LG_SLOT_D = 2, /* der(x[index]): a state derivative, computed by deriv */
    LG_SLOT_S = 3  /* str_start[index]: a String parameter or constant */
} lg_slot_kind;

/* Most periodic clocks (sample partitions) one model may have: the size of the runtime's
 * per-clock arrays; the generator rejects a model with more. */
#define LG_MAX_CLOCKS 64

typedef struct lg_model {
    const char *name;   /* the Modelica class name */
    int nx;             /* continuous states: Y[0..nx-1] */
    int ny;             /* length of Y: states, algebraic variables, Real inputs */
    int np;             /* length of P: parameters, discrete variables, pre() snapshots, memories */
    int nz;             /* relations (lg_roots outputs), with and without an event indicator */
    int ndisc;          /* discrete rows: outputs of discrete, entries of disc_* */
    int nact;           /* assert/terminate actions: outputs of action_cond, entries of action_kind */
    int nblocks;        /* algebraic blocks of the continuous equations (block_off has nblocks+1) */
    int niblocks;       /* blocks of the implicit initial equations (iblock_off has niblocks+1) */
    int ninitrows;      /* implicit initial equation rows (entries of init_row_prog) */
    int npre;           /* pre() snapshots copied into P at an event (entries of pre_*) */
    int ntimeev;        /* scheduled time events (entries of time_events, ascending) */
    int ndyntime;       /* outputs of dyn_time: next time-event instants computed at run time */
    int nclocks;        /* periodic clocks, at most LG_MAX_CLOCKS */
    int nvars;          /* model variables = value references 0..nvars-1 (entries of var_*) */
    /* dx[0..nx-1] = der(x) from Y and P (the algebraic variables solved before) */
    void (*deriv)(double t, const double *Y, const double *P, double *dx);
    /* res[rows of program prog] of the continuous residual rows (rows are indices into Y) */
    void (*residual_prog)(int prog, double t, const double *Y, const double *P, double *res);
    const int *row_prog;        /* per residual row (ny): the residual_prog program computing it, -1: none */
    const int *block_rows;      /* rows of all blocks, block b at block_off[b]..block_off[b+1]-1 */
    const int *block_vars;      /* unknowns (Y indices) of all blocks, same offsets as block_rows */
    const int *block_off;       /* nblocks+1 offsets into block_rows and block_vars */
    int (*explicit_prog)(int prog, double t, double *Y, const double *P); /* 0: solved; else Newton */
    const int *block_explicit;  /* per block: explicit_prog program solving it exactly, -1: Newton */
    /* the blocks b, b+1, ... solved in order by their explicit programs (the same arithmetic as
     * explicit_prog(block_explicit[k]) for each, without a call per block) up to the first one
     * that has none (block_explicit -1) or whose program returns nonzero; returns that block,
     * nblocks when all are solved.  NULL: the runtime calls explicit_prog block by block */
    int (*explicit_run)(int b, double t, double *Y, const double *P);
    /* initial assignments (start values bound to expressions, calculated parameters) */
    void (*init_update)(double t, double *Y, double *P);
    /* res[rows of program prog] of the implicit initial equations */
    void (*init_residual_prog)(int prog, double t, const double *Y, const double *P, double *res);
    const int *init_row_prog;   /* per initial row (ninitrows): its init_residual_prog program */
    const int *iblock_rows;     /* rows of all initial blocks, offsets iblock_off */
    const int *iblock_vars;     /* their unknowns: i >= 0 is Y[i], i < 0 is P[-1 - i] */
    const int *iblock_off;      /* niblocks+1 offsets into iblock_rows and iblock_vars */
    int ninitchecks;            /* surplus initial rows (no unknown: an over-determined start) */
    const int *init_check_rows; /* their rows: must vanish after the initial blocks, or init fails */
    const char *const *init_check_text; /* per check: the equation and its location (messages) */
    /* P slots recomputed from Y and P at every evaluation (continuous values kept in P); the only
     * function besides init_update that writes P.  Its slots must be a function of t, Y and the
     * other slots of P: the runtime calls it without changing the version of P that keys the CS
     * indicator memo (lg_runtime.h, lg_p_eval) */
    void (*runtime_assign)(double t, const double *Y, double *P);
    /* out[0..ndisc-1]: new values of the discrete rows (when-clauses, discrete equations) */
    void (*discrete)(double t, const double *Y, const double *P, double *out);
    const int *disc_kind;       /* per discrete row: LG_SLOT_Y or LG_SLOT_P of its target */
    const int *disc_index;      /* per discrete row: index of its target in Y or P */
    const int *disc_clock;      /* per discrete row: clock that activates it, -1: unclocked */
    const int *disc_internal;   /* per discrete row: 1 if its target is rumoca's own (when memory) */
    const int *pre_dest;        /* per pre() snapshot: P index receiving the value */
    const int *pre_kind;        /* per pre() snapshot: LG_SLOT_Y or LG_SLOT_P of its source */
    const int *pre_src;         /* per pre() snapshot: index of its source */
    /* z[0..nz-1]: the relation functions (sign changes are events) */
    void (*roots)(double t, const double *Y, const double *P, double *z);
    const int *rel_mem;         /* per relation: P index of its remembered value, -1: none */
    const int *rel_dom;         /* per relation (true for z < 0): 1 if it is also true at z == 0 */
    const double *time_events;  /* ntimeev scheduled time-event instants, ascending */
    /* out[0..ndyntime-1]: time-event instants that depend on the current values */
    void (*dyn_time)(double t, const double *Y, const double *P, double *out);
    /* out[0..nact-1]: the conditions of the assert/terminate actions (non-zero: it fires) */
    void (*action_cond)(double t, const double *Y, const double *P, double *out);
    /* the message of action i into buf (size n) */
    void (*action_msg)(int i, double t, const double *Y, const double *P, char *buf, size_t n);
    const int *action_kind;     /* per action: 0 assert, 1 terminate */
    /* period and phase of clock i from the current parameters */
    void (*clock_sched)(int i, const double *P, double *period, double *phase);
    const int *clock_act;       /* per clock: P index of its activation flag */
    const double *p_start;      /* np start values of P */
    const double *y_start;      /* ny start values of Y */
    const int *var_kind;        /* per value reference: its lg_slot_kind */
    const int *var_index;       /* per value reference: index in Y, P, the states or str_start */
    const int *var_type;        /* per value reference: 0 Real, 1 Integer or enumeration, 2 Boolean, 3 String */
    const int *var_settable;    /* per value reference: 1 if fmi2Set* may set it */
    const double *x_nominal;    /* nx nominal values of the states (> 0) */
    int initial_event_p;        /* P index of rumoca's `initial()` flag, -1: none */
    const unsigned char *jac_pattern; /* nx*nx row-major structural d(der x)/dx, or NULL */
    int nstr;                         /* String parameters and constants (var_kind LG_SLOT_S) */
    const char *const *str_start;     /* their start values */
    /* torn blocks (rumoca's tearing): block b has tear_off[b+1]-tear_off[b] tear unknowns
     * (0: solve all its unknowns together), causal steps (explicit_prog ids, in order) and
     * residual rows */
    const int *tear_vars;       /* tear unknowns (Y indices) of all blocks, offsets tear_off */
    const int *tear_off;        /* nblocks+1 offsets into tear_vars */
    const int *tear_causal;     /* causal steps (explicit_prog ids) of all blocks, offsets tear_causal_off */
    const int *tear_causal_off; /* nblocks+1 offsets into tear_causal */
    const int *tear_rows;       /* residual rows of the tear unknowns, offsets tear_rows_off */
    const int *tear_rows_off;   /* nblocks+1 offsets into tear_rows */
    /* event indicators: the nzx relations on continuous values (zmap[k]: relation of indicator
     * k); the other nz - nzx relations (on parameters and discrete variables) have none and are
     * evaluated at initialization and at events */
    int nzx;                    /* event indicators of the FMU (fmi2GetEventIndicators) */
    const int *zmap;            /* per indicator: the relation it tracks */
    const char *const *rel_name;      /* per relation: source text, location, variables read */
    /* FMI 3.0 arrays: per value reference, the number of elements of the FMI 3.0 variable with
     * that value reference (1: a scalar; n: an array whose elements are value references vr ..
     * vr + n - 1, row-major), 0 for the further elements of an array (no FMI 3.0 variable) */
    const int *var_elements;
    /* 1 when roots reads only states, time and P slots that runtime_assign does not write: the
     * relations can be evaluated at a new state without solving the continuous equations */
    int roots_states_only;
    /* 1 when roots_states_only, the assert/terminate conditions read no algebraic variable
     * (states, time, P), runtime_assign reads none either, and every algebraic block is solved
     * explicitly (block_explicit): the end of a Co-Simulation step needs runtime_assign but no
     * solution of the continuous equations, which are solved when a value is read (prepare_get) */
    int step_end_lazy;
    /* P index of the flag under which a when-equation that does not fire keeps v instead of
     * pre(v) (set only while a round of the event iteration without a solution is solved again,
     * lg_events.c), -1: no when-equation keeps a value */
    int hold_p;
    /* the algebraic blocks (ascending indices, nroot_blocks of them) that the relations read,
     * directly or through other blocks: the Co-Simulation solver evaluates its event indicators
     * on those only (compute_roots); -1: every block (roots_states_only, or runtime_assign reads
     * algebraics) */
    int nroot_blocks;
    const int *root_blocks;
} lg_model;

extern const lg_model LG_MODEL;
/* the name of the variable with value reference vr, for messages (generated in model.c) */
const char *lg_var_name(unsigned vr);

static inline double lg_pow(double a, double b) { return pow(a, b); }
static inline double lg_sign(double a) { return (a > 0) - (a < 0); }
static inline double lg_mod(double a, double b) { return a - floor(a / b) * b; }
static inline double lg_div(double a, double b) { return trunc(a / b); }
static inline size_t lg_cat(char *buf, size_t n, const char *s)
{
    size_t l = strlen(s);
    if (n == 0) return 0;
    if (l >= n) l = n - 1;
    memcpy(buf, s, l);
    buf[l] = 0;
    return l;
}
static inline size_t lg_fmtnum(char *buf, size_t n, double v, int kind)
{
    int w;
    if (n == 0) return 0;
    if (kind == 1) w = snprintf(buf, n, "%.0f", v);
    else if (kind == 2) w = snprintf(buf, n, "%s", v != 0.0 ? "true" : "false");
    else w = snprintf(buf, n, "%.6g", v);
    if (w < 0) return 0;
    return (size_t)w < n ? (size_t)w : n - 1;
}
#endif
