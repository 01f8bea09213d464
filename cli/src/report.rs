//! `swingarm report`: the paper's results for each description — formulas, post-failure
//! ranges (Table 5), the tabulation of Sec. 5.2, and for planar arms the workspaces of
//! Fig. 4 — written to a folder with a Markdown summary. Every file is planned and
//! checked before anything is computed, and written once everything has been.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use swingarm_codegen::Model;
use swingarm_codegen::formulas::{Style, formulas};

use crate::files::{Folder, Inputs, Outputs};
use crate::{CliError, draw, load, to_json};

/// The bundled descriptions, reported when no file is named.
pub const BUNDLED: [&str; 5] = [
    "robots/planar3r.toml",
    "robots/k1207i.toml",
    "robots/panda.toml",
    "robots/ur5.toml",
    "robots/xarm7.toml",
];

/// What every report starts with.
const HEADER: &str = "# swingarm report\n\nFailure tolerance through active braking, computed for each arm: its swing angles\n(Eq. 6) in closed form, the values each joint can still be locked at after it fails\n(Sec. 5.1, as Table 5), a configuration for every degree of those ranges (Sec. 5.2), and\nfor planar arms the hand's guaranteed post-failure workspaces (Fig. 4).\n";

/// The files of every arm's folder, beside its table `NAME.table`.
const ROBOT_FILES: [&str; 7] = [
    "formulas.txt",
    "formulas.tex",
    "ranges.txt",
    "ranges.json",
    "workspace.txt",
    "workspace.json",
    "workspace.svg",
];

/// `swingarm report`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct ReportArgs {
    /// Robot descriptions (D-H TOML, TOML pointer or URDF); none means the bundled robots.
    pub files: Vec<PathBuf>,
    /// The folder to write (created if needed); it may hold none of the descriptions.
    #[arg(short, long, value_name = "DIR", default_value = "report")]
    pub output: PathBuf,
}

/// One description to report.
struct Robot {
    file: PathBuf,
    model: Model,
    /// Its folder in the report: the arm's name in lower case.
    folder: String,
}

/// Why two descriptions cannot share a report.
#[derive(Debug, thiserror::Error)]
#[error(
    "{} and {} both name an arm `{}` (in any case), so both reports would be written to {}: report them to separate folders (-o) or rename one",
    second.display(),
    first.display(),
    name,
    folder.display()
)]
pub struct SameFolder {
    /// The earlier description.
    pub first: PathBuf,
    /// The later one.
    pub second: PathBuf,
    /// The later arm's name.
    pub name: String,
    /// The folder both would use.
    pub folder: PathBuf,
}

/// Writes the report of every description in `args.files` (the bundled robots when
/// empty) under `args.output`, returning what to print: where everything went.
pub fn run(args: &ReportArgs) -> Result<String, CliError> {
    let bundled = args.files.is_empty();
    let files: Vec<PathBuf> = if bundled {
        BUNDLED.iter().map(PathBuf::from).collect()
    } else {
        args.files.clone()
    };
    let out = &args.output;
    let mut inputs = Inputs::new();
    let robots = read(&files, &mut inputs)?;
    distinct_folders(&robots, out)?;
    let mut outputs = Outputs::new(&inputs);
    outputs.folder_without_inputs("-o", out)?;
    let mut folders = robots
        .iter()
        .map(|robot| {
            Folder::plan(
                &mut outputs,
                "-o",
                &out.join(&robot.folder),
                &files_of(robot, bundled),
            )
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut scenarios = match bundled {
        true => Some(crate::showcase::plan_scenarios(
            &mut outputs,
            &out.join("scenarios"),
        )?),
        false => None,
    };
    let mut top = Folder::plan(&mut outputs, "-o", out, &["summary.md".to_owned()])?;
    // Five stages per description; drawn only on a terminal.
    let progress = ProgressBar::new(5 * robots.len() as u64);
    if let Ok(style) = ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}") {
        progress.set_style(style);
    }
    let mut summary = String::from(HEADER);
    for (robot, folder) in robots.iter().zip(&mut folders) {
        summary.push_str(&section(robot, folder, bundled, &progress)?);
    }
    if let Some(folder) = &mut scenarios {
        progress.set_message("scenarios");
        summary.push_str(&crate::showcase::scenarios_section(folder)?);
    }
    progress.finish_and_clear();
    top.put("summary.md", summary)?;
    for folder in folders.iter().chain(&scenarios).chain([&top]) {
        folder.write()?;
    }
    Ok(format!(
        "wrote the report to {} (summary: {})\n",
        out.display(),
        top.path("summary.md").display()
    ))
}

/// Every description loaded, its files remembered as inputs.
fn read(files: &[PathBuf], inputs: &mut Inputs) -> Result<Vec<Robot>, CliError> {
    files
        .iter()
        .map(|file| {
            let model = load(file, inputs)?;
            Ok(Robot {
                file: file.clone(),
                folder: model.name.to_lowercase(),
                model,
            })
        })
        .collect()
}

/// Refuses two descriptions whose reports would share a folder.
fn distinct_folders(robots: &[Robot], out: &Path) -> Result<(), SameFolder> {
    for (k, robot) in robots.iter().enumerate() {
        if let Some(first) = robots[..k].iter().find(|r| r.folder == robot.folder) {
            return Err(SameFolder {
                first: first.file.clone(),
                second: robot.file.clone(),
                name: robot.model.name.clone(),
                folder: out.join(&robot.folder),
            });
        }
    }
    Ok(())
}

/// The files of `robot`'s folder.
fn files_of(robot: &Robot, bundled: bool) -> Vec<String> {
    let mut names: Vec<String> = ROBOT_FILES.iter().map(|&name| name.to_owned()).collect();
    names.push(table_name(robot));
    if showcased(robot, bundled) {
        names.extend(
            crate::showcase::DYNAMICS_FILES
                .iter()
                .map(|&name| name.to_owned()),
        );
    }
    names
}

/// The table's file name.
fn table_name(robot: &Robot) -> String {
    format!("{}.table", robot.folder)
}

/// Whether the report adds the planar arm's dynamics for `robot`.
fn showcased(robot: &Robot, bundled: bool) -> bool {
    bundled && robot.model.name == "Planar3R"
}

/// One arm's section of the summary, its files put in `folder`.
fn section(
    robot: &Robot,
    folder: &mut Folder,
    bundled: bool,
    progress: &ProgressBar,
) -> Result<String, CliError> {
    let model = &robot.model;
    let mut summary = format!("\n## {} (`{}`)\n\n", model.name, robot.file.display());
    if let Some(text) = &model.summary {
        let _ = writeln!(summary, "{text}; {} joints.\n", model.dof());
    }
    let stages: [(&str, Stage); 4] = [
        ("formulas", formulas_section),
        ("ranges", ranges_section),
        ("table", table_section),
        ("workspaces", workspace_section),
    ];
    for (stage, run) in stages {
        progress.set_message(format!("{}: {stage}", model.name));
        summary.push_str(&run(robot, folder)?);
        progress.inc(1);
    }
    if showcased(robot, bundled) {
        progress.set_message(format!("{}: dynamics", model.name));
        summary.push_str(&crate::showcase::dynamics_section(
            robot.file.clone(),
            model,
            folder,
            &robot.folder,
        )?);
    }
    progress.inc(1);
    Ok(summary)
}

/// A stage of an arm's report: its files put in the folder, its part of the summary.
type Stage = fn(&Robot, &mut Folder) -> Result<String, CliError>;

/// The swing angles in closed form.
fn formulas_section(robot: &Robot, folder: &mut Folder) -> Result<String, CliError> {
    let model = &robot.model;
    let printed = |joint, style| {
        formulas(model, joint, style).map_err(|e| crate::formulas::derive_error(model, e))
    };
    folder.put("formulas.txt", printed(None, Style::Text)?)?;
    folder.put("formulas.tex", printed(None, Style::Latex)?)?;
    Ok(format!(
        "### Swing angles\n\nJoint 1 (all joints in `{0}/formulas.txt`, LaTeX in `{0}/formulas.tex`):\n\n```text\n{1}```\n\n",
        robot.folder,
        printed(Some(0), Style::Text)?
    ))
}

/// The post-failure ranges (Table 5).
fn ranges_section(robot: &Robot, folder: &mut Folder) -> Result<String, CliError> {
    let ranges = crate::ranges::ranges(&robot.model)?;
    folder.put("ranges.txt", crate::ranges::render_text(&ranges))?;
    folder.put("ranges.json", to_json(&ranges)?)?;
    Ok(format!(
        "### Post-failure joint ranges (Sec. 5.1)\n\n{}",
        ranges_markdown(&ranges)
    ))
}

/// The tabulated configurations (Sec. 5.2).
fn table_section(robot: &Robot, folder: &mut Folder) -> Result<String, CliError> {
    let (text, coverage) = crate::table::build(&robot.model, robot.model.name.clone())?;
    let name = table_name(robot);
    folder.put(&name, text)?;
    let (filled, bins) = coverage
        .joints
        .iter()
        .fold((0, 0), |(f, b), j| (f + j.filled, b + j.bins));
    let percent = if bins == 0 {
        100.0
    } else {
        100.0 * filled as f64 / bins as f64
    };
    Ok(format!(
        "\n### Tabulated configurations (Sec. 5.2)\n\n`{}/{name}`: {filled} of {bins} one-degree bins of the ranges filled ({percent:.1} %).\n",
        robot.folder
    ))
}

/// The workspaces of Fig. 4, or why there are none.
fn workspace_section(robot: &Robot, folder: &mut Folder) -> Result<String, CliError> {
    let areas = match crate::workspace::compute(&robot.model, true) {
        Ok(areas) => areas,
        Err(why) => return Ok(format!("\n### Workspaces\n\nNot computed: {why}\n")),
    };
    let text = crate::workspace::render_text(&areas);
    folder.put("workspace.txt", text.as_str())?;
    folder.put("workspace.json", to_json(&areas)?)?;
    if let Some(svg) = areas.svg.clone() {
        let path = folder.path("workspace.svg");
        folder.put("workspace.svg", draw::drawn(svg, "-o", &path)?)?;
    }
    Ok(format!(
        "\n### Guaranteed post-failure workspaces (Fig. 4)\n\nFor any single joint failure the hand can still reach {:.1} m² if the joint swings\nfreely, {:.1} m² if it is locked where it failed, and {:.1} m² when the brake can switch\nit between the two.\n\n```text\n{text}```\n\n![workspaces]({}/workspace.svg)\n",
        areas.free_swinging.any, areas.locking.any, areas.switching.any, robot.folder
    ))
}

/// The ranges as a Markdown table in the manner of Table 5.
fn ranges_markdown(ranges: &crate::ranges::RangesReport) -> String {
    let mut out = String::from("| joint | limits | post-failure range |\n|---|---|---|\n");
    for joint in &ranges.joints {
        let limits = joint.limits.map_or_else(
            || "free".to_owned(),
            |[lo, hi]| format!("[{lo:.4}, {hi:.4}]"),
        );
        let range = if joint.full_range && joint.degenerate.is_none() {
            "all (unchanged)".to_owned()
        } else {
            crate::ranges::range_text(joint)
        };
        let _ = writeln!(out, "| {} | {limits} | {range} |", joint.joint);
    }
    out
}
