/* The logger of the C masters in this folder: it formats each message as the FMU asks
 * (which must be "%s" with one argument) and counts them. */
#ifndef COUNTING_LOGGER_H
#define COUNTING_LOGGER_H

#include <stdarg.h>
#include <stdio.h>
#include "wheelset_hunting.h"

static int messages;

static void logger(void *env, const char *instance, fmi2Status status, const char *category,
                   const char *format, ...) {
    char text[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(text, sizeof text, format, args);
    va_end(args);
    (void)env, (void)instance, (void)status, (void)category;
    messages++;
}

#endif
