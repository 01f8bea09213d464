//! No allocation at control rate: every generated entry point of both bundled robots and
//! every control-rate runtime function (the failure-mode kinematics of Eqs. 18–32, the
//! dynamics of Eqs. 9–15), run through [`swingarm_nostd_check::cycle`] at many
//! configurations under a counting global allocator, allocates nothing. A second test
//! holds `cycle` to the generated files: it must reach every entry point they define.

#![allow(
    unsafe_code,
    reason = "a counting global allocator implements the unsafe trait GlobalAlloc"
)]
#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::collections::BTreeSet;
use std::f64::consts::PI;
use std::hint::black_box;

use swingarm::Config;
use swingarm_nostd_check::{
    k1207i_cycle, k1207i_parameterised_cycle, planar3r_cycle, planar3r_parameterised_cycle,
};

thread_local! {
    /// Allocations made by this thread while counting is on; `None` while it is off.
    static COUNT: Cell<Option<usize>> = const { Cell::new(None) };
}

/// The system allocator, counting the allocations of threads that asked it to.
struct Counting;

// SAFETY: every call is forwarded unchanged to `System`; the bookkeeping touches only a
// thread-local `Cell` with a constant initialiser, which never allocates.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: the caller upholds `alloc`'s contract, which `System.alloc` shares.
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        // SAFETY: as for `alloc`.
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        // SAFETY: the caller upholds `realloc`'s contract, which `System.realloc` shares.
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from this allocator, that is from `System`, with `layout`.
        unsafe { System.dealloc(ptr, layout) }
    }
}

fn count() {
    // `try_with`: during thread teardown the slot may be gone; nothing is counted then.
    let _ = COUNT.try_with(|c| c.set(c.get().map(|n| n + 1)));
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The allocations `f` makes on this thread.
fn allocations(f: impl FnOnce()) -> usize {
    COUNT.with(|c| c.set(Some(0)));
    f();
    COUNT.with(|c| c.replace(None)).unwrap_or(0)
}

/// Reproducible angles in `[−π, π)` (a Weyl sequence), with the degenerate and exact
/// configurations of Sec. 6 among them.
fn configs<const N: usize>(count: usize) -> Vec<Config<N>> {
    let mut x = 0.5f64;
    let mut out = vec![
        Config::<N>::zeros(),
        Config::<N>::repeat(PI),
        Config::repeat(PI / 2.0),
    ];
    while out.len() < count {
        out.push(Config::from_fn(|_, _| {
            x = (x + 0.618_033_988_749_894_9) % 1.0;
            2.0 * PI * x - PI
        }));
    }
    out
}

#[test]
fn the_control_rate_functions_allocate_nothing() {
    let (planar, k1207i) = (configs::<3>(500), configs::<7>(100));
    let mut non_finite = 0;
    let counted = allocations(|| {
        for q in &planar {
            non_finite += black_box(planar3r_cycle(black_box(q))).non_finite;
            let held = planar3r_parameterised_cycle(black_box(q), 2.0, [0.1, 0.05, 0.0]);
            non_finite += black_box(held).non_finite;
        }
        for q in &k1207i {
            non_finite += black_box(k1207i_cycle(black_box(q))).non_finite;
            let held = k1207i_parameterised_cycle(black_box(q), 2.0, [0.05, 0.0, 0.1]);
            non_finite += black_box(held).non_finite;
        }
    });
    assert_eq!(non_finite, 0, "the cycles' results are finite");
    assert_eq!(counted, 0, "control-rate calls allocated {counted} times");
    // The counter works: the same scope sees an allocation made in it.
    let seen = allocations(|| drop(black_box(vec![1u8; 16])));
    assert_eq!(seen, 1, "the counting allocator counts");
}

/// The `pub fn`s a generated file defines, read with syn.
fn entry_points(file: &str) -> BTreeSet<String> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../generated/src")
        .join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let parsed = syn::parse_file(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut names = BTreeSet::new();
    for item in parsed.items {
        if let syn::Item::Impl(block) = item {
            for item in block.items {
                if let syn::ImplItem::Fn(f) = item
                    && matches!(f.vis, syn::Visibility::Public(_))
                {
                    names.insert(f.sig.ident.to_string());
                }
            }
        }
    }
    names
}

/// What `cycle` reaches through the traits: each joint's four single-joint functions
/// (`swing_terms`, `swing_angle`, `swing_gradient`, `swing_hessian` dispatch to them) and
/// the flat ones the last three run (`value_joint_i_into` …), the
/// three all-joint functions and the flat ones they run (`values_into` …), the pose and the
/// Jacobian; `formulas` is a constant string.
fn reached(joints: usize, parameters: bool) -> BTreeSet<String> {
    let mut names: BTreeSet<String> = ["values_all", "gradients_all", "hessians_all"]
        .into_iter()
        .chain(["values_into", "gradients_into", "hessians_into"])
        .chain(["hand_pose_of", "jacobian_of", "formulas"])
        .map(String::from)
        .collect();
    for joint in 1..=joints {
        for prefix in ["terms", "value", "gradient", "hessian"] {
            names.insert(format!("{prefix}_joint_{joint}"));
        }
        for prefix in ["value", "gradient", "hessian"] {
            names.insert(format!("{prefix}_joint_{joint}_into"));
        }
    }
    if parameters {
        // The parameterised arm's traits reach the `_with` forms of each; its own
        // methods, the parameter type's and the parameters' partials are called by name.
        let with: Vec<String> = (names.iter())
            .filter(|n| *n != "formulas" && *n != "hand_pose_of" && *n != "jacobian_of")
            .map(|n| match n.strip_suffix("_into") {
                Some(stem) => format!("{stem}_with_into"),
                None => format!("{}_with", n.trim_end_matches("_all")),
            })
            .collect();
        names.extend(with);
        names.extend(
            [
                "parameter_gradients_into",
                "gravity_regressor_into",
                "check",
                "to_array",
                "from_array",
            ]
            .into_iter()
            .chain(["new", "params", "set_params"])
            .map(String::from),
        );
    }
    names
}

#[test]
fn the_cycle_reaches_every_generated_entry_point() {
    for (file, joints, parameters) in [("planar3r.rs", 3, true), ("k1207i.rs", 7, true)] {
        assert_eq!(
            entry_points(file),
            reached(joints, parameters),
            "{file}: the generated entry points and those `cycle` calls differ; extend \
             swingarm_nostd_check::cycle to call the new ones"
        );
    }
}
