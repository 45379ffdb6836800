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

#define ENTER(fn, states, ifaces)                                                    \
    inst_t *c = (inst_t *)comp;                                                      \
    if (!c) return fmi2Error;                                                        \
    if (!lg_allowed(c, fn, states, ifaces)) return fmi2Error

/* ---- FMI 2.0 common ------------------------------------------------------------------------ */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String cats[])
{
    (void)n; (void)cats;
    return (fmi2Status)lg_set_debug_logging((inst_t *)comp, "fmi2SetDebugLogging", on);
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid,
                              fmi2String resourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)guid; (void)resourceLocation; (void)visible;
    if (!functions) return NULL;
    return (fmi2Component)lg_new_instance(2, instanceName, fmuType == fmi2CoSimulation ? LG_CS : LG_ME, loggingOn,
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
    return (fmi2Status)lg_setup_experiment((inst_t *)comp, "fmi2SetupExperiment", toleranceDefined, tolerance,
                                           startTime, stopTimeDefined, stopTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp)
{
    return (fmi2Status)lg_enter_initialization((inst_t *)comp, "fmi2EnterInitializationMode");
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp)
{
    ENTER("fmi2ExitInitializationMode", S_(ST_INIT), IF_BOTH);
    return (fmi2Status)lg_exit_initialization(c);
}

fmi2Status fmi2Terminate(fmi2Component comp)
{
    return (fmi2Status)lg_terminate((inst_t *)comp, "fmi2Terminate");
}

fmi2Status fmi2Reset(fmi2Component comp)
{
    return (fmi2Status)lg_reset((inst_t *)comp, "fmi2Reset");
}

/* ---- values ------------------------------------------------------------------------------------ */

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

LG_FMU_STATE_API(fmi2Status, fmi2Component, fmi2FMUstate, fmi2Byte, fmi2GetFMUstate, fmi2SetFMUstate,
                 fmi2FreeFMUstate, fmi2SerializedFMUstateSize, fmi2SerializeFMUstate, fmi2DeSerializeFMUstate)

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
    return (fmi2Status)lg_enter_event_mode((inst_t *)comp, "fmi2EnterEventMode", S_(ST_EVENT) | S_(ST_CONT), IF_ME);
}

fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info)
{
    lg_event_info e;
    int st = lg_update_discrete((inst_t *)comp, "fmi2NewDiscreteStates", IF_ME, &e);
    if (st != LG_OK) return (fmi2Status)st;
    /* fmi2EventInfo has lg_event_info's fields in its order; fmi2Boolean is 0/1 */
    *info = (fmi2EventInfo){e.need_update, e.terminate, e.nominals_changed, e.values_changed, e.next_defined,
                            e.next_time};
    return fmi2OK;
}

LG_ME_API(fmi2Status, fmi2Component, fmi2Real, fmi2Boolean, fmi2True, fmi2False, "nx", "nz",
          fmi2EnterContinuousTimeMode, fmi2CompletedIntegratorStep, fmi2SetTime, fmi2SetContinuousStates,
          fmi2GetDerivatives, fmi2GetEventIndicators, fmi2GetContinuousStates, fmi2GetNominalsOfContinuousStates)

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
    if (!lg_not_terminated(c, "fmi2DoStep")) return fmi2Error;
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
