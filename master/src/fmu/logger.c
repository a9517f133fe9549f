/* FMI 2.0 logger callback: the FMU's printf-style message is formatted here (Rust cannot
   define a C-variadic function) and handed to mrsim_fmu_log in src/fmu/binding.rs. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

/* Longest message kept; longer ones are cut (a runaway FMU must not exhaust memory). */
#define MRSIM_MAX_MESSAGE (64 * 1024)

extern void mrsim_fmu_log(void *env, const char *instance, unsigned int status,
                          const char *category, const char *message);

void mrsim_fmu_logger(void *env, const char *instance, unsigned int status,
                      const char *category, const char *message, ...) {
  char small[512];
  va_list args;
  int n;
  char *big;

  if (message == NULL) {
    mrsim_fmu_log(env, instance, status, category, "");
    return;
  }
  va_start(args, message);
  n = vsnprintf(small, sizeof small, message, args);
  va_end(args);
  if (n < 0) {
    /* Formatting failed: pass the format string itself. */
    mrsim_fmu_log(env, instance, status, category, message);
    return;
  }
  if ((size_t)n < sizeof small) {
    mrsim_fmu_log(env, instance, status, category, small);
    return;
  }
  if (n > MRSIM_MAX_MESSAGE) {
    n = MRSIM_MAX_MESSAGE;
  }
  big = malloc((size_t)n + 1);
  if (big == NULL) {
    mrsim_fmu_log(env, instance, status, category, small);
    return;
  }
  va_start(args, message);
  vsnprintf(big, (size_t)n + 1, message, args);
  va_end(args);
  mrsim_fmu_log(env, instance, status, category, big);
  free(big);
}
