/* The Co-Simulation communication loop of the harness (harness/runner.py, FMUSession._communicate)
 * in C: the same communication points as fmpy.simulate_fmu, computed with the same double
 * arithmetic as the Python loop, calling the FMU's fmi2DoStep and fmi2GetReal through the function
 * pointers fmpy loaded. Python pays one ctypes call per run instead of two per communication point.
 *
 * Compiled by harness/cloop.py with the system's C compiler (cached per source); no FMI header is
 * needed: fmi2Status and fmi2Boolean are ints, fmi2ValueReference is unsigned int, fmi2Real double.
 */
#include <math.h>
#include <stddef.h>
#include <time.h>

typedef int (*do_step_t)(void *c, double t, double h, int no_set_prior);
typedef int (*get_real_t)(void *c, const unsigned int *vr, size_t n, double *value);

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

/* state[0] = t, state[1] = n (the index of the regular points reached), state[2] = rows written,
 * state[3] = the FMI status of a failed call. Samples the nvr Reals after each step into
 * values[rows * nvr ...] with the time in times[rows] when record != 0 (at most cap rows).
 * deadline: the perf_counter time to return at (LG_LOOP_TIMEOUT; the caller goes on when it was
 * only the end of a time slice). */
int lg_cloop_run(void *do_step_p, void *get_real_p, void *comp, double start, double stop,
                 double interval, int variable, const unsigned int *vr, size_t nvr, int record,
                 double *times, double *values, long cap, double deadline, double *state)
{
    do_step_t do_step = (do_step_t)do_step_p;
    get_real_t get_real = (get_real_t)get_real_p;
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
            st = nvr ? get_real(comp, vr, nvr, values + (size_t)rows * nvr) : 0;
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
