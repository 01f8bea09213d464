//! `swingarm workspace`: the guaranteed post-failure workspaces of a planar arm (Sec. 6.1.1,
//! Fig. 4) — areas per joint and for any joint, JSON, and the figure as SVG.

use std::fmt::Write as _;

use serde::Serialize;
use swingarm::workspace::{Kind, Region, WorkspaceOptions, Workspaces, workspaces};
use swingarm_codegen::Model;

use swingarm_bridge::{WithDof, reference, with_dof};

/// The areas of one kind of failure.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct KindAreas {
    /// The intersection over joints: what survives any single failure (m²).
    pub any: f64,
    /// One per joint, base to hand (m²).
    pub per_joint: Vec<f64>,
}

/// What `workspace` computed; serialised, the `--json` output.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkspaceReport {
    /// The arm's name.
    pub robot: String,
    /// The joint swings freely.
    pub free_swinging: KindAreas,
    /// The joint is stuck at an unknown value.
    pub locking: KindAreas,
    /// The brake can lock the joint anywhere in `K_i`.
    pub switching: KindAreas,
    /// The figure, when asked for.
    #[serde(skip)]
    pub svg: Option<String>,
}

struct Job<'a> {
    model: &'a Model,
    draw: bool,
}

impl WithDof for Job<'_> {
    type Output = Result<WorkspaceReport, String>;

    fn run<const N: usize>(self) -> Self::Output {
        let arm = reference::<N>(self.model).ok_or("the description's joint count changed")?;
        let regions = workspaces(&arm, &WorkspaceOptions::default())
            .map_err(|why| format!("error: {}: {why}", self.model.name))?;
        let areas = |kind: Kind| {
            let w = regions.get(kind);
            KindAreas {
                any: w.any.area,
                per_joint: w.joints.iter().map(|r| r.area).collect(),
            }
        };
        Ok(WorkspaceReport {
            robot: self.model.name.clone(),
            free_swinging: areas(Kind::FreeSwinging),
            locking: areas(Kind::Locking),
            switching: areas(Kind::Switching),
            svg: self.draw.then(|| figure(&self.model.name, &regions)),
        })
    }
}

/// The workspaces of `model` (a planar arm; a spatial one is a clear error).
pub fn compute(model: &Model, draw: bool) -> Result<WorkspaceReport, String> {
    with_dof(model.dof(), Job { model, draw })
        .unwrap_or_else(|| Err(format!("error: {} has too many joints", model.name)))
}

/// The text report, like the Fig. 4 caption.
pub fn render_text(report: &WorkspaceReport) -> String {
    let mut out = format!(
        "{}: guaranteed post-failure workspaces (m²), Fig. 4\n\n",
        report.robot
    );
    let joints = report.locking.per_joint.len();
    let _ = write!(out, "{:<15}", "failure");
    for j in 1..=joints {
        let _ = write!(out, "{:>10}", format!("joint {j}"));
    }
    let _ = writeln!(out, "{:>10}", "any");
    for (name, areas) in [
        ("free-swinging", &report.free_swinging),
        ("locking", &report.locking),
        ("switching", &report.switching),
    ] {
        let _ = write!(out, "{name:<15}");
        for a in &areas.per_joint {
            let _ = write!(out, "{a:>10.3}");
        }
        let _ = writeln!(out, "{:>10.3}", areas.any);
    }
    out
}

/// Fig. 4 as SVG: a row per kind of failure, a column per joint and one for any joint;
/// each region drawn as runs of raster cells, downsampled to at most 200 a side.
fn figure(robot: &str, regions: &Workspaces) -> String {
    const PANEL: f64 = 180.0;
    const GAP: f64 = 24.0;
    const LABEL: f64 = 110.0;
    let colours = [
        ("free-swinging", "#d9822b"),
        ("locking", "#2b6cb0"),
        ("switching", "#2f855a"),
    ];
    let columns = regions.locking.joints.len() + 1;
    let width = LABEL + columns as f64 * (PANEL + GAP);
    let height = 40.0 + 3.0 * (PANEL + GAP) + 30.0;
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"sans-serif\" font-size=\"13\" shape-rendering=\"crispEdges\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    );
    for c in 0..columns {
        let title = if c + 1 == columns {
            "any joint".to_owned()
        } else {
            format!("joint {}", c + 1)
        };
        let x = LABEL + c as f64 * (PANEL + GAP) + PANEL / 2.0;
        let _ = writeln!(
            svg,
            "<text x=\"{x:.1}\" y=\"26\" text-anchor=\"middle\">{title}</text>"
        );
    }
    for (row, kind) in Kind::ALL.iter().enumerate() {
        let workspace = regions.get(*kind);
        let (name, colour) = colours[row];
        let y0 = 40.0 + row as f64 * (PANEL + GAP);
        let _ = writeln!(
            svg,
            "<text x=\"8\" y=\"{:.1}\">{name}</text>",
            y0 + PANEL / 2.0
        );
        for (c, region) in workspace
            .joints
            .iter()
            .chain(core::iter::once(&workspace.any))
            .enumerate()
        {
            let x0 = LABEL + c as f64 * (PANEL + GAP);
            panel(&mut svg, region, x0, y0, PANEL, colour);
        }
    }
    let any = |kind: Kind| regions.get(kind).any.area;
    let _ = writeln!(
        svg,
        "<text x=\"8\" y=\"{:.1}\">{robot}: areas for any joint: free-swinging {:.1} m², locking {:.1} m², switching {:.1} m²</text>",
        height - 10.0,
        any(Kind::FreeSwinging),
        any(Kind::Locking),
        any(Kind::Switching)
    );
    svg.push_str("</svg>\n");
    svg
}

/// One region in a `size`-pixel square at (`x0`, `y0`), the base marked, on a light frame.
fn panel(svg: &mut String, region: &Region, x0: f64, y0: f64, size: f64, colour: &str) {
    let grid = &region.grid;
    let _ = writeln!(
        svg,
        "<rect x=\"{x0:.1}\" y=\"{y0:.1}\" width=\"{size:.1}\" height=\"{size:.1}\" fill=\"none\" stroke=\"#bbb\"/>"
    );
    let step = grid.width.max(grid.height).div_ceil(200).max(1);
    let (cols, rows) = (grid.width.div_ceil(step), grid.height.div_ceil(step));
    let scale = size / cols.max(rows) as f64;
    for r in 0..rows {
        let mut run: Option<usize> = None;
        for c in 0..=cols {
            let filled = c < cols
                && (0..step)
                    .any(|dr| (0..step).any(|dc| grid.contains(c * step + dc, r * step + dr)));
            match (filled, run) {
                (true, None) => run = Some(c),
                (false, Some(start)) => {
                    // Row 0 of the raster is at the bottom.
                    let y = y0 + size - (r + 1) as f64 * scale;
                    let _ = writeln!(
                        svg,
                        "<rect x=\"{:.2}\" y=\"{y:.2}\" width=\"{:.2}\" height=\"{scale:.2}\" fill=\"{colour}\"/>",
                        x0 + start as f64 * scale,
                        (c - start) as f64 * scale
                    );
                    run = None;
                }
                _ => {}
            }
        }
    }
    // The base: where frame 0's origin falls on the raster.
    let (bx, by) = (
        -grid.origin[0] / (grid.cell * step as f64) * scale,
        -grid.origin[1] / (grid.cell * step as f64) * scale,
    );
    let _ = writeln!(
        svg,
        "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3\" fill=\"#222\"/>",
        x0 + bx,
        y0 + size - by
    );
    let _ = writeln!(
        svg,
        "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\" fill=\"#444\">{:.2} m²</text>",
        x0 + 4.0,
        y0 + 14.0,
        region.area
    );
}
