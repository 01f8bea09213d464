//! `swingarm report`: the paper's results for each description — formulas, post-failure
//! ranges (Table 5), the tabulation of Sec. 5.2, and for planar arms the workspaces of
//! Fig. 4 — written to a folder with a Markdown summary.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use indicatif::{ProgressBar, ProgressStyle};
use swingarm_codegen::formulas::{Style, formulas};

use crate::{load, to_json};

/// The bundled descriptions, reported when no file is named.
pub const BUNDLED: [&str; 5] = [
    "robots/planar3r.toml",
    "robots/k1207i.toml",
    "robots/panda.toml",
    "robots/ur5.toml",
    "robots/xarm7.toml",
];

/// Writes the report of every description in `files` (the bundled robots when empty)
/// under `out`, returning what to print: where everything went.
pub fn report(files: &[PathBuf], out: &Path) -> Result<String, String> {
    let bundled = files.is_empty();
    let files: Vec<PathBuf> = if bundled {
        BUNDLED.iter().map(PathBuf::from).collect()
    } else {
        files.to_vec()
    };
    let write = |path: &Path, text: &str| {
        std::fs::write(path, text)
            .map_err(|why| format!("error: cannot write {}: {why}", path.display()))
    };
    std::fs::create_dir_all(out)
        .map_err(|why| format!("error: cannot create {}: {why}", out.display()))?;
    // Five stages per description; drawn only on a terminal.
    let progress = ProgressBar::new(5 * files.len() as u64);
    if let Ok(style) = ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}") {
        progress.set_style(style);
    }
    let mut summary = String::from(
        "# swingarm report\n\nFailure tolerance through active braking, computed for each arm: its swing angles\n(Eq. 6) in closed form, the values each joint can still be locked at after it fails\n(Sec. 5.1, as Table 5), a configuration for every degree of those ranges (Sec. 5.2), and\nfor planar arms the hand's guaranteed post-failure workspaces (Fig. 4).\n",
    );
    for file in &files {
        let model = &load(file)?;
        let folder = model.name.to_lowercase();
        let dir = out.join(&folder);
        std::fs::create_dir_all(&dir)
            .map_err(|why| format!("error: cannot create {}: {why}", dir.display()))?;
        let _ = write!(summary, "\n## {} (`{}`)\n\n", model.name, file.display());
        if let Some(text) = &model.summary {
            let _ = writeln!(summary, "{text}; {} joints.\n", model.dof());
        }
        progress.set_message(format!("{}: formulas", model.name));
        write(
            &dir.join("formulas.txt"),
            &formulas(model, None, Style::Text).map_err(|e| format!("error: {e}"))?,
        )?;
        write(
            &dir.join("formulas.tex"),
            &formulas(model, None, Style::Latex).map_err(|e| format!("error: {e}"))?,
        )?;
        let _ = write!(
            summary,
            "### Swing angles\n\nJoint 1 (all joints in `{0}/formulas.txt`, LaTeX in `{0}/formulas.tex`):\n\n```text\n{1}```\n\n",
            folder,
            formulas(model, Some(0), Style::Text).map_err(|e| format!("error: {e}"))?
        );
        progress.inc(1);
        progress.set_message(format!("{}: ranges", model.name));
        let ranges = crate::ranges::ranges(model)?;
        let ranges_text = crate::ranges::render_text(&ranges);
        write(&dir.join("ranges.txt"), &ranges_text)?;
        write(&dir.join("ranges.json"), &to_json(&ranges)?)?;
        summary.push_str("### Post-failure joint ranges (Sec. 5.1)\n\n");
        summary.push_str(&ranges_markdown(&ranges));
        progress.inc(1);
        progress.set_message(format!("{}: table", model.name));
        let table_name = format!("{folder}/{folder}.table");
        let table_path = out.join(&table_name);
        let coverage = crate::table::table(model, &table_path, None)?;
        let (filled, bins) = coverage
            .joints
            .iter()
            .fold((0, 0), |(f, b), j| (f + j.filled, b + j.bins));
        let percent = if bins == 0 {
            100.0
        } else {
            100.0 * filled as f64 / bins as f64
        };
        let _ = write!(
            summary,
            "\n### Tabulated configurations (Sec. 5.2)\n\n`{table_name}`: {filled} of {bins} one-degree bins of the ranges filled ({percent:.1} %).\n"
        );
        progress.inc(1);
        progress.set_message(format!("{}: workspaces", model.name));
        match crate::workspace::compute(model, true) {
            Ok(areas) => {
                write(
                    &dir.join("workspace.txt"),
                    &crate::workspace::render_text(&areas),
                )?;
                write(&dir.join("workspace.json"), &to_json(&areas)?)?;
                if let Some(svg) = &areas.svg {
                    write(&dir.join("workspace.svg"), svg)?;
                }
                let _ = write!(
                    summary,
                    "\n### Guaranteed post-failure workspaces (Fig. 4)\n\nFor any single joint failure the hand can still reach {:.1} m² if the joint swings\nfreely, {:.1} m² if it is locked where it failed, and {:.1} m² when the brake can switch\nit between the two.\n\n```text\n{}```\n\n![workspaces]({}/workspace.svg)\n",
                    areas.free_swinging.any,
                    areas.locking.any,
                    areas.switching.any,
                    crate::workspace::render_text(&areas),
                    folder
                );
            }
            Err(why) => {
                let why = why.trim_start_matches("error: ");
                let _ = write!(summary, "\n### Workspaces\n\nNot computed: {why}\n");
            }
        }
        if bundled && model.name == "Planar3R" {
            progress.set_message(format!("{}: dynamics", model.name));
            summary.push_str(&crate::showcase::dynamics_section(model, &dir, &folder)?);
        }
        progress.inc(2);
    }
    if bundled {
        progress.set_message("scenarios");
        summary.push_str(&crate::showcase::scenarios_section(out)?);
    }
    progress.finish_and_clear();
    let path = out.join("summary.md");
    write(&path, &summary)?;
    Ok(format!(
        "wrote the report to {} (summary: {})\n",
        out.display(),
        path.display()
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
