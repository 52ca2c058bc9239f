/* A minimal FMI 2.0 co-simulation host, the same source for Linux (dlopen)
 * and Windows (LoadLibrary, run under wine): loads the FMU binary, sets
 * real variables, initializes, steps and prints one output per step with
 * full precision, so that the two platforms' binaries can be compared.
 *
 * usage: fmu_host <library> <guid> <steps> <h> <output vr> [<vr>=<value> ...]
 *
 * With FMU_HOST_CYCLES=n in the environment the whole instantiate ..
 * free cycle runs n times and the last one prints: built with
 * -fsanitize=address, or run under valgrind, this is the leak check over
 * many instance lifetimes.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "library.h"

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef int fmi2Status;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void *stepFinished;
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

static void logger(fmi2ComponentEnvironment env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%s] %s status %d: ", category, name, status);
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

typedef fmi2Component (*instantiate_t)(const char *, int, const char *, const char *,
                                       const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef fmi2Status (*setup_t)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*component_t)(fmi2Component);
typedef fmi2Status (*real_t)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*set_real_t)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*do_step_t)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef void (*free_t)(fmi2Component);

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: fmu_host <library> <guid> <steps> <h> <output vr> [<vr>=<value> ...]\n");
        return 2;
    }
    library_t lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 3;
    }
    LOAD(instantiate_t, fmi2Instantiate)
    LOAD(setup_t, fmi2SetupExperiment)
    LOAD(component_t, fmi2EnterInitializationMode)
    LOAD(component_t, fmi2ExitInitializationMode)
    LOAD(component_t, fmi2Terminate)
    LOAD(real_t, fmi2GetReal)
    LOAD(set_real_t, fmi2SetReal)
    LOAD(do_step_t, fmi2DoStep)
    LOAD(free_t, fmi2FreeInstance)

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};
    const char *cycles_text = getenv("FMU_HOST_CYCLES");
    int cycles = cycles_text ? atoi(cycles_text) : 1;
    int steps = atoi(argv[3]);
    double h = atof(argv[4]);
    fmi2ValueReference out = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
    for (int cycle = 1; cycle <= cycles; ++cycle) {
        fmi2Component c = fmi2Instantiate("host", 1 /* fmi2CoSimulation */, argv[2], "file:///", &callbacks, 0, 0);
        if (!c) return 4;
        if (fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) || fmi2EnterInitializationMode(c)) return 5;
        for (int k = 6; k < argc; ++k) {
            char *eq = strchr(argv[k], '=');
            if (!eq) return 2;
            fmi2ValueReference vr = (fmi2ValueReference)strtoul(argv[k], NULL, 10);
            double value = atof(eq + 1);
            if (fmi2SetReal(c, &vr, 1, &value)) return 6;
        }
        if (fmi2ExitInitializationMode(c)) return 7;
        for (int n = 0; n < steps; ++n) {
            double value;
            if (fmi2DoStep(c, n * h, h, 1) || fmi2GetReal(c, &out, 1, &value)) return 8;
            if (cycle == cycles) printf("%.17e\n", value);
        }
        fmi2Terminate(c);
#ifndef FMU_HOST_LEAK_INSTANCES /* defined only to show that the leak check bites */
        fmi2FreeInstance(c);
#endif
    }
    close_library(lib);
    return 0;
}
