/*
 * lg_fmi3.c -- the FMI 3.0 API (Model Exchange + Co-Simulation) of the LandingGear rumoca
 * target: a thin layer over the same version-independent runtime core as lg_fmi2.c
 * (lg_runtime.h), for the same generated model.c.
 *
 * Variables: the value references of the model's variables are those of the FMI 2.0 FMU (they
 * are unique across types); the FMI 3.0 FMU adds the independent variable time (value reference
 * LG_MODEL.nvars) and one Float64 variable per event indicator (LG_MODEL.nvars + 1 + k), which
 * <EventIndicator> in modelDescription.xml refers to.  An array of the model is one FMI 3.0
 * variable (<Dimension>) with the value reference vr of its first element; its elements are the
 * runtime's value references vr .. vr + n - 1 (LG_MODEL.var_elements[vr] = n), in row-major
 * order, and nValues counts them.  Real -> Float64, Integer -> Int32,
 * Enumeration -> Int64 (Int32 is accepted too: the runtime stores both as one integer kind),
 * Boolean, String.  Other types (Float32, Int8 ... UInt64, Binary, Clock) have no variables: a
 * call with a value reference returns fmi3Error.
 *
 * State machine (FMI 3.0 sections 3.2, 4.2): every function checks the instance's state and
 * interface; a call that is not allowed returns fmi3Error with a message and leaves the instance
 * as it was.  Co-Simulation: eventModeUsed and earlyReturnAllowed as given to
 * fmi3InstantiateCoSimulation:
 *   earlyReturnAllowed, not eventModeUsed: fmi3DoStep handles a state or time event inside the
 *       step and returns early at the event time (earlyReturn, lastSuccessfulTime = event time);
 *   earlyReturnAllowed and eventModeUsed: fmi3DoStep stops at the event before handling it
 *       (eventHandlingNeeded); the importer enters Event Mode, calls fmi3UpdateDiscreteStates and
 *       fmi3EnterStepMode;
 *   neither: as FMI 2.0 (events are handled inside the step, the step completes).
 * Termination: when the model calls terminate(), fmi3DoStep returns fmi3OK with
 * terminateSimulation true and lastSuccessfulTime the time reached (earlyReturn true when early
 * return is allowed), fmi3UpdateDiscreteStates returns terminateSimulation true.  From then on the
 * instance keeps that state: calls that would advance the simulation return fmi3Error with the
 * message "the model called terminate() at t=..."; getters, fmi3Terminate, fmi3Reset,
 * fmi3FreeInstance and the FMU state functions work.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "lg_runtime.h"

#define VR_TIME ((fmi3ValueReference)M->nvars)
#define VR_IND0 ((fmi3ValueReference)M->nvars + 1u)

static void emit3(inst_t *c, int st, const char *cat, const char *text)
{
    fmi3LogMessageCallback log = (fmi3LogMessageCallback)c->logger;
    log((fmi3InstanceEnvironment)c->env, (fmi3Status)st, cat, text);
}

#define ENTER(fn, states, ifaces)                                                    \
    inst_t *c = (inst_t *)instance;                                                  \
    if (!c) return fmi3Error;                                                        \
    if (!lg_allowed(c, fn, states, ifaces)) return fmi3Error

/* ---- common ----------------------------------------------------------------------------------- */

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[])
{
    (void)nCategories; (void)categories;
    return (fmi3Status)lg_set_debug_logging((inst_t *)instance, "fmi3SetDebugLogging", loggingOn);
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage)
{
    (void)instantiationToken; (void)resourcePath; (void)visible;
    return (fmi3Instance)lg_new_instance(3, instanceName, LG_ME, loggingOn, NULL, NULL, emit3, instanceEnvironment,
                                         (lg_any_fn)logMessage);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate)
{
    inst_t *c;
    (void)instantiationToken; (void)resourcePath; (void)visible;
    (void)requiredIntermediateVariables; (void)nRequiredIntermediateVariables; (void)intermediateUpdate;
    c = lg_new_instance(3, instanceName, LG_CS, loggingOn, NULL, NULL, emit3, instanceEnvironment, (lg_any_fn)logMessage);
    if (!c) return NULL;
    c->event_mode_used = eventModeUsed ? 1 : 0;
    c->early_return = earlyReturnAllowed ? 1 : 0;
    return (fmi3Instance)c;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption)
{
    (void)instantiationToken; (void)resourcePath; (void)visible; (void)loggingOn; (void)clockUpdate;
    (void)lockPreemption; (void)unlockPreemption;
    if (logMessage)
        logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                   "fmi3InstantiateScheduledExecution: this FMU has no Scheduled Execution interface");
    (void)instanceName;
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) { lg_free_instance((inst_t *)instance); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime)
{
    static const char *fn = "fmi3EnterInitializationMode";
    inst_t *c = (inst_t *)instance;
    int st = lg_setup_experiment(c, fn, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
    return (fmi3Status)(st == LG_OK ? lg_enter_initialization(c, fn) : st);
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance)
{
    int st;
    ENTER("fmi3ExitInitializationMode", S_(ST_INIT), IF_BOTH);
    st = lg_exit_initialization(c);
    if (st == LG_OK && c->type == LG_CS && c->event_mode_used) c->state = ST_EVENT;
    return (fmi3Status)st;
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance)
{
    return (fmi3Status)lg_enter_event_mode((inst_t *)instance, "fmi3EnterEventMode",
                                           S_(ST_EVENT) | S_(ST_CONT) | S_(ST_STEP), IF_BOTH);
}

fmi3Status fmi3Terminate(fmi3Instance instance)
{
    return (fmi3Status)lg_terminate((inst_t *)instance, "fmi3Terminate");
}

fmi3Status fmi3Reset(fmi3Instance instance)
{
    return (fmi3Status)lg_reset((inst_t *)instance, "fmi3Reset");
}

/* ---- values ------------------------------------------------------------------------------------ */

enum { T_REAL = 0, T_INT = 1, T_BOOL = 2, T_STRING = 3 };

static const char *type_name(int t)
{
    return t == T_REAL ? "Float64" : t == T_INT ? "Int32 / Int64 (Integer, Enumeration)" : t == T_BOOL ? "Boolean" : "String";
}

/* the number of values of the FMI 3.0 variable vr: 1 for a scalar, time and an indicator, the
 * element count of an array (LG_MODEL.var_elements), 0 when vr is an array's further element */
static size_t n_elements(fmi3ValueReference vr)
{
    if (vr >= VR_TIME || !M->var_elements) return 1;
    return (size_t)M->var_elements[vr];
}

/* 0 when vr is a variable of type `want` (time and the indicators are Float64) */
static int check_type(inst_t *c, const char *fn, fmi3ValueReference vr, int want)
{
    int t;
    if (vr == VR_TIME || (vr >= VR_IND0 && vr < VR_IND0 + (fmi3ValueReference)M->nzx)) t = T_REAL;
    else if (check_vr(c, vr)) return -1;
    else if (n_elements(vr) == 0) {
        logmsg(c, LG_ERROR, "logStatusError", "%s: value reference %u is not a variable of this FMU (an element "
               "inside the array %s)", fn, (unsigned)vr, lg_var_name(vr));
        return -1;
    }
    else t = M->var_type[vr];
    if (t != want) {
        logmsg(c, LG_ERROR, "logStatusError", "%s: value reference %u is a %s variable", fn, (unsigned)vr, type_name(t));
        return -1;
    }
    return 0;
}

/* 0 when the value references (their types checked) have nValues values in all */
static int check_vrs(inst_t *c, const char *fn, const fmi3ValueReference vr[], size_t nvr, size_t nValues, int type)
{
    size_t i, n = 0;
    for (i = 0; i < nvr; i++) {
        if (check_type(c, fn, vr[i], type)) return -1;
        n += n_elements(vr[i]);
    }
    if (n == nValues) return 0;
    logmsg(c, LG_ERROR, "logStatusError", "%s: %lu value references with %lu values (arrays count their elements) "
           "but nValues = %lu", fn, (unsigned long)nvr, (unsigned long)n, (unsigned long)nValues);
    return -1;
}

static double get3(inst_t *c, fmi3ValueReference vr)
{
    if (vr == VR_TIME) return c->t;
    if (vr >= VR_IND0) {
        /* the exported (hysteresis) indicator, as fmi3GetEventIndicators */
        int k = (int)(vr - VR_IND0);
        double v, *h = (double *)xcalloc(c, (size_t)M->nzx + 1, sizeof(double));
        if (!h) return NAN;
        M->roots(c->t, c->Y, c->P, c->z);
        export_indicators(c, c->z, h);
        v = h[k];
        xfree(c, h);
        return v;
    }
    return get_value(c, vr);
}

/* the numeric getters: checks, then the values (compute once); an array gives its elements,
 * which are the value references vr .. vr + n - 1 of the runtime */
static fmi3Status get_numbers(inst_t *c, const char *fn, const fmi3ValueReference vr[], size_t nvr, size_t nValues,
                              int type, double *out)
{
    size_t i, k, j = 0;
    int st;
    if (check_vrs(c, fn, vr, nvr, nValues, type)) return fmi3Error;
    if (nvr == 0) return fmi3OK;
    st = prepare_get(c);
    for (i = 0; i < nvr; i++)
        for (k = 0; k < n_elements(vr[i]); k++) out[j++] = get3(c, vr[i] + (fmi3ValueReference)k);
    return (fmi3Status)st;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                          fmi3Float64 values[], size_t nValues)
{
    ENTER("fmi3GetFloat64", S_READ, IF_BOTH);
    return get_numbers(c, "fmi3GetFloat64", valueReferences, nValueReferences, nValues, T_REAL, values);
}

fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                         fmi3String values[], size_t nValues)
{
    size_t i;
    ENTER("fmi3GetString", S_READ, IF_BOTH);
    if (check_vrs(c, "fmi3GetString", valueReferences, nValueReferences, nValues, T_STRING)) return fmi3Error;
    for (i = 0; i < nValueReferences; i++) values[i] = c->S[M->var_index[valueReferences[i]]];
    return fmi3OK;
}

/* a setter may only set the model's variables (not time or an indicator) */
static fmi3Status set_numbers(inst_t *c, const char *fn, const fmi3ValueReference vr[], size_t nvr, size_t nValues,
                              int type, const double *v)
{
    size_t i, k, j = 0;
    for (i = 0; i < nvr; i++)
        if (vr[i] >= VR_TIME) {
            logmsg(c, LG_ERROR, "logStatusError", "%s: value reference %u (%s) cannot be set", fn, (unsigned)vr[i],
                   vr[i] == VR_TIME ? "time" : "an event indicator");
            return fmi3Error;
        }
    if (check_vrs(c, fn, vr, nvr, nValues, type)) return fmi3Error;
    for (i = 0; i < nvr; i++)
        for (k = 0; k < n_elements(vr[i]); k++)
            if (set_value(c, vr[i] + (fmi3ValueReference)k, v[j++]) != LG_OK) return fmi3Error;
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                          const fmi3Float64 values[], size_t nValues)
{
    ENTER("fmi3SetFloat64", S_SET, IF_BOTH);
    return set_numbers(c, "fmi3SetFloat64", valueReferences, nValueReferences, nValues, T_REAL, values);
}

/* The Int32, Int64 and Boolean accessors: their values pass through a buffer of doubles, the
 * runtime's values, converted element by element (load: values[i] as a double, for a setter;
 * store: a double into values[i], for a getter) */
typedef struct {
    int type; /* T_INT or T_BOOL */
    double (*load)(const void *values, size_t i);
    void (*store)(void *values, size_t i, double v);
} conv_t;

static double load_i32(const void *v, size_t i) { return (double)((const fmi3Int32 *)v)[i]; }
static void store_i32(void *v, size_t i, double x) { ((fmi3Int32 *)v)[i] = (fmi3Int32)floor(x + 0.5); }
static double load_i64(const void *v, size_t i) { return (double)((const fmi3Int64 *)v)[i]; }
static void store_i64(void *v, size_t i, double x) { ((fmi3Int64 *)v)[i] = (fmi3Int64)floor(x + 0.5); }
static double load_bool(const void *v, size_t i) { return ((const fmi3Boolean *)v)[i] ? 1.0 : 0.0; }
static void store_bool(void *v, size_t i, double x) { ((fmi3Boolean *)v)[i] = x != 0.0 ? fmi3True : fmi3False; }

static const conv_t CONV_INT32 = {T_INT, load_i32, store_i32};
static const conv_t CONV_INT64 = {T_INT, load_i64, store_i64};
static const conv_t CONV_BOOL = {T_BOOL, load_bool, store_bool};

/* a setter (set: in -> doubles -> set_numbers) or a getter (get_numbers -> doubles -> out; nothing
 * is written when the values could not be computed) */
static fmi3Status convert_numbers(inst_t *c, const char *fn, const fmi3ValueReference vr[], size_t nvr,
                                  size_t nValues, const conv_t *conv, int set, void *out, const void *in)
{
    size_t i;
    fmi3Status st;
    double *tmp = (double *)xcalloc(c, nValues + 1, sizeof(double));
    if (!tmp) return fmi3Error;
    if (set) {
        for (i = 0; i < nValues; i++) tmp[i] = conv->load(in, i);
        st = set_numbers(c, fn, vr, nvr, nValues, conv->type, tmp);
    } else {
        st = get_numbers(c, fn, vr, nvr, nValues, conv->type, tmp);
        if (st <= fmi3Warning)
            for (i = 0; i < nValues; i++) conv->store(out, i, tmp[i]);
    }
    xfree(c, tmp);
    return st;
}

/* fmi3Get<T> and fmi3Set<T> of a type converted through doubles */
#define CONV_ACCESSORS(T, CTYPE, CONV)                                                               \
    fmi3Status fmi3Get##T(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, \
                          CTYPE values[], size_t nValues)                                            \
    {                                                                                                \
        ENTER("fmi3Get" #T, S_READ, IF_BOTH);                                                        \
        return convert_numbers(c, "fmi3Get" #T, valueReferences, nValueReferences, nValues, &CONV, 0, values, NULL); \
    }                                                                                                \
    fmi3Status fmi3Set##T(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, \
                          const CTYPE values[], size_t nValues)                                      \
    {                                                                                                \
        ENTER("fmi3Set" #T, S_SET, IF_BOTH);                                                         \
        return convert_numbers(c, "fmi3Set" #T, valueReferences, nValueReferences, nValues, &CONV, 1, NULL, values); \
    }

CONV_ACCESSORS(Int32, fmi3Int32, CONV_INT32)
CONV_ACCESSORS(Int64, fmi3Int64, CONV_INT64)
CONV_ACCESSORS(Boolean, fmi3Boolean, CONV_BOOL)

fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                         const fmi3String values[], size_t nValues)
{
    size_t i;
    ENTER("fmi3SetString", S_SET, IF_BOTH);
    for (i = 0; i < nValueReferences; i++)
        if (valueReferences[i] >= VR_TIME) return (fmi3Status)st_error(c, "fmi3SetString", "value reference %u is not a String", (unsigned)valueReferences[i]);
    if (check_vrs(c, "fmi3SetString", valueReferences, nValueReferences, nValues, T_STRING)) return fmi3Error;
    for (i = 0; i < nValueReferences; i++)
        if (set_string(c, valueReferences[i], values[i]) != LG_OK) return fmi3Error;
    return fmi3OK;
}

/* types without variables in this FMU: a call with value references is an error */
static fmi3Status no_such_type(inst_t *c, const char *fn, size_t nvr)
{
    if (nvr == 0) return fmi3OK;
    logmsg(c, LG_ERROR, "logStatusError", "%s: this FMU has no variables of that type", fn);
    return fmi3Error;
}

#define NO_TYPE_GET(NAME, CTYPE)                                                                     \
    fmi3Status NAME(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, \
                    CTYPE values[], size_t nValues)                                                  \
    {                                                                                                \
        ENTER(#NAME, S_READ, IF_BOTH);                                                               \
        (void)valueReferences; (void)values; (void)nValues;                                          \
        return no_such_type(c, #NAME, nValueReferences);                                             \
    }
#define NO_TYPE_SET(NAME, CTYPE)                                                                     \
    fmi3Status NAME(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, \
                    const CTYPE values[], size_t nValues)                                            \
    {                                                                                                \
        ENTER(#NAME, S_SET, IF_BOTH);                                                                \
        (void)valueReferences; (void)values; (void)nValues;                                          \
        return no_such_type(c, #NAME, nValueReferences);                                             \
    }

NO_TYPE_GET(fmi3GetFloat32, fmi3Float32)
NO_TYPE_GET(fmi3GetInt8, fmi3Int8)
NO_TYPE_GET(fmi3GetUInt8, fmi3UInt8)
NO_TYPE_GET(fmi3GetInt16, fmi3Int16)
NO_TYPE_GET(fmi3GetUInt16, fmi3UInt16)
NO_TYPE_GET(fmi3GetUInt32, fmi3UInt32)
NO_TYPE_GET(fmi3GetUInt64, fmi3UInt64)
NO_TYPE_SET(fmi3SetFloat32, fmi3Float32)
NO_TYPE_SET(fmi3SetInt8, fmi3Int8)
NO_TYPE_SET(fmi3SetUInt8, fmi3UInt8)
NO_TYPE_SET(fmi3SetInt16, fmi3Int16)
NO_TYPE_SET(fmi3SetUInt16, fmi3UInt16)
NO_TYPE_SET(fmi3SetUInt32, fmi3UInt32)
NO_TYPE_SET(fmi3SetUInt64, fmi3UInt64)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                         size_t valueSizes[], fmi3Binary values[], size_t nValues)
{
    ENTER("fmi3GetBinary", S_READ, IF_BOTH);
    (void)valueReferences; (void)valueSizes; (void)values; (void)nValues;
    return no_such_type(c, "fmi3GetBinary", nValueReferences);
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                         const size_t valueSizes[], const fmi3Binary values[], size_t nValues)
{
    ENTER("fmi3SetBinary", S_SET, IF_BOTH);
    (void)valueReferences; (void)valueSizes; (void)values; (void)nValues;
    return no_such_type(c, "fmi3SetBinary", nValueReferences);
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                        fmi3Clock values[])
{
    ENTER("fmi3GetClock", S_ANY, IF_BOTH);
    (void)valueReferences; (void)values;
    return no_such_type(c, "fmi3GetClock", nValueReferences);
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                        const fmi3Clock values[])
{
    ENTER("fmi3SetClock", S_ANY, IF_BOTH);
    (void)valueReferences; (void)values;
    return no_such_type(c, "fmi3SetClock", nValueReferences);
}

/* ---- variable dependencies (not provided: the <ModelStructure> lists them) ---------------------- */

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies)
{
    ENTER("fmi3GetNumberOfVariableDependencies", S_ANY, IF_BOTH);
    (void)valueReference; (void)nDependencies;
    logmsg(c, LG_ERROR, "logStatusError", "fmi3GetNumberOfVariableDependencies: not provided (providesPerElementDependencies=\"false\")");
    return fmi3Error;
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies)
{
    ENTER("fmi3GetVariableDependencies", S_ANY, IF_BOTH);
    (void)dependent; (void)elementIndicesOfDependent; (void)independents; (void)elementIndicesOfIndependents;
    (void)dependencyKinds; (void)nDependencies;
    logmsg(c, LG_ERROR, "logStatusError", "fmi3GetVariableDependencies: not provided (providesPerElementDependencies=\"false\")");
    return fmi3Error;
}

/* ---- FMU state (lg_state.c) ------------------------------------------------------------------ */

LG_FMU_STATE_API(fmi3Status, fmi3Instance, fmi3FMUState, fmi3Byte, fmi3GetFMUState, fmi3SetFMUState,
                 fmi3FreeFMUState, fmi3SerializedFMUStateSize, fmi3SerializeFMUState, fmi3DeserializeFMUState)

/* ---- directional and adjoint derivatives (lg_deriv.c) ----------------------------------------- */

/* the runtime's (scalar) value references of the FMI 3.0 variables vr[0..n-1], arrays element
 * by element, in *out (xcalloc'ed; the caller frees it) and their number in *nout */
static int expand_vrs(inst_t *c, const char *fn, const fmi3ValueReference vr[], size_t n, unsigned **out, size_t *nout)
{
    size_t i, k, m = 0;
    for (i = 0; i < n; i++) {
        if (vr[i] < VR_TIME && check_type(c, fn, vr[i], T_REAL)) return LG_ERROR;
        m += n_elements(vr[i]);
    }
    *out = (unsigned *)xcalloc(c, m + 1, sizeof(unsigned));
    if (!*out) return st_error(c, fn, "out of memory");
    for (i = 0, m = 0; i < n; i++)
        for (k = 0; k < n_elements(vr[i]); k++) (*out)[m++] = vr[i] + (unsigned)k;
    *nout = m;
    return LG_OK;
}

typedef int (*lg_derivative_fn)(inst_t *, const char *, const unsigned *, size_t, const unsigned *, size_t,
                                const double *, double *);

/* directional (adjoint = 0) or adjoint derivative of FMI 3.0 variables: arrays count their
 * elements in nSeed and nSensitivity (seed over the knowns, or the unknowns for the adjoint) */
static fmi3Status derivative3(fmi3Instance instance, const char *fn, int adjoint, const fmi3ValueReference unknowns[],
                              size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                              const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    unsigned *u = NULL, *k = NULL;
    size_t nu = 0, nk = 0;
    int st;
    lg_derivative_fn f = adjoint ? lg_adjoint : lg_directional;
    ENTER(fn, S_READ, IF_BOTH);
    st = expand_vrs(c, fn, unknowns, nUnknowns, &u, &nu);
    if (st == LG_OK) st = expand_vrs(c, fn, knowns, nKnowns, &k, &nk);
    if (st == LG_OK && (nSeed != (adjoint ? nu : nk) || nSensitivity != (adjoint ? nk : nu)))
        st = st_error(c, fn, "nSeed = %lu (must be the number of values of the %s, %lu), nSensitivity = %lu (must be "
                      "that of the %s, %lu)", (unsigned long)nSeed, adjoint ? "unknowns" : "knowns",
                      (unsigned long)(adjoint ? nu : nk), (unsigned long)nSensitivity,
                      adjoint ? "knowns" : "unknowns", (unsigned long)(adjoint ? nk : nu));
    if (st == LG_OK) st = f(c, fn, u, nu, k, nk, seed, sensitivity);
    xfree(c, u);
    xfree(c, k);
    return (fmi3Status)st;
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                        size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    return derivative3(instance, "fmi3GetDirectionalDerivative", 0, unknowns, nUnknowns, knowns, nKnowns, seed,
                       nSeed, sensitivity, nSensitivity);
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
{
    return derivative3(instance, "fmi3GetAdjointDerivative", 1, unknowns, nUnknowns, knowns, nKnowns, seed, nSeed,
                       sensitivity, nSensitivity);
}

/* ---- configuration mode and clocks (none in this FMU) ---------------------------------------- */

static fmi3Status unsupported(inst_t *c, const char *fn, const char *why)
{
    logmsg(c, LG_ERROR, "logStatusError", "%s: %s", fn, why);
    return fmi3Error;
}

#define NO_STRUCT "the FMU has no structural parameters (no Configuration Mode)"
#define NO_CLOCKS "the FMU exports no clocks"

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance)
{
    ENTER("fmi3EnterConfigurationMode", S_ANY, IF_BOTH);
    return unsupported(c, "fmi3EnterConfigurationMode", NO_STRUCT);
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance)
{
    ENTER("fmi3ExitConfigurationMode", S_ANY, IF_BOTH);
    return unsupported(c, "fmi3ExitConfigurationMode", NO_STRUCT);
}

/* the interval and shift functions of clocks: USE marks the further parameters (__VA_ARGS__) used */
#define NO_CLOCK_FN(NAME, USE, ...)                                                                  \
    fmi3Status NAME(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, \
                    __VA_ARGS__)                                                                     \
    {                                                                                                \
        ENTER(#NAME, S_ANY, IF_BOTH);                                                                \
        (void)valueReferences; (void)nValueReferences; USE;                                          \
        return unsupported(c, #NAME, NO_CLOCKS);                                                     \
    }

NO_CLOCK_FN(fmi3GetIntervalDecimal, (void)intervals; (void)qualifiers, fmi3Float64 intervals[],
            fmi3IntervalQualifier qualifiers[])
NO_CLOCK_FN(fmi3GetIntervalFraction, (void)counters; (void)resolutions; (void)qualifiers, fmi3UInt64 counters[],
            fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
NO_CLOCK_FN(fmi3GetShiftDecimal, (void)shifts, fmi3Float64 shifts[])
NO_CLOCK_FN(fmi3GetShiftFraction, (void)counters; (void)resolutions, fmi3UInt64 counters[], fmi3UInt64 resolutions[])
NO_CLOCK_FN(fmi3SetIntervalDecimal, (void)intervals, const fmi3Float64 intervals[])
NO_CLOCK_FN(fmi3SetIntervalFraction, (void)counters; (void)resolutions, const fmi3UInt64 counters[],
            const fmi3UInt64 resolutions[])
NO_CLOCK_FN(fmi3SetShiftDecimal, (void)shifts, const fmi3Float64 shifts[])
NO_CLOCK_FN(fmi3SetShiftFraction, (void)counters; (void)resolutions, const fmi3UInt64 counters[],
            const fmi3UInt64 resolutions[])

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance)
{
    ENTER("fmi3EvaluateDiscreteStates", S_ANY, IF_BOTH);
    return unsupported(c, "fmi3EvaluateDiscreteStates", NO_CLOCKS);
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime)
{
    ENTER("fmi3ActivateModelPartition", S_ANY, IF_BOTH);
    (void)clockReference; (void)activationTime;
    return unsupported(c, "fmi3ActivateModelPartition", "the FMU has no Scheduled Execution interface");
}

/* ---- Event Mode (ME, and CS with eventModeUsed) ---------------------------------------------- */

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime)
{
    lg_event_info e;
    int st = lg_update_discrete((inst_t *)instance, "fmi3UpdateDiscreteStates", IF_BOTH, &e);
    if (st != LG_OK) return (fmi3Status)st;
    *discreteStatesNeedUpdate = e.need_update ? fmi3True : fmi3False;
    *terminateSimulation = e.terminate ? fmi3True : fmi3False;
    *nominalsOfContinuousStatesChanged = e.nominals_changed ? fmi3True : fmi3False;
    *valuesOfContinuousStatesChanged = e.values_changed ? fmi3True : fmi3False;
    *nextEventTimeDefined = e.next_defined ? fmi3True : fmi3False;
    *nextEventTime = e.next_time;
    return fmi3OK;
}

/* ---- Model Exchange -------------------------------------------------------------------------- */

LG_ME_API(fmi3Status, fmi3Instance, fmi3Float64, fmi3Boolean, fmi3True, fmi3False, "nContinuousStates",
          "nEventIndicators", fmi3EnterContinuousTimeMode, fmi3CompletedIntegratorStep, fmi3SetTime,
          fmi3SetContinuousStates, fmi3GetContinuousStateDerivatives, fmi3GetEventIndicators, fmi3GetContinuousStates,
          fmi3GetNominalsOfContinuousStates)

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators)
{
    ENTER("fmi3GetNumberOfEventIndicators", S_ANY, IF_BOTH);
    *nEventIndicators = (size_t)M->nzx;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates)
{
    ENTER("fmi3GetNumberOfContinuousStates", S_ANY, IF_BOTH);
    *nContinuousStates = (size_t)M->nx;
    return fmi3OK;
}

/* ---- Co-Simulation ---------------------------------------------------------------------------- */

fmi3Status fmi3EnterStepMode(fmi3Instance instance)
{
    ENTER("fmi3EnterStepMode", S_(ST_EVENT), IF_CS);
    if (!lg_not_terminated(c, "fmi3EnterStepMode")) return fmi3Error;
    lg_cs_after_event(c);
    c->state = ST_STEP;
    return fmi3OK;
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Int32 orders[], fmi3Float64 values[],
                                    size_t nValues)
{
    ENTER("fmi3GetOutputDerivatives", S_ANY, IF_CS);
    (void)valueReferences; (void)nValueReferences; (void)orders; (void)values; (void)nValues;
    return unsupported(c, "fmi3GetOutputDerivatives", "not provided (maxOutputDerivativeOrder=\"0\")");
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean *eventHandlingNeeded,
                      fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    double t_reached, tend = currentCommunicationPoint + communicationStepSize;
    double tol = 1e-12 * (fabs(tend) > 1 ? fabs(tend) : 1);
    int ev = 0, st;
    ENTER("fmi3DoStep", S_(ST_STEP), IF_CS);
    (void)noSetFMUStatePriorToCurrentPoint;
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = c->t;
    if (!lg_not_terminated(c, "fmi3DoStep")) return fmi3Error;
    if (c->event_pending) {
        logmsg(c, LG_ERROR, "logStatusError", "fmi3DoStep: an event at t=%.17g waits for Event Mode (fmi3EnterEventMode)", c->t);
        return fmi3Error;
    }
    st = lg_do_step(c, currentCommunicationPoint, communicationStepSize, &t_reached, &ev);
    *lastSuccessfulTime = t_reached;
    if (st == LG_DISCARD) {
        /* the model called terminate(): FMI 3.0 signals it by terminateSimulation */
        *terminateSimulation = fmi3True;
        *earlyReturn = c->early_return && t_reached < tend - tol ? fmi3True : fmi3False;
        return fmi3OK;
    }
    if (st != LG_OK) return (fmi3Status)st;
    *eventHandlingNeeded = ev ? fmi3True : fmi3False;
    *earlyReturn = c->early_return && t_reached < tend - tol ? fmi3True : fmi3False;
    return fmi3OK;
}
