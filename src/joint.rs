//! Joint numbers: 1-based where a user sees them, as in the paper; 0-based inside code.

use core::fmt;

use nalgebra::{SMatrix, SVector};

/// One joint of an arm with `N` joints. Holding a `Joint<N>` proves the joint exists,
/// so indexing with it never fails.
///
/// ```
/// use swingarm::Joint;
/// let j = Joint::<7>::new(2).expect("the K-1207i has a joint 2");
/// assert_eq!((j.number(), j.index()), (2, 1));
/// assert!(Joint::<7>::new(0).is_none() && Joint::<7>::new(8).is_none());
/// assert_eq!(j.to_string(), "joint 2");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Joint<const N: usize> {
    index: usize,
}

impl<const N: usize> Joint<N> {
    /// The joint numbered `number`, counting from 1 at the base; `None` outside `1..=N`.
    pub const fn new(number: usize) -> Option<Self> {
        if number >= 1 && number <= N {
            Some(Joint { index: number - 1 })
        } else {
            None
        }
    }

    /// The joint at zero-based `index`; `None` outside `0..N`.
    pub const fn from_index(index: usize) -> Option<Self> {
        if index < N {
            Some(Joint { index })
        } else {
            None
        }
    }

    /// The paper's number of this joint, `1..=N`.
    pub const fn number(self) -> usize {
        self.index + 1
    }

    /// The zero-based index of this joint, `0..N`.
    pub const fn index(self) -> usize {
        self.index
    }

    /// An array holding `f(joint)` for every joint, base to hand.
    pub fn each<T>(mut f: impl FnMut(Self) -> T) -> [T; N] {
        core::array::from_fn(|index| f(Joint { index }))
    }

    /// Every joint, base to hand.
    pub fn all() -> impl DoubleEndedIterator<Item = Self> + ExactSizeIterator + Clone {
        (0..N).map(|index| Joint { index })
    }
}

/// Per-joint entries, read and written through a `Joint<N>`: in bounds by construction,
/// so control-rate code indexes without a check that could panic. This is the one place
/// the runtime indexes by a number clippy cannot bound.
#[allow(
    clippy::indexing_slicing,
    reason = "a Joint<N>'s index is below N: its field is private and every constructor checks"
)]
impl<const N: usize> Joint<N> {
    /// This joint's entry of a per-joint array.
    pub fn of<T>(self, entries: &[T; N]) -> &T {
        &entries[self.index]
    }

    /// This joint's entry of a per-joint array, to change.
    pub fn of_mut<T>(self, entries: &mut [T; N]) -> &mut T {
        &mut entries[self.index]
    }

    /// This joint's entry of a per-joint vector (a configuration, rates, a gradient).
    pub fn entry(self, v: &SVector<f64, N>) -> f64 {
        v[self.index]
    }

    /// This joint's entry of a per-joint vector, to change.
    pub fn entry_mut(self, v: &mut SVector<f64, N>) -> &mut f64 {
        &mut v[self.index]
    }

    /// Entry `(self, column)` of a joint-by-joint matrix (a weight, a mass matrix, a
    /// Hessian).
    pub fn pair(self, column: Joint<N>, m: &SMatrix<f64, N, N>) -> f64 {
        m[(self.index, column.index)]
    }

    /// Entry `(self, column)` of a joint-by-joint matrix, to change.
    pub fn pair_mut(self, column: Joint<N>, m: &mut SMatrix<f64, N, N>) -> &mut f64 {
        &mut m[(self.index, column.index)]
    }
}

impl<const N: usize> fmt::Display for Joint<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "joint {}", self.number())
    }
}
