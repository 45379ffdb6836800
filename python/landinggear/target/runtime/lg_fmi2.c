/*
 * lg_fmi2.c -- the FMI 2.0 API (Model Exchange + Co-Simulation) of the LandingGear rumoca
 * target: a thin layer over the version-independent runtime core (lg_runtime.h; lg_core.c,
 * lg_events.c, lg_cosim.c, lg_state.c, lg_deriv.c).  The model itself is the table LG_MODEL
 * filled in by the generated model.c.
 *
 * State machine: every function checks that it may be called in the instance's current state
 * (the tables of the FMI 2.0 standard, sections 3.2.3 and 4.2.4) and for the instance's interface
 * (Model Exchange / Co-Simulation).  A call that is not allowed returns fmi2Error with a message
 * naming the function and the state, and leaves the instance as it was (so an importer can still
 * read values, take an FMU state, call fmi2Terminate, fmi2Reset or fmi2FreeInstance).  A call that
 * fails (assert, solver failure) puts the instance into the error state, where only getters,
 * FMU state functions, fmi2Reset and fmi2FreeInstance remain allowed.
 *
 * Termination: when the model calls terminate(), fmi2DoStep returns fmi2Discard with the time
 * reached (fmi2GetRealStatus(fmi2LastSuccessfulTime)) and fmi2GetBooleanStatus(fmi2Terminated)
 * true; fmi2NewDiscreteStates returns terminateSimulation true.  From then on the instance keeps
 * that terminated state: every call that would advance the simulation (fmi2DoStep,
 * fmi2NewDiscreteStates, fmi2EnterEventMode, fmi2EnterContinuousTimeMode, fmi2SetTime,
 * fmi2SetContinuousStates, fmi2CompletedIntegratorStep) returns fmi2Error with the message
 * "the model called terminate() at t=..."; values stay readable, fmi2Terminate, fmi2Reset,
 * fmi2FreeInstance and the FMU state functions work (restoring an earlier FMU state clears it).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "lg_runtime.h"

#define S_(s) (1u << (s))
#define S_ANY (S_(ST_INSTANTIATED) | S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT) | S_(ST_STEP) | S_(ST_TERMINATED) | S_(ST_ERROR))
#define S_READ (S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT) | S_(ST_STEP) | S_(ST_TERMINATED) | S_(ST_ERROR))
#define IF_ME 1u
#define IF_CS 2u
#define IF_BOTH 3u

/* The message goes to the importer's logger as the format string with no arguments ('%'
 * doubled): importers that cannot read variadic arguments (Python ctypes loggers) get the text,
 * C importers that format it get the same text. */
static void emit2(inst_t *c, int st, const char *cat, const char *text)
{
    char esc[4096];
    size_t i, j = 0;
    fmi2CallbackLogger log = (fmi2CallbackLogger)c->logger;
    for (i = 0; text[i] && j + 2 < sizeof esc; i++) {
        if (text[i] == '%') esc[j++] = '%';
        esc[j++] = text[i];
    }
    esc[j] = 0;
    log((fmi2ComponentEnvironment)c->env, c->name, (fmi2Status)st, cat, esc);
}

/* the state machine: 1 when fn may be called now, else the reason logged and 0 */
static int allowed(inst_t *c, const char *fn, unsigned states, unsigned ifaces)
{
    if (!(ifaces & (c->type == LG_CS ? IF_CS : IF_ME))) {
        logmsg(c, LG_ERROR, "logStatusError", "%s: a %s function, this instance is %s", fn,
               ifaces == IF_ME ? "Model Exchange" : "Co-Simulation",
               c->type == LG_CS ? "Co-Simulation" : "Model Exchange");
        return 0;
    }
    if (!(states & S_(c->state))) {
        logmsg(c, LG_ERROR, "logStatusError", "%s: not allowed in %s (FMI 2.0 state machine)", fn,
               c->type == LG_CS && c->state == ST_STEP ? "stepComplete" : state_name(c->state));
        return 0;
    }
    return 1;
}

/* calls that advance the simulation after the model's terminate() */
static int not_terminated(inst_t *c, const char *fn)
{
    if (!c->terminate) return 1;
    logmsg(c, LG_ERROR, "logStatusError", "%s: the model called terminate() at t=%.17g (fmi2Terminated is true): "
           "the simulation has ended; call fmi2Terminate, fmi2Reset or fmi2FreeInstance", fn, c->t);
    return 0;
}

#define ENTER(fn, states, ifaces)                                                    \
    inst_t *c = (inst_t *)comp;                                                      \
    if (!c) return fmi2Error;                                                        \
    if (!allowed(c, fn, states, ifaces)) return fmi2Error

/* ---- FMI 2.0 common ------------------------------------------------------------------------ */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String cats[])
{
    ENTER("fmi2SetDebugLogging", S_ANY, IF_BOTH);
    (void)n; (void)cats;
    c->logging = on ? 1 : 0;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid,
                              fmi2String resourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)guid; (void)resourceLocation; (void)visible;
    if (!functions) return NULL;
    return (fmi2Component)lg_new_instance(instanceName, fmuType == fmi2CoSimulation ? LG_CS : LG_ME, loggingOn,
                                          functions->allocateMemory, functions->freeMemory, emit2,
                                          functions->componentEnvironment, (lg_any_fn)functions->logger);
}

void fmi2FreeInstance(fmi2Component comp)
{
    lg_free_instance((inst_t *)comp);
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    ENTER("fmi2SetupExperiment", S_(ST_INSTANTIATED), IF_BOTH);
    if (toleranceDefined && tolerance > 0) c->rtol = tolerance;
    c->t = startTime;
    c->stop_defined = stopTimeDefined;
    c->tstop = stopTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    ENTER("fmi2EnterInitializationMode", S_(ST_INSTANTIATED), IF_BOTH);
    c->state = ST_INIT;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    ENTER("fmi2ExitInitializationMode", S_(ST_INIT), IF_BOTH);
    return (fmi2Status)lg_exit_initialization(c);
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    ENTER("fmi2Terminate", S_(ST_EVENT) | S_(ST_CONT) | S_(ST_STEP), IF_BOTH);
    c->state = ST_TERMINATED;
    if (c->solver && c->logging) {
        lg_solver_stats st;
        lg_solver_get_stats(c->solver, &st);
        logmsg(c, LG_OK, "logEvents", "solver: %ld steps, %ld rejected, %ld rhs, %ld jacobians, %ld LU, %ld indicator evaluations, %ld roots, %ld resets",
               st.n_steps, st.n_rejected, st.n_rhs, st.n_jac, st.n_lu, st.n_ind, st.n_roots, st.n_resets);
    }
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    ENTER("fmi2Reset", S_ANY, IF_BOTH);
    if (c->solver) { lg_solver_free(c->solver); c->solver = NULL; }
    reset_values(c);
    c->rtol = 1e-6;
    return fmi2OK;
}

/* ---- values ------------------------------------------------------------------------------------ */

#define S_SET_ME (S_(ST_INSTANTIATED) | S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT))
#define S_SET_CS (S_(ST_INSTANTIATED) | S_(ST_INIT) | S_(ST_STEP))
#define S_SET (S_SET_ME | S_SET_CS)

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    size_t i;
    fmi2Status st;
    ENTER("fmi2GetReal", S_READ, IF_BOTH);
    if (nvr == 0) return fmi2OK;
    st = (fmi2Status)prepare_get(c);
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        value[i] = get_value(c, vr[i]);
    }
    return st;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    size_t i;
    fmi2Status st;
    ENTER("fmi2GetInteger", S_READ, IF_BOTH);
    if (nvr == 0) return fmi2OK;
    st = (fmi2Status)prepare_get(c);
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        value[i] = (fmi2Integer)floor(get_value(c, vr[i]) + 0.5);
    }
    return st;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    size_t i;
    fmi2Status st;
    ENTER("fmi2GetBoolean", S_READ, IF_BOTH);
    if (nvr == 0) return fmi2OK;
    st = (fmi2Status)prepare_get(c);
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        value[i] = get_value(c, vr[i]) != 0.0 ? fmi2True : fmi2False;
    }
    return st;
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    size_t i;
    ENTER("fmi2GetString", S_READ, IF_BOTH);
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, vr[i])) return fmi2Error;
        if (M->var_kind[vr[i]] != 3) {
            logmsg(c, LG_ERROR, "logStatusError", "value reference %u is not a String", (unsigned)vr[i]);
            return fmi2Error;
        }
        value[i] = c->S[M->var_index[vr[i]]];
    }
    return fmi2OK;
}

static unsigned set_states(inst_t *c) { return c->type == LG_CS ? S_SET_CS : S_SET_ME; }

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    size_t i;
    ENTER("fmi2SetReal", set_states(c), IF_BOTH);
    for (i = 0; i < nvr; i++) if (set_value(c, vr[i], value[i]) != LG_OK) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    size_t i;
    ENTER("fmi2SetInteger", set_states(c), IF_BOTH);
    for (i = 0; i < nvr; i++) if (set_value(c, vr[i], (double)value[i]) != LG_OK) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    size_t i;
    ENTER("fmi2SetBoolean", set_states(c), IF_BOTH);
    for (i = 0; i < nvr; i++) if (set_value(c, vr[i], value[i] ? 1.0 : 0.0) != LG_OK) return fmi2Error;
    return fmi2OK;
}

/* String parameters have variability "fixed": settable until initialization ends.  The
 * equations do not read them (rumoca folds String values into the code); an importer sees the
 * value it set. */
fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    size_t i;
    ENTER("fmi2SetString", set_states(c), IF_BOTH);
    for (i = 0; i < nvr; i++) if (set_string(c, vr[i], value[i]) != LG_OK) return fmi2Error;
    return fmi2OK;
}

/* ---- FMU state (lg_state.c) ------------------------------------------------------------------ */

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *FMUstate)
{
    ENTER("fmi2GetFMUstate", S_ANY, IF_BOTH);
    return (fmi2Status)lg_get_state(c, "fmi2GetFMUstate", FMUstate);
}

fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate FMUstate)
{
    ENTER("fmi2SetFMUstate", S_ANY, IF_BOTH);
    return (fmi2Status)lg_set_state(c, "fmi2SetFMUstate", FMUstate);
}

fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *FMUstate)
{
    ENTER("fmi2FreeFMUstate", S_ANY, IF_BOTH);
    return (fmi2Status)lg_free_state(c, "fmi2FreeFMUstate", FMUstate);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate FMUstate, size_t *size)
{
    ENTER("fmi2SerializedFMUstateSize", S_ANY, IF_BOTH);
    return (fmi2Status)lg_state_size(c, "fmi2SerializedFMUstateSize", FMUstate, size);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    ENTER("fmi2SerializeFMUstate", S_ANY, IF_BOTH);
    return (fmi2Status)lg_serialize_state(c, "fmi2SerializeFMUstate", FMUstate, (unsigned char *)serializedState, size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    ENTER("fmi2DeSerializeFMUstate", S_ANY, IF_BOTH);
    return (fmi2Status)lg_deserialize_state(c, "fmi2DeSerializeFMUstate", (const unsigned char *)serializedState,
                                            size, FMUstate);
}

/* ---- directional derivatives (lg_deriv.c) ------------------------------------------------------ */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    ENTER("fmi2GetDirectionalDerivative", S_READ, IF_BOTH);
    return (fmi2Status)lg_directional(c, "fmi2GetDirectionalDerivative", vUnknown_ref, nUnknown, vKnown_ref, nKnown,
                                      dvKnown, dvUnknown);
}

/* ---- Model Exchange -------------------------------------------------------------------------- */

fmi2Status fmi2EnterEventMode(fmi2Component comp)
{
    ENTER("fmi2EnterEventMode", S_(ST_EVENT) | S_(ST_CONT), IF_ME);
    if (!not_terminated(c, "fmi2EnterEventMode")) return fmi2Error;
    c->state = ST_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info)
{
    int xch = 0;
    ENTER("fmi2NewDiscreteStates", S_(ST_EVENT), IF_ME);
    if (!not_terminated(c, "fmi2NewDiscreteStates")) return fmi2Error;
    if (event_iteration(c, &xch)) return (fmi2Status)fail(c);
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = c->terminate ? fmi2True : fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    /* true also when only a relation or a discrete variable changed: the right-hand side may
     * then be discontinuous, and importers that restart their integrator only on this flag
     * (the literal FMI 2.0 reading) must restart it (tests/me_driver.py is such an importer) */
    info->valuesOfContinuousStatesChanged = (xch || c->modes_changed) ? fmi2True : fmi2False;
    info->nextEventTimeDefined = isfinite(c->next_time) ? fmi2True : fmi2False;
    info->nextEventTime = isfinite(c->next_time) ? c->next_time : 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component comp)
{
    ENTER("fmi2EnterContinuousTimeMode", S_(ST_EVENT), IF_ME);
    if (!not_terminated(c, "fmi2EnterContinuousTimeMode")) return fmi2Error;
    c->state = ST_CONT;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component comp, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    int ev = 0, st;
    ENTER("fmi2CompletedIntegratorStep", S_(ST_CONT), IF_ME);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!not_terminated(c, "fmi2CompletedIntegratorStep")) return fmi2Error;
    st = lg_completed_step(c, &ev);
    *enterEventMode = ev ? fmi2True : fmi2False;
    *terminateSimulation = fmi2False;
    return (fmi2Status)st;
}

fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real time)
{
    ENTER("fmi2SetTime", S_(ST_EVENT) | S_(ST_CONT), IF_ME);
    if (!not_terminated(c, "fmi2SetTime")) return fmi2Error;
    c->t = time;
    c->dirty = 1;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t nx)
{
    ENTER("fmi2SetContinuousStates", S_(ST_CONT), IF_ME);
    if (!not_terminated(c, "fmi2SetContinuousStates")) return fmi2Error;
    if ((int)nx != M->nx) return (fmi2Status)st_error(c, "fmi2SetContinuousStates", "nx = %lu, the model has %d states", (unsigned long)nx, M->nx);
    memcpy(c->Y, x, sizeof(double) * nx);
    c->dirty = 1;
    return fmi2OK;
}

#define S_MODEL (S_(ST_INIT) | S_(ST_EVENT) | S_(ST_CONT) | S_(ST_TERMINATED) | S_(ST_ERROR))

fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real dx[], size_t nx)
{
    ENTER("fmi2GetDerivatives", S_MODEL, IF_ME);
    if ((int)nx != M->nx) return (fmi2Status)st_error(c, "fmi2GetDerivatives", "nx = %lu, the model has %d states", (unsigned long)nx, M->nx);
    if (compute(c)) return (fmi2Status)fail(c);
    M->deriv(eval_time(c), c->Y, c->P, dx);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real z[], size_t nz)
{
    ENTER("fmi2GetEventIndicators", S_MODEL, IF_ME);
    if ((int)nz != M->nzx) return (fmi2Status)st_error(c, "fmi2GetEventIndicators", "nz = %lu, the model has %d event indicators", (unsigned long)nz, M->nzx);
    if (nz == 0) return fmi2OK;
    if (compute(c)) return (fmi2Status)fail(c);
    M->roots(c->t, c->Y, c->P, c->z);
    export_indicators(c, c->z, z);
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t nx)
{
    ENTER("fmi2GetContinuousStates", S_MODEL, IF_ME);
    if ((int)nx != M->nx) return (fmi2Status)st_error(c, "fmi2GetContinuousStates", "nx = %lu, the model has %d states", (unsigned long)nx, M->nx);
    memcpy(x, c->Y, sizeof(double) * nx);
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x_nominal[], size_t nx)
{
    ENTER("fmi2GetNominalsOfContinuousStates", S_ANY, IF_ME);
    if ((int)nx != M->nx) return (fmi2Status)st_error(c, "fmi2GetNominalsOfContinuousStates", "nx = %lu, the model has %d states", (unsigned long)nx, M->nx);
    memcpy(x_nominal, M->x_nominal, sizeof(double) * nx);
    return fmi2OK;
}

/* ---- Co-Simulation ---------------------------------------------------------------------------- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    ENTER("fmi2SetRealInputDerivatives", S_ANY, IF_CS);
    (void)vr; (void)nvr; (void)order; (void)value;
    logmsg(c, LG_ERROR, "logStatusError", "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs=\"false\")");
    return fmi2Error;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    ENTER("fmi2GetRealOutputDerivatives", S_ANY, IF_CS);
    (void)vr; (void)nvr; (void)order; (void)value;
    logmsg(c, LG_ERROR, "logStatusError", "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder=\"0\")");
    return fmi2Error;
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentCommunicationPoint)
{
    double t_reached;
    int ev;
    ENTER("fmi2DoStep", S_(ST_STEP), IF_CS);
    (void)noSetFMUStatePriorToCurrentCommunicationPoint;
    if (!not_terminated(c, "fmi2DoStep")) return fmi2Error;
    return (fmi2Status)lg_do_step(c, currentCommunicationPoint, communicationStepSize, &t_reached, &ev);
}

fmi2Status fmi2CancelStep(fmi2Component comp)
{
    ENTER("fmi2CancelStep", S_ANY, IF_CS);
    logmsg(c, LG_ERROR, "logStatusError", "fmi2CancelStep: fmi2DoStep never returns fmi2Pending");
    return fmi2Error;
}

#define S_STATUS (S_(ST_STEP) | S_(ST_TERMINATED) | S_(ST_ERROR))

fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value)
{
    ENTER("fmi2GetStatus", S_STATUS, IF_CS);
    (void)s;
    *value = fmi2OK;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value)
{
    ENTER("fmi2GetRealStatus", S_STATUS, IF_CS);
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = c->t;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value)
{
    ENTER("fmi2GetIntegerStatus", S_STATUS, IF_CS);
    (void)s; (void)value;
    return fmi2Discard;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value)
{
    ENTER("fmi2GetBooleanStatus", S_STATUS, IF_CS);
    if (s != fmi2Terminated) return fmi2Discard;
    *value = c->terminate ? fmi2True : fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value)
{
    ENTER("fmi2GetStringStatus", S_STATUS, IF_CS);
    (void)s; (void)value;
    return fmi2Discard;
}
