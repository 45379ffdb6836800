/*
 * loader_common.h -- what the FMI 2.0 and 3.0 C importers (fmu_loader.c, fmu_loader3.c) share:
 * symbol loading, the status check, the value references of the command line, the explicit Euler
 * loop of their Model Exchange runs (step end, state update, indicator sign change) and the output.
 * The status codes OK, Warning, Discard, Error, Fatal are 0..4 in both versions of the standard.
 */
#ifndef LOADER_COMMON_H
#define LOADER_COMMON_H

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

/* a local function pointer NAME of type NAMETYPE from the library ``lib``, or exit status 3 */
#define LOAD(name) \
    name##TYPE *name = (name##TYPE *)dlsym(lib, #name); \
    if (!name) { fprintf(stderr, "missing symbol %s\n", #name); return 3; }

/* the call must return OK or Warning (status <= 1), else exit status 4 */
#define CHECK(call) \
    do { int st_ = (int)(call); \
         if (st_ > 1) { fprintf(stderr, "%s failed: %d\n", #call, st_); return 4; } } while (0)

#define MAX_VRS 64

/* the FMU's shared library, or NULL (after a message) */
static void *open_library(const char *path)
{
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) fprintf(stderr, "dlopen: %s\n", dlerror());
    return lib;
}

/* the value references argv[first..argc-1] (at most MAX_VRS) into vr; their number */
static int read_vrs(int argc, char **argv, int first, unsigned int vr[MAX_VRS])
{
    int i, n = argc - first < MAX_VRS ? argc - first : MAX_VRS;
    for (i = 0; i < n; i++) vr[i] = (unsigned int)strtoul(argv[first + i], NULL, 10);
    return n;
}

/* the end of the next Model Exchange step from t: t + h, not past the next time event nor the stop */
static double euler_step_end(double t, double h, int time_event_defined, double next_event, double tstop)
{
    double tn = t + h;
    if (time_event_defined && next_event < tn) tn = next_event;
    return tn > tstop ? tstop : tn;
}

/* x += dt * dx */
static void euler_update(double *x, const double *dx, size_t n, double dt)
{
    size_t i;
    for (i = 0; i < n; i++) x[i] += dt * dx[i];
}

/* some indicator changed sign (or reached zero from one side) between zp and z */
static int sign_changed(const double *zp, const double *z, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++)
        if ((zp[i] > 0 && z[i] <= 0) || (zp[i] < 0 && z[i] >= 0)) return 1;
    return 0;
}

/* the lines "<tag> <vr> <value>" of the values at the end of a run */
static void print_values(const char *tag, const unsigned int *vr, int n, const double *values)
{
    int i;
    for (i = 0; i < n; i++) printf("%s %u %.12g\n", tag, vr[i], values[i]);
}

#endif
