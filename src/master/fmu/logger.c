/* The importer's FMI logger: FMI 2.0 hands messages to a C-variadic, printf-style
 * callback, which stable Rust cannot define. This formats the message with vsnprintf and
 * passes the finished text to a Rust sink (src/master/log.rs). Hidden visibility keeps it
 * out of the exported symbols of the cdylib. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*arm26_log_sink)(void *user, const char *instance, int status,
                               const char *category, const char *message);

typedef struct {
    arm26_log_sink sink;
    void *user;
} arm26_log_env;

__attribute__((visibility("hidden"))) void
arm26_master_logger(void *env, const char *instance, int status, const char *category,
                    const char *format, ...) {
    arm26_log_env *e = (arm26_log_env *)env;
    char small[1024];
    va_list ap;
    va_list ap2;
    int n;
    if (e == NULL || e->sink == NULL) {
        return;
    }
    if (format == NULL) {
        e->sink(e->user, instance, status, category, "");
        return;
    }
    va_start(ap, format);
    va_copy(ap2, ap);
    n = vsnprintf(small, sizeof small, format, ap);
    va_end(ap);
    if (n < 0) {
        e->sink(e->user, instance, status, category, format);
    } else if ((size_t)n < sizeof small) {
        e->sink(e->user, instance, status, category, small);
    } else {
        char *big = malloc((size_t)n + 1);
        if (big != NULL) {
            vsnprintf(big, (size_t)n + 1, format, ap2);
            e->sink(e->user, instance, status, category, big);
            free(big);
        } else {
            e->sink(e->user, instance, status, category, small);
        }
    }
    va_end(ap2);
}
