/* The FMI 3.0 twin of fmu_host.c: the same arguments and output, through
 * the FMI 3.0 functions, for Linux (dlopen) and Windows (LoadLibrary, run
 * under wine), so that a platform's FMI 3.0 entry points can be compared
 * with its FMI 2.0 ones in the same binary.
 *
 * usage: fmu3_host <library> <token> <steps> <h> <output vr> [<vr>=<value> ...]
 */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "library.h"

typedef void *fmi3Instance;
typedef unsigned int fmi3ValueReference;
typedef int fmi3Status;
typedef void (*log_t)(void *, fmi3Status, const char *, const char *);

static void logger(void *env, fmi3Status status, const char *category, const char *message) {
    (void)env;
    fprintf(stderr, "[%s] status %d: %s\n", category, status, message);
}

typedef fmi3Instance (*instantiate_t)(const char *, const char *, const char *, bool, bool, bool, bool,
                                      const fmi3ValueReference *, size_t, void *, log_t, void *);
typedef fmi3Status (*enter_init_t)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*instance_t)(fmi3Instance);
typedef fmi3Status (*get_t)(fmi3Instance, const fmi3ValueReference *, size_t, double *, size_t);
typedef fmi3Status (*set_t)(fmi3Instance, const fmi3ValueReference *, size_t, const double *, size_t);
typedef fmi3Status (*do_step_t)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *);
typedef void (*free_t)(fmi3Instance);

int main(int argc, char **argv) {
    if (argc < 6) {
        fprintf(stderr, "usage: fmu3_host <library> <token> <steps> <h> <output vr> [<vr>=<value> ...]\n");
        return 2;
    }
    library_t lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 3;
    }
    LOAD(instantiate_t, fmi3InstantiateCoSimulation)
    LOAD(enter_init_t, fmi3EnterInitializationMode)
    LOAD(instance_t, fmi3ExitInitializationMode)
    LOAD(instance_t, fmi3Terminate)
    LOAD(get_t, fmi3GetFloat64)
    LOAD(set_t, fmi3SetFloat64)
    LOAD(do_step_t, fmi3DoStep)
    LOAD(free_t, fmi3FreeInstance)

    int steps = atoi(argv[3]);
    double h = atof(argv[4]);
    fmi3ValueReference out = (fmi3ValueReference)strtoul(argv[5], NULL, 10);
    fmi3Instance c = fmi3InstantiateCoSimulation("host", argv[2], NULL, false, false, false, false, NULL, 0,
                                                 NULL, logger, NULL);
    if (!c) return 4;
    if (fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0)) return 5;
    for (int k = 6; k < argc; ++k) {
        char *eq = strchr(argv[k], '=');
        if (!eq) return 2;
        fmi3ValueReference vr = (fmi3ValueReference)strtoul(argv[k], NULL, 10);
        double value = atof(eq + 1);
        if (fmi3SetFloat64(c, &vr, 1, &value, 1)) return 6;
    }
    if (fmi3ExitInitializationMode(c)) return 7;
    for (int n = 0; n < steps; ++n) {
        bool event, terminate, early;
        double last, value;
        /* Two statements: a compiler may fuse n * h + h into one rounding. */
        double t = n * h;
        if (fmi3DoStep(c, t, h, true, &event, &terminate, &early, &last)) return 8;
        if (event || terminate || early || last != t + h) return 9;
        if (fmi3GetFloat64(c, &out, 1, &value, 1)) return 8;
        printf("%.17e\n", value);
    }
    fmi3Terminate(c);
    fmi3FreeInstance(c);
    close_library(lib);
    return 0;
}
