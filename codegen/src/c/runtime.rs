//! The fixed C text every file shares: the types of the header (the swing states as an
//! enum, the terms, a proven-constant entry), and the runtime the source's functions call
//! — the paper's classification (Eqs. 6–7) as the Rust runtime's `SwingState::of` and
//! `SwingState::angle` do it, and the sines, cosines and arctangents of the Rust runtime's
//! `swingarm::math` (fdlibm's kernels after a Cody–Waite reduction, batched four lanes at
//! a time with bit-mask selects, libm for arguments outside the fast path), operation for
//! operation, so the two languages agree to the bit where the C compiler does not
//! contract products into fused multiply-adds (ISO C mode, `-ffp-contract=off`).
//!
//! Both are guarded by a macro, so that several arms' headers can be included in one
//! translation unit, and several arms' sources concatenated into one (a unity build).
//! Every function is `static inline` (and marked unused for gcc and clang): no symbol is
//! exported, and an arm that calls one of them never is warns about nothing.

/// The types the header declares, once per translation unit.
pub(super) const TYPES: &str = "\
#ifndef SWINGARM_TYPES
#define SWINGARM_TYPES
/* Which case of the paper a swing angle is. */
typedef enum swingarm_swing_state {
    /* Eq. 6 holds and the derivatives are defined. */
    SWINGARM_REGULAR = 0,
    /* Eq. 7: s* or g is parallel to the joint axis; the angle is 0, the derivatives
       are undefined (written as 0). */
    SWINGARM_AXIS_ALIGNED = 1,
    /* The angle is pi: the links beyond balance above the axis; the derivatives are
       undefined (written as 0). */
    SWINGARM_INVERTED = 2,
    /* The configuration is not finite: the angle and every derivative written as 0. */
    SWINGARM_INVALID = 3
} swingarm_swing_state;

/* The terms of Eq. 6: u_i1, u_i2 and the scale ||s*|| ||g|| of Eq. 7. */
typedef struct swingarm_terms {
    double u1;
    double u2;
    double scale;
} swingarm_terms;

/* A gradient entry the compiler proved constant (known != 0): its value. */
typedef struct swingarm_known_entry {
    int known;
    double value;
} swingarm_known_entry;
#endif
";

/// The runtime of the source file, once per translation unit.
pub(super) const RUNTIME: &str = "\
#ifndef SWINGARM_RUNTIME
#define SWINGARM_RUNTIME
/* The runtime's functions are static inline, and an arm may not call every one of
   them: clang warns of an unused one in a source file unless it is marked so. */
#if defined(__GNUC__) || defined(__clang__)
#define SWINGARM_UNUSED __attribute__((unused))
#else
#define SWINGARM_UNUSED
#endif
/* As the Rust runtime's AXIS_TOLERANCE and INVERTED_TOLERANCE. */
#define SWINGARM_AXIS_TOLERANCE 1e-12
#define SWINGARM_INVERTED_TOLERANCE 1e-12
#define SWINGARM_PI 3.141592653589793

/* Whether every entry of q is finite: x - x is 0 for a finite x and NaN otherwise. */
SWINGARM_UNUSED static inline int swingarm_finite(const double *q, int n)
{
    double sum = 0.0;
    int k;
    for (k = 0; k < n; ++k) {
        sum += q[k] - q[k];
    }
    return sum == 0.0;
}

/* len entries of values set to 0. */
SWINGARM_UNUSED static inline void swingarm_clear(double *values, int len)
{
    int k;
    for (k = 0; k < len; ++k) {
        values[k] = 0.0;
    }
}

/* Every one of n states set to state. */
SWINGARM_UNUSED static inline void swingarm_fill(swingarm_swing_state *states, int n,
                                 swingarm_swing_state state)
{
    int k;
    for (k = 0; k < n; ++k) {
        states[k] = state;
    }
}

/* The terms (u1, u2, scale). */
SWINGARM_UNUSED static inline swingarm_terms swingarm_terms_of(double u1, double u2, double scale)
{
    swingarm_terms terms;
    terms.u1 = u1;
    terms.u2 = u2;
    terms.scale = scale;
    return terms;
}

/* Which case Atan2(u1, u2) is, given (||s*|| ||g||)^2, without the arctangent: Eq. 7
   when u is negligible against the scale, inverted when the angle is within the
   tolerance of pi. The terms are those of a finite configuration. */
SWINGARM_UNUSED static inline swingarm_swing_state swingarm_state_of(double u1, double u2,
                                                     double scale_squared)
{
    const double tolerance = SWINGARM_AXIS_TOLERANCE * SWINGARM_AXIS_TOLERANCE;
    if (u1 * u1 + u2 * u2 <= tolerance * scale_squared) {
        return SWINGARM_AXIS_ALIGNED;
    }
    if (u2 < 0.0 && fabs(u1) <= SWINGARM_INVERTED_TOLERANCE * -u2) {
        return SWINGARM_INVERTED;
    }
    return SWINGARM_REGULAR;
}

/* The swing angle of a state: the arctangent where regular, 0 by Eq. 7 (and where
   invalid), pi when inverted. */
SWINGARM_UNUSED static inline double swingarm_angle(swingarm_swing_state state, double arctangent)
{
    switch (state) {
    case SWINGARM_REGULAR:
        return arctangent;
    case SWINGARM_INVERTED:
        return SWINGARM_PI;
    case SWINGARM_AXIS_ALIGNED:
    case SWINGARM_INVALID:
    default:
        return 0.0;
    }
}
/* The bits of x, and the double of bits b: memcpy, which compilers reduce to a move. */
SWINGARM_UNUSED static inline uint64_t swingarm_bits(double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

SWINGARM_UNUSED static inline double swingarm_double(uint64_t b)
{
    double x;
    memcpy(&x, &b, sizeof x);
    return x;
}

/* Lanes of a batch: four, one AVX register or two SSE2 registers. */
#define SWINGARM_LANES 4
/* Above this |x| the two-part Cody-Waite reduction by pi/2 loses accuracy (2^19). */
#define SWINGARM_REDUCTION_LIMIT 524288.0
#define SWINGARM_INV_PIO2 6.36619772367581382433e-01
/* The first 33 bits of pi/2, and the rest. */
#define SWINGARM_PIO2_1 1.57079632673412561417e+00
#define SWINGARM_PIO2_1T 6.07710050650619224932e-11
/* 1.5 * 2^52: adding and subtracting it rounds to the nearest integer. */
#define SWINGARM_TO_INT 6755399441055744.0

/* sin r for |r| <= pi/4 (fdlibm __kernel_sin with no tail). */
SWINGARM_UNUSED static inline double swingarm_kernel_sin(double x)
{
    const double z = x * x;
    const double w = z * z;
    const double r = 8.33333333332248946124e-03 + z * (-1.98412698298579493134e-04
        + z * 2.75573137070700676789e-06) + z * w * (-2.50507602534068634195e-08
        + z * 1.58969099521155010221e-10);
    return x + z * x * (-1.66666666666666324348e-01 + z * r);
}

/* cos r for |r| <= pi/4 (fdlibm __kernel_cos with no tail). */
SWINGARM_UNUSED static inline double swingarm_kernel_cos(double x)
{
    const double z = x * x;
    const double w = z * z;
    const double r = z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03
        + z * 2.48015872894767294178e-05)) + w * w * (-2.75573143513906633035e-07
        + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
    const double hz = 0.5 * z;
    const double v = 1.0 - hz;
    return v + (((1.0 - v) - hz) + z * r);
}

/* sin x and cos x for |x| <= 2^19, with no branch: x = k pi/2 + r, the quadrant k mod 4
   read from the bits of the rounded 2x/pi, the swap and the signs applied as masks. */
SWINGARM_UNUSED static inline void swingarm_sin_cos_reducible(double x, double *sine, double *cosine)
{
    const double shifted = x * SWINGARM_INV_PIO2 + SWINGARM_TO_INT;
    const double k = shifted - SWINGARM_TO_INT;
    const double r = (x - k * SWINGARM_PIO2_1) - k * SWINGARM_PIO2_1T;
    const uint64_t s = swingarm_bits(swingarm_kernel_sin(r));
    const uint64_t c = swingarm_bits(swingarm_kernel_cos(r));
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

/* The sines and cosines of q[0..n): the values of swingarm_sin_cos, in batches of four
   with no branch inside a batch (if one angle is outside the fast path, all are
   computed one at a time), so the compiler keeps each batch in vector registers. */
SWINGARM_UNUSED static inline void swingarm_sin_cos_all(const double *q, int n, double *sines,
                                        double *cosines)
{
    int k, l, reducible = 1;
    for (k = 0; k < n; ++k) {
        reducible &= fabs(q[k]) <= SWINGARM_REDUCTION_LIMIT;
    }
    if (!reducible) {
        for (k = 0; k < n; ++k) {
            swingarm_sin_cos(q[k], &sines[k], &cosines[k]);
        }
        return;
    }
    for (k = 0; k < n; k += SWINGARM_LANES) {
        double x[SWINGARM_LANES], s[SWINGARM_LANES], c[SWINGARM_LANES];
        for (l = 0; l < SWINGARM_LANES; ++l) {
            x[l] = k + l < n ? q[k + l] : 0.0;
        }
        for (l = 0; l < SWINGARM_LANES; ++l) {
            swingarm_sin_cos_reducible(x[l], &s[l], &c[l]);
        }
        for (l = 0; l < SWINGARM_LANES && k + l < n; ++l) {
            sines[k + l] = s[l];
            cosines[k + l] = c[l];
        }
    }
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

/* s with atan t = t - t s for |t| <= 7/16 (fdlibm atan's polynomial). */
SWINGARM_UNUSED static inline double swingarm_atan_series(double t)
{
    const double z = t * t;
    const double w = z * z;
    const double odd = z * (3.33333333333329318027e-01 + w * (1.42857142725034663711e-01
        + w * (9.09088713343650656196e-02 + w * (6.66107313738753120669e-02
        + w * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02)))));
    const double even = w * (-1.99999999998764832476e-01 + w * (-1.11111104054623557880e-01
        + w * (-7.69187620504482999495e-02 + w * (-5.83357013379057348645e-02
        + w * -3.65315727442169155270e-02))));
    return odd + even;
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
    double a = hi - ((t * swingarm_atan_series(t) - lo) - t);
    a = swingarm_select(swap, (SWINGARM_PIO2_HI - a) + SWINGARM_PIO2_LO, a);
    a = swingarm_select(swingarm_mask((int)(swingarm_bits(x) >> 63)),
                        (SWINGARM_PI_HI - a) + SWINGARM_PI_LO, a);
    return swingarm_double((swingarm_bits(a) & ~((uint64_t)1 << 63))
                           | (swingarm_bits(y) & ((uint64_t)1 << 63)));
}

/* atan2(y, x). */
SWINGARM_UNUSED static inline double swingarm_atan2(double y, double x)
{
    return swingarm_atan2_fast(y, x) ? swingarm_atan2_reducible(y, x) : atan2(y, x);
}

/* atan2(y[k], x[k]) for k in [0, n): the values of swingarm_atan2, in batches of four
   with no branch inside a batch (if one pair is outside the fast path, all are computed
   one at a time), the division too in vector registers. */
SWINGARM_UNUSED static inline void swingarm_atan2_all(const double *y, const double *x, int n,
                                      double *angles)
{
    int k, l, fast = 1;
    for (k = 0; k < n; ++k) {
        fast &= swingarm_atan2_fast(y[k], x[k]);
    }
    if (!fast) {
        for (k = 0; k < n; ++k) {
            angles[k] = swingarm_atan2(y[k], x[k]);
        }
        return;
    }
    for (k = 0; k < n; k += SWINGARM_LANES) {
        /* Unused lanes hold atan2(0, 1). */
        double ly[SWINGARM_LANES], lx[SWINGARM_LANES], a[SWINGARM_LANES];
        for (l = 0; l < SWINGARM_LANES; ++l) {
            ly[l] = k + l < n ? y[k + l] : 0.0;
            lx[l] = k + l < n ? x[k + l] : 1.0;
        }
        for (l = 0; l < SWINGARM_LANES; ++l) {
            a[l] = swingarm_atan2_reducible(ly[l], lx[l]);
        }
        for (l = 0; l < SWINGARM_LANES && k + l < n; ++l) {
            angles[k + l] = a[l];
        }
    }
}
#endif
";
