//! The bundled descriptions load with the paper's numbers (Sec. 6.1; Tables 2-4).
#![allow(
    clippy::approx_constant,
    reason = "Table 3 prints limits such as 3.1410 and 6.28; they are the paper's numbers, not pi"
)]

use std::path::Path;

use swingarm_codegen::{Angle, Convention, Errors, Limits, Model, load};

/// The bundled description `file`, which must load without warnings.
fn robot(file: &str) -> Result<Model, Errors> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../robots")
        .join(file);
    let described = load(&path)?;
    assert_eq!(described.warnings, [], "{file} must load without warnings");
    Ok(described.model)
}

#[test]
fn planar3r_is_the_arm_of_sec_6_1() -> Result<(), Errors> {
    let model = robot("planar3r.toml")?;
    assert_eq!(model.name, "Planar3R");
    assert_eq!(model.convention, Convention::DhPaul);
    assert_eq!(model.gravity_up, [0.0, 9.8, 0.0]);
    assert_eq!(model.dof(), 3);
    for (i, link) in model.links.iter().enumerate() {
        let row = link.dh().expect("a D-H row");
        assert_eq!(
            (row.a, row.d, row.alpha, row.offset),
            (1.0, 0.0, Angle::ZERO, Angle::ZERO)
        );
        assert_eq!((link.mass, link.com), (10.0, [-0.5, 0.0, 0.0]));
        // Eq. 43: thin rods, J_cm = diag(0, 5/6, 5/6).
        let rod = [
            [0.0, 0.0, 0.0],
            [0.0, 5.0 / 6.0, 0.0],
            [0.0, 0.0, 5.0 / 6.0],
        ];
        assert_eq!(link.inertia, Some(rod));
        assert_eq!(link.limits, Limits::Free);
        // Sec. 6.1.3: V_11 = 15.0 on the failed joint one only.
        assert_eq!(link.friction, if i == 0 { 15.0 } else { 0.0 });
    }
    Ok(())
}

#[test]
fn k1207i_matches_tables_2_to_4() -> Result<(), Errors> {
    let model = robot("k1207i.toml")?;
    assert_eq!(model.name, "K1207i");
    assert_eq!(model.gravity_up, [9.8, 0.0, 0.0]);
    assert_eq!(model.dof(), 7);
    // Table 2, written exactly.
    let quarter = |k| Angle::PiRational { num: k, den: 2 };
    let alphas: Vec<Angle> = model
        .links
        .iter()
        .map(|l| l.dh().expect("a D-H row").alpha)
        .collect();
    let expected = [
        quarter(-1),
        quarter(1),
        quarter(-1),
        quarter(1),
        quarter(-1),
        quarter(1),
    ];
    assert_eq!(alphas[..6], expected);
    assert_eq!(alphas[6], Angle::ZERO);
    assert_eq!(alphas[0].cos_sin(), (0.0, -1.0));
    let a: Vec<f64> = model
        .links
        .iter()
        .map(|l| l.dh().expect("a D-H row").a)
        .collect();
    assert_eq!(a, [-0.1016, 0.1016, -0.0857, 0.0857, -0.0591, 0.0591, 0.0]);
    let d: Vec<f64> = model
        .links
        .iter()
        .map(|l| l.dh().expect("a D-H row").d)
        .collect();
    assert_eq!(d, [0.0, 0.0, 0.5461, 0.0, 0.5461, 0.0, 0.1778]);
    // Table 3, [lower, upper] as printed.
    let limits: Vec<Limits> = model.links.iter().map(|l| l.limits).collect();
    let range = |lower, upper| Limits::Range {
        lower: Angle::from_radians(lower),
        upper: Angle::from_radians(upper),
    };
    let expected = [
        range(-3.1410, 3.1410),
        range(-3.0510, -0.0543),
        range(-6.2800, 0.0),
        range(-3.0510, 0.0),
        range(-6.28, 6.28),
        range(-2.967, 0.61),
        range(-6.28, 6.28),
    ];
    assert_eq!(limits, expected);
    // Table 4: masses and centres of mass (c_z only).
    let mass: Vec<f64> = model.links.iter().map(|l| l.mass).collect();
    assert_eq!(mass, [19.051, 9.299, 11.113, 5.897, 4.536, 2.381, 0.325]);
    let com: Vec<[f64; 3]> = model.links.iter().map(|l| l.com).collect();
    let cz = [-0.0030, 0.3239, 0.0064, 0.3200, 0.0127, 0.1219, -0.0200];
    assert_eq!(com, cz.map(|z| [0.0, 0.0, z]));
    assert!(
        model
            .links
            .iter()
            .all(|l| l.inertia.is_none() && l.friction == 0.0)
    );
    Ok(())
}

#[test]
fn unreadable_file_names_the_path_and_the_os_error() {
    let path = Path::new("no/such/robot.toml");
    let message = load(path).map(|d| d.model.name).map_err(|e| e.to_string());
    let message = message.err().unwrap_or_default();
    let expected = "no/such/robot.toml: error: cannot read the description: ";
    assert!(message.starts_with(expected), "{message}");
    assert!(message.contains("os error"), "{message}");
}
