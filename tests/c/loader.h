/* What the two platform masters (platform.c for FMI 2.0, platform3.c for FMI 3.0) share:
 * the FMU's library opened at run time as a tool on each platform opens it, its functions
 * resolved by name, and the output of the default case written out. */
#ifndef LOADER_H
#define LOADER_H

#include <stdio.h>

#ifdef _WIN32
#include <windows.h>
#define OPEN(path) ((void *)LoadLibraryA(path))
#define SYMBOL(lib, name) ((void *)GetProcAddress((HMODULE)(lib), name))
#else
#include <dlfcn.h>
#define OPEN(path) dlopen(path, RTLD_NOW | RTLD_LOCAL)
#define SYMBOL(lib, name) dlsym(lib, name)
#endif

/* p_NAME = the function NAME of lib as a TYPE; from main, which returns 2 if it is missing. */
#define LOAD_AS(name, type)                                          \
    p_##name = (type)SYMBOL(lib, #name);                             \
    if (!p_##name) { fprintf(stderr, "missing %s\n", #name); return 2; }

/* The n values y to path, one a line with 17 significant digits (an exact round trip), and
 * "default case: N steps" printed; 0 on success, 2 if path cannot be written. */
static int write_default_case(const char *path, const double *y, int n) {
    FILE *out = fopen(path, "w");
    if (!out) { fprintf(stderr, "cannot write %s\n", path); return 2; }
    for (long i = 0; i < n; i++) fprintf(out, "%.17g\n", y[i]);
    fclose(out);
    printf("default case: %d steps\n", n);
    return 0;
}

#endif
