/* GENERATED */
/* The template is chain3dof_cli/kernels/template.c; the arithmetic is that of
   chain3dof_cli/kernels/generated.py's torque_terms, with the same common subexpressions.

   chain3dof_cli.kernels._compiled.torque_batch(q, qd, qdd, parameters, out): q, qd, qdd are C-ordered
   float64 buffers of 3 joints x N states (one row per joint), parameters the arm's values in
   the order of generated.PARAMETERS, out a writable float64 buffer of OUTPUTS x N.

   States go through in blocks: first the sines and cosines of a block, then its arithmetic.
   The arithmetic has no branch and no call, so the compiler runs several states at once in
   vector registers; target_clones picks the widest the processor has when the module loads. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define OUTPUTS /* OUTPUTS */
#define PARAMETERS /* PARAMETERS */
#define BLOCK 512

__attribute__((target_clones("avx512f", "avx2", "default")))
static void arithmetic(Py_ssize_t n, Py_ssize_t stride, const double *restrict trig,
                       const double *restrict qds, const double *restrict qdds,
                       const double *restrict p, double *restrict outs)
{
    /* PARAMETER VALUES */
    /* The body is too long for the vectoriser's own analysis; the states are independent. */
    #pragma omp simd
    for (Py_ssize_t k = 0; k < n; k++) {
        /* STATE */
    }
}

static void torque_batch_loop(Py_ssize_t n, const double *q, const double *qd,
                              const double *qdd, const double *p, double *out)
{
    double trig[6 * BLOCK];
    for (Py_ssize_t start = 0; start < n; start += BLOCK) {
        Py_ssize_t m = n - start < BLOCK ? n - start : BLOCK;
        for (int j = 0; j < 3; j++)
            for (Py_ssize_t k = 0; k < m; k++)
                sincos(q[j * n + start + k], &trig[j * BLOCK + k], &trig[(3 + j) * BLOCK + k]);
        arithmetic(m, n, trig, qd + start, qdd + start, p, out + start);
    }
}

static int check(Py_buffer *b, Py_ssize_t doubles, const char *name)
{
    if (b->len != doubles * (Py_ssize_t)sizeof(double)) {
        PyErr_Format(PyExc_ValueError, "%s holds %zd bytes, expected %zd doubles",
                     name, b->len, doubles);
        return 0;
    }
    return 1;
}

static PyObject *torque_batch(PyObject *self, PyObject *args)
{
    Py_buffer q, qd, qdd, p, out;
    PyObject *result = NULL;
    if (!PyArg_ParseTuple(args, "y*y*y*y*w*", &q, &qd, &qdd, &p, &out))
        return NULL;
    Py_ssize_t n = q.len / (3 * (Py_ssize_t)sizeof(double));
    if (check(&q, 3 * n, "q") && check(&qd, 3 * n, "qd") && check(&qdd, 3 * n, "qdd")
        && check(&p, PARAMETERS, "parameters") && check(&out, OUTPUTS * n, "out")) {
        Py_BEGIN_ALLOW_THREADS
        torque_batch_loop(n, q.buf, qd.buf, qdd.buf, p.buf, out.buf);
        Py_END_ALLOW_THREADS
        result = Py_None;
        Py_INCREF(result);
    }
    PyBuffer_Release(&q);
    PyBuffer_Release(&qd);
    PyBuffer_Release(&qdd);
    PyBuffer_Release(&p);
    PyBuffer_Release(&out);
    return result;
}

/* The longest text Python's '%.17g' gives a double: "-1.2345678901234567e-308". */
#define CELL 24

static PyObject *format_rows(PyObject *self, PyObject *args)
{
    Py_buffer t;
    Py_ssize_t columns;
    if (!PyArg_ParseTuple(args, "y*n", &t, &columns))
        return NULL;
    Py_ssize_t n = t.len / (Py_ssize_t)sizeof(double);
    if (columns < 1 || n % columns || t.len % (Py_ssize_t)sizeof(double)) {
        PyErr_SetString(PyExc_ValueError, "format_rows: a whole number of rows of float64");
        PyBuffer_Release(&t);
        return NULL;
    }
    char *text = PyMem_Malloc((size_t)n * (CELL + 1) + 1), *end = text;
    const double *x = t.buf;
    PyObject *result = NULL;
    if (text == NULL) {
        PyErr_NoMemory();
        goto done;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        /* What '%.17g' % x gives in Python, byte for byte: C's %.17g is correctly rounded
           too, and formats alike but for the sign of a NaN, which Python never prints. */
        if (isnan(x[i])) {
            memcpy(end, "nan", 3);
            end += 3;
        }
        else
            end += snprintf(end, CELL + 1, "%.17g", x[i]);
        *end++ = (i + 1) % columns ? ',' : '\n';
    }
    result = PyUnicode_DecodeASCII(text, end - text, NULL);
done:
    PyMem_Free(text);
    PyBuffer_Release(&t);
    return result;
}

static PyMethodDef methods[] = {
    {"torque_batch", torque_batch, METH_VARARGS,
     "torque_batch(q, qd, qdd, parameters, out): the torque terms, body shares and totals "
     "of N states (inputs 3 x N, out OUTPUTS x N, float64)."},
    {"format_rows", format_rows, METH_VARARGS,
     "format_rows(table, columns): the rows of a C-contiguous float64 table as CSV text, each "
     "value as '%.17g' formats it, comma-separated, each row ending in a newline."},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_compiled",
    "Batches of states through the generated torque kernel, compiled.", -1, methods,
};

PyMODINIT_FUNC PyInit__compiled(void)
{
    PyObject *m = PyModule_Create(&module);
    if (m == NULL)
        return NULL;
    /* The names of the output's rows, JOINTS (3) values each, in order. */
    PyObject *rows = Py_BuildValue("(/* ROWS FORMAT */)", /* ROWS */);
    if (rows == NULL || PyModule_AddObject(m, "ROWS", rows) < 0) {  /* steals rows if added */
        Py_XDECREF(rows);
        Py_DECREF(m);
        return NULL;
    }
    if (PyModule_AddIntConstant(m, "OUTPUTS", OUTPUTS) < 0) {
        Py_DECREF(m);
        return NULL;
    }
    return m;
}
