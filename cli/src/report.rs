//! `swingarm report`: the paper's results for each description — formulas, post-failure
//! ranges (Table 5), the tabulation of Sec. 5.2, and for planar arms the workspaces of
//! Fig. 4 — written to a folder with a Markdown summary and one self-contained page,
//! `index.html` (`page`: figures inlined, formulas as MathML, the scenarios' playback in
//! `playback`). Every file is planned and checked before anything is computed, and
//! written once everything has been. The stages of one arm are in `arm`.

mod arm;
mod page;
mod playback;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use swingarm_codegen::Model;

use crate::args::DescriptionArgs;
use crate::files::{Folder, Inputs, Outputs};
use crate::{CliError, draw, load};

pub(crate) use page::{Level, Page, escape, figure, paragraph, table};

/// The playback figure of the scenario `name` (its timeline drawn for `path`), or the
/// error naming the file.
pub(crate) fn playback(
    name: &str,
    outcome: &crate::scenario::ScenarioOutcome,
    path: &Path,
) -> Result<String, CliError> {
    let caption = format!(
        "Fig. 5 played back: {name}'s arm at the sample the slider chooses (the last one until it is moved), the hand's whole path (green) and the target; the arm is blue while the failed joint's brake holds it and orange while it swings freely (Eqs. 29, 32, 21). Without scripts the figure shows the end of the run."
    );
    draw::drawn(playback::figure(name, outcome, &caption), "-o", path)
}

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
const ROBOT_FILES: [&str; 10] = [
    "formulas.txt",
    "formulas.tex",
    "ranges.txt",
    "ranges.json",
    "workspace.txt",
    "workspace.json",
    "workspace.svg",
    "slice-xy.svg",
    "slice-xz.svg",
    "slice-yz.svg",
];

/// `swingarm report`'s arguments.
#[derive(Clone, Debug, clap::Args)]
pub struct ReportArgs {
    /// Robot descriptions (D-H TOML, TOML pointer, URDF or MJCF `.xml`); none means the bundled robots.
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
    let top_files = ["summary.md".to_owned(), "index.html".to_owned()];
    let mut top = Folder::plan(&mut outputs, "-o", out, &top_files)?;
    // Five stages per description, one per scenario, and the page; drawn only on a
    // terminal (stderr).
    let scenario_count = if bundled {
        crate::scenario::NAMES.len()
    } else {
        0
    };
    let progress = ProgressBar::new((5 * robots.len() + scenario_count + 1) as u64);
    if let Ok(style) = ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}") {
        progress.set_style(style);
    }
    let mut summary = String::from(HEADER);
    let mut page = Page::default();
    for (robot, folder) in robots.iter().zip(&mut folders) {
        summary.push_str(&section(robot, folder, bundled, &progress, &mut page)?);
    }
    if let Some(folder) = &mut scenarios {
        summary.push_str(&crate::showcase::scenarios_section(
            folder, &mut page, &progress,
        )?);
    }
    progress.set_message("page");
    top.put("summary.md", summary)?;
    top.put("index.html", page.html(&intro()))?;
    progress.inc(1);
    progress.finish_and_clear();
    for folder in folders.iter().chain(&scenarios).chain([&top]) {
        folder.write()?;
    }
    let index = top.path("index.html");
    let shown = std::fs::canonicalize(&index).unwrap_or(index);
    Ok(format!(
        "wrote the report to {}\nopen {} in a browser (summary: {})\n",
        out.display(),
        shown.display(),
        top.path("summary.md").display()
    ))
}

/// The page's introduction: what the report holds and how it was computed.
fn intro() -> String {
    let text = HEADER.trim_start_matches("# swingarm report").trim();
    let mut out = page::paragraph(&text.replace('\n', " "));
    out.push_str(&page::paragraph(
        "Each arm's section gives its description, its swing angles in closed form, the post-failure ranges, the tabulated configurations and, for planar arms, the workspaces; the bundled planar arm adds the dynamics of Sec. 6.1.3, and the last section runs the controller through a joint failure, with a time slider to play each run back. Every figure names the paper's figure or equation it reproduces; the files beside this page hold the same results as text, JSON, LaTeX and SVG.",
    ));
    out
}

/// Every description loaded, its files remembered as inputs.
fn read(files: &[PathBuf], inputs: &mut Inputs) -> Result<Vec<Robot>, CliError> {
    files
        .iter()
        .map(|file| {
            let model = load(file, &DescriptionArgs::default(), inputs)?;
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
    if swept(robot, bundled) {
        names.extend(
            crate::inertial::REPORT_FILES
                .iter()
                .map(|&name| name.to_owned()),
        );
    }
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

/// Whether the report adds `K_i` against the payload for `robot`.
fn swept(robot: &Robot, bundled: bool) -> bool {
    bundled && robot.model.name == "K1207i"
}

/// One arm's section of the summary, its files put in `folder` and its chapter on
/// `page`.
fn section(
    robot: &Robot,
    folder: &mut Folder,
    bundled: bool,
    progress: &ProgressBar,
    page: &mut Page,
) -> Result<String, CliError> {
    let model = &robot.model;
    let mut summary = format!("\n## {} (`{}`)\n\n", model.name, robot.file.display());
    if let Some(text) = &model.summary {
        let _ = writeln!(summary, "{text}; {} joints.\n", model.dof());
    }
    arm::chapter(robot, page);
    for (stage, run) in arm::STAGES {
        progress.set_message(format!("{}: {stage}", model.name));
        summary.push_str(&run(robot, folder, page)?);
        progress.inc(1);
    }
    if swept(robot, bundled) {
        progress.set_message(format!("{}: K_i against the payload", model.name));
        summary.push_str(&crate::inertial::report_section(
            model,
            folder,
            &robot.folder,
            page,
        )?);
    }
    if showcased(robot, bundled) {
        progress.set_message(format!("{}: dynamics", model.name));
        summary.push_str(&crate::showcase::dynamics_section(
            robot.file.clone(),
            model,
            folder,
            &robot.folder,
            page,
        )?);
    }
    progress.inc(1);
    Ok(summary)
}
