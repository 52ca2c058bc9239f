/* Loading an FMU binary and its symbols, the same for the FMI 2.0 and 3.0
 * hosts on Linux (dlopen) and Windows (LoadLibrary, run under wine). */
#ifndef FMU_HOST_LIBRARY_H
#define FMU_HOST_LIBRARY_H

#include <stdio.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t lib, const char *name) { return (void *)GetProcAddress(lib, name); }
static void close_library(library_t lib) { FreeLibrary(lib); }
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t lib, const char *name) { return dlsym(lib, name); }
static void close_library(library_t lib) { dlclose(lib); }
#endif

/* Declares `name` of function-pointer `type` from `lib`; returns 3 from
 * the enclosing function when the binary lacks it. */
#define LOAD(type, name)                                              \
    type name = (type)symbol(lib, #name);                             \
    if (!name) {                                                      \
        fprintf(stderr, "missing symbol %s\n", #name);                \
        return 3;                                                     \
    }

#endif
