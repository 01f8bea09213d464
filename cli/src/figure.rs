//! Fig. 4 drawn with plotters' SVG backend: the guaranteed post-failure workspaces of a
//! planar arm, a row per kind of failure, a column per joint and one for any joint, each
//! region as runs of raster cells (downsampled to at most 200 a side), the base marked.

use plotters::backend::SVGBackend;
use plotters::drawing::IntoDrawingArea;
use plotters::element::{Circle, Rectangle, Text};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, IntoFont, RGBColor, WHITE};
use swingarm::workspace::{Kind, Region, Workspaces};

use crate::draw::{Area, AreaError, DrawError, INK};

/// Side of one panel (px).
const PANEL: i32 = 180;
/// Space between panels (px).
const GAP: i32 = 24;
/// Room left of the panels for the row names (px).
const LABEL: i32 = 110;
/// The most raster cells drawn along a side.
const MAX_CELLS: usize = 200;

/// The colour of each kind's regions, in the order of `Kind::ALL`.
const KINDS: [(&str, RGBColor); 3] = [
    ("free-swinging", RGBColor(0xd9, 0x82, 0x2b)),
    ("locking", RGBColor(0x2b, 0x6c, 0xb0)),
    ("switching", RGBColor(0x2f, 0x85, 0x5a)),
];
const FRAME: RGBColor = RGBColor(0xbb, 0xbb, 0xbb);
const BASE: RGBColor = RGBColor(0x22, 0x22, 0x22);

/// Fig. 4 for `robot` as SVG text.
pub fn workspaces(robot: &str, regions: &Workspaces) -> Result<String, DrawError> {
    let columns = regions.locking.joints.len() as i32 + 1;
    let width = LABEL + columns * (PANEL + GAP);
    let height = 40 + 3 * (PANEL + GAP) + 30;
    let mut text = String::new();
    {
        let root =
            SVGBackend::with_string(&mut text, (width as u32, height as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(DrawError::of)?;
        draw(&root, robot, regions, height).map_err(DrawError::of)?;
        root.present().map_err(DrawError::of)?;
    }
    Ok(text)
}

/// The titles, the panels and the caption.
fn draw(root: &Area<'_>, robot: &str, regions: &Workspaces, height: i32) -> Result<(), AreaError> {
    let font = ("sans-serif", 16.0).into_font().color(&INK);
    let columns = regions.locking.joints.len() + 1;
    for c in 0..columns {
        let title = if c + 1 == columns {
            "any joint".to_owned()
        } else {
            format!("joint {}", c + 1)
        };
        let x = LABEL + c as i32 * (PANEL + GAP) + PANEL / 2;
        let centred = font.pos(Pos::new(HPos::Center, VPos::Bottom));
        root.draw(&Text::new(title, (x, 26), centred))?;
    }
    for (row, (kind, (name, colour))) in Kind::ALL.iter().zip(KINDS).enumerate() {
        let workspace = regions.get(*kind);
        let y0 = 40 + row as i32 * (PANEL + GAP);
        let left = font.pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(name, (8, y0 + PANEL / 2), left))?;
        let all = workspace
            .joints
            .iter()
            .chain(core::iter::once(&workspace.any));
        for (c, region) in all.enumerate() {
            panel(root, region, (LABEL + c as i32 * (PANEL + GAP), y0), colour)?;
        }
    }
    let any = |kind: Kind| regions.get(kind).any.area;
    let caption = format!(
        "{robot}: areas for any joint: free-swinging {:.1} m², locking {:.1} m², switching {:.1} m²",
        any(Kind::FreeSwinging),
        any(Kind::Locking),
        any(Kind::Switching)
    );
    let left = font.pos(Pos::new(HPos::Left, VPos::Bottom));
    root.draw(&Text::new(caption, (8, height - 10), left))?;
    Ok(())
}

/// One region in the panel whose top-left corner is `(x0, y0)`, on a light frame.
fn panel(
    root: &Area<'_>,
    region: &Region,
    (x0, y0): (i32, i32),
    colour: RGBColor,
) -> Result<(), AreaError> {
    let grid = &region.grid;
    root.draw(&Rectangle::new(
        [(x0, y0), (x0 + PANEL, y0 + PANEL)],
        FRAME.stroke_width(1),
    ))?;
    let step = grid.width.max(grid.height).div_ceil(MAX_CELLS).max(1);
    let (cols, rows) = (grid.width.div_ceil(step), grid.height.div_ceil(step));
    let scale = f64::from(PANEL) / cols.max(rows).max(1) as f64;
    let px = |cells: usize| (cells as f64 * scale).round() as i32;
    for r in 0..rows {
        let filled = |c: usize| {
            (0..step).any(|dr| (0..step).any(|dc| grid.contains(c * step + dc, r * step + dr)))
        };
        let mut run: Option<usize> = None;
        for c in 0..=cols {
            match (c < cols && filled(c), run) {
                (true, None) => run = Some(c),
                (false, Some(start)) => {
                    // Row 0 of the raster is at the bottom.
                    let (top, bottom) = (y0 + PANEL - px(r + 1), y0 + PANEL - px(r));
                    let cells = [(x0 + px(start), top), (x0 + px(c), bottom.max(top + 1))];
                    root.draw(&Rectangle::new(cells, colour.filled()))?;
                    run = None;
                }
                _ => {}
            }
        }
    }
    // The base: where frame 0's origin falls on the raster.
    let cell = grid.cell * step as f64;
    let base = (
        x0 + (-grid.origin[0] / cell * scale).round() as i32,
        y0 + PANEL - (-grid.origin[1] / cell * scale).round() as i32,
    );
    root.draw(&Circle::new(base, 3, BASE.filled()))?;
    let small = ("sans-serif", 13.0).into_font().color(&INK);
    let label = format!("{:.2} m²", region.area);
    root.draw(&Text::new(
        label,
        (x0 + 4, y0 + 4),
        small.pos(Pos::new(HPos::Left, VPos::Top)),
    ))?;
    Ok(())
}
