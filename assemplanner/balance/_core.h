/* What the two compiled cores (_bbr.c, _tabu.c) share: a monotonic clock, a splitmix64
 * generator and reading a Python sequence of 32-bit integers. Header-only: each core is
 * its own extension module. */
#ifndef ASSEMPLANNER_CORE_H
#define ASSEMPLANNER_CORE_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static uint64_t splitmix(uint64_t *x) {
    uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/* seq -> a malloc'd int array; 0 with a Python error set (not integers, outside 32 bits). */
static int int_list(PyObject *seq, int **out, Py_ssize_t *len) {
    PyObject *f = PySequence_Fast(seq, "expected a sequence of integers");
    if (!f) return 0;
    Py_ssize_t n = PySequence_Fast_GET_SIZE(f);
    int *a = malloc((n ? n : 1) * sizeof(int));
    if (!a) { Py_DECREF(f); PyErr_NoMemory(); return 0; }
    for (Py_ssize_t i = 0; i < n; i++) {
        long v = PyLong_AsLong(PySequence_Fast_GET_ITEM(f, i));
        if (v == -1 && PyErr_Occurred()) { free(a); Py_DECREF(f); return 0; }
        if (v > INT_MAX || v < INT_MIN) {
            PyErr_SetString(PyExc_ValueError, "an integer is out of the 32-bit range");
            free(a); Py_DECREF(f); return 0;
        }
        a[i] = (int)v;
    }
    Py_DECREF(f);
    *out = a;
    *len = n;
    return 1;
}

#endif
