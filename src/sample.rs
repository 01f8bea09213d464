//! A small deterministic generator (SplitMix64) for reproducible sampling: the range
//! finder samples with it, and tests draw configurations with it, so a failure names a
//! seed and repeats.

use crate::chain::JointLimits;
use crate::traits::Config;

/// SplitMix64 (Steele, Lea and Flood, 2014): one 64-bit state, one output per step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sampler(u64);

impl Sampler {
    /// A generator for `seed`.
    pub const fn new(seed: u64) -> Self {
        Sampler(seed)
    }

    /// The next 64 bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in `[0, 1)`, from the top 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform number in `[lower, upper)`.
    pub fn between(&mut self, lower: f64, upper: f64) -> f64 {
        lower + (upper - lower) * self.unit()
    }

    /// A configuration uniform within `limits` (a free joint in `[−π, π)`).
    pub fn config<const N: usize>(&mut self, limits: &[JointLimits; N]) -> Config<N> {
        Config::from_iterator(limits.iter().map(|limits| match *limits {
            JointLimits::Free => self.between(-core::f64::consts::PI, core::f64::consts::PI),
            JointLimits::Range { lower, upper } => self.between(lower, upper),
        }))
    }
}
