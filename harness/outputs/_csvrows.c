/* The CSV rows of a float table, every value as CPython's "%.9g" writes it.
 *
 * An optional accelerator of harness.outputs.files.csv_rows_pure, which stays the reference.
 * Zero, and a value of magnitude in [1e-14, 1e9) (a flight's every value), is rounded to
 * nine significant digits in exact integer arithmetic: x = m * 2^-s with m < 2^53, and
 * m * 10^p < 2^127 for p <= 22, so x * 10^p splits into an integer part and a remainder with
 * nothing lost, and the remainder decides the rounding (half to even, as CPython's dtoa).
 * Every other value (inf, subnormal, huge or tiny) goes through
 * PyOS_double_to_string(v, 'g', 9, 0, NULL), the very call that bytes % formatting makes for
 * "%.9g". The tests compare both paths with the pure one over random doubles and whole files.
 *
 * NaN is the empty field, as in the pure path (which removes the "nan" that % writes), and a
 * row of one NaN field is the quoted empty field "" (so that it reads back as a row).
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <stdint.h>
#include <string.h>

/* Longest "%.9g" of a double: "-1.23456789e-308" is 16 bytes; one more for the separator. */
#define MAX_FIELD 17

typedef unsigned __int128 u128;

/* 10^p for p in [0, 22] as 128-bit integers (10^22 < 2^74). */
static u128 pow10_128[23];

static void
init_pow10(void)
{
    u128 v = 1;
    for (int p = 0; p <= 22; p++) {
        pow10_128[p] = v;
        v *= 10;
    }
}

/* The "%.9g" text of x = 0 or 1e-14 <= |x| < 1e9 into out; its length, or 0 when x
 * is outside that range (the caller formats it the slow way). */
static size_t
format_g9_fast(double x, char *out)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    if ((bits << 1) == 0) {              /* zero: "0", or "-0" with its sign */
        char *q = out;
        if (bits >> 63)
            *q++ = '-';
        *q++ = '0';
        return (size_t)(q - out);
    }
    int biased = (int)((bits >> 52) & 0x7ff);
    if (biased == 0 || biased == 0x7ff)  /* subnormal, inf, nan */
        return 0;
    int e2 = biased - 1075;              /* x = m * 2^e2 */
    uint64_t m = (bits & ((UINT64_C(1) << 52) - 1)) | (UINT64_C(1) << 52);
    int s = -e2;
    if (s < 1 || s > 120)
        return 0;
    /* 2^E <= x < 2^(E+1) with E = e2 + 52, so the decimal exponent k of x is
     * floor(E log10 2) or one more; try the larger: if x * 10^(8-k) < 10^8, it is the smaller */
    int k = (((e2 + 52) * 78913) >> 18) + 1;
    int p = 8 - k;
    if (p < 0 || p > 22)
        return 0;
    u128 big = (u128)m * pow10_128[p];
    uint64_t f = (uint64_t)(big >> s);
    if (f < 100000000u) {
        k -= 1;
        p += 1;
        if (p > 22)
            return 0;
        big = (u128)m * pow10_128[p];
        f = (uint64_t)(big >> s);
    }
    if (f >= 1000000000u)                /* the estimate was not k or k - 1: cannot happen */
        return 0;
    u128 rem = big & (((u128)1 << s) - 1);
    u128 half = (u128)1 << (s - 1);
    if (rem > half || (rem == half && (f & 1)))
        f += 1;
    if (f == 1000000000u) {
        f = 100000000u;
        k += 1;
    }
    if (k < -14 || k > 8)                /* outside the range this path promises */
        return 0;

    char digits[9];
    for (int i = 8; i >= 0; i--) {
        digits[i] = (char)('0' + f % 10);
        f /= 10;
    }
    int nd = 9;
    while (nd > 1 && digits[nd - 1] == '0')
        nd--;

    char *p_out = out;
    if (bits >> 63)
        *p_out++ = '-';
    if (k >= -4) {                       /* fixed: k + 1 digits before the point */
        if (k >= 0) {
            memcpy(p_out, digits, (size_t)k + 1);
            p_out += k + 1;
            if (nd > k + 1) {
                *p_out++ = '.';
                memcpy(p_out, digits + k + 1, (size_t)(nd - k - 1));
                p_out += nd - k - 1;
            }
        } else {
            *p_out++ = '0';
            *p_out++ = '.';
            for (int i = 0; i < -k - 1; i++)
                *p_out++ = '0';
            memcpy(p_out, digits, (size_t)nd);
            p_out += nd;
        }
    } else {                             /* exponent: d[.ddd]e-XX, at least two digits */
        *p_out++ = digits[0];
        if (nd > 1) {
            *p_out++ = '.';
            memcpy(p_out, digits + 1, (size_t)nd - 1);
            p_out += nd - 1;
        }
        *p_out++ = 'e';
        *p_out++ = '-';
        int ek = -k;
        *p_out++ = (char)('0' + ek / 10);
        *p_out++ = (char)('0' + ek % 10);
    }
    return (size_t)(p_out - out);
}

static PyObject *
rows(PyObject *self, PyObject *arg)
{
    Py_buffer view;
    if (PyObject_GetBuffer(arg, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) < 0)
        return NULL;
    if (view.ndim != 2 || view.format == NULL || strcmp(view.format, "d") != 0
            || view.itemsize != (Py_ssize_t)sizeof(double)) {
        PyBuffer_Release(&view);
        PyErr_SetString(PyExc_TypeError, "values: expected a C-contiguous 2-D float64 array");
        return NULL;
    }
    Py_ssize_t nrows = view.shape[0], width = view.shape[1];
    Py_ssize_t count = nrows * width;
    if (width > 0 && count / width != nrows) {
        PyBuffer_Release(&view);
        return PyErr_NoMemory();
    }
    if (width == 0) {  /* a row of no fields is an empty line */
        PyBuffer_Release(&view);
        PyObject *out = PyBytes_FromStringAndSize(NULL, nrows);
        if (out != NULL)
            memset(PyBytes_AS_STRING(out), '\n', (size_t)nrows);
        return out;
    }
    if (count > PY_SSIZE_T_MAX / MAX_FIELD) {
        PyBuffer_Release(&view);
        return PyErr_NoMemory();
    }
    PyObject *out = PyBytes_FromStringAndSize(NULL, count * MAX_FIELD);
    if (out == NULL) {
        PyBuffer_Release(&view);
        return NULL;
    }
    char *p = PyBytes_AS_STRING(out);
    const double *v = (const double *)view.buf;
    for (Py_ssize_t r = 0; r < nrows; r++) {
        for (Py_ssize_t c = 0; c < width; c++) {
            double x = *v++;
            if (Py_IS_NAN(x)) {
                if (width == 1) {
                    *p++ = '"';
                    *p++ = '"';
                }
                *p++ = (c + 1 == width) ? '\n' : ',';
                continue;
            }
            size_t fast = format_g9_fast(x, p);
            if (fast) {
                p += fast;
                *p++ = (c + 1 == width) ? '\n' : ',';
                continue;
            }
            char *s = PyOS_double_to_string(x, 'g', 9, 0, NULL);
            if (s == NULL) {
                Py_DECREF(out);
                PyBuffer_Release(&view);
                return NULL;
            }
            size_t n = strlen(s);
            memcpy(p, s, n);
            PyMem_Free(s);
            p += n;
            *p++ = (c + 1 == width) ? '\n' : ',';
        }
    }
    PyBuffer_Release(&view);
    if (_PyBytes_Resize(&out, p - PyBytes_AS_STRING(out)) < 0)
        return NULL;
    return out;
}

static PyMethodDef methods[] = {
    {"rows", rows, METH_O,
     "rows(values) -> bytes: the lines of a C-contiguous 2-D float64 array, each value as\n"
     "\"%.9g\" % value (NaN as the empty field), separated by commas, each row ending in a newline."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_csvrows",
    "CSV rows of a float table, each value as CPython's \"%.9g\" (see harness.outputs.files).",
    -1, methods,
};

PyMODINIT_FUNC
PyInit__csvrows(void)
{
    init_pow10();
    return PyModule_Create(&module);
}
