/* Small hand-written FMI 2.0 FMUs, deliberately unlike the LandingGear exporter's, for the harness
 * tests (tests/test_foreign_fmus.py builds them with gcc; the modelDescription.xml files are written
 * by tests/foreign/build.py). One source, three models chosen with -DFOREIGN_VARIANT=N:
 *
 * 1 "Strings" (ME + CS): y' = rate (y = rate*t); String parameter greeting; String outputs
 *   message = greeting + " world" and phase ("accelerating" before t = 0.5 s, "coasting" after);
 *   Enumeration parameter gear (up=1, down=2, locked=3) and Enumeration output mode (gear before
 *   t = 0.5 s, locked after; a time event at 0.5 s in ME).
 * 2 "FixedStep" (CS only): x' = -a x + u with explicit Euler at the fixed internal step h = 0.01 s;
 *   a communication step that is not a whole number of internal steps is refused (fmi2Error).
 *   After n steps x = x0 (1 - a h)^n. Integer parameter misbehave: 1 dereferences a null pointer
 *   in fmi2DoStep (a segfault), 2 loops forever in it (a hang), 3 calls abort().
 * 3 "Terminator" (ME + CS): x' = 1; asks to terminate at t = tEnd (CS: fmi2DoStep returns
 *   fmi2Discard with fmi2Terminated true and fmi2LastSuccessfulTime = tEnd; ME: a time event at
 *   tEnd whose fmi2NewDiscreteStates sets terminateSimulation). Boolean output done.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#ifndef FOREIGN_VARIANT
#define FOREIGN_VARIANT 1
#endif

#define NR 4
#define NI 3
#define NB 1
#define NS 3

typedef struct {
    fmi2CallbackFunctions cb;
    char name[64];
    int cs;
    double t, tStop;
    double r[NR];
    int i[NI];
    int b[NB];
    char s[NS][128];
    int terminated;
    double lastOk;
} Inst;

static void logf_(Inst *m, fmi2Status st, const char *msg)
{
    if (m->cb.logger)
        m->cb.logger(m->cb.componentEnvironment, m->name, st, st == fmi2OK ? "logAll" : "logError", "%s", msg);
}

static void set_defaults(Inst *m)
{
    memset(m->r, 0, sizeof m->r);
    memset(m->i, 0, sizeof m->i);
    memset(m->b, 0, sizeof m->b);
    memset(m->s, 0, sizeof m->s);
    m->t = 0.0;
    m->terminated = 0;
    m->lastOk = 0.0;
#if FOREIGN_VARIANT == 1
    m->r[1] = 1.0;               /* rate */
    m->i[1] = 2;                 /* gear = down */
    strcpy(m->s[0], "hello");    /* greeting */
#elif FOREIGN_VARIANT == 2
    m->r[0] = 1.0;               /* x, start 1 */
    m->r[1] = 2.0;               /* a */
    m->r[3] = 0.01;              /* h (fixed) */
#else
    m->r[1] = 0.3;               /* tEnd */
#endif
}

static void outputs(Inst *m)
{
#if FOREIGN_VARIANT == 1
    m->r[2] = m->r[1];
    m->i[2] = m->t < 0.5 ? m->i[1] : 3;
    snprintf(m->s[1], sizeof m->s[1], "%s world", m->s[0]);
    strcpy(m->s[2], m->t < 0.5 ? "accelerating" : "coasting");
#elif FOREIGN_VARIANT == 3
    m->r[2] = 1.0;
    m->b[0] = m->t >= m->r[1] - 1e-12;
#else
    (void)m;
#endif
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean on, size_t n, const fmi2String cats[])
{
    (void)c; (void)on; (void)n; (void)cats;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *f, fmi2Boolean visible, fmi2Boolean logging)
{
    Inst *m;
    (void)guid; (void)res; (void)visible; (void)logging;
#if FOREIGN_VARIANT == 2
    if (type != fmi2CoSimulation)
        return NULL; /* Co-Simulation only */
#endif
    m = (Inst *)calloc(1, sizeof(Inst));
    if (!m)
        return NULL;
    m->cb = *f;
    strncpy(m->name, name ? name : "foreign", sizeof m->name - 1);
    m->cs = type == fmi2CoSimulation;
    set_defaults(m);
    return m;
}

void fmi2FreeInstance(fmi2Component c) { free(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tolDef, fmi2Real tol, fmi2Real start,
                               fmi2Boolean stopDef, fmi2Real stop)
{
    Inst *m = (Inst *)c;
    (void)tolDef; (void)tol;
    m->t = start;
    m->lastOk = start;
    m->tStop = stopDef ? stop : 1e300;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { outputs((Inst *)c); return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component c) { (void)c; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) { set_defaults((Inst *)c); return fmi2OK; }

#define CHECK_VR(vr, n) do { if ((vr) >= (n)) return fmi2Error; } while (0)

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    outputs(m);
    for (k = 0; k < n; k++) { CHECK_VR(vr[k], NR); v[k] = m->r[vr[k]]; }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    outputs(m);
    for (k = 0; k < n; k++) { CHECK_VR(vr[k], NI); v[k] = m->i[vr[k]]; }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    outputs(m);
    for (k = 0; k < n; k++) { CHECK_VR(vr[k], NB); v[k] = m->b[vr[k]]; }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    outputs(m);
    for (k = 0; k < n; k++) { CHECK_VR(vr[k], NS); v[k] = m->s[vr[k]]; }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Real v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    for (k = 0; k < n; k++) { CHECK_VR(vr[k], NR); m->r[vr[k]] = v[k]; }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    for (k = 0; k < n; k++) { CHECK_VR(vr[k], NI); m->i[vr[k]] = v[k]; }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    for (k = 0; k < n; k++) { CHECK_VR(vr[k], NB); m->b[vr[k]] = v[k] != 0; }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[])
{
    Inst *m = (Inst *)c;
    size_t k;
    for (k = 0; k < n; k++) {
        CHECK_VR(vr[k], NS);
        strncpy(m->s[vr[k]], v[k] ? v[k] : "", sizeof m->s[0] - 1);
        m->s[vr[k]][sizeof m->s[0] - 1] = '\0';
    }
    return fmi2OK;
}

/* no FMU state, no directional derivatives */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { (void)c; (void)s; return fmi2Error; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n)
{ (void)c; (void)s; (void)n; return fmi2Error; }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n)
{ (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s)
{ (void)c; (void)s; (void)b; (void)n; return fmi2Error; }
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dz[],
                                        fmi2Real dv[])
{ (void)c; (void)u; (void)nu; (void)z; (void)nz; (void)dz; (void)dv; return fmi2Error; }

/* ------------------------------------------------------------------ Model Exchange */
fmi2Status fmi2EnterEventMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *e)
{
    Inst *m = (Inst *)c;
    e->newDiscreteStatesNeeded = fmi2False;
    e->terminateSimulation = fmi2False;
    e->nominalsOfContinuousStatesChanged = fmi2False;
    e->valuesOfContinuousStatesChanged = fmi2False;
    e->nextEventTimeDefined = fmi2False;
    e->nextEventTime = 0.0;
#if FOREIGN_VARIANT == 3
    if (m->t >= m->r[1] - 1e-12) {
        logf_(m, fmi2OK, "Terminator: reached tEnd, terminating");
        e->terminateSimulation = fmi2True;
    } else {
        e->nextEventTimeDefined = fmi2True;
        e->nextEventTime = m->r[1];
    }
#elif FOREIGN_VARIANT == 1
    if (m->t < 0.5) { /* phase and mode change at t = 0.5 */
        e->nextEventTimeDefined = fmi2True;
        e->nextEventTime = 0.5;
    }
#else
    (void)m;
#endif
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) { (void)c; return fmi2OK; }

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noPrior, fmi2Boolean *enterEvent,
                                       fmi2Boolean *terminate)
{
    (void)c; (void)noPrior;
    *enterEvent = fmi2False;
    *terminate = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real t) { ((Inst *)c)->t = t; return fmi2OK; }

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t n)
{
    if (n != 1) return fmi2Error;
    ((Inst *)c)->r[0] = x[0];
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t n)
{
    if (n != 1) return fmi2Error;
    x[0] = ((Inst *)c)->r[0];
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real dx[], size_t n)
{
    Inst *m = (Inst *)c;
    if (n != 1) return fmi2Error;
#if FOREIGN_VARIANT == 1
    dx[0] = m->r[1];
#elif FOREIGN_VARIANT == 3
    dx[0] = 1.0;
#else
    dx[0] = -m->r[1] * m->r[0] + m->r[2];
#endif
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t n)
{ (void)c; (void)z; return n == 0 ? fmi2OK : fmi2Error; }

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x[], size_t n)
{
    size_t k;
    (void)c;
    for (k = 0; k < n; k++) x[k] = 1.0;
    return fmi2OK;
}

/* ------------------------------------------------------------------ Co-Simulation */
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real v[])
{ (void)c; (void)vr; (void)n; (void)order; (void)v; return fmi2Error; }

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real v[])
{ (void)c; (void)vr; (void)n; (void)order; (void)v; return fmi2Error; }

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real H, fmi2Boolean noPrior)
{
    Inst *m = (Inst *)c;
    (void)noPrior;
    if (m->terminated) {
        logf_(m, fmi2Error, "fmi2DoStep called after the FMU asked to terminate");
        return fmi2Error;
    }
#if FOREIGN_VARIANT == 1
    m->t = t + H;
    m->r[0] += m->r[1] * H;
    m->lastOk = m->t;
    return fmi2OK;
#elif FOREIGN_VARIANT == 2
    {
        double h = m->r[3], ratio = H / h;
        long n = lround(ratio), k;
        if (m->i[0] == 1) {
            volatile double *p = NULL;
            *p = 1.0; /* misbehave = 1: a segfault */
        }
        if (m->i[0] == 2) {
            volatile int spin = 1;
            while (spin) {} /* misbehave = 2: a hang */
        }
        if (m->i[0] == 3)
            abort();
        if (n < 1 || fabs(ratio - (double)n) > 1e-9 * ratio) {
            char msg[160];
            snprintf(msg, sizeof msg, "FixedStep: communication step %g is not a multiple of the internal step %g", H, h);
            logf_(m, fmi2Error, msg);
            return fmi2Error;
        }
        for (k = 0; k < n; k++) {
            m->r[0] += h * (-m->r[1] * m->r[0] + m->r[2]);
            m->i[1] += 1; /* steps */
        }
        m->t = t + H;
        m->lastOk = m->t;
        return fmi2OK;
    }
#else
    if (t + H >= m->r[1] - 1e-12) {
        m->r[0] += m->r[1] - t;
        m->t = m->r[1];
        m->lastOk = m->t;
        m->terminated = 1;
        logf_(m, fmi2OK, "Terminator: reached tEnd, terminating");
        return fmi2Discard;
    }
    m->r[0] += H;
    m->t = t + H;
    m->lastOk = m->t;
    return fmi2OK;
#endif
}

fmi2Status fmi2CancelStep(fmi2Component c) { (void)c; return fmi2Error; }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *v)
{ (void)c; (void)s; *v = fmi2OK; return fmi2OK; }

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *v)
{
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *v = ((Inst *)c)->lastOk;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *v)
{ (void)c; (void)s; (void)v; return fmi2Discard; }

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *v)
{
    if (s != fmi2Terminated) return fmi2Discard;
    *v = ((Inst *)c)->terminated ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *v)
{ (void)c; (void)s; (void)v; return fmi2Discard; }
