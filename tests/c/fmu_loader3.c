/*
 * fmu_loader3.c -- load an FMI 3.0 FMU's shared library with dlopen and run it through the FMI 3.0
 * C API, without Python (the FMI 3.0 counterpart of fmu_loader.c).
 *
 * usage: fmu_loader3 BINARY.so INSTANTIATION_TOKEN STOP_TIME VR [VR ...]
 *   Prints "version <v>", runs Co-Simulation (fmi3DoStep, step 0.01 s, no event mode, no early
 *   return) and then Model Exchange (explicit Euler with step 1e-4 s, event indicators checked each
 *   step, fmi3UpdateDiscreteStates, time events), and prints "CS <vr> <value>" / "ME <vr> <value>"
 *   at the stop time (or at terminate()), and "CS-terminated <t>" / "ME-terminated <t>" when the
 *   model asked to terminate (terminateSimulation; <t> is lastSuccessfulTime in CS).
 * Exit status: 0 ok, 2 usage, 3 dlopen/dlsym, 4 an FMI call failed.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "loader_common.h"

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message)
{
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category ? category : "", message ? message : "");
}

int main(int argc, char **argv)
{
    void *lib;
    const char *token;
    double tstop;
    int nvr;
    fmi3ValueReference vr[MAX_VRS];
    if (argc < 5) {
        fprintf(stderr, "usage: %s BINARY.so INSTANTIATION_TOKEN STOP_TIME VR...\n", argv[0]);
        return 2;
    }
    lib = open_library(argv[1]);
    if (!lib) return 3;
    token = argv[2];
    tstop = atof(argv[3]);
    nvr = read_vrs(argc, argv, 4, vr);
    {
        LOAD(fmi3GetVersion)
        LOAD(fmi3InstantiateCoSimulation)
        LOAD(fmi3InstantiateModelExchange)
        LOAD(fmi3FreeInstance)
        LOAD(fmi3EnterInitializationMode)
        LOAD(fmi3ExitInitializationMode)
        LOAD(fmi3Terminate)
        LOAD(fmi3GetFloat64)
        LOAD(fmi3DoStep)
        LOAD(fmi3EnterEventMode)
        LOAD(fmi3UpdateDiscreteStates)
        LOAD(fmi3EnterContinuousTimeMode)
        LOAD(fmi3CompletedIntegratorStep)
        LOAD(fmi3SetTime)
        LOAD(fmi3SetContinuousStates)
        LOAD(fmi3GetContinuousStates)
        LOAD(fmi3GetContinuousStateDerivatives)
        LOAD(fmi3GetEventIndicators)
        LOAD(fmi3GetNumberOfContinuousStates)
        LOAD(fmi3GetNumberOfEventIndicators)
        fmi3Instance c;
        double t, h, values[MAX_VRS];
        printf("version %s\n", fmi3GetVersion());

        /* ---- Co-Simulation ---- */
        c = fmi3InstantiateCoSimulation("cs", token, NULL, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                        NULL, logger, NULL);
        if (!c) { fprintf(stderr, "fmi3InstantiateCoSimulation failed\n"); return 4; }
        CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, tstop));
        CHECK(fmi3ExitInitializationMode(c));
        t = 0.0;
        h = 0.01;
        while (t < tstop - 1e-12) {
            double step = t + h > tstop ? tstop - t : h, last = t;
            fmi3Boolean event = fmi3False, term = fmi3False, early = fmi3False;
            CHECK(fmi3DoStep(c, t, step, fmi3True, &event, &term, &early, &last));
            if (term) { printf("CS-terminated %.10g\n", last); break; }
            t += step;
        }
        CHECK(fmi3GetFloat64(c, vr, (size_t)nvr, values, (size_t)nvr));
        print_values("CS", vr, nvr, values);
        fmi3Terminate(c);
        fmi3FreeInstance(c);

        /* ---- Model Exchange (explicit Euler, for the import check only) ---- */
        {
            size_t nx = 0, nz = 0;
            double *x, *dx, *z, *zp, tnext = 0.0;
            fmi3Boolean need = fmi3True, stopsim = fmi3False, nomch, valch, tdef = fmi3False;
            int term = 0;
            c = fmi3InstantiateModelExchange("me", token, NULL, fmi3False, fmi3False, NULL, logger);
            if (!c) { fprintf(stderr, "fmi3InstantiateModelExchange failed\n"); return 4; }
            CHECK(fmi3GetNumberOfContinuousStates(c, &nx));
            CHECK(fmi3GetNumberOfEventIndicators(c, &nz));
            x = calloc(nx + 1, sizeof(double)); dx = calloc(nx + 1, sizeof(double));
            z = calloc(nz + 1, sizeof(double)); zp = calloc(nz + 1, sizeof(double));
            CHECK(fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, tstop));
            CHECK(fmi3ExitInitializationMode(c));
            while (need && !stopsim) CHECK(fmi3UpdateDiscreteStates(c, &need, &stopsim, &nomch, &valch, &tdef, &tnext));
            CHECK(fmi3EnterContinuousTimeMode(c));
            CHECK(fmi3GetContinuousStates(c, x, nx));
            CHECK(fmi3GetEventIndicators(c, zp, nz));
            t = 0.0;
            h = 1e-4;
            while (t < tstop - 1e-12 && !term) {
                int state_event, time_event;
                double tn = euler_step_end(t, h, tdef, tnext, tstop);
                fmi3Boolean enter = fmi3False, stop = fmi3False;
                CHECK(fmi3GetContinuousStateDerivatives(c, dx, nx));
                euler_update(x, dx, nx, tn - t);
                t = tn;
                CHECK(fmi3SetTime(c, t));
                CHECK(fmi3SetContinuousStates(c, x, nx));
                CHECK(fmi3GetEventIndicators(c, z, nz));
                state_event = sign_changed(zp, z, nz);
                CHECK(fmi3CompletedIntegratorStep(c, fmi3True, &enter, &stop));
                if (stop) break;
                time_event = tdef && fabs(t - tnext) < 1e-12;
                if (state_event || time_event || enter) {
                    CHECK(fmi3EnterEventMode(c));
                    need = fmi3True;
                    while (need && !stopsim) CHECK(fmi3UpdateDiscreteStates(c, &need, &stopsim, &nomch, &valch, &tdef, &tnext));
                    if (stopsim) { term = 1; printf("ME-terminated %.10g\n", t); break; }
                    CHECK(fmi3EnterContinuousTimeMode(c));
                    CHECK(fmi3GetContinuousStates(c, x, nx));
                    CHECK(fmi3GetEventIndicators(c, z, nz));
                }
                memcpy(zp, z, sizeof(double) * nz);
            }
            CHECK(fmi3GetFloat64(c, vr, (size_t)nvr, values, (size_t)nvr));
            print_values("ME", vr, nvr, values);
            fmi3Terminate(c);
            fmi3FreeInstance(c);
            free(x); free(dx); free(z); free(zp);
        }
    }
    dlclose(lib);
    return 0;
}
