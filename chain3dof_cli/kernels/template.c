/* GENERATED */
/* The template is chain3dof_cli/kernels/template.c; the arithmetic is that of
   chain3dof_cli/kernels/generated.py's torque_terms, with the same common subexpressions.

   chain3dof_cli.kernels._compiled.torque_batch(q, qd, qdd, parameters, out): q, qd, qdd are C-ordered
   float64 buffers of 3 joints x N states (one row per joint), parameters the arm's values in
   the order of generated.PARAMETERS, out a writable float64 buffer of OUTPUTS x N.

   States go through in blocks of BLOCK: first the block's angles are gathered and their sines
   and cosines taken (sin_cos below: no call, no branch), then the block's arithmetic.  Neither
   loop has a branch or a call, so the compiler runs several states at once in vector registers;
   target_clones picks the widest the processor has (AVX-512, AVX2, else SSE2) when the module
   loads.  The inputs are read in either layout: one row per joint (3 x N) or one row per state
   (N x 3, as numpy holds a table of states), gathered into the block's own rows. */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define OUTPUTS /* OUTPUTS */
#define PARAMETERS /* PARAMETERS */
#define BLOCK 512

/* sin_cos: the sine and cosine of x, |x| <= TRIG_LIMIT, within 1 ulp of the correctly rounded
   values, as an inline function without a branch or a call, so that a loop over states
   vectorises with the trigonometry included.

   Reduction (Cody and Waite, with fdlibm's constants): k = x * 2/pi rounded to the nearest
   integer, r = x - k pi/2 with pi/2 carried in four parts, PIO2_1..3 of 33 significant bits
   each and their 53-bit tail PIO2_3T (152 bits in all).  For |k| < 2^20 the products
   k * PIO2_1..3 are exact and x - k * PIO2_1 is exact; the two further subtractions are exact
   sums (Knuth's two-sum), so r + rr (head and tail) is x - k pi/2 to some 2^-130 absolutely,
   which keeps even the doubles nearest a multiple of pi/2 (r ~ 1e-13 at x ~ 1e3) accurate to
   the last bit.  TRIG_LIMIT (1e6 rad, |k| <= 636620) keeps |k| < 2^20; a block holding an
   angle beyond it (or NaN or an infinity) takes libm's sincos instead.
   Polynomials: fdlibm's __kernel_sin and __kernel_cos (minimax on |r| <= pi/4, error below
   2^-58), with the tail rr.  Quadrant: k mod 4, from k and k/4 rounded, as floating point.
   The arithmetic is written to be evaluated as it reads; the build must not reassociate it
   (no -ffast-math). */
#define TRIG_LIMIT 1e6
#define ROUNDER 0x1.8p52             /* x + ROUNDER - ROUNDER: x rounded to an integer */
#define TWO_OVER_PI 0x1.45f306dc9c883p-1
#define PIO2_1 0x1.921fb544p+0       /* fdlibm's pio2_1, pio2_2, pio2_3, pio2_3t */
#define PIO2_2 0x1.0b4611a6p-34
#define PIO2_3 0x1.3198a2ep-69
#define PIO2_3T 0x1.b839a252049c1p-104

static inline __attribute__((always_inline)) void two_sum(double a, double b, double *s, double *e)
{
    *s = a + b;
    const double v = *s - a;
    *e = (a - (*s - v)) + (b - v);
}

static inline __attribute__((always_inline)) void sin_cos(double x, double *sine, double *cosine)
{
    const double k = (x * TWO_OVER_PI + ROUNDER) - ROUNDER;
    double t, e, t2, e2;
    two_sum(x - k * PIO2_1, -(k * PIO2_2), &t, &e);
    two_sum(t, -(k * PIO2_3), &t2, &e2);
    const double tail = (e + e2) - k * PIO2_3T;
    const double r = t2 + tail, rr = (t2 - r) + tail;

    const double z = r * r, w = z * z, v = z * r;
    const double ps = 8.33333333332248946124e-03 + z * (-1.98412698298579493134e-04
        + z * 2.75573137070700676789e-06) + z * w * (-2.50507602534068634195e-08
        + z * 1.58969099521155010221e-10);
    const double s = r - ((z * (0.5 * rr - v * ps) - rr) - v * -1.66666666666666324348e-01);
    const double pc = z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03
        + z * 2.48015872894767294178e-05)) + w * w * (-2.75573143513906633035e-07
        + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
    const double hz = 0.5 * z, one_hz = 1.0 - hz;
    const double c = one_hz + (((1.0 - one_hz) - hz) + (z * pc - r * rr));

    const double quarter = (k * 0.25 + ROUNDER) - ROUNDER;
    const double n = k - 4.0 * quarter;                 /* k mod 4, as -2, -1, 0, 1 or 2 */
    const int odd = n == 1.0 || n == -1.0;
    const double sin_x = odd ? c : s, cos_x = odd ? s : c;
    *sine = n < 0.0 || n > 1.5 ? -sin_x : sin_x;
    *sine = x == 0.0 ? x : *sine;                       /* sin(-0) = -0 */
    *cosine = n > 0.5 || n < -1.5 ? -cos_x : cos_x;
}

/* The sines (rows 0-2) and cosines (rows 3-5) of a block of m angles of each of 3 joints
   (rows of q, BLOCK apart); 0 when an angle lies beyond TRIG_LIMIT (or is not a number) and
   the block must take libm's sincos instead. */
__attribute__((target_clones("avx512f", "avx2", "default")))
static int block_trig(Py_ssize_t m, const double *restrict q, double *restrict trig)
{
    int outside = 0;
    for (int j = 0; j < 3; j++) {
        #pragma omp simd reduction(|:outside)
        for (Py_ssize_t k = 0; k < m; k++) {
            const double x = q[j * BLOCK + k];
            outside |= !(fabs(x) <= TRIG_LIMIT);
            sin_cos(x, &trig[j * BLOCK + k], &trig[(3 + j) * BLOCK + k]);
        }
    }
    return !outside;
}

static void libm_trig(Py_ssize_t m, const double *q, double *trig)
{
    for (int j = 0; j < 3; j++)
        for (Py_ssize_t k = 0; k < m; k++)
            sincos(q[j * BLOCK + k], &trig[j * BLOCK + k], &trig[(3 + j) * BLOCK + k]);
}

static void sines_and_cosines(Py_ssize_t m, const double *q, double *trig)
{
    if (!block_trig(m, q, trig))
        libm_trig(m, q, trig);
}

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

/* Rows 0-2 of `block` (BLOCK apart): joints 0-2 of states start .. start + m of x, which holds
   n states as one row per joint (by_state 0) or one row per state (by_state 1). */
static void gather(const double *x, Py_ssize_t n, int by_state, Py_ssize_t start,
                   Py_ssize_t m, double *block)
{
    for (int j = 0; j < 3; j++)
        for (Py_ssize_t k = 0; k < m; k++)
            block[j * BLOCK + k] = by_state ? x[3 * (start + k) + j] : x[j * n + start + k];
}

static void torque_batch_loop(Py_ssize_t n, int by_state, const double *q, const double *qd,
                              const double *qdd, const double *p, double *out)
{
    double trig[6 * BLOCK], angles[3 * BLOCK], rates[3 * BLOCK], accelerations[3 * BLOCK];
    for (Py_ssize_t start = 0; start < n; start += BLOCK) {
        Py_ssize_t m = n - start < BLOCK ? n - start : BLOCK;
        gather(q, n, by_state, start, m, angles);
        gather(qd, n, by_state, start, m, rates);
        gather(qdd, n, by_state, start, m, accelerations);
        sines_and_cosines(m, angles, trig);
        arithmetic(m, n, trig, rates, accelerations, p, out + start);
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
    int by_state = 0;
    PyObject *result = NULL;
    if (!PyArg_ParseTuple(args, "y*y*y*y*w*|p", &q, &qd, &qdd, &p, &out, &by_state))
        return NULL;
    Py_ssize_t n = q.len / (3 * (Py_ssize_t)sizeof(double));
    if (check(&q, 3 * n, "q") && check(&qd, 3 * n, "qd") && check(&qdd, 3 * n, "qdd")
        && check(&p, PARAMETERS, "parameters") && check(&out, OUTPUTS * n, "out")) {
        Py_BEGIN_ALLOW_THREADS
        torque_batch_loop(n, by_state, q.buf, qd.buf, qdd.buf, p.buf, out.buf);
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

/* sin_cos(x, sines, cosines): the kernel's own sines and cosines of the float64 buffer x, a
   block at a time as torque_batch takes them (libm's for a block beyond TRIG_LIMIT), so that
   the tests can hold them against math.sin and math.cos. */
static PyObject *sin_cos_batch(PyObject *self, PyObject *args)
{
    Py_buffer x, s, c;
    PyObject *result = NULL;
    if (!PyArg_ParseTuple(args, "y*w*w*", &x, &s, &c))
        return NULL;
    Py_ssize_t n = x.len / (Py_ssize_t)sizeof(double);
    if (check(&x, n, "x") && check(&s, n, "sines") && check(&c, n, "cosines")) {
        double angles[3 * BLOCK] = {0}, trig[6 * BLOCK];
        const double *in = x.buf;
        double *sines = s.buf, *cosines = c.buf;
        for (Py_ssize_t start = 0; start < n; start += BLOCK) {
            Py_ssize_t m = n - start < BLOCK ? n - start : BLOCK;
            memcpy(angles, in + start, m * sizeof(double));
            sines_and_cosines(m, angles, trig);
            memcpy(sines + start, trig, m * sizeof(double));
            memcpy(cosines + start, trig + 3 * BLOCK, m * sizeof(double));
        }
        result = Py_None;
        Py_INCREF(result);
    }
    PyBuffer_Release(&x);
    PyBuffer_Release(&s);
    PyBuffer_Release(&c);
    return result;
}

/* The longest text Python's '%.17g' gives a double: "-1.2345678901234567e-308". */
#define CELL 24

/* '%.17g' of x, exactly as printf (and Python) give it, for 1e-6 <= |x| < 1e17, where it
   needs no more than 128-bit integers: x = m 2^-s (m < 2^53) times 10^k (k = 16 - E <= 22,
   10^22 < 2^74) is below 2^127, so D = x 10^k rounded half to even is exact (E, the decimal
   exponent, is that of x itself, found from floor(x 10^k) and corrected by one), and D's 17
   digits with the exponent E are laid out as %g does (fixed for -4 <= E < 17, else d.ddde-0E;
   trailing zeros dropped).  Returns the length written, or 0 when x lies outside that range
   (or is 0, not finite) and snprintf must do it. */
static int format_g17(double x, char *out)
{
    static const unsigned long long P10[23] = {
        1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL, 1000000ULL, 10000000ULL,
        100000000ULL, 1000000000ULL, 10000000000ULL, 100000000000ULL, 1000000000000ULL,
        10000000000000ULL, 100000000000000ULL, 1000000000000000ULL, 10000000000000000ULL,
        100000000000000000ULL, 1000000000000000000ULL, 10000000000000000000ULL};
    const double a = fabs(x);
    if (!(a >= 1e-6 && a < 1e17))
        return 0;
    unsigned long long bits;
    memcpy(&bits, &a, sizeof bits);
    const int biased = (int)(bits >> 52);          /* a is normal: 1e-6 <= a < 1e17 */
    const unsigned long long m = (bits & ((1ULL << 52) - 1)) | (1ULL << 52);
    const int s = 1075 - biased;                  /* a = m / 2^s, s in [-4, 72] */
    int E = (int)floor((biased - 1023) * 0.30102999566398120);   /* log10(a), or one less */
    unsigned long long D = 0;
    for (int attempt = 0; attempt < 2; attempt++) {
        const int k = 16 - E;
        if (k < 0 || k > 22 || s < 1)
            return 0;
        unsigned __int128 p10 = k <= 19 ? (unsigned __int128)P10[k]
                                        : (unsigned __int128)P10[19] * P10[k - 19];
        const unsigned __int128 N = (unsigned __int128)m * p10;
        const unsigned __int128 q = N >> s, rem = N & ((((unsigned __int128)1) << s) - 1),
                                half = ((unsigned __int128)1) << (s - 1);
        if (q >= P10[17])                         /* E from the value, not its rounding */
            E++;
        else if (q < P10[16])
            E--;
        else {
            D = (unsigned long long)q + (rem > half || (rem == half && (q & 1)));
            break;
        }
    }
    if (D == P10[17]) {                           /* 9.99..95 rounded up to the next power */
        D = P10[16];
        E++;
    }
    if (D < P10[16] || D >= P10[17] || E >= 17)
        return 0;
    static const char PAIRS[] =
        "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
        "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
        "8081828384858687888990919293949596979899";
    char digits[18];
    for (int i = 15; i >= 1; i -= 2, D /= 100)
        memcpy(digits + i, PAIRS + 2 * (D % 100), 2);
    digits[0] = (char)('0' + D);
    int last = 16;
    while (last > 0 && digits[last] == '0')
        last--;
    char *p = out;
    if (x < 0)
        *p++ = '-';
    if (E < -4) {                                 /* d.ddd e-05, e-06 */
        *p++ = digits[0];
        if (last > 0) {
            *p++ = '.';
            memcpy(p, digits + 1, last);
            p += last;
        }
        p += sprintf(p, "e-%02d", -E);
    } else if (E < 0) {                           /* 0.000ddd */
        *p++ = '0';
        *p++ = '.';
        for (int i = 0; i < -E - 1; i++)
            *p++ = '0';
        memcpy(p, digits, last + 1);
        p += last + 1;
    } else {                                      /* ddd.ddd */
        memcpy(p, digits, E + 1);
        p += E + 1;
        if (last > E) {
            *p++ = '.';
            memcpy(p, digits + E + 1, last - E);
            p += last - E;
        }
    }
    return (int)(p - out);
}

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
        else {
            int length = format_g17(x[i], end);
            end += length ? length : snprintf(end, CELL + 1, "%.17g", x[i]);
        }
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
     "torque_batch(q, qd, qdd, parameters, out, by_state=False): the torque terms, body shares "
     "and totals of N states (inputs 3 x N, or N x 3 with by_state; out OUTPUTS x N; float64)."},
    {"sin_cos", sin_cos_batch, METH_VARARGS,
     "sin_cos(x, sines, cosines): the batch kernel's sines and cosines of the float64 buffer x."},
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
