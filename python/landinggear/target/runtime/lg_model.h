/* LandingGear FMI 2.0 runtime: the table a generated model.c fills in. */
#ifndef LG_MODEL_H
#define LG_MODEL_H
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

typedef struct lg_model {
    const char *name;
    int nx, ny, np, nz, ndisc, nact;
    int nblocks, niblocks, ninitrows, npre, ntimeev, ndyntime, nclocks, nvars;
    void (*deriv)(double t, const double *Y, const double *P, double *dx);
    void (*residual_prog)(int prog, double t, const double *Y, const double *P, double *res);
    const int *row_prog, *block_rows, *block_vars, *block_off;
    int (*explicit_prog)(int prog, double t, double *Y, const double *P); /* 0: solved; else Newton */
    const int *block_explicit;
    void (*init_update)(double t, double *Y, double *P);
    void (*init_residual_prog)(int prog, double t, const double *Y, const double *P, double *res);
    const int *init_row_prog, *iblock_rows, *iblock_vars, *iblock_off;
    void (*runtime_assign)(double t, const double *Y, double *P);
    void (*discrete)(double t, const double *Y, const double *P, double *out);
    const int *disc_kind, *disc_index, *disc_mode, *disc_clock, *disc_internal;
    const int *pre_dest, *pre_kind, *pre_src;
    void (*roots)(double t, const double *Y, const double *P, double *z);
    const int *rel_mem, *rel_dom;
    const double *time_events;
    void (*dyn_time)(double t, const double *Y, const double *P, double *out);
    void (*action_cond)(double t, const double *Y, const double *P, double *out);
    void (*action_msg)(int i, double t, const double *Y, const double *P, char *buf, size_t n);
    const int *action_kind;
    void (*clock_sched)(int i, const double *P, double *period, double *phase);
    const int *clock_act;
    const double *p_start, *y_start;
    const int *var_kind, *var_index, *var_type, *var_settable;
    const double *x_nominal;
    int initial_event_p;
    const unsigned char *jac_pattern; /* nx*nx row-major structural d(der x)/dx, or NULL */
    int nstr;                         /* String parameters and constants (var_kind 3) */
    const char *const *str_start;     /* their start values */
    /* torn blocks (rumoca's tearing): block b has tear_off[b+1]-tear_off[b] tear unknowns
     * (0: solve all its unknowns together), causal steps (explicit_prog ids, in order) and
     * residual rows */
    const int *tear_vars, *tear_off, *tear_causal, *tear_causal_off, *tear_rows, *tear_rows_off;
    /* event indicators: the nzx relations on continuous values (zmap[k]: relation of indicator
     * k); the other nz - nzx relations (on parameters and discrete variables) have none and are
     * evaluated at initialization and at events */
    int nzx;
    const int *zmap;
    const char *const *rel_name;      /* per relation: source text, location, variables read */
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
