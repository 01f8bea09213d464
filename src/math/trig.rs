//! Sine, cosine and arctangent in plain Rust: fdlibm's polynomial kernels (as in libm,
//! whose algorithms these are) with the reductions written branch-free for the arguments
//! generated code sees — joint angles of moderate size and the finite, non-zero terms of
//! a regular swing angle — so they compile to short straight-line code in the build's
//! instruction set. Anything else goes to libm.
#![allow(
    clippy::excessive_precision,
    reason = "fdlibm's constants, written as it publishes them"
)]

/// Above this `|x|` the two-part Cody–Waite reduction by π/2 loses accuracy; libm's
/// reduction takes over.
const REDUCTION_LIMIT: f64 = 524_288.0; // 2¹⁹

/// 2/π.
const INV_PIO2: f64 = core::f64::consts::FRAC_2_PI;
/// The first 33 bits of π/2 (so `k · PIO2_1` is exact for `|k| < 2²⁰`).
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
/// π/2 − `PIO2_1`.
const PIO2_1T: f64 = 6.077_100_506_506_192_249_32e-11;
/// 1.5 · 2⁵²: adding and subtracting it rounds to the nearest integer.
const TO_INT: f64 = 6_755_399_441_055_744.0;

/// `(sin x, cos x)`.
#[inline]
pub(super) fn sin_cos(x: f64) -> (f64, f64) {
    let reducible = x.abs() <= REDUCTION_LIMIT;
    if !reducible {
        return libm::sincos(x);
    }
    // x = k π/2 + r, |r| ≤ π/4 (plus rounding).
    let k = (x * INV_PIO2 + TO_INT) - TO_INT;
    let r = (x - k * PIO2_1) - k * PIO2_1T;
    let (s, c) = (kernel_sin(r), kernel_cos(r));
    // The quadrant: k mod 4 = 0 → (s, c), 1 → (c, −s), 2 → (−s, −c), 3 → (−c, s).
    #[allow(clippy::cast_possible_truncation, reason = "|k| < 2²⁰")]
    let quadrant = k as i64 as u64;
    let (a, b) = if quadrant & 1 == 0 { (s, c) } else { (c, s) };
    let flip = |v: f64, bit: u64| f64::from_bits(v.to_bits() ^ ((bit & 2) << 62));
    (flip(a, quadrant), flip(b, quadrant.wrapping_add(1)))
}

/// Lanes of the batched sine and cosine: four, so that one AVX register or two SSE2
/// registers hold a batch.
const LANES: usize = 4;

/// `(sin q_k, cos q_k)` of every entry, as two arrays: the same values as [`sin_cos`],
/// computed in batches of [`LANES`] with no branch inside a batch (the quadrant read from
/// the bits of the rounded `2x/π`, the swap and the signs applied as bit masks), so the
/// compiler keeps each batch in vector registers.
#[inline]
pub(super) fn sin_cos_all<const N: usize>(q: &[f64; N]) -> ([f64; N], [f64; N]) {
    let (mut sines, mut cosines) = ([0.0; N], [0.0; N]);
    let reducible = q.iter().fold(true, |ok, x| ok & (x.abs() <= REDUCTION_LIMIT));
    if !reducible {
        for ((s, c), &x) in sines.iter_mut().zip(cosines.iter_mut()).zip(q) {
            (*s, *c) = sin_cos(x);
        }
        return (sines, cosines);
    }
    let batches = q.chunks(LANES).zip(sines.chunks_mut(LANES).zip(cosines.chunks_mut(LANES)));
    for (x, (s, c)) in batches {
        let mut lanes = [0.0; LANES];
        lanes.iter_mut().zip(x).for_each(|(l, &x)| *l = x);
        let (bs, bc) = batch(&lanes);
        s.iter_mut().zip(&bs).for_each(|(s, &v)| *s = v);
        c.iter_mut().zip(&bc).for_each(|(c, &v)| *c = v);
    }
    (sines, cosines)
}

/// One batch of [`sin_cos_all`], every lane reducible.
#[inline(always)]
fn batch(x: &[f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
    let (mut sines, mut cosines) = ([0.0; LANES], [0.0; LANES]);
    for ((sine, cosine), &x) in sines.iter_mut().zip(cosines.iter_mut()).zip(x) {
        let shifted = x * INV_PIO2 + TO_INT;
        let k = shifted - TO_INT;
        let r = (x - k * PIO2_1) - k * PIO2_1T;
        let (s, c) = (kernel_sin(r).to_bits(), kernel_cos(r).to_bits());
        // `shifted` is 2⁵² + 2⁵¹ + k in a binade of unit spacing: its low bits are k's.
        let bits = shifted.to_bits();
        let swap = 0_u64.wrapping_sub(bits & 1);
        let (a, b) = ((s & !swap) | (c & swap), (c & !swap) | (s & swap));
        *sine = f64::from_bits(a ^ ((bits & 2) << 62));
        *cosine = f64::from_bits(b ^ ((bits.wrapping_add(1) & 2) << 62));
    }
    (sines, cosines)
}

/// sin r for |r| ≤ π/4 (fdlibm `__kernel_sin` with no tail).
#[inline]
fn kernel_sin(x: f64) -> f64 {
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_34e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    x + z * x * (S1 + z * r)
}

/// cos r for |r| ≤ π/4 (fdlibm `__kernel_cos` with no tail).
#[inline]
fn kernel_cos(x: f64) -> f64 {
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_78e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_90e-9;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + z * r)
}

/// tan(π/8): above it `atan t = π/4 + atan((t − 1)/(t + 1))`.
const TAN_PI_8: f64 = 0.414_213_562_373_095_1;
/// π/4 in two parts.
const PIO4_HI: f64 = core::f64::consts::FRAC_PI_4;
const PIO4_LO: f64 = 3.061_616_997_868_383_017_93e-17;
/// π/2 in two parts.
const PIO2_HI: f64 = core::f64::consts::FRAC_PI_2;
const PIO2_LO: f64 = 6.123_233_995_736_766_035_87e-17;
/// π in two parts.
const PI_HI: f64 = core::f64::consts::PI;
const PI_LO: f64 = 1.224_646_799_147_353_207_2e-16;

/// `atan2(y, x)`.
#[inline]
pub(super) fn atan2(y: f64, x: f64) -> f64 {
    if !reducible(y, x) {
        return libm::atan2(y, x);
    }
    atan2_reducible(y, x)
}

/// `atan2(y_k, x_k)` of every pair: the values of [`atan2`], computed in batches of
/// [`LANES`] with no branch inside a batch (if a pair is one [`atan2`] passes to libm,
/// all are computed one at a time), so the compiler keeps each batch, its division too,
/// in vector registers.
#[inline]
pub(super) fn atan2_all<const N: usize>(y: &[f64; N], x: &[f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    let fast = (y.iter().zip(x)).fold(true, |ok, (&y, &x)| ok & reducible(y, x));
    if !fast {
        for (o, (&y, &x)) in out.iter_mut().zip(y.iter().zip(x)) {
            *o = atan2(y, x);
        }
        return out;
    }
    let (ys, y_rest) = y.as_chunks::<LANES>();
    let (xs, x_rest) = x.as_chunks::<LANES>();
    let (outs, out_rest) = out.as_chunks_mut::<LANES>();
    for (o, (y, x)) in outs.iter_mut().zip(ys.iter().zip(xs)) {
        *o = atan2_batch(y, x);
    }
    // The last, partial batch; unused lanes hold atan2(0, 1).
    let (mut ly, mut lx) = ([0.0; LANES], [1.0; LANES]);
    ly.iter_mut().zip(y_rest).for_each(|(l, &v)| *l = v);
    lx.iter_mut().zip(x_rest).for_each(|(l, &v)| *l = v);
    let last = atan2_batch(&ly, &lx);
    out_rest.iter_mut().zip(&last).for_each(|(o, &a)| *o = a);
    out
}

/// One batch of [`atan2_all`], every pair reducible.
#[inline(always)]
fn atan2_batch(y: &[f64; LANES], x: &[f64; LANES]) -> [f64; LANES] {
    let mut angles = [0.0; LANES];
    for (a, (&y, &x)) in angles.iter_mut().zip(y.iter().zip(x)) {
        *a = atan2_reducible(y, x);
    }
    angles
}

/// `if mask { a } else { b }` for a mask of all ones or all zeros, as bit operations
/// (what a vector register does).
#[inline(always)]
fn select(mask: u64, a: f64, b: f64) -> f64 {
    f64::from_bits((a.to_bits() & mask) | (b.to_bits() & !mask))
}

/// All ones if `condition`, else all zeros.
#[inline(always)]
fn mask(condition: bool) -> u64 {
    0_u64.wrapping_sub(u64::from(condition))
}

/// Whether [`atan2_reducible`] serves `(y, x)`: the larger magnitude positive and finite
/// (a NaN in the smaller propagates through it).
#[inline(always)]
fn reducible(y: f64, x: f64) -> bool {
    let (ax, ay) = (x.abs(), y.abs());
    let d = if ay > ax { ay } else { ax };
    d > 0.0 && d <= f64::MAX
}

/// `atan2(y, x)` for a pair [`reducible`] admits, with bit-mask selects only.
#[inline(always)]
fn atan2_reducible(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    // atan(n/d) with n ≤ d, reduced to |t| ≤ tan(π/8) by one division.
    let swap = mask(ay > ax);
    let (n, d) = (select(swap, ax, ay), select(swap, ay, ax));
    let reduce = mask(n > TAN_PI_8 * d);
    let p = select(reduce, n - d, n);
    let q = select(reduce, n + d, d);
    let (hi, lo) = (select(reduce, PIO4_HI, 0.0), select(reduce, PIO4_LO, 0.0));
    let t = p / q;
    let a = hi - ((t * atan_series(t) - lo) - t);
    let a = select(swap, (PIO2_HI - a) + PIO2_LO, a);
    let a = select(mask(x.is_sign_negative()), (PI_HI - a) + PI_LO, a);
    a.copysign(y)
}

/// `s` with `atan t = t − t s` for |t| ≤ 7/16 (fdlibm `atan`'s polynomial).
#[inline]
fn atan_series(t: f64) -> f64 {
    const AT: [f64; 11] = [
        3.333_333_333_333_293_180_27e-1,
        -1.999_999_999_987_648_324_76e-1,
        1.428_571_427_250_346_637_11e-1,
        -1.111_111_040_546_235_578_80e-1,
        9.090_887_133_436_506_561_96e-2,
        -7.691_876_205_044_829_994_95e-2,
        6.661_073_137_387_531_206_69e-2,
        -5.833_570_133_790_573_486_45e-2,
        4.976_877_994_615_932_360_17e-2,
        -3.653_157_274_421_691_552_70e-2,
        1.628_582_011_536_578_236_23e-2,
    ];
    let z = t * t;
    let w = z * z;
    let odd = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let even = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    odd + even
}

#[cfg(test)]
#[allow(
    clippy::indexing_slicing,
    clippy::panic,
    reason = "a test indexes its fixed inputs and fails by panicking"
)]
mod tests {
    use super::{atan2, sin_cos};

    /// The distance in ulps of the larger.
    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE))
    }

    #[test]
    fn sin_cos_agrees_with_libm() {
        let mut worst: f64 = 0.0;
        for k in -200_000..=200_000 {
            let x = f64::from(k) * 1.0e-4 * core::f64::consts::PI;
            let (s, c) = sin_cos(x);
            let (ls, lc) = libm::sincos(x);
            // Absolute error against the magnitude 1 of the functions.
            worst = worst.max((s - ls).abs()).max((c - lc).abs());
        }
        assert!(worst <= 4.0 * f64::EPSILON, "worst absolute error {worst:e}");
        for x in [1.0e-300, 1.0e-8, 0.5, 1.0e3, 5.0e5, 1.0e6, 1.0e20, -7.25] {
            let (s, c) = sin_cos(x);
            let (ls, lc) = libm::sincos(x);
            assert!(ulps(s, ls) <= 2.0 && ulps(c, lc) <= 2.0, "x = {x:e}");
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
    }

    #[test]
    fn the_batches_agree_with_one_at_a_time() {
        let q = [0.3, -2.9, 7.5, 1.0e-9, -0.0, 3.0e5, 12.0];
        let (s, c) = super::sin_cos_all(&q);
        for k in 0..q.len() {
            assert_eq!((s[k].to_bits(), c[k].to_bits()), {
                let (a, b) = sin_cos(q[k]);
                (a.to_bits(), b.to_bits())
            });
        }
        let far = [1.0, 1.0e7, f64::NAN];
        let (s, c) = super::sin_cos_all(&far);
        assert_eq!(s[1], libm::sin(1.0e7));
        assert_eq!(c[0], sin_cos(1.0).1);
        assert!(s[2].is_nan() && c[2].is_nan());
    }

    #[test]
    fn the_batched_arctangents_agree_with_one_at_a_time() {
        let y = [0.3, -2.9, 0.0, 1.0e-9, -0.0, 3.0e5, 12.0, f64::NAN, 1.0];
        let x = [-1.0, 0.2, -3.0, 1.0e-9, 4.0, -0.1, 0.0, 1.0, 0.0];
        let all = super::atan2_all(&y, &x);
        for k in 0..y.len() {
            let one = atan2(y[k], x[k]);
            assert!(all[k].to_bits() == one.to_bits() || (all[k].is_nan() && one.is_nan()));
        }
        let zeros = super::atan2_all(&[0.0, -0.0, 1.0], &[0.0, -1.0, 1.0]);
        assert_eq!(zeros, [libm::atan2(0.0, 0.0), libm::atan2(-0.0, -1.0), libm::atan2(1.0, 1.0)]);
    }

    #[test]
    fn atan2_agrees_with_libm() {
        let mut worst: f64 = 0.0;
        for i in -300..=300 {
            for j in -300..=300 {
                let (y, x) = (f64::from(i) * 0.37, f64::from(j) * 0.41 + 0.005 * f64::from(i));
                if y == 0.0 && x == 0.0 {
                    continue;
                }
                worst = worst.max(ulps(atan2(y, x), libm::atan2(y, x)));
            }
        }
        assert!(worst <= 2.0, "worst error {worst} ulps");
        for (y, x) in [
            (0.0, 0.0),
            (-0.0, -0.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, f64::INFINITY),
            (f64::INFINITY, f64::INFINITY),
            (1.0e-310, 1.0),
            (1.0, 1.0e-310),
            (1.0e308, -1.0e308),
        ] {
            let (a, b) = (atan2(y, x), libm::atan2(y, x));
            assert!(a.to_bits() == b.to_bits() || ulps(a, b) <= 2.0, "atan2({y:e}, {x:e})");
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
    }
}
