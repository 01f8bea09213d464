//! The limits of what a description may say, each refused with the limit named: the
//! admissible ranges of [`bounds`] from every front end (TOML, `robot!`, URDF, a TOML
//! pointing to a URDF), at the line of the value; more than [`MAX_JOINTS`] joints
//! (TOML, `robot!`, URDF); more than [`MAX_DESCRIPTION_BYTES`] of text (a 50 MB file,
//! refused unread); and files that are not regular files (a FIFO, a device, a
//! directory), refused before they are opened.

#![allow(clippy::panic, reason = "a test fails by panicking")]

use std::str::FromStr;

use swingarm_codegen::describe::urdf::{UrdfOptions, parse as parse_urdf};
use swingarm_codegen::describe::{MAX_DESCRIPTION_BYTES, MAX_JOINTS, Unread, bounds, described};
use swingarm_codegen::{load, parse_toml, robot_macro};

const LINK: &str = "\n[[link]]\na = 1.0\nd = 0.0\nalpha = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\nlimits = \"free\"\n";

/// A chain of `joints` one-metre links.
fn chain(joints: usize) -> String {
    format!(
        "name = \"Long\"\nconvention = \"dh-paul\"\ngravity_up = [0.0, 9.8, 0.0]\n{}",
        LINK.repeat(joints)
    )
}

#[test]
fn a_200_joint_chain_is_refused_with_the_limit() {
    let errors = match parse_toml(&chain(200), "long.toml") {
        Ok(_) => panic!("200 joints must be refused"),
        Err(errors) => errors.to_string(),
    };
    assert!(
        errors.contains(&format!("200 links is more than swingarm compiles: a description has at most {MAX_JOINTS} joints")),
        "{errors}"
    );
    assert!(errors.starts_with("long.toml:"), "{errors}");
    let limit = parse_toml(&chain(MAX_JOINTS), "twelve.toml");
    assert!(limit.is_ok(), "{MAX_JOINTS} joints are accepted");
}

#[test]
fn a_200_joint_robot_macro_is_a_compile_error_naming_the_limit() {
    let link = "{ a: 1.0, d: 0.0, alpha: 0.0, mass: 1.0, com: [-0.5, 0.0, 0.0], limits: free },";
    let input = format!(
        "pub struct Long {{ convention: \"dh-paul\", gravity_up: [0.0, 9.8, 0.0], links: [{}] }}",
        link.repeat(200)
    );
    let tokens = proc_macro2::TokenStream::from_str(&input).unwrap_or_else(|e| panic!("{e}"));
    let expanded = robot_macro(tokens).to_string();
    assert!(expanded.contains("compile_error"), "{expanded}");
    assert!(
        expanded.contains(&format!("at most {MAX_JOINTS} joints")),
        "{expanded}"
    );
}

#[test]
fn a_50_megabyte_file_is_refused_unread() {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("fifty_megabytes.toml");
    let mut text = chain(2);
    text.push_str(&"# padding\n".repeat(5_000_000));
    std::fs::write(&path, &text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let refused = load(&path);
    let _ = std::fs::remove_file(&path);
    let errors = match refused {
        Ok(_) => panic!("a 50 MB description must be refused"),
        Err(errors) => errors.to_string(),
    };
    assert!(
        errors.contains(&format!(
            "is {} bytes, more than the {MAX_DESCRIPTION_BYTES} bytes (1 MiB)",
            text.len()
        )),
        "{errors}"
    );
    let direct = parse_toml(&text, "big.toml").err().map(|e| e.to_string());
    assert!(
        direct.is_some_and(|e| e.contains("1 MiB")),
        "parse_toml refuses it too"
    );
}

/// A device is not a description: `/dev/zero` (which reads zeros without end) is refused
/// before it is opened, as every file that is not a regular file is.
#[test]
fn a_device_is_refused_unread() {
    let endless = std::path::Path::new("/dev/zero");
    if !endless.exists() {
        return;
    }
    let errors = load(endless)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert_eq!(
        errors,
        "/dev/zero: error: this is a device, not a regular file; a description is read from a \
         regular file"
    );
}

/// A quantity with an admissible range, and where each front end writes it.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Field {
    Length,
    Mass,
    Inertia,
    Gravity,
    Friction,
    Limit,
}

/// One bound tried: the value as written (a joint limit `v` is written `[-v, v]`), and
/// whether it is admitted.
const BOUNDS: &[(Field, &str, bool)] = &[
    (Field::Length, "1e3", true),
    (Field::Length, "-1000.0", true),
    (Field::Length, "1000.000001", false),
    (Field::Length, "-1e308", false),
    (Field::Mass, "0", true),
    (Field::Mass, "1e-6", true),
    (Field::Mass, "1e6", true),
    (Field::Mass, "9.99e-7", false),
    (Field::Mass, "1000000.1", false),
    (Field::Mass, "5e-324", false),
    (Field::Mass, "1e308", false),
    (Field::Inertia, "1e6", true),
    (Field::Inertia, "1000000.1", false),
    (Field::Inertia, "1e300", false),
    (Field::Gravity, "1e-6", true),
    (Field::Gravity, "1e3", true),
    (Field::Gravity, "9.99e-7", false),
    (Field::Gravity, "1000.001", false),
    (Field::Gravity, "1e-170", false),
    (Field::Gravity, "5e-324", false),
    (Field::Friction, "0", true),
    (Field::Friction, "1e6", true),
    (Field::Friction, "1000000.1", false),
    (Field::Friction, "1e300", false),
    (Field::Limit, "12.566370614359172", true),
    (Field::Limit, "12.5664", false),
    (Field::Limit, "1e9", false),
    (Field::Limit, "1e300", false),
];

/// The placeholders of the templates, one per field, with the default value.
const PLACEHOLDERS: &[(Field, &str, &str)] = &[
    (Field::Length, "@A", "1.0"),
    (Field::Mass, "@M", "1.0"),
    (Field::Inertia, "@I", "0.1"),
    (Field::Gravity, "@G", "9.8"),
    (Field::Friction, "@F", "0.0"),
    (Field::Limit, "@L", "1.0"),
];

const TOML: &str = "name = \"Arm\"\nconvention = \"dh-paul\"\ngravity_up = [0.0, @G, 0.0]\n\n\
    [[link]]\na = @A\nd = 0.0\nalpha = 0.0\nmass = @M\ncom = [-0.5, 0.0, 0.0]\n\
    inertia = { ixx = @I, iyy = @I, izz = @I }\nlimits = [-@L, @L]\nfriction = @F\n";

const TOKENS: &str = "pub struct Arm { convention: \"dh-paul\", gravity_up: [0.0, @G, 0.0], \
    links: [{ a: @A, d: 0.0, alpha: 0.0, mass: @M, com: [-0.5, 0.0, 0.0], \
    inertia: { ixx: @I, iyy: @I, izz: @I }, limits: [-@L, @L], friction: @F }] }";

const URDF: &str = "<robot name=\"arm\">\n<link name=\"base\"/>\n\
    <link name=\"upper\"><inertial><origin xyz=\"0 0 0.1\"/><mass value=\"@M\"/>\n\
    <inertia ixx=\"@I\" ixy=\"0\" ixz=\"0\" iyy=\"@I\" iyz=\"0\" izz=\"@I\"/></inertial></link>\n\
    <joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/><child link=\"upper\"/>\n\
    <origin xyz=\"0 0 @A\"/><axis xyz=\"0 1 0\"/>\n<limit lower=\"-@L\" upper=\"@L\"/>\n\
    <dynamics damping=\"@F\"/></joint>\n</robot>\n";

const POINTER: &str = "name = \"Arm\"\nurdf = \"arm.urdf\"\ngravity_up = [0.0, 0.0, @G]\n\
    limits = { shoulder = [-@L, @L] }\n";

/// `template` with `field` set to `value` and every other field at its default; the
/// 1-based line of the value, or `None` when the template does not write the field.
fn filled(template: &str, field: Field, value: &str) -> Option<(String, usize)> {
    let (_, mark, _) = PLACEHOLDERS.iter().find(|(f, ..)| *f == field)?;
    let line = template.lines().position(|l| l.contains(mark))? + 1;
    let mut text = template.to_owned();
    for (f, placeholder, default) in PLACEHOLDERS {
        text = text.replace(placeholder, if *f == field { value } else { default });
    }
    Some((text.replace("--", ""), line))
}

/// The description's errors from one front end, as printed, or `None` when accepted.
type FrontEnd = fn(&str) -> Option<String>;

fn from_toml(text: &str) -> Option<String> {
    parse_toml(text, "arm.toml").err().map(|e| e.to_string())
}

fn from_tokens(text: &str) -> Option<String> {
    let tokens = proc_macro2::TokenStream::from_str(text).unwrap_or_else(|e| panic!("{e}"));
    let expanded = robot_macro(tokens).to_string();
    expanded.contains("compile_error").then_some(expanded)
}

fn from_urdf(text: &str) -> Option<String> {
    parse_urdf(text, "arm.urdf", &UrdfOptions::default())
        .err()
        .map(|e| e.to_string())
}

fn from_pointer(text: &str) -> Option<String> {
    let (urdf, _) = filled(URDF, Field::Length, "1.0").unwrap_or_default();
    let mut resolve =
        |_: &str| -> Result<(String, String), Unread> { Ok((urdf.clone(), "arm.urdf".to_owned())) };
    described(text, "arm.toml", &mut resolve)
        .err()
        .map(|e| e.to_string())
}

/// Every bound of [`BOUNDS`], from every front end that writes its quantity: admitted
/// values are accepted, the others refused at the value's line with "admissible range"
/// and the unit.
#[test]
fn admissible_ranges_hold_for_every_front_end() {
    let front_ends: &[(&str, &str, FrontEnd, &str)] = &[
        ("TOML", TOML, from_toml, "arm.toml"),
        ("robot!", TOKENS, from_tokens, ""),
        ("URDF", URDF, from_urdf, "arm.urdf"),
        ("pointer", POINTER, from_pointer, "arm.toml"),
    ];
    let unit = |field: Field| match field {
        Field::Length => "m",
        Field::Mass => "kg",
        Field::Inertia => "kg m²",
        Field::Gravity => "m/s²",
        Field::Friction => "N m s/rad",
        Field::Limit => "rad",
    };
    let mut tried = 0;
    for &(name, template, run, file) in front_ends {
        for &(field, value, admitted) in BOUNDS {
            let Some((text, line)) = filled(template, field, value) else {
                continue;
            };
            tried += 1;
            let outcome = run(&text);
            let case = format!("{name}, {field:?} = {value}");
            match (admitted, outcome) {
                (true, None) => {}
                (true, Some(errors)) => panic!("{case}: refused:\n{errors}"),
                (false, None) => panic!("{case}: accepted"),
                (false, Some(errors)) => {
                    let unit = unit(field);
                    assert!(
                        errors.contains("admissible range") && errors.contains(unit),
                        "{case}: {errors}"
                    );
                    if !file.is_empty() {
                        let at = format!("{file}:{line}:");
                        assert!(errors.contains(&at), "{case}: not at {at}\n{errors}");
                    }
                }
            }
        }
    }
    // TOML and `robot!` write every quantity, the URDF all but gravity, the pointer
    // gravity and the limits.
    assert_eq!(tried, 2 * BOUNDS.len() + (BOUNDS.len() - 6) + (6 + 4));
}

/// The bounds are the shared ones (SI units).
#[test]
fn the_bounds_are_the_documented_ones() {
    assert_eq!(
        [
            bounds::MAX_LENGTH,
            bounds::MIN_MASS,
            bounds::MAX_MASS,
            bounds::MAX_INERTIA,
            bounds::MIN_GRAVITY,
            bounds::MAX_GRAVITY,
            bounds::MAX_FRICTION
        ],
        [1e3, 1e-6, 1e6, 1e6, 1e-6, 1e3, 1e6]
    );
    assert_eq!(bounds::MAX_TURNS, 2);
}

/// A URDF chain of `joints` revolute joints, one per line after the first two.
fn urdf_chain(joints: usize) -> String {
    let mut text = String::from("<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for k in 1..=joints {
        text.push_str(&format!(
            "<link name=\"l{k}\"><inertial><mass value=\"1\"/></inertial></link><joint \
             name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/><axis \
             xyz=\"0 0 1\"/><origin xyz=\"0.1 0 0\"/><limit lower=\"-1\" upper=\"1\"/></joint>\n",
            k - 1
        ));
    }
    text + "</robot>\n"
}

/// The joint limit holds for URDFs too, read directly or through a pointer: 13 to 200
/// joints are refused at the thirteenth joint, 12 compile.
#[test]
fn joint_count_limit_holds_for_urdfs() {
    for joints in [13, 20, 200] {
        let text = urdf_chain(joints);
        let errors = from_urdf(&text).unwrap_or_else(|| panic!("{joints} joints accepted"));
        // The joint element follows its child link on line 2 + 13.
        let expected = format!("arm.urdf:{}:63: error: ", MAX_JOINTS + 3);
        assert!(errors.starts_with(&expected), "{errors}");
        assert!(
            errors.contains(&format!(
                "has {joints} revolute and continuous joints, more than swingarm compiles: a \
                 description has at most {MAX_JOINTS} joints; this is joint 13"
            )),
            "{errors}"
        );
        let mut resolve = |_: &str| -> Result<(String, String), Unread> {
            Ok((text.clone(), "arm.urdf".to_owned()))
        };
        let pointed = described("urdf = \"arm.urdf\"\n", "arm.toml", &mut resolve);
        let errors = pointed.err().map(|e| e.to_string()).unwrap_or_default();
        assert!(errors.starts_with(&expected), "pointer: {errors}");
    }
    assert_eq!(from_urdf(&urdf_chain(MAX_JOINTS)), None);
}

/// `f` run on a thread, answered within 10 s (a blocked read fails the test instead of
/// hanging it).
fn answered<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    let (send, receive) = std::sync::mpsc::channel();
    std::thread::spawn(move || send.send(f()));
    receive
        .recv_timeout(std::time::Duration::from_secs(10))
        .unwrap_or_else(|_| panic!("no answer in 10 s: the read blocked"))
}

/// Special files — a FIFO (which would block the reader for ever), a symbolic link to
/// one, a directory, a device — are refused before they are opened, as the description
/// and as the URDF a description points to; a symbolic link to a regular file is read.
#[test]
fn special_files_are_refused_before_they_are_opened() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("special_files");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    let fifo = |name: &str| {
        let path = dir.join(name);
        let made = std::process::Command::new("mkfifo").arg(&path).status();
        assert!(made.is_ok_and(|s| s.success()), "mkfifo {}", path.display());
        path
    };
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap_or_else(|e| panic!("{e}"));
        path
    };
    let link = |name: &str, target: &std::path::Path| {
        let path = dir.join(name);
        std::os::unix::fs::symlink(target, &path).unwrap_or_else(|e| panic!("{e}"));
        path
    };
    let fifo_toml = fifo("fifo.toml");
    let fifo_urdf = fifo("fifo.urdf");
    let folder = dir.join("folder.toml");
    std::fs::create_dir_all(&folder).unwrap_or_else(|e| panic!("{e}"));
    let cases = [
        (fifo_toml.clone(), "a FIFO (named pipe)"),
        (fifo_urdf, "a FIFO (named pipe)"),
        (link("link_to_fifo.toml", &fifo_toml), "a FIFO (named pipe)"),
        (folder, "a directory"),
        (
            write("to_fifo.toml", "urdf = \"fifo.urdf\"\n"),
            "a FIFO (named pipe)",
        ),
        (
            write("to_device.toml", "urdf = \"/dev/null\"\n"),
            "a device",
        ),
        (
            write("to_folder.toml", "urdf = \"folder.toml\"\n"),
            "a directory",
        ),
    ];
    for (path, kind) in cases {
        let shown = path.display().to_string();
        let errors = answered(move || load(&path).err().map(|e| e.to_string()));
        let errors = errors.unwrap_or_else(|| panic!("{shown}: accepted"));
        assert!(
            errors.contains(&format!(
                "error: this is {kind}, not a regular file; a description is read from a \
                 regular file"
            )),
            "{shown}: {errors}"
        );
    }
    let good = write("good.toml", &chain(2));
    let linked = link("link_to_good.toml", &good);
    assert!(load(&linked).is_ok(), "a link to a regular file is read");
}
