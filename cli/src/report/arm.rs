//! One arm's stages of the report: its description, the swing angles in closed form
//! (Eqs. 6 and 8), the post-failure ranges (Table 5), the tabulation (Sec. 5.2) and the
//! workspaces (Fig. 4). Each stage puts its files in the arm's folder, adds its part to
//! the page and returns its part of the Markdown summary.

use std::fmt::Write as _;

use swingarm_codegen::formulas::{Style, joint_formulas, parameterised};

use super::Robot;
use super::page::{self, Level, Page, escape, figure, file_link, paragraph, table};
use crate::files::Folder;
use crate::ranges::{RangeReport, RangesReport, range_text};
use crate::slices::{self, Cut, Plane};
use crate::{CliError, draw, to_json};
use swingarm::workspace::Kind;

/// A stage of an arm's report.
pub(super) type Stage = fn(&Robot, &mut Folder, &mut Page) -> Result<String, CliError>;

/// The stages, in order, with the names the progress bar shows.
pub(super) const STAGES: [(&str, Stage); 4] = [
    ("formulas", formulas_section),
    ("ranges", ranges_section),
    ("table", table_section),
    ("workspaces", workspace_section),
];

/// The arm's chapter on the page: its name, file and description.
pub(super) fn chapter(robot: &Robot, page: &mut Page) {
    let model = &robot.model;
    let mut body = String::new();
    if let Some(summary) = &model.summary {
        body.push_str(&paragraph(summary));
    }
    let gravity: Vec<String> = model.gravity_up.iter().map(|g| g.to_string()).collect();
    let facts = [
        (
            "description",
            format!("<code>{}</code>", escape(&robot.file.display().to_string())),
        ),
        ("joints", model.dof().to_string()),
        ("convention", model.convention.name().to_owned()),
        (
            "upward gravity g (base frame)",
            format!("({})", gravity.join(", ")),
        ),
        (
            "link masses (kg)",
            model
                .links
                .iter()
                .map(|l| l.mass.to_string())
                .collect::<Vec<_>>()
                .join(", "),
        ),
    ];
    body.push_str(&page::facts(&facts));
    page.push(Level::Chapter, &robot.folder, &robot.model.name, body);
}

/// The swing angles in closed form.
fn formulas_section(
    robot: &Robot,
    folder: &mut Folder,
    page: &mut Page,
) -> Result<String, CliError> {
    let model = &robot.model;
    let derived = |e| crate::formulas::derive_error(model, e);
    folder.put(
        "formulas.txt",
        parameterised(model, None, Style::Text).map_err(derived)?,
    )?;
    folder.put(
        "formulas.tex",
        parameterised(model, None, Style::Latex).map_err(derived)?,
    )?;
    let name = &robot.folder;
    let mut body = paragraph(
        "Each joint's swing angle θ̂_i = Atan2[u_i1, u_i2] (Eq. 6), with u_i1 and u_i2 of Eqs. 4–5, and its gradient (Eq. 8), as the compiler derives them; where u_i1 and u_i2 share a positive factor it is divided out, which changes neither. ⁱ∇θ̂_i is the gradient without its own entry. Gradients hold where θ̂_i ≠ π (Sec. 2.1).",
    );
    let _ = writeln!(
        body,
        "<p>The same as text: {}; as LaTeX: {}.</p>",
        file_link(&format!("{name}/formulas.txt")),
        file_link(&format!("{name}/formulas.tex"))
    );
    let scalars = model.parameters.scalars();
    if !scalars.is_empty() {
        let names: Vec<String> = scalars.iter().map(|s| s.name()).collect();
        body.push_str(&paragraph(&format!(
            "The run-time parameters ({}) enter the text and LaTeX files as symbols where they enter u_i1, u_i2 and s* (linear in each body's mass and first moment, Eq. 3), with their defaults; a fact that holds only at some of their values is written there as a run-time state, which the generated code classifies as it evaluates. Below, the formulas at the defaults, as the fixed-value entry points compute them (`swingarm formulas --fixed`).",
            names.join(", ")
        )));
    }
    let all = joint_formulas(&model.at_defaults()).map_err(derived)?;
    let open = all.len() <= 3;
    for joint in &all {
        let i = joint.joint + 1;
        let state = if open || i == 1 { " open" } else { "" };
        let _ = write!(
            body,
            "<details{state}><summary>Joint {i}</summary>\n<div class=\"formulas\">\n{}</div>\n</details>\n",
            joint.mathml().join("\n")
        );
    }
    page.push(
        Level::Part,
        &format!("{name}-formulas"),
        "Swing angles (Eqs. 6 and 8)",
        body,
    );
    Ok(format!(
        "### Swing angles\n\nJoint 1 (all joints in `{0}/formulas.txt`, LaTeX in `{0}/formulas.tex`):\n\n```text\n{1}```\n\n",
        name,
        parameterised(model, Some(0), Style::Text).map_err(derived)?
    ))
}

/// The post-failure ranges (Table 5).
fn ranges_section(robot: &Robot, folder: &mut Folder, page: &mut Page) -> Result<String, CliError> {
    let ranges = crate::ranges::ranges(&robot.model)?;
    folder.put("ranges.txt", crate::ranges::render_text(&ranges))?;
    folder.put("ranges.json", to_json(&ranges)?)?;
    let name = &robot.folder;
    let mut body = paragraph(
        "The values each joint can still be locked at after it fails (K_i, Sec. 5.1): where a brake can hold it with the healthy joints anywhere within their limits, found as the range of the settle angle and intersected with the joint's own limits; one row per segment, as in Table 5 (rad).",
    );
    body.push_str(&table(
        &[
            "joint",
            "upper limit",
            "lower limit",
            "joint limits before the failure",
            "note",
        ],
        &table_5_rows(&ranges),
    ));
    let _ = writeln!(
        body,
        "<p>With the witness configurations: {}; as JSON: {}.</p>",
        file_link(&format!("{name}/ranges.txt")),
        file_link(&format!("{name}/ranges.json"))
    );
    page.push(
        Level::Part,
        &format!("{name}-ranges"),
        "Post-failure joint ranges (Sec. 5.1, Table 5)",
        body,
    );
    Ok(format!(
        "### Post-failure joint ranges (Sec. 5.1)\n\n{}",
        ranges_markdown(&ranges)
    ))
}

/// The rows of the ranges in the manner of Table 5: joint, upper and lower end of each
/// segment, the limits, a note.
fn table_5_rows(ranges: &RangesReport) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    for joint in &ranges.joints {
        let limits = joint.limits.map_or_else(
            || "free".to_owned(),
            |[lo, hi]| format!("[{lo:.4}, {hi:.4}]"),
        );
        let note = note(joint);
        if joint.postfailure.is_empty() || joint.degenerate.is_some() {
            rows.push(vec![
                joint.joint.to_string(),
                "none".into(),
                "none".into(),
                limits,
                note,
            ]);
            continue;
        }
        for (k, [lower, upper]) in joint.postfailure.iter().enumerate() {
            let number = if k == 0 {
                joint.joint.to_string()
            } else {
                String::new()
            };
            let (limits, note) = if k == 0 {
                (limits.clone(), note.clone())
            } else {
                (String::new(), String::new())
            };
            rows.push(vec![
                number,
                format!("{upper:.4}"),
                format!("{lower:.4}"),
                limits,
                note,
            ]);
        }
    }
    rows
}

/// What a row of Table 5 says beside its numbers.
fn note(joint: &RangeReport) -> String {
    match (
        joint.degenerate.as_deref(),
        joint.full_range,
        joint.postfailure.len(),
    ) {
        (Some(why), _, _) => escape(&format!("degenerate: {why} (θ̂_{} ≡ 0, Eq. 7)", joint.joint)),
        (None, true, _) => "all values within the limits (unchanged)".to_owned(),
        (None, false, 0) => "no value can be held".to_owned(),
        (None, false, 1) => String::new(),
        (None, false, n) => format!("{n} segments"),
    }
}

/// The tabulated configurations (Sec. 5.2).
fn table_section(robot: &Robot, folder: &mut Folder, page: &mut Page) -> Result<String, CliError> {
    let (text, coverage) = crate::table::build(&robot.model, robot.model.name.clone())?;
    let name = super::table_name(robot);
    folder.put(&name, text)?;
    let (filled, bins) = coverage
        .joints
        .iter()
        .fold((0, 0), |(f, b), j| (f + j.filled, b + j.bins));
    let percent = |filled: usize, bins: usize| match bins {
        0 => 100.0,
        _ => 100.0 * filled as f64 / bins as f64,
    };
    let rows: Vec<Vec<String>> = coverage
        .joints
        .iter()
        .map(|j| {
            vec![
                j.joint.to_string(),
                j.filled.to_string(),
                j.bins.to_string(),
                format!("{:.1} %", percent(j.filled, j.bins)),
            ]
        })
        .collect();
    let mut body = paragraph(
        "For every one-degree bin of each K_i, a configuration of the healthy joints that holds the failed joint there (Sec. 5.2), ready to be looked up when a joint fails.",
    );
    body.push_str(&table(
        &["joint", "bins filled", "bins meeting K_i", "coverage"],
        &rows,
    ));
    let _ = writeln!(
        body,
        "<p>In all {filled} of {bins} bins ({:.1} %); the table file: {}.</p>",
        percent(filled, bins),
        file_link(&format!("{}/{name}", robot.folder))
    );
    page.push(
        Level::Part,
        &format!("{}-table", robot.folder),
        "Tabulated configurations (Sec. 5.2)",
        body,
    );
    Ok(format!(
        "\n### Tabulated configurations (Sec. 5.2)\n\n`{}/{name}`: {filled} of {bins} one-degree bins of the ranges filled ({:.1} %).\n",
        robot.folder,
        percent(filled, bins)
    ))
}

/// The workspaces of Fig. 4, or why there are none.
fn workspace_section(
    robot: &Robot,
    folder: &mut Folder,
    page: &mut Page,
) -> Result<String, CliError> {
    let id = format!("{}-workspaces", robot.folder);
    let title = "Guaranteed post-failure workspaces (Sec. 6.1.1, Fig. 4)";
    let areas = match crate::workspace::compute(&robot.model, true) {
        Ok(areas) => areas,
        Err(_) if !crate::spatial::planar(&robot.model)? => {
            return spatial_section(robot, folder, page, &id);
        }
        Err(why) => {
            let text = format!("Not computed: {why}");
            page.push(
                Level::Part,
                &id,
                title,
                format!("<p class=\"note\">{}</p>\n", escape(&text)),
            );
            return Ok(format!("\n### Workspaces\n\n{text}\n"));
        }
    };
    let text = crate::workspace::render_text(&areas);
    folder.put("workspace.txt", text.as_str())?;
    folder.put("workspace.json", to_json(&areas)?)?;
    let mut body = String::new();
    let _ = writeln!(
        body,
        "<p>For any single joint failure the hand can still reach {:.1} m² if the joint swings freely, {:.1} m² if it is locked where it failed, and {:.1} m² when the brake can switch it between the two (the paper's 7.7, 0.0 and 19.8 m² for its planar arm).</p>",
        areas.free_swinging.any, areas.locking.any, areas.switching.any
    );
    if let Some(svg) = areas.svg.clone() {
        let path = folder.path("workspace.svg");
        let svg = draw::drawn(svg, "-o", &path)?;
        body.push_str(&figure(
            &svg,
            "Fig. 4: the guaranteed post-failure workspaces, a row per kind of failure (free-swinging, locking, switching), a column per failed joint and one for any joint (their intersection); each area above its panel, the base as a dot and the arm's reach as a circle.",
        ));
        folder.put("workspace.svg", svg)?;
    }
    body.push_str(&page::preformatted(&text));
    page.push(Level::Part, &id, title, body);
    Ok(format!(
        "\n### Guaranteed post-failure workspaces (Fig. 4)\n\nFor any single joint failure the hand can still reach {:.1} m² if the joint swings\nfreely, {:.1} m² if it is locked where it failed, and {:.1} m² when the brake can switch\nit between the two.\n\n```text\n{text}```\n\n![workspaces]({}/workspace.svg)\n",
        areas.free_swinging.any, areas.locking.any, areas.switching.any, robot.folder
    ))
}

/// The voxel of a report's spatial workspaces (m): about two CPU seconds for the K-1207i.
const REPORT_VOXEL: f64 = 0.1;

/// A spatial arm's post-failure volumes on the voxel lattice (issue 22).
fn spatial_section(
    robot: &Robot,
    folder: &mut Folder,
    page: &mut Page,
    id: &str,
) -> Result<String, CliError> {
    let (report, found) = crate::spatial::compute(&robot.model, REPORT_VOXEL, false, false)?;
    let text = crate::spatial::render_text(&report);
    folder.put("workspace.txt", text.as_str())?;
    folder.put("workspace.json", to_json(&report)?)?;
    let mut figures = String::new();
    let mut links = Vec::new();
    if let Some(cut) = Cut::nearest(found.any(Kind::Locking), [0.0; 3]) {
        for &plane in Plane::of(found.section) {
            let path = folder.path(plane.file());
            let svg = draw::drawn(
                slices::figure(&robot.model.name, &found, plane, &cut),
                "-o",
                &path,
            )?;
            figures.push_str(&figure(
                &svg,
                &format!(
                    "The post-failure regions cut by the plane through the base ({}), as Fig. 4's panels: a row per kind of failure (free-swinging, locking, switching), a column per failed joint and one for any joint.",
                    plane.file()
                ),
            ));
            links.push(format!(
                "![{}]({}/{})",
                plane.file(),
                robot.folder,
                plane.file()
            ));
            folder.put(plane.file(), svg)?;
        }
    }
    let summary = format!(
        "For any single joint failure the hand can still reach {:.2} m³ if the joint swings freely, {:.2} m³ if it is locked where it failed (whatever the value), and {:.2} m³ when the brake can switch it between the two; on {} m voxels, each counted only where a configuration within every limit reaches its centre (`swingarm workspace --convergence` refines them).",
        report.free_swinging.any, report.locking.any, report.switching.any, REPORT_VOXEL
    );
    let mut body = format!("<p>{}</p>\n", escape(&summary));
    body.push_str(&figures);
    body.push_str(&page::preformatted(&text));
    page.push(
        Level::Part,
        id,
        "Post-failure volumes (Fig. 4 in three dimensions)",
        body,
    );
    Ok(format!(
        "\n### Post-failure volumes (Fig. 4 in three dimensions)\n\n{summary}\n\n```text\n{text}```\n\n{}\n",
        links.join("\n")
    ))
}

/// The ranges as a Markdown table in the manner of Table 5.
fn ranges_markdown(ranges: &RangesReport) -> String {
    let mut out = String::from("| joint | limits | post-failure range |\n|---|---|---|\n");
    for joint in &ranges.joints {
        let limits = joint.limits.map_or_else(
            || "free".to_owned(),
            |[lo, hi]| format!("[{lo:.4}, {hi:.4}]"),
        );
        let range = if joint.full_range && joint.degenerate.is_none() {
            "all (unchanged)".to_owned()
        } else {
            range_text(joint)
        };
        let _ = writeln!(out, "| {} | {limits} | {range} |", joint.joint);
    }
    out
}
