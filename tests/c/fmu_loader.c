/*
 * fmu_loader.c -- load an FMU's shared library with dlopen and run it through the FMI 2.0 C API,
 * without Python: proves the FMUs import into any FMI 2.0 tool.
 *
 * usage: fmu_loader BINARY.so MODEL_IDENTIFIER GUID RESOURCE_URI STOP_TIME NX NZ VR [VR ...]
 *   Runs Co-Simulation (fmi2DoStep, step 0.01 s) and then Model Exchange (explicit Euler with
 *   step 1e-4 s, event indicators checked each step, event iteration with fmi2NewDiscreteStates,
 *   time events), and prints "CS <vr> <value>" / "ME <vr> <value>" at the stop time (or at
 *   terminate()), and "CS-terminated <t>" / "ME-terminated <t>" when the model terminated.
 * Exit status: 0 ok, 2 usage, 3 dlopen/dlsym, 4 an FMI call failed.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "loader_common.h"

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    va_list ap;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", name ? name : "", (int)status, category ? category : "");
    va_start(ap, message);
    vfprintf(stderr, message, ap);
    va_end(ap);
    fputc('\n', stderr);
}

int main(int argc, char **argv)
{
    void *lib;
    const char *guid, *res;
    double tstop;
    int nx, nz, nvr;
    fmi2ValueReference vr[MAX_VRS];
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    if (argc < 9) {
        fprintf(stderr, "usage: %s BINARY.so MODEL_IDENTIFIER GUID RESOURCE_URI STOP_TIME NX NZ VR...\n", argv[0]);
        return 2;
    }
    lib = open_library(argv[1]);
    if (!lib) return 3;
    guid = argv[3];
    res = argv[4];
    tstop = atof(argv[5]);
    nx = atoi(argv[6]);
    nz = atoi(argv[7]);
    nvr = read_vrs(argc, argv, 8, vr);
    {
        LOAD(fmi2GetVersion)
        LOAD(fmi2GetTypesPlatform)
        LOAD(fmi2Instantiate)
        LOAD(fmi2FreeInstance)
        LOAD(fmi2SetupExperiment)
        LOAD(fmi2EnterInitializationMode)
        LOAD(fmi2ExitInitializationMode)
        LOAD(fmi2Terminate)
        LOAD(fmi2GetReal)
        LOAD(fmi2DoStep)
        LOAD(fmi2GetBooleanStatus)
        LOAD(fmi2GetRealStatus)
        LOAD(fmi2EnterEventMode)
        LOAD(fmi2NewDiscreteStates)
        LOAD(fmi2EnterContinuousTimeMode)
        LOAD(fmi2CompletedIntegratorStep)
        LOAD(fmi2SetTime)
        LOAD(fmi2SetContinuousStates)
        LOAD(fmi2GetContinuousStates)
        LOAD(fmi2GetDerivatives)
        LOAD(fmi2GetEventIndicators)
        fmi2Component c;
        double t, h, values[MAX_VRS];
        printf("version %s platform %s\n", fmi2GetVersion(), fmi2GetTypesPlatform());

        /* ---- Co-Simulation ---- */
        c = fmi2Instantiate("cs", fmi2CoSimulation, guid, res, &cb, fmi2False, fmi2False);
        if (!c) { fprintf(stderr, "fmi2Instantiate (CS) failed\n"); return 4; }
        CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, tstop));
        CHECK(fmi2EnterInitializationMode(c));
        CHECK(fmi2ExitInitializationMode(c));
        t = 0.0;
        h = 0.01;
        while (t < tstop - 1e-12) {
            double step = t + h > tstop ? tstop - t : h;
            fmi2Status st = fmi2DoStep(c, t, step, fmi2True);
            if (st == fmi2Discard) {
                fmi2Boolean term = fmi2False;
                fmi2GetBooleanStatus(c, fmi2Terminated, &term);
                fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &t);
                if (term) { printf("CS-terminated %.10g\n", t); break; }
                fprintf(stderr, "fmi2DoStep discarded\n");
                return 4;
            }
            if (st > fmi2Warning) { fprintf(stderr, "fmi2DoStep failed: %d\n", (int)st); return 4; }
            t += step;
        }
        CHECK(fmi2GetReal(c, vr, (size_t)nvr, values));
        print_values("CS", vr, nvr, values);
        fmi2Terminate(c);
        fmi2FreeInstance(c);

        /* ---- Model Exchange (explicit Euler, for the import check only) ---- */
        {
            double *x = calloc((size_t)nx + 1, sizeof(double)), *dx = calloc((size_t)nx + 1, sizeof(double));
            double *z = calloc((size_t)nz + 1, sizeof(double)), *zp = calloc((size_t)nz + 1, sizeof(double));
            fmi2EventInfo ev;
            int term = 0;
            c = fmi2Instantiate("me", fmi2ModelExchange, guid, res, &cb, fmi2False, fmi2False);
            if (!c) { fprintf(stderr, "fmi2Instantiate (ME) failed\n"); return 4; }
            CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, tstop));
            CHECK(fmi2EnterInitializationMode(c));
            CHECK(fmi2ExitInitializationMode(c));
            memset(&ev, 0, sizeof ev);
            ev.newDiscreteStatesNeeded = fmi2True;
            while (ev.newDiscreteStatesNeeded && !ev.terminateSimulation) CHECK(fmi2NewDiscreteStates(c, &ev));
            CHECK(fmi2EnterContinuousTimeMode(c));
            CHECK(fmi2GetContinuousStates(c, x, (size_t)nx));
            CHECK(fmi2GetEventIndicators(c, zp, (size_t)nz));
            t = 0.0;
            h = 1e-4;
            while (t < tstop - 1e-12 && !term) {
                int state_event, time_event;
                double tn = euler_step_end(t, h, ev.nextEventTimeDefined, ev.nextEventTime, tstop);
                fmi2Boolean enter = fmi2False, stop = fmi2False;
                CHECK(fmi2GetDerivatives(c, dx, (size_t)nx));
                euler_update(x, dx, (size_t)nx, tn - t);
                t = tn;
                CHECK(fmi2SetTime(c, t));
                CHECK(fmi2SetContinuousStates(c, x, (size_t)nx));
                CHECK(fmi2GetEventIndicators(c, z, (size_t)nz));
                state_event = sign_changed(zp, z, (size_t)nz);
                CHECK(fmi2CompletedIntegratorStep(c, fmi2True, &enter, &stop));
                if (stop) break;
                time_event = ev.nextEventTimeDefined && fabs(t - ev.nextEventTime) < 1e-12;
                if (state_event || time_event || enter) {
                    CHECK(fmi2EnterEventMode(c));
                    ev.newDiscreteStatesNeeded = fmi2True;
                    while (ev.newDiscreteStatesNeeded && !ev.terminateSimulation) CHECK(fmi2NewDiscreteStates(c, &ev));
                    if (ev.terminateSimulation) { term = 1; printf("ME-terminated %.10g\n", t); break; }
                    CHECK(fmi2EnterContinuousTimeMode(c));
                    CHECK(fmi2GetContinuousStates(c, x, (size_t)nx));
                    CHECK(fmi2GetEventIndicators(c, z, (size_t)nz));
                }
                memcpy(zp, z, sizeof(double) * (size_t)nz);
            }
            CHECK(fmi2GetReal(c, vr, (size_t)nvr, values));
            print_values("ME", vr, nvr, values);
            fmi2Terminate(c);
            fmi2FreeInstance(c);
            free(x); free(dx); free(z); free(zp);
        }
    }
    dlclose(lib);
    return 0;
}
