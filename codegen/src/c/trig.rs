//! The sines, cosines and arctangents of the C runtime, as the Rust runtime's
//! `swingarm::math` computes them: fdlibm's kernels after a Cody–Waite reduction, batched
//! four lanes at a time with bit-mask selects, libm for arguments outside the fast path,
//! operation for operation, so that the two languages agree to the bit where the C
//! compiler does not contract products into fused multiply-adds (ISO C mode,
//! `-ffp-contract=off`).
//!
//! The polynomials are macros, one text for a double and for a batch. Where the compiler
//! has gcc's vector extensions (gcc and clang) a batch is a vector of four doubles, so
//! that it stays in vector registers, as LLVM keeps the Rust runtime's: gcc does not
//! vectorise the lanes of a loop over arrays. Elsewhere, or with `SWINGARM_NO_VECTORS`
//! defined, the same batch is computed lane by lane in plain C99; both write the same bits.

/// The trigonometry of the source file's runtime, after [`super::runtime::RUNTIME`] and
/// inside its guard.
pub(super) const TRIG: &str = r"/* Lanes of a batch: four, one AVX register or two SSE2 registers. */
#define SWINGARM_LANES 4
/* Above this |x| the two-part Cody-Waite reduction by pi/2 loses accuracy (2^19). */
#define SWINGARM_REDUCTION_LIMIT 524288.0
#define SWINGARM_INV_PIO2 6.36619772367581382433e-01
/* The first 33 bits of pi/2, and the rest. */
#define SWINGARM_PIO2_1 1.57079632673412561417e+00
#define SWINGARM_PIO2_1T 6.07710050650619224932e-11
/* 1.5 * 2^52: adding and subtracting it rounds to the nearest integer. */
#define SWINGARM_TO_INT 6755399441055744.0
/* The sign bit of a double. */
#define SWINGARM_SIGN ((uint64_t)1 << 63)

/* The polynomials are macros, so that one text serves a double and a batch of four (a
   vector, where the compiler has vector extensions): the same operations in the same
   order either way. */

/* sin r for |r| <= pi/4, given z = r^2 and w = z^2 (fdlibm __kernel_sin with no tail). */
#define SWINGARM_KERNEL_SIN(r, z, w) ((r) + (z) * (r) * (-1.66666666666666324348e-01 \
    + (z) * (8.33333333332248946124e-03 + (z) * (-1.98412698298579493134e-04 \
    + (z) * 2.75573137070700676789e-06) + (z) * (w) * (-2.50507602534068634195e-08 \
    + (z) * 1.58969099521155010221e-10))))

/* cos r for |r| <= pi/4, given z = r^2, w = z^2 and v = 1 - z/2 (fdlibm __kernel_cos
   with no tail). */
#define SWINGARM_KERNEL_COS(z, w, v) ((v) + (((1.0 - (v)) - 0.5 * (z)) \
    + (z) * ((z) * (4.16666666666666019037e-02 + (z) * (-1.38888888888741095749e-03 \
    + (z) * 2.48015872894767294178e-05)) + (w) * (w) * (-2.75573143513906633035e-07 \
    + (z) * (2.08757232129817482790e-09 + (z) * -1.13596475577881948265e-11)))))

/* s with atan t = t - t s for |t| <= 7/16, given z = t^2 and w = z^2 (fdlibm atan's
   polynomial, its odd and even parts). */
#define SWINGARM_ATAN_SERIES(z, w) ((z) * (3.33333333333329318027e-01 \
    + (w) * (1.42857142725034663711e-01 + (w) * (9.09088713343650656196e-02 \
    + (w) * (6.66107313738753120669e-02 + (w) * (4.97687799461593236017e-02 \
    + (w) * 1.62858201153657823623e-02))))) + (w) * (-1.99999999998764832476e-01 \
    + (w) * (-1.11111104054623557880e-01 + (w) * (-7.69187620504482999495e-02 \
    + (w) * (-5.83357013379057348645e-02 + (w) * -3.65315727442169155270e-02)))))

/* sin x and cos x for |x| <= 2^19, with no branch: x = k pi/2 + r, the quadrant k mod 4
   read from the bits of the rounded 2x/pi, the swap and the signs applied as masks. */
SWINGARM_UNUSED static inline void swingarm_sin_cos_reducible(double x, double *sine,
                                              double *cosine)
{
    const double shifted = x * SWINGARM_INV_PIO2 + SWINGARM_TO_INT;
    const double k = shifted - SWINGARM_TO_INT;
    const double r = (x - k * SWINGARM_PIO2_1) - k * SWINGARM_PIO2_1T;
    const double z = r * r, w = z * z, v = 1.0 - 0.5 * z;
    const uint64_t s = swingarm_bits(SWINGARM_KERNEL_SIN(r, z, w));
    const uint64_t c = swingarm_bits(SWINGARM_KERNEL_COS(z, w, v));
    /* shifted is 2^52 + 2^51 + k in a binade of unit spacing: its low bits are k's. */
    const uint64_t b = swingarm_bits(shifted);
    const uint64_t swap = (uint64_t)0 - (b & 1u);
    const uint64_t first = (s & ~swap) | (c & swap);
    const uint64_t second = (c & ~swap) | (s & swap);
    *sine = swingarm_double(first ^ ((b & 2u) << 62));
    *cosine = swingarm_double(second ^ (((b + 1u) & 2u) << 62));
}

/* sin x and cos x. */
SWINGARM_UNUSED static inline void swingarm_sin_cos(double x, double *sine, double *cosine)
{
    if (fabs(x) <= SWINGARM_REDUCTION_LIMIT) {
        swingarm_sin_cos_reducible(x, sine, cosine);
    } else {
        *sine = sin(x);
        *cosine = cos(x);
    }
}

/* Whether swingarm_sin_cos_reducible serves every one of q[0..n). */
SWINGARM_UNUSED static inline int swingarm_reducible_all(const double *q, int n)
{
    int k, reducible = 1;
    for (k = 0; k < n; ++k) {
        reducible &= fabs(q[k]) <= SWINGARM_REDUCTION_LIMIT;
    }
    return reducible;
}

/* tan(pi/8), and pi/4, pi/2 and pi in two parts. */
#define SWINGARM_TAN_PI_8 0.4142135623730951
#define SWINGARM_PIO4_HI 7.85398163397448278999e-01
#define SWINGARM_PIO4_LO 3.06161699786838301793e-17
#define SWINGARM_PIO2_HI 1.57079632679489655800e+00
#define SWINGARM_PIO2_LO 6.12323399573676603587e-17
#define SWINGARM_PI_HI 3.14159265358979311600e+00
#define SWINGARM_PI_LO 1.2246467991473532072e-16

/* a where mask is all ones, b where it is all zeros. */
SWINGARM_UNUSED static inline double swingarm_select(uint64_t mask, double a, double b)
{
    return swingarm_double((swingarm_bits(a) & mask) | (swingarm_bits(b) & ~mask));
}

/* All ones where condition holds, else all zeros. */
SWINGARM_UNUSED static inline uint64_t swingarm_mask(int condition)
{
    return (uint64_t)0 - (uint64_t)(condition != 0);
}

/* Whether swingarm_atan2_reducible serves (y, x): the larger magnitude positive and
   finite (a NaN in the smaller propagates through it). */
SWINGARM_UNUSED static inline int swingarm_atan2_fast(double y, double x)
{
    const double ax = fabs(x), ay = fabs(y);
    const double d = ay > ax ? ay : ax;
    return d > 0.0 && d <= 1.7976931348623157e308;
}

/* Whether swingarm_atan2_reducible serves every one of the n pairs (y[k], x[k]). */
SWINGARM_UNUSED static inline int swingarm_atan2_fast_all(const double *y, const double *x,
                                           int n)
{
    int k, fast = 1;
    for (k = 0; k < n; ++k) {
        fast &= swingarm_atan2_fast(y[k], x[k]);
    }
    return fast;
}

/* atan2(y, x) for a pair swingarm_atan2_fast admits, with mask selects only: atan(n/d)
   with n <= d, reduced to |t| <= tan(pi/8) by one division. */
SWINGARM_UNUSED static inline double swingarm_atan2_reducible(double y, double x)
{
    const double ax = fabs(x), ay = fabs(y);
    const uint64_t swap = swingarm_mask(ay > ax);
    const double n = swingarm_select(swap, ax, ay), d = swingarm_select(swap, ay, ax);
    const uint64_t reduce = swingarm_mask(n > SWINGARM_TAN_PI_8 * d);
    const double p = swingarm_select(reduce, n - d, n);
    const double q = swingarm_select(reduce, n + d, d);
    const double hi = swingarm_select(reduce, SWINGARM_PIO4_HI, 0.0);
    const double lo = swingarm_select(reduce, SWINGARM_PIO4_LO, 0.0);
    const double t = p / q;
    const double z = t * t, w = z * z;
    double a = hi - ((t * SWINGARM_ATAN_SERIES(z, w) - lo) - t);
    a = swingarm_select(swap, (SWINGARM_PIO2_HI - a) + SWINGARM_PIO2_LO, a);
    a = swingarm_select(swingarm_mask((int)(swingarm_bits(x) >> 63)),
                        (SWINGARM_PI_HI - a) + SWINGARM_PI_LO, a);
    return swingarm_double((swingarm_bits(a) & ~SWINGARM_SIGN)
                           | (swingarm_bits(y) & SWINGARM_SIGN));
}

/* atan2(y, x). */
SWINGARM_UNUSED static inline double swingarm_atan2(double y, double x)
{
    return swingarm_atan2_fast(y, x) ? swingarm_atan2_reducible(y, x) : atan2(y, x);
}

#if (defined(__GNUC__) || defined(__clang__)) && !defined(SWINGARM_NO_VECTORS)
/* A batch as vectors (gcc's and clang's vector extensions; define SWINGARM_NO_VECTORS
   for the lane-by-lane code every C99 compiler takes): four doubles, and their bits. A
   batch function takes and gives its vectors by pointer, because a vector argument
   changes the ABI without AVX; once inlined, the vectors stay in registers. */
#define SWINGARM_VECTORS
typedef double swingarm_v4d __attribute__((vector_size(32)));
typedef uint64_t swingarm_v4u __attribute__((vector_size(32)));
/* swingarm_select and fabs, lane by lane. */
#define SWINGARM_SELECT4(mask, a, b) \
    ((swingarm_v4d)(((swingarm_v4u)(a) & (mask)) | ((swingarm_v4u)(b) & ~(mask))))
#define SWINGARM_FABS4(x) ((swingarm_v4d)((swingarm_v4u)(x) & ~SWINGARM_SIGN))

/* swingarm_sin_cos_reducible of each lane of *lanes. */
SWINGARM_UNUSED static inline void swingarm_sin_cos_batch(const swingarm_v4d *lanes,
                                          swingarm_v4d *sines, swingarm_v4d *cosines)
{
    const swingarm_v4d x = *lanes;
    const swingarm_v4d shifted = x * SWINGARM_INV_PIO2 + SWINGARM_TO_INT;
    const swingarm_v4d k = shifted - SWINGARM_TO_INT;
    const swingarm_v4d r = (x - k * SWINGARM_PIO2_1) - k * SWINGARM_PIO2_1T;
    const swingarm_v4d z = r * r, w = z * z, v = 1.0 - 0.5 * z;
    const swingarm_v4u s = (swingarm_v4u)(SWINGARM_KERNEL_SIN(r, z, w));
    const swingarm_v4u c = (swingarm_v4u)(SWINGARM_KERNEL_COS(z, w, v));
    const swingarm_v4u b = (swingarm_v4u)shifted;
    const swingarm_v4u swap = -(b & 1u);
    const swingarm_v4u first = (s & ~swap) | (c & swap);
    const swingarm_v4u second = (c & ~swap) | (s & swap);
    *sines = (swingarm_v4d)(first ^ ((b & 2u) << 62));
    *cosines = (swingarm_v4d)(second ^ (((b + 1u) & 2u) << 62));
}

/* swingarm_atan2_reducible of each lane of (*ys, *xs). */
SWINGARM_UNUSED static inline void swingarm_atan2_batch(const swingarm_v4d *ys,
                                        const swingarm_v4d *xs, swingarm_v4d *angles)
{
    const swingarm_v4d zero = {0.0, 0.0, 0.0, 0.0};
    const swingarm_v4d y = *ys, x = *xs, ax = SWINGARM_FABS4(x), ay = SWINGARM_FABS4(y);
    const swingarm_v4u swap = (swingarm_v4u)(ay > ax);
    const swingarm_v4d n = SWINGARM_SELECT4(swap, ax, ay), d = SWINGARM_SELECT4(swap, ay, ax);
    const swingarm_v4u reduce = (swingarm_v4u)(n > SWINGARM_TAN_PI_8 * d);
    const swingarm_v4d p = SWINGARM_SELECT4(reduce, n - d, n);
    const swingarm_v4d q = SWINGARM_SELECT4(reduce, n + d, d);
    const swingarm_v4d hi = SWINGARM_SELECT4(reduce, zero + SWINGARM_PIO4_HI, zero);
    const swingarm_v4d lo = SWINGARM_SELECT4(reduce, zero + SWINGARM_PIO4_LO, zero);
    const swingarm_v4d t = p / q;
    const swingarm_v4d z = t * t, w = z * z;
    swingarm_v4d a = hi - ((t * SWINGARM_ATAN_SERIES(z, w) - lo) - t);
    a = SWINGARM_SELECT4(swap, (SWINGARM_PIO2_HI - a) + SWINGARM_PIO2_LO, a);
    a = SWINGARM_SELECT4(-((swingarm_v4u)x >> 63), (SWINGARM_PI_HI - a) + SWINGARM_PI_LO, a);
    *angles = (swingarm_v4d)(((swingarm_v4u)a & ~SWINGARM_SIGN)
                             | ((swingarm_v4u)y & SWINGARM_SIGN));
}
#endif

/* The sines and cosines of q[0..n): the values of swingarm_sin_cos, in batches of four
   with no branch inside a batch (if one angle is outside the fast path, all are
   computed one at a time), each batch in vector registers where there are vectors. */
SWINGARM_UNUSED static inline void swingarm_sin_cos_all(const double *q, int n, double *sines,
                                        double *cosines)
{
    int k, l;
    if (!swingarm_reducible_all(q, n)) {
        for (k = 0; k < n; ++k) {
            swingarm_sin_cos(q[k], &sines[k], &cosines[k]);
        }
        return;
    }
    for (k = 0; k < n; k += SWINGARM_LANES) {
#if defined(SWINGARM_VECTORS)
        swingarm_v4d x, s, c;
        for (l = 0; l < SWINGARM_LANES; ++l) {
            x[l] = k + l < n ? q[k + l] : 0.0;
        }
        swingarm_sin_cos_batch(&x, &s, &c);
#else
        double s[SWINGARM_LANES], c[SWINGARM_LANES];
        for (l = 0; l < SWINGARM_LANES; ++l) {
            swingarm_sin_cos_reducible(k + l < n ? q[k + l] : 0.0, &s[l], &c[l]);
        }
#endif
        if (k + SWINGARM_LANES <= n) {
            memcpy(&sines[k], &s, sizeof s);
            memcpy(&cosines[k], &c, sizeof c);
        } else {
            for (l = 0; k + l < n; ++l) {
                sines[k + l] = s[l];
                cosines[k + l] = c[l];
            }
        }
    }
}

/* atan2(y[k], x[k]) for k in [0, n): the values of swingarm_atan2, in batches of four
   with no branch inside a batch (if one pair is outside the fast path, all are computed
   one at a time), each batch, its division too, in vector registers where there are
   vectors. Unused lanes hold atan2(0, 1). */
SWINGARM_UNUSED static inline void swingarm_atan2_all(const double *y, const double *x, int n,
                                      double *angles)
{
    int k, l;
    if (!swingarm_atan2_fast_all(y, x, n)) {
        for (k = 0; k < n; ++k) {
            angles[k] = swingarm_atan2(y[k], x[k]);
        }
        return;
    }
    for (k = 0; k < n; k += SWINGARM_LANES) {
#if defined(SWINGARM_VECTORS)
        swingarm_v4d ly, lx, a;
        for (l = 0; l < SWINGARM_LANES; ++l) {
            ly[l] = k + l < n ? y[k + l] : 0.0;
            lx[l] = k + l < n ? x[k + l] : 1.0;
        }
        swingarm_atan2_batch(&ly, &lx, &a);
#else
        double a[SWINGARM_LANES];
        for (l = 0; l < SWINGARM_LANES; ++l) {
            a[l] = k + l < n ? swingarm_atan2_reducible(y[k + l], x[k + l]) : 0.0;
        }
#endif
        if (k + SWINGARM_LANES <= n) {
            memcpy(&angles[k], &a, sizeof a);
        } else {
            for (l = 0; k + l < n; ++l) {
                angles[k + l] = a[l];
            }
        }
    }
}
";
