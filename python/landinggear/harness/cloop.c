/* The Co-Simulation communication loop of the harness (harness/runner.py, FMUSession._communicate)
 * in C: the same communication points as fmpy.simulate_fmu, computed with the same double
 * arithmetic as the Python loop, calling the FMU's fmi2DoStep and fmi2GetReal through the function
 * pointers fmpy loaded (and fmi2GetInteger / fmi2GetBoolean for Integer, Enumeration and Boolean
 * outputs). Python pays one ctypes call per run instead of two or more per communication point.
 *
 * Compiled by harness/cloop.py with the system's C compiler (cached per source); no FMI header is
 * needed: fmi2Status and fmi2Boolean are ints, fmi2ValueReference is unsigned int, fmi2Real double.
 */
#include <math.h>
#include <stddef.h>
#include <time.h>

typedef int (*do_step_t)(void *c, double t, double h, int no_set_prior);
typedef int (*get_real_t)(void *c, const unsigned int *vr, size_t n, double *value);
/* fmi2GetInteger and fmi2GetBoolean: fmi2Integer and fmi2Boolean are both int */
typedef int (*get_int_t)(void *c, const unsigned int *vr, size_t n, int *value);

/* What lg_cloop_run returns */
enum { LG_LOOP_DONE = 0, LG_LOOP_STEP_STATUS = 1, LG_LOOP_GET_STATUS = 2, LG_LOOP_TIMEOUT = 3,
       LG_LOOP_FULL = 4 };

/* math.isclose(a, b) with its defaults: rel_tol = 1e-9, abs_tol = 0 */
static int isclose(double a, double b)
{
    double diff;
    if (a == b)
        return 1;
    if (isinf(a) || isinf(b))
        return 0;
    diff = fabs(b - a);
    return diff <= fabs(1e-9 * b) || diff <= fabs(1e-9 * a);
}

static double now_seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts); /* time.perf_counter's clock on Linux */
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The recorded variables come in ngroups groups, read in that order after each step: group g has
 * counts[g] value references (consecutive in vr) read by getters[g], an fmi2GetReal (kinds[g] == 0)
 * or an fmi2GetInteger / fmi2GetBoolean (kinds[g] == 1: ints, stored as doubles, exact for 32-bit
 * values; iscratch holds at least counts[g] ints).  A row of values holds nvr doubles: the groups'
 * values one after the other. */
static int sample(void *comp, int ngroups, void *const *getters, const int *kinds, const size_t *counts,
                  const unsigned int *vr, double *row, int *iscratch)
{
    int g;
    for (g = 0; g < ngroups; g++) {
        size_t n = counts[g], i;
        int st;
        if (n == 0)
            continue;
        if (kinds[g] == 0) {
            st = ((get_real_t)getters[g])(comp, vr, n, row);
        } else {
            st = ((get_int_t)getters[g])(comp, vr, n, iscratch);
            for (i = 0; i < n; i++)
                row[i] = (double)iscratch[i];
        }
        if (st > 1)
            return st;
        vr += n;
        row += n;
    }
    return 0;
}

/* state[0] = t, state[1] = n (the index of the regular points reached), state[2] = rows written,
 * state[3] = the FMI status of a failed call. Samples the nvr recorded variables (the groups
 * above) after each step into values[rows * nvr ...] with the time in times[rows] when
 * record != 0 (at most cap rows).
 * deadline: the perf_counter time to return at (LG_LOOP_TIMEOUT; the caller goes on when it was
 * only the end of a time slice). */
int lg_cloop_run(void *do_step_p, int ngroups, void *const *getters, const int *kinds, const size_t *counts,
                 void *comp, double start, double stop, double interval, int variable, const unsigned int *vr,
                 size_t nvr, int record, double *times, double *values, long cap, double deadline,
                 double *state, int *iscratch)
{
    do_step_t do_step = (do_step_t)do_step_p;
    double t = state[0];
    long n = (long)state[1];
    long rows = (long)state[2];
    int rc = LG_LOOP_DONE;

    while (!(t > stop || isclose(t, stop))) {
        double regular, nxt;
        int st;
        if (now_seconds() > deadline) {
            rc = LG_LOOP_TIMEOUT;
            break;
        }
        if (record && rows >= cap) {
            rc = LG_LOOP_FULL;
            break;
        }
        regular = start + (double)(n + 1) * interval;
        nxt = regular;
        if (nxt > stop && !isclose(nxt, stop)) {
            if (!variable)
                break;
            nxt = stop;
        }
        st = do_step(comp, t, nxt - t, 1); /* noSetFMUStatePriorToCurrentPoint = fmi2True, as fmpy */
        if (st > 1) { /* fmi2Discard or worse: Python asks whether the FMU terminated */
            state[3] = (double)st;
            rc = LG_LOOP_STEP_STATUS;
            break;
        }
        t = nxt;
        if (record) {
            st = nvr ? sample(comp, ngroups, getters, kinds, counts, vr, values + (size_t)rows * nvr, iscratch) : 0;
            if (st > 1) {
                state[3] = (double)st;
                rc = LG_LOOP_GET_STATUS;
                break;
            }
            times[rows++] = t;
        }
        if (isclose(t, regular))
            n += 1;
    }
    state[0] = t;
    state[1] = (double)n;
    state[2] = (double)rows;
    return rc;
}
