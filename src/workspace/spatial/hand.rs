//! The hand's position and its position Jacobian in one pass over the chain, what every
//! step of the witness search needs: the sines and cosines of all joints at once
//! ([`sin_cos_all`], four in a vector register), each frame composed once, the Jacobian's
//! columns from the frames on the way (`z_{k−1} × (p − o_{k−1})`). The same chain and
//! the same products as [`Reference`](crate::Reference)'s `frames`, so the same hand to
//! rounding; about a third of the work of its `hand_pose` and `jacobian` called in turn.

use nalgebra::{SMatrix, Vector3};

use crate::chain::{Chain, Frame};
use crate::math::sin_cos_all;
use crate::traits::Config;

/// A chain's frames, ready for [`Hand::at`].
#[derive(Clone, Debug)]
pub(crate) struct Hand<const N: usize> {
    base: Frame,
    fixed: [Frame; N],
}

/// `a · b` of two row-major rotations.
#[inline(always)]
fn times(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    core::array::from_fn(|r| {
        core::array::from_fn(|c| a[r][0] * b[0][c] + a[r][1] * b[1][c] + a[r][2] * b[2][c])
    })
}

impl<const N: usize> Hand<N> {
    /// The frames of `chain`.
    pub(crate) fn new(chain: &Chain<N>) -> Self {
        Hand {
            base: chain.base,
            fixed: core::array::from_fn(|k| chain.links[k].fixed),
        }
    }

    /// The hand's position in the base frame's parent (as `hand_pose`), and, when
    /// `jacobian` is given, the position rows of the Jacobian written into it.
    #[inline]
    pub(crate) fn at(
        &self,
        q: &Config<N>,
        jacobian: Option<&mut SMatrix<f64, 3, N>>,
    ) -> Vector3<f64> {
        let (sines, cosines) = sin_cos_all(&q.data.0[0]);
        let mut rotation = self.base.rotation;
        let mut origin = self.base.translation;
        // Joint k + 1 turns about z of frame k, through its origin: kept for the columns.
        let mut axes = [[0.0; 3]; N];
        let mut origins = [[0.0; 3]; N];
        for k in 0..N {
            axes[k] = [rotation[0][2], rotation[1][2], rotation[2][2]];
            origins[k] = origin;
            let (s, c) = (sines[k], cosines[k]);
            // rotation · RotZ(q_k): the first two columns turn, the third stays.
            let turned: [[f64; 3]; 3] = core::array::from_fn(|r| {
                let [x, y, z] = rotation[r];
                [x * c + y * s, y * c - x * s, z]
            });
            let t = self.fixed[k].translation;
            for (o, row) in origin.iter_mut().zip(&turned) {
                *o += row[0] * t[0] + row[1] * t[1] + row[2] * t[2];
            }
            if k + 1 < N {
                rotation = times(&turned, &self.fixed[k].rotation); // the hand's is not needed
            }
        }
        let hand = Vector3::from(origin);
        if let Some(j) = jacobian {
            for k in 0..N {
                let axis = Vector3::from(axes[k]);
                let arm = hand - Vector3::from(origins[k]);
                j.set_column(k, &axis.cross(&arm));
            }
        }
        hand
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Reference;
    use crate::chain::{JointLimits, Link};
    use crate::traits::Kinematics;

    #[test]
    fn the_hand_and_its_jacobian_are_the_references() {
        let link = |a: f64, d: f64, alpha: f64, offset: f64| Link {
            fixed: Frame::dh(
                a,
                d,
                (alpha.cos(), alpha.sin()),
                (offset.cos(), offset.sin()),
            ),
            mass: 1.0,
            com: [0.0; 3],
            inertia: [[0.0; 3]; 3],
            limits: JointLimits::Free,
            friction: 0.0,
        };
        let base = Frame::dh(0.1, 0.3, (0.6, 0.8), (0.0, 1.0));
        let links = [
            link(0.0, 0.5, 1.2, 0.0),
            link(0.7, 0.1, -0.4, 0.3),
            link(0.4, -0.2, 2.0, -1.0),
            link(0.0, 0.3, 0.9, 0.5),
        ];
        let chain = Chain {
            base,
            links,
            gravity_up: [0.0, 0.0, 9.81],
        };
        let reference = Reference::new("four joints", chain);
        let hand = Hand::new(&chain);
        for k in 0..20 {
            let q = Config::<4>::from_fn(|j, _| ((k * 4 + j) as f64 * 0.77).sin() * 3.0);
            let mut j = SMatrix::<f64, 3, 4>::zeros();
            let p = hand.at(&q, Some(&mut j));
            let expected = reference.jacobian(&q);
            assert!((p - reference.hand_pose(&q).position).norm() < 1e-12);
            assert!((j - expected.fixed_rows::<3>(0)).amax() < 1e-12);
        }
    }
}
