/* A small hand-written FMI 3.0 Co-Simulation FMU for the harness tests ("Fmi3Ramp"):
 * x' = rate (x = rate*t), a String output phase ("low" while x < 0.5, "high" after), an
 * Enumeration output level (low=1, high=2, the same switch) and a request to terminate at t = tEnd
 * (fmi3DoStep stops there and sets terminateSimulation). Value references (unique across types):
 * 1 x, 2 rate, 3 tEnd (Float64); 4 phase (String); 5 level (Enumeration as Int64).
 */
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

typedef struct {
    fmi3InstanceEnvironment env;
    fmi3LogMessageCallback log;
    double t, x, rate, tEnd;
    char phase[16];
    long long level;
} Ramp;

static void defaults(Ramp *m)
{
    m->t = 0.0;
    m->x = 0.0;
    m->rate = 1.0;
    m->tEnd = 1e300;
}

static void outputs(Ramp *m)
{
    strcpy(m->phase, m->x < 0.5 ? "low" : "high");
    m->level = m->x < 0.5 ? 1 : 2;
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance i, fmi3Boolean on, size_t n, const fmi3String c[])
{ (void)i; (void)on; (void)n; (void)c; return fmi3OK; }

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String res, fmi3Boolean visible,
                                         fmi3Boolean logging, fmi3Boolean eventMode, fmi3Boolean early,
                                         const fmi3ValueReference req[], size_t nreq,
                                         fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
                                         fmi3IntermediateUpdateCallback upd)
{
    Ramp *m = (Ramp *)calloc(1, sizeof(Ramp));
    (void)name; (void)token; (void)res; (void)visible; (void)logging; (void)eventMode; (void)early;
    (void)req; (void)nreq; (void)upd;
    if (!m)
        return NULL;
    m->env = env;
    m->log = log;
    defaults(m);
    return m;
}

void fmi3FreeInstance(fmi3Instance i) { free(i); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance i, fmi3Boolean tolDef, fmi3Float64 tol, fmi3Float64 start,
                                       fmi3Boolean stopDef, fmi3Float64 stop)
{
    Ramp *m = (Ramp *)i;
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    m->t = start;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance i) { outputs((Ramp *)i); return fmi3OK; }
fmi3Status fmi3EnterStepMode(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3Terminate(fmi3Instance i) { (void)i; return fmi3OK; }
fmi3Status fmi3Reset(fmi3Instance i) { defaults((Ramp *)i); return fmi3OK; }

static double *real_ref(Ramp *m, fmi3ValueReference vr)
{
    return vr == 1 ? &m->x : vr == 2 ? &m->rate : vr == 3 ? &m->tEnd : NULL;
}

fmi3Status fmi3GetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Float64 v[], size_t nv)
{
    Ramp *m = (Ramp *)i;
    size_t k;
    (void)nv;
    for (k = 0; k < n; k++) {
        double *p = real_ref(m, vr[k]);
        if (!p) return fmi3Error;
        v[k] = *p;
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, const fmi3Float64 v[], size_t nv)
{
    Ramp *m = (Ramp *)i;
    size_t k;
    (void)nv;
    for (k = 0; k < n; k++) {
        double *p = real_ref(m, vr[k]);
        if (!p) return fmi3Error;
        *p = v[k];
    }
    return fmi3OK;
}

fmi3Status fmi3GetInt64(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3Int64 v[], size_t nv)
{
    Ramp *m = (Ramp *)i;
    size_t k;
    (void)nv;
    outputs(m);
    for (k = 0; k < n; k++) {
        if (vr[k] != 5) return fmi3Error;
        v[k] = m->level;
    }
    return fmi3OK;
}

fmi3Status fmi3GetString(fmi3Instance i, const fmi3ValueReference vr[], size_t n, fmi3String v[], size_t nv)
{
    Ramp *m = (Ramp *)i;
    size_t k;
    (void)nv;
    outputs(m);
    for (k = 0; k < n; k++) {
        if (vr[k] != 4) return fmi3Error;
        v[k] = m->phase;
    }
    return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance i, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noPrior, fmi3Boolean *eventNeeded,
                      fmi3Boolean *terminate, fmi3Boolean *early, fmi3Float64 *last)
{
    Ramp *m = (Ramp *)i;
    double end = t + h;
    (void)noPrior;
    *eventNeeded = fmi3False;
    *early = fmi3False;
    *terminate = fmi3False;
    if (end >= m->tEnd) {
        end = m->tEnd;
        *terminate = fmi3True;
        if (m->log)
            m->log(m->env, fmi3OK, "logEvents", "Fmi3Ramp: reached tEnd, terminating");
    }
    m->x += m->rate * (end - t);
    m->t = end;
    *last = end;
    outputs(m);
    return fmi3OK;
}
