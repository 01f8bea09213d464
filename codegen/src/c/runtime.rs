//! The fixed C text every file shares: the types of the header (the swing states as an
//! enum, the terms, a proven-constant entry), and the runtime the source's functions call
//! — the paper's classification (Eqs. 6–7) as the Rust runtime's `SwingState::of` and
//! `SwingState::angle` do it, the checks and clears of `swingarm::math`, and the bit
//! moves the trigonometry ([`super::trig`]) is written with.
//!
//! Types and runtime are each guarded by a macro (the source file puts the runtime and
//! the trigonometry inside `SWINGARM_RUNTIME`), so that several arms' headers can be
//! included in one translation unit, and several arms' sources concatenated into one (a
//! unity build). Every function is `static inline` (and marked unused for gcc and clang):
//! no symbol is exported, and an arm that calls one of them never is warns about nothing.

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

/// The runtime of the source file, once per translation unit, before [`super::trig::TRIG`].
pub(super) const RUNTIME: &str = "\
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

";
