//! The free-swinging workspace of one joint: the hand positions of the configurations
//! where gravity holds the failed joint (`θ̂_i = 0`), as the image of the healthy joints.
//!
//! Since `∂θ̂_i/∂q_i = −1` (Sec. 3.2), a free-swinging joint settles at
//! `q_i = θ̂_i|_{q_i=0}` wherever the healthy joints are: what
//! [`FailureKinematics::settle`] does from `q_i = 0`, with Eq. 7 told apart. Two healthy
//! joints are sampled over a turn each on a periodic grid; the settled hand positions of
//! neighbouring samples span two triangles, and every cell whose centre a triangle covers
//! is set. That is the image of the piecewise-linear interpolant of the map, which has
//! no holes; near a fold of the map it falls short of the true image by at most the
//! map's second-order term over one sample step. Arms with more than two healthy joints
//! sweep the others over `sweep` values each and take the union, which can also fall
//! short between swept values, by at most how far the settled hand moves over half a
//! swept step. Configurations where the swing angle is undefined (Eq. 7, no gravity
//! torque on the joint) hold nothing.
//!
//! [`FailureKinematics::settle`]: crate::failure::FailureKinematics::settle

use core::f64::consts::{PI, TAU};

use super::Grid;
use crate::chain::Frame;
use crate::joint::Joint;
use crate::swing::Swing;
use crate::traits::{Config, Kinematics, SwingAngles};

/// A point of the world in the plane of frame 0.
fn in_plane(base: &Frame, p: [f64; 3]) -> [f64; 2] {
    let d = [
        p[0] - base.translation[0],
        p[1] - base.translation[1],
        p[2] - base.translation[2],
    ];
    let r = base.rotation;
    // Rᵀ·d, the first two rows.
    [
        r[0][0] * d[0] + r[1][0] * d[1] + r[2][0] * d[2],
        r[0][1] * d[0] + r[1][1] * d[1] + r[2][1] * d[2],
    ]
}

/// Sets the cells of `joint`'s free-swinging workspace in `grid`, sampling each of the
/// two first healthy joints `samples` times a turn and every further one `sweep` times.
pub(super) fn fill<A, const N: usize>(
    arm: &A,
    joint: Joint<N>,
    grid: &mut Grid,
    samples: usize,
    sweep: usize,
) where
    A: Kinematics<N> + SwingAngles<N>,
{
    let failed = joint.index();
    let healthy: Vec<usize> = (0..N).filter(|&k| k != failed).collect();
    let [u, v, swept @ ..] = healthy.as_slice() else {
        return; // one healthy joint or none: a curve or a point, no area
    };
    let base = arm.chain().base;
    let step = TAU / samples as f64;
    let mut q = Config::<N>::zeros();
    let mut points: Vec<Option<[f64; 2]>> = vec![None; samples * samples];
    let mut odometer = vec![0usize; swept.len()];
    loop {
        for (&k, &n) in swept.iter().zip(&odometer) {
            q[k] = -PI + TAU * n as f64 / sweep as f64;
        }
        for a in 0..samples {
            for b in 0..samples {
                q[*u] = -PI + step * a as f64;
                q[*v] = -PI + step * b as f64;
                q[failed] = 0.0;
                let settled = match arm.swing_angle(joint, &q) {
                    Swing::Regular { angle, .. } if angle.is_finite() => Some(angle),
                    Swing::Inverted => Some(PI),
                    _ => None, // Eq. 7, or no finite answer: holds nothing
                };
                points[a * samples + b] = settled.map(|angle| {
                    q[failed] = angle; // settled: θ̂_i = 0
                    let p = arm.hand_pose(&q).position;
                    in_plane(&base, [p.x, p.y, p.z])
                });
            }
        }
        for a in 0..samples {
            for b in 0..samples {
                let at = |da: usize, db: usize| {
                    points[(a + da) % samples * samples + (b + db) % samples]
                };
                if let (Some(p00), Some(p10), Some(p11), Some(p01)) =
                    (at(0, 0), at(1, 0), at(1, 1), at(0, 1))
                {
                    grid.fill_triangle(p00, p10, p11);
                    grid.fill_triangle(p00, p11, p01);
                }
            }
        }
        // The next combination of swept values, or done.
        let Some(digit) = odometer.iter().position(|&n| n + 1 < sweep) else {
            return;
        };
        odometer[digit] += 1;
        odometer[..digit].fill(0);
    }
}
