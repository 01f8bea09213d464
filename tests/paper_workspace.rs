//! Guaranteed post-failure workspaces of the planar arm (Sec. 6.1.1, Fig. 4): the
//! caption's areas for any joint, the single-joint cases that have closed forms, the
//! same result from generated code and the numeric reference, and arms refused.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;

use std::f64::consts::PI;
use std::sync::LazyLock;

use swingarm::workspace::{Kind, Region, WorkspaceError, WorkspaceOptions, Workspaces, workspaces};
use swingarm::{Arm, Chain, Frame, JointLimits, Reference};
use swingarm_generated::{K1207i, Planar3R};

/// 1200 cells a side (5 mm) and 360 samples a turn (1°). At this resolution the
/// regions with closed forms below (π, 4π, 9π) come within 0.05 % of them, and every
/// area within 0.05 % of its value at 4800 cells and 2880 samples (1.25 mm, 0.125°):
/// so 0.5 % is ten times the error of the method.
const FINE: WorkspaceOptions = WorkspaceOptions {
    cells: 1200,
    samples: 360,
    sweep: 1,
    ranges: swingarm::ranges::RangeOptions {
        samples: 4096,
        starts: 8,
        seed: 0x5a17_a2e5,
    },
};

/// Relative tolerance of an area at [`FINE`].
const TOLERANCE: f64 = 5e-3;

static PLANAR: LazyLock<Workspaces> = LazyLock::new(|| match workspaces(&Planar3R, &FINE) {
    Ok(found) => {
        for kind in Kind::ALL {
            let areas: Vec<String> = found
                .get(kind)
                .joints
                .iter()
                .map(|r| format!("{:.4}", r.area))
                .collect();
            println!(
                "{kind}: joints [{}], any {:.4} m²",
                areas.join(", "),
                found.get(kind).any.area
            );
        }
        found
    }
    Err(error) => panic!("the planar arm is planar: {error}"),
});

fn assert_area(what: &str, region: &Region, expected: f64) {
    let relative = (region.area - expected).abs() / expected;
    assert!(
        relative <= TOLERANCE,
        "{what}: {} m², expected {expected} m² within {TOLERANCE}",
        region.area
    );
}

/// Cells of `inner` outside `outer`, which must share its raster.
fn outside(inner: &Region, outer: &Region) -> usize {
    inner
        .grid
        .outside(&outer.grid)
        .unwrap_or_else(|| panic!("regions of one computation share their raster"))
}

#[test]
fn fig4_areas_for_any_joint() {
    // Fig. 4's caption: free-swinging 7.7 m², locking 0.0 m², switching 19.8 m² for any
    // joint. Sec. 6.1.1 prints K_1 = [atan(3/4) − π, −atan(−3/4)]; the upper end is a
    // misprint: physics (the arm hangs below joint one) and the 19.8 m² give −atan(3/4),
    // which is what joint_ranges finds and what this uses.
    let found = &*PLANAR;
    let (free, locked, switching) = (
        &found.free_swinging.any,
        &found.locking.any,
        &found.switching.any,
    );
    assert_eq!(format!("{:.1}", free.area), "7.7", "Fig. 4, free-swinging");
    assert_eq!(format!("{:.1}", locked.area), "0.0", "Fig. 4, locking");
    assert_eq!(
        format!("{:.1}", switching.area),
        "19.8",
        "Fig. 4, switching"
    );
    // The areas to three decimals (from 4800 cells, 2880 samples).
    assert_area("Fig. 4, free-swinging, any joint", free, 7.678);
    assert_area("Fig. 4, switching, any joint", switching, 19.835);
    assert_eq!(locked.area, 0.0, "Fig. 4, locking: a circle has no area");
}

#[test]
fn fig4_single_joint_cases() {
    let found = &*PLANAR;
    // Locking joint 1 anywhere: the disk of radius 2 about every point of the unit
    // circle holds the unit disk and no more.
    assert_area("locking joint 1", &found.locking.joints[0], PI);
    // Locking joint 2 (or 3) anywhere: folded double it reaches only the unit circle.
    for k in [1, 2] {
        assert_eq!(found.locking.joints[k].area, 0.0, "locking joint {}", k + 1);
    }
    // Switching joints 2 and 3: K_2 and K_3 are whole turns (Eqs. 45–46 never vanish),
    // so the whole disk of radius 3.
    for k in [1, 2] {
        assert_area(
            &format!("switching joint {}", k + 1),
            &found.switching.joints[k],
            9.0 * PI,
        );
    }
    // ... which holds joint 1's: the any-joint switching region is joint 1's, exactly.
    assert_eq!(found.switching.any.grid, found.switching.joints[0].grid);
    // Joint 3 swinging freely hangs straight down from the end of link 2, anywhere in
    // the disk of radius 2: the disk of radius 2 about (0, −1).
    assert_area(
        "free-swinging joint 3",
        &found.free_swinging.joints[2],
        4.0 * PI,
    );
    // Locking at any ℓ and hanging free (ℓ ∈ K_i) are both within switching; only
    // cells on a boundary may differ.
    for k in 0..3 {
        for (kind, region) in [
            (Kind::Locking, &found.locking.joints[k]),
            (Kind::FreeSwinging, &found.free_swinging.joints[k]),
        ] {
            let stray = outside(region, &found.switching.joints[k]);
            assert!(
                stray <= 40,
                "{kind}, joint {}: {stray} cells outside switching",
                k + 1
            );
        }
    }
}

/// Areas and rasters from two arms that describe one mechanism agree to a few cells on
/// a boundary (the two evaluate the same functions to about 1e-10).
fn assert_same(what: &str, a: &Workspaces, b: &Workspaces) {
    for kind in Kind::ALL {
        let pairs = a
            .get(kind)
            .joints
            .iter()
            .zip(&b.get(kind).joints)
            .chain([(&a.get(kind).any, &b.get(kind).any)]);
        for (n, (x, y)) in pairs.enumerate() {
            let differ = outside(x, y) + outside(y, x);
            assert!(
                differ <= 2,
                "{what}, {kind}, region {}: {} vs {} m², {differ} cells differ",
                n + 1,
                x.area,
                y.area
            );
        }
    }
}

/// 10 mm cells and 3° samples, for the comparisons.
const COARSE: WorkspaceOptions = WorkspaceOptions {
    cells: 300,
    samples: 120,
    ..FINE
};

fn computed<const N: usize, A: swingarm::failure::FailureKinematics<N>>(arm: &A) -> Workspaces {
    workspaces(arm, &COARSE).unwrap_or_else(|error| panic!("{}: {error}", arm.name()))
}

#[test]
fn generated_and_reference_agree() {
    let generated = computed(&Planar3R);
    let reference = computed(&common::reference::<3>("planar3r.toml"));
    assert_same("Planar3R against the reference", &generated, &reference);
    // Even at 10 mm and 3°, the caption's decimals.
    assert_eq!(format!("{:.1}", reference.free_swinging.any.area), "7.7");
    assert_eq!(format!("{:.1}", reference.switching.any.area), "19.8");
}

#[test]
fn antiparallel_axes_are_planar() {
    // Twisting link 1 by α = π turns joints 2 and 3 about −z: the same mechanism with
    // q2 and q3 measured clockwise, so the same workspaces.
    let mut chain: Chain<3> = *Planar3R.chain();
    chain.links[0].fixed = Frame::dh(1.0, 0.0, (-1.0, 0.0), (1.0, 0.0));
    let flipped = Reference::new("FlippedPlanar3R", chain);
    assert_same("α1 = π", &computed(&Planar3R), &computed(&flipped));
}

#[test]
fn arms_that_are_not_planar_or_free_are_refused() {
    // The K-1207i: link 1 twists by −π/2, so joint 2's axis is not parallel to joint 1's.
    let error = workspaces(&K1207i, &COARSE).err();
    assert_eq!(error, Some(WorkspaceError::NotPlanar { joint: 2 }));
    let message = error.map(|e| e.to_string()).unwrap_or_default();
    assert!(
        message.contains("joint 2's axis is not parallel to joint 1's"),
        "{message}"
    );
    // A planar arm with a limited joint: with limits, a locked joint's reach is no
    // annulus.
    let mut chain: Chain<3> = *Planar3R.chain();
    chain.links[1].limits = JointLimits::Range {
        lower: -2.0,
        upper: 2.0,
    };
    let limited = Reference::new("LimitedPlanar3R", chain);
    let error = workspaces(&limited, &COARSE).err();
    assert_eq!(
        error,
        Some(WorkspaceError::Limited {
            joint: 2,
            lower: -2.0,
            upper: 2.0
        })
    );
    let message = error.map(|e| e.to_string()).unwrap_or_default();
    assert!(
        message.starts_with("joint 2 has limits [-2, 2]"),
        "{message}"
    );
    // Options out of range.
    let tiny = WorkspaceOptions { cells: 4, ..COARSE };
    let error = workspaces(&Planar3R, &tiny).err();
    assert!(
        matches!(error, Some(WorkspaceError::Parameter(p)) if p.name == "WorkspaceOptions::cells"),
        "{error:?}"
    );
}

/// Cells set in every region of `a` and `b` differ by at most two per region (rasters of
/// arms that differ by a scale: the cells scale with the reach).
fn assert_same_cells(what: &str, a: &Workspaces, b: &Workspaces) {
    for kind in Kind::ALL {
        let (x, y) = (a.get(kind), b.get(kind));
        let pairs = x.joints.iter().zip(&y.joints).chain([(&x.any, &y.any)]);
        for (n, (x, y)) in pairs.enumerate() {
            let (p, q) = (x.grid.count(), y.grid.count());
            assert!(
                p.abs_diff(q) <= 2,
                "{what}, {kind}, region {}: {p} vs {q} cells",
                n + 1
            );
        }
    }
}

#[test]
fn workspaces_scale_with_the_arm_at_the_extremes_of_the_admissible_ranges() {
    // A common scale of masses or gravity changes nothing; one of lengths scales every
    // region (the cells with it): no guaranteed area is over-stated for such arms.
    let nominal = computed(&Planar3R);
    let ones = [1.0; 3];
    let arms = [
        (
            "masses 1e-6 kg",
            common::scaled_planar([1e-6; 3], 9.8, ones),
        ),
        (
            "masses 1e6 kg, gravity 1e3",
            common::scaled_planar([1e6; 3], 1e3, ones),
        ),
        ("gravity 1e-6", common::scaled_planar([10.0; 3], 1e-6, ones)),
        (
            "lengths 1e-9 m",
            common::scaled_planar([10.0; 3], 9.8, [1e-9; 3]),
        ),
        (
            "lengths 1e3 m",
            common::scaled_planar([10.0; 3], 9.8, [1e3; 3]),
        ),
    ];
    for (name, arm) in &arms {
        assert_same_cells(name, &nominal, &computed(arm));
    }
}

#[test]
fn unusable_swing_angles_never_over_state_a_workspace() {
    // With no usable derivatives K_1 is the sampled arc, within the true one: the
    // switching workspace for any joint is at most Fig. 4's 19.8 m², not the 9π m² of
    // the whole reach a full K_1 would give.
    use common::degraded::{Degraded, Spoil};
    let nominal = computed(&Planar3R);
    for spoil in [Spoil::ValueAbove2, Spoil::Derivatives] {
        let found = computed(&Degraded {
            arm: Planar3R,
            spoil,
        });
        for kind in Kind::ALL {
            let extra = outside(&found.get(kind).any, &nominal.get(kind).any);
            assert!(
                extra <= 2,
                "{spoil:?}, {kind}: {extra} cells beyond the true region"
            );
        }
        assert!(
            found.switching.any.area < 20.0,
            "{spoil:?}: {}",
            found.switching.any.area
        );
    }
}
