//! The fixed C text every file shares: the types of the header (the swing states as an
//! enum, the terms, a proven-constant entry), and the runtime the source's functions call
//! — the paper's classification (Eqs. 6–7) and the quotient rule of Eq. 8 and its
//! derivative, as the Rust runtime's `SwingState::classify` and `Swing::from_*` do them,
//! operation for operation, so the two languages agree to rounding.
//!
//! Both are guarded by a macro, so that several arms' headers can be included in one
//! translation unit, and several arms' sources concatenated into one (a unity build).
//! Every function is `static inline`: no symbol is exported, and an arm that calls one
//! of them never is warns about nothing.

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
/* As the Rust runtime's AXIS_TOLERANCE and INVERTED_TOLERANCE. */
#define SWINGARM_AXIS_TOLERANCE 1e-12
#define SWINGARM_INVERTED_TOLERANCE 1e-12
#define SWINGARM_PI 3.141592653589793

/* Whether every entry of q is finite: x - x is 0 for a finite x and NaN otherwise. */
static inline int swingarm_finite(const double *q, int n)
{
    double sum = 0.0;
    int k;
    for (k = 0; k < n; ++k) {
        sum += q[k] - q[k];
    }
    return sum == 0.0;
}

/* len entries of values set to 0. */
static inline void swingarm_clear(double *values, int len)
{
    int k;
    for (k = 0; k < len; ++k) {
        values[k] = 0.0;
    }
}

/* Every one of n states set to state. */
static inline void swingarm_fill(swingarm_swing_state *states, int n,
                                 swingarm_swing_state state)
{
    int k;
    for (k = 0; k < n; ++k) {
        states[k] = state;
    }
}

/* The terms (u1, u2, scale). */
static inline swingarm_terms swingarm_terms_of(double u1, double u2, double scale)
{
    swingarm_terms terms;
    terms.u1 = u1;
    terms.u2 = u2;
    terms.scale = scale;
    return terms;
}

/* Atan2(u1, u2) classified given (||s*|| ||g||)^2, its angle written to *angle (0 by
   Eq. 7, pi when inverted). The terms are those of a finite configuration. */
static inline swingarm_swing_state swingarm_classify(double u1, double u2,
                                                     double scale_squared, double *angle)
{
    const double tolerance = SWINGARM_AXIS_TOLERANCE * SWINGARM_AXIS_TOLERANCE;
    if (u1 * u1 + u2 * u2 <= tolerance * scale_squared) {
        *angle = 0.0;
        return SWINGARM_AXIS_ALIGNED;
    }
    const double a = atan2(u1, u2);
    if (SWINGARM_PI - fabs(a) <= SWINGARM_INVERTED_TOLERANCE) {
        *angle = SWINGARM_PI;
        return SWINGARM_INVERTED;
    }
    *angle = a;
    return SWINGARM_REGULAR;
}

/* The swing angle from its terms: Invalid (and 0) for terms that are not finite. */
static inline swingarm_swing_state swingarm_from_terms(swingarm_terms t, double *theta)
{
    if (!(isfinite(t.u1) && isfinite(t.u2) && isfinite(t.scale))) {
        *theta = 0.0;
        return SWINGARM_INVALID;
    }
    return swingarm_classify(t.u1, t.u2, t.scale * t.scale, theta);
}

/* Eq. 8: (du1_j u2 - du2_j u1) / (u1^2 + u2^2), or the known value. */
static inline void swingarm_quotient_gradient(int n, swingarm_terms t, const double *du1,
                                              const double *du2,
                                              const swingarm_known_entry *known,
                                              double *gradient)
{
    const double inverse = 1.0 / (t.u1 * t.u1 + t.u2 * t.u2);
    const double p = t.u2 * inverse;
    const double m = t.u1 * inverse;
    int j;
    for (j = 0; j < n; ++j) {
        gradient[j] = known[j].known ? known[j].value : p * du1[j] - m * du2[j];
    }
}

/* The swing angle and its gradient from the terms and their first partials. */
static inline swingarm_swing_state swingarm_from_partials(int n, swingarm_terms t,
                                                          const double *du1,
                                                          const double *du2,
                                                          const swingarm_known_entry *known,
                                                          double *theta, double *gradient)
{
    const swingarm_swing_state state = swingarm_from_terms(t, theta);
    if (state != SWINGARM_REGULAR) {
        swingarm_clear(gradient, n);
        return state;
    }
    swingarm_quotient_gradient(n, t, du1, du2, known, gradient);
    return state;
}

/* The swing angle, its gradient and its Hessian (row-major, n by n) from the terms and
   their first and second partials (row-major; only j <= k is read). Known entries of
   the gradient are taken as given, their rows and columns of the Hessian are 0. */
static inline swingarm_swing_state swingarm_from_second_partials(
    int n, swingarm_terms t, const double *du1, const double *du2, const double *d2u1,
    const double *d2u2, const swingarm_known_entry *known, double *theta, double *gradient,
    double *hessian)
{
    const swingarm_swing_state state = swingarm_from_terms(t, theta);
    double inverse;
    double p;
    double m;
    int j;
    int k;
    swingarm_clear(hessian, n * n);
    if (state != SWINGARM_REGULAR) {
        swingarm_clear(gradient, n);
        return state;
    }
    swingarm_quotient_gradient(n, t, du1, du2, known, gradient);
    inverse = 1.0 / (t.u1 * t.u1 + t.u2 * t.u2);
    p = t.u2 * inverse;
    m = t.u1 * inverse;
    for (j = 0; j < n; ++j) {
        for (k = j; k < n; ++k) {
            /* Half of d ln r^2 / dq, for j and k. */
            const double ej = m * du1[j] + p * du2[j];
            const double ek = m * du1[k] + p * du2[k];
            double entry;
            if (known[j].known || known[k].known) {
                continue;
            }
            entry = p * d2u1[n * j + k] - m * d2u2[n * j + k]
                    - (gradient[j] * ek + gradient[k] * ej);
            hessian[n * j + k] = entry;
            hessian[n * k + j] = entry;
        }
    }
    return state;
}
#endif
";
