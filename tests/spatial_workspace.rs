//! Post-failure workspaces of spatial arms (issue 22): Fig. 4's areas from the spatial
//! code on the planar arm's section `z = 0`, every region holding only centres the arm
//! reaches (checked against the planar arm's closed forms, and for the K-1207i at lock
//! values the intersection never sampled), the convergence table, one target's
//! reachability, and options refused.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::f64::consts::PI;
use std::sync::LazyLock;

use swingarm::Joint;
use swingarm::workspace::spatial::{
    AssembleError, Convergence, Hold, Plan, ReachOptions, SpatialOptions, SpatialWorkspaces,
    Voxels, convergence, reach, spatial_workspaces, witness,
};
use swingarm::workspace::{Kind, WorkspaceError};
use swingarm_generated::{K1207i, Planar3R};

/// Slack of a closed-form membership test (m): centres exactly on a boundary.
const SLACK: f64 = 1e-9;

/// The planar arm's sections at 5 cm.
static PLANAR: LazyLock<SpatialWorkspaces> = LazyLock::new(|| {
    let options = SpatialOptions {
        voxel: 0.05,
        section: true,
        ..SpatialOptions::default()
    };
    match spatial_workspaces(&Planar3R, &options) {
        Ok(found) => found,
        Err(error) => panic!("the planar arm's section: {error}"),
    }
});

/// The K-1207i at 20 cm.
static K1207I: LazyLock<SpatialWorkspaces> = LazyLock::new(|| {
    let options = SpatialOptions {
        voxel: 0.2,
        ..SpatialOptions::default()
    };
    match spatial_workspaces(&K1207i, &options) {
        Ok(found) => found,
        Err(error) => panic!("the K-1207i: {error}"),
    }
});

fn centres(v: &Voxels) -> Vec<[f64; 3]> {
    v.cells().map(|c| v.centre(c)).collect()
}

/// Fig. 4's caption: 7.7, 0.0 and 19.8 m² for any joint (7.678, 0.0, 19.835 from the
/// closed forms of `workspace`), within the resolution's error: the boundary voxels'
/// area, where a centre count can err.
#[test]
fn fig4_any_joint_areas_from_the_spatial_code_on_the_planar_section() {
    for (kind, fig4) in [
        (Kind::FreeSwinging, 7.678),
        (Kind::Locking, 0.0),
        (Kind::Switching, 19.835),
    ] {
        let region = PLANAR.any(kind);
        let error = region.boundary() as f64 * region.unit();
        let area = region.measure();
        println!("{kind}: {area:.3} m² (Fig. 4: {fig4}), resolution error {error:.3} m²");
        assert!(
            (area - fig4).abs() <= error,
            "{kind}: {area} m², Fig. 4 {fig4} m², resolution error {error}"
        );
    }
}

/// The distance from `p` to the arc `(cos ℓ, sin ℓ)`, `ℓ ∈ [lower, upper]`.
fn to_arc(p: [f64; 3], lower: f64, upper: f64) -> f64 {
    let angle = p[1].atan2(p[0]);
    let turned = angle + 2.0 * PI * ((lower - angle) / (2.0 * PI)).ceil();
    if turned <= upper {
        return ((p[0] * p[0] + p[1] * p[1]).sqrt() - 1.0).abs();
    }
    [lower, upper]
        .map(|l| ((p[0] - l.cos()).powi(2) + (p[1] - l.sin()).powi(2)).sqrt())
        .into_iter()
        .fold(f64::INFINITY, f64::min)
}

/// The guarantee carried over from the planar code: every centre a region holds, the arm
/// reaches. The planar arm's closed forms: locked anywhere, joint 1 leaves the unit disk;
/// switching, the radius-two disks about the arc of `K_1` (Sec. 6.1.1); free-swinging,
/// joint 3 hangs link 3 straight down, so the hand covers the radius-two disk about
/// `(0, −1)`. Each region is an under-estimate; it misses no more than the eroded rim of
/// the intersection, or the boundary voxels of the others.
#[test]
fn planar_regions_hold_only_centres_the_arm_reaches() {
    let joints = &PLANAR.joints;
    let norm = |p: [f64; 3]| (p[0] * p[0] + p[1] * p[1]).sqrt();
    let locked = &joints[0].locking;
    assert!(centres(locked).iter().all(|&p| norm(p) <= 1.0 + SLACK));
    let rim = 1.0 - joints[0].margin;
    let inner = PI * rim * rim;
    assert!(locked.measure() >= inner - locked.boundary() as f64 * locked.unit());
    assert!(locked.measure() <= PI);
    let (lower, upper) = joints[0].segments[0];
    assert!((lower - (0.75f64.atan() - PI)).abs() < 1e-6 && (upper + 0.75f64.atan()).abs() < 1e-6);
    let switching = &joints[0].switching;
    assert!(
        centres(switching)
            .iter()
            .all(|&p| to_arc(p, lower, upper) <= 2.0 + SLACK)
    );
    let free = &joints[2].free_swinging;
    let hung = |p: [f64; 3]| (p[0] * p[0] + (p[1] + 1.0) * (p[1] + 1.0)).sqrt();
    assert!(centres(free).iter().all(|&p| hung(p) <= 2.0 + SLACK));
    let error = free.boundary() as f64 * free.unit();
    assert!(
        (free.measure() - 4.0 * PI).abs() <= error,
        "{}",
        free.measure()
    );
    // Locked at any one value, joint 1 leaves the radius-two disk about link 1's end.
    for at in &joints[0].per_lock {
        assert!((at.measure - 4.0 * PI).abs() <= 0.01 * 4.0 * PI, "{at:?}");
    }
    // Joints 2 and 3 are guaranteed only a circle, which holds no area.
    assert_eq!(
        (joints[1].locking.count(), joints[2].locking.count()),
        (0, 0)
    );
}

/// The locking intersection samples the lock values; between them its erosion keeps it
/// safe. Every voxel it holds must be reached at lock values it never sampled.
#[test]
fn k1207i_locking_voxels_are_reached_at_unsampled_lock_values() {
    let mut checked = 0;
    for (k, found) in K1207I.joints.iter().enumerate() {
        let Some(joint) = Joint::<7>::new(k + 1) else {
            panic!("seven joints")
        };
        let all = centres(&found.locking);
        let picked = all.iter().step_by(all.len().div_ceil(8).max(1));
        let (lower, upper) = found.lock_range;
        for (n, &p) in picked.enumerate() {
            for m in 0..3 {
                // Irrational fractions of the range: never a sampled lock value.
                let at = lower + (upper - lower) * ((n * 3 + m) as f64 * 0.618_034 + 0.1).fract();
                let seed = (k * 1000 + n * 10 + m) as u64;
                assert!(
                    witness(&K1207i, joint, Hold::Locked(at), p, 512, seed).is_some(),
                    "joint {}: {p:?} not reached locked at {at}",
                    k + 1
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 30, "{checked} checks");
}

/// The K-1207i's regions are nested as the definitions nest them: the guaranteed region
/// within switching, any joint within every joint.
#[test]
fn k1207i_regions_nest() {
    for j in &K1207I.joints {
        assert_eq!(
            j.locking.outside(&j.switching),
            Some(0),
            "joint {}",
            j.joint
        );
        assert_eq!(
            j.free_swinging.outside(&j.switching),
            Some(0),
            "joint {}",
            j.joint
        );
        println!(
            "joint {}: locking {:.3}, free-swinging {:.3}, switching {:.3} m³",
            j.joint,
            j.locking.measure(),
            j.free_swinging.measure(),
            j.switching.measure()
        );
        for kind in Kind::ALL {
            assert_eq!(K1207I.any(kind).outside(j.get(kind)), Some(0));
        }
    }
    // Joint 7's swing angle is undefined everywhere (Eq. 7): no free-swinging region, and
    // switching is locking.
    let seventh = &K1207I.joints[6];
    assert_eq!(seventh.free_swinging.count(), 0);
    assert!(seventh.segments.is_empty() && seventh.switching == seventh.locking);
    assert!(K1207I.any(Kind::Switching).count() > 0);
}

/// The convergence table of the planar section at 20, 10 and 5 cm: the guaranteed
/// locking region grows towards the unit disk from below as its margin shrinks, and the
/// error estimate is the last change.
#[test]
fn convergence_of_the_planar_section() {
    let options = SpatialOptions {
        voxel: 0.2,
        section: true,
        ..SpatialOptions::default()
    };
    let table = match convergence(&Planar3R, &options, 3) {
        Ok(table) => table,
        Err(error) => panic!("{error}"),
    };
    for row in &table.rows {
        println!("h {:.3}: any {:?}", row.voxel, row.any);
    }
    let locked: Vec<f64> = table.rows.iter().map(|r| r.joints[1][0]).collect();
    assert!(
        locked[0] < locked[1] && locked[1] < locked[2] && locked[2] < PI,
        "{locked:?}"
    );
    let switching = |r: usize| table.rows[r].any[2];
    let (last, previous) = (switching(2) - switching(1), switching(1) - switching(0));
    let expected = Convergence::estimate(last, Some(previous));
    assert!(table.error.any[2] == expected && expected >= last.abs());
    assert!(table.error.any[2] < 0.05 * 19.835);
}

/// The error estimate of a convergence table: a first-order series leaves its last
/// change, a slower one the rest of its geometric series, one that does not shrink has
/// no estimate.
#[test]
fn the_error_estimate_follows_the_observed_ratio() {
    let check = |last: f64, previous: Option<f64>, expected: f64| {
        let got = Convergence::estimate(last, previous);
        assert!(
            (got - expected).abs() <= 1e-12 * expected.abs() || got == expected,
            "{last} after {previous:?}: {got}, not {expected}"
        );
    };
    check(0.5, Some(1.0), 0.5); // first order: as much again is left
    check(-0.25, Some(-1.0), 0.25); // faster: at least the last change
    check(0.6, Some(1.0), 0.9); // r = 0.6: 0.6 · 0.6 / 0.4
    check(0.3, Some(-1.0), 0.3); // changes of both signs: the last change
    check(0.3, None, 0.3); // two resolutions
    check(1.0, Some(1.0), f64::INFINITY); // not shrinking: not converged
}

/// Sec. 6.1.2's target `(−2.5, 0)` after joint 1 fails: locked, only `q_1` with
/// `cos q_1 ≤ −13/20` reaches it; by switching, the part of that within `K_1`. A target
/// beyond the reach is unreachable, and the nearest point is on the rim.
#[test]
fn reach_of_one_target() {
    let Some(joint) = Joint::<3>::new(1) else {
        panic!("three joints")
    };
    let options = ReachOptions::default();
    let found = match reach(&Planar3R, joint, [-2.5, 0.0, 0.0], &options) {
        Ok(found) => found,
        Err(error) => panic!("{error}"),
    };
    let edge = (-13.0f64 / 20.0).acos();
    assert!(found.reachable() && !found.every_lock);
    assert_eq!(found.locked.len(), 2, "{:?}", found.locked);
    let step = found.lock_step;
    let (low, high) = (&found.locked[0], &found.locked[1]);
    assert!((low.lower + PI).abs() < 1e-12 && (low.upper + edge).abs() <= step);
    assert!((high.lower - edge).abs() <= step && (high.upper - PI).abs() < 1e-12);
    let Some(q) = found.switching else {
        panic!("switching reaches it")
    };
    assert!(
        0.75f64.atan() - PI <= q[0] && q[0].cos() <= -0.65 + 1e-9,
        "{q:?}"
    );
    let far = match reach(&Planar3R, joint, [4.0, 0.0, 0.0], &options) {
        Ok(found) => found,
        Err(error) => panic!("{error}"),
    };
    assert!(!far.reachable());
    let Some((nearest, _)) = far.nearest else {
        panic!("a nearest point")
    };
    // The switching region's nearest point to (4, 0): on the rim, |p| = 3 at the end of
    // K_1 nearest the x axis, ℓ = −atan(3/4): (cos ℓ, sin ℓ) + 2·(unit towards (4, 0)).
    let end: [f64; 2] = [0.8, -0.6];
    let towards = [4.0 - end[0], 0.0 - end[1]];
    let length = (towards[0] * towards[0] + towards[1] * towards[1]).sqrt();
    let expected = [
        end[0] + 2.0 * towards[0] / length,
        end[1] + 2.0 * towards[1] / length,
    ];
    let miss = ((nearest[0] - expected[0]).powi(2) + (nearest[1] - expected[1]).powi(2)).sqrt();
    assert!(miss < 1e-3, "{nearest:?} vs {expected:?}");
}

#[test]
fn options_out_of_range_are_refused() {
    let refused = |options: SpatialOptions| spatial_workspaces(&K1207i, &options).err();
    let base = SpatialOptions::default();
    assert!(matches!(
        refused(SpatialOptions {
            voxel: 0.005,
            ..base
        }),
        Some(WorkspaceError::Budget {
            quantity: "voxels",
            ..
        })
    ));
    for bad in [
        SpatialOptions {
            voxel: f64::NAN,
            ..base
        },
        SpatialOptions {
            voxel: -1.0,
            ..base
        },
        SpatialOptions {
            locks: Some(1),
            ..base
        },
        SpatialOptions { starts: 0, ..base },
        SpatialOptions {
            reported: 65,
            ..base
        },
    ] {
        assert!(
            matches!(refused(bad), Some(WorkspaceError::Parameter(_))),
            "{bad:?}"
        );
    }
    let Some(joint) = Joint::<7>::new(1) else {
        panic!("seven joints")
    };
    let far = reach(
        &K1207i,
        joint,
        [f64::NAN, 0.0, 0.0],
        &ReachOptions::default(),
    );
    assert!(matches!(far, Err(WorkspaceError::Parameter(_))));
}

/// Issue 22 §5: the computation's units in 4 shards, each run alone and in another
/// order, assemble into exactly the single run's workspaces; a shard missing or given
/// twice is refused.
#[test]
fn four_shards_assemble_into_the_single_run() {
    let options = SpatialOptions {
        voxel: 0.1,
        section: true,
        ..SpatialOptions::default()
    };
    let single = match spatial_workspaces(&Planar3R, &options) {
        Ok(found) => found,
        Err(error) => panic!("{error}"),
    };
    let plan = match Plan::new(&Planar3R, &options) {
        Ok(plan) => plan,
        Err(error) => panic!("{error}"),
    };
    let shards: Vec<_> = (0..4)
        .rev()
        .map(|k| plan.run(&plan.shard(k, 4), &|_| {}))
        .collect();
    assert_eq!(
        shards.iter().map(Vec::len).sum::<usize>(),
        plan.units().len()
    );
    let all: Vec<_> = shards.iter().flatten().cloned().collect();
    match plan.assemble(all.clone()) {
        Ok(merged) => assert!(
            merged == single,
            "the merged shards differ from the single run"
        ),
        Err(error) => panic!("{error}"),
    }
    let missing: Vec<_> = shards[1..].iter().flatten().cloned().collect();
    assert!(matches!(
        plan.assemble(missing),
        Err(AssembleError::Missing { .. })
    ));
    let mut twice = all;
    twice.push(twice[0].clone());
    assert!(matches!(plan.assemble(twice), Err(AssembleError::Twice(_))));
}
