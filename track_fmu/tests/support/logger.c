/* Test host logger for the FMI 2.0 integration tests.
 *
 * A host receives (env, instanceName, status, category, format, ...) and
 * formats the message printf-style, as fmpy and most importers do. Doing the
 * same here means a test sees exactly what a user would, including what
 * happens to a '%' in a message. The formatted text goes to a Rust sink. */
#include <stdarg.h>
#include <stdio.h>

extern void fmi2_test_log_sink(void *env, const char *instance, int status,
                               const char *category, const char *message);

void fmi2_test_logger(void *env, const char *instance, int status,
                      const char *category, const char *format, ...) {
    char message[8192];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    fmi2_test_log_sink(env, instance, status, category, message);
}
