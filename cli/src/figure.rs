//! Fig. 4 drawn with plotters' SVG backend: the guaranteed post-failure workspaces of a
//! planar arm, a row per kind of failure, a column per joint and one for any joint. Each
//! panel has axes in metres with ticks, the base and the arm's reach circle, and the
//! region as runs of raster cells (downsampled to at most 200 a side); its area is
//! written above the panel, where nothing covers it.

use plotters::backend::SVGBackend;
use plotters::drawing::IntoDrawingArea;
use plotters::element::{Circle, Rectangle, Text};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, IntoFont, RGBColor, WHITE};
use swingarm::workspace::{Kind, Region, Workspaces};

use crate::draw::axes::{self, Frame, Labels};
use crate::draw::layout::Layout;
use crate::draw::{Area, AreaError, CAPTION_FONT, DrawError, INK, LINE};

/// Side of one panel (px).
const PANEL: i32 = 190;
/// Room between two panels of a row: the next one's tick numbers (px).
pub(crate) const GAP_X: i32 = axes::TICK_ROOM.1 + 12;
/// Room between two rows: the tick numbers, and the next row's area labels (px).
pub(crate) const GAP_Y: i32 = axes::TICK_ROOM.0 + 26;
/// Room left of the panels for the row names, the y label and the tick numbers (px).
pub(crate) const LEFT: i32 = 112 + axes::LABEL_ROOM + axes::TICK_ROOM.1;
/// Room above the first row for the column names and the area labels (px).
pub(crate) const TOP: i32 = 50;
/// The most raster cells drawn along a side.
pub(crate) const MAX_CELLS: usize = 200;
/// Font size of row and column names.
pub(crate) const NAME_FONT: f64 = 17.0;
/// Font size of the area labels.
pub(crate) const AREA_FONT: f64 = 15.0;

/// The colour of each kind's regions, in the order of `Kind::ALL`.
pub(crate) const KINDS: [(&str, RGBColor); 3] = [
    ("free-swinging", RGBColor(0xd9, 0x82, 0x2b)),
    ("locking", RGBColor(0x2b, 0x6c, 0xb0)),
    ("switching", RGBColor(0x2f, 0x85, 0x5a)),
];
pub(crate) const FRAME: RGBColor = RGBColor(0x99, 0x99, 0x99);
const BASE: RGBColor = RGBColor(0x22, 0x22, 0x22);
const REACH: RGBColor = RGBColor(0x55, 0x55, 0x55);

/// Fig. 4 for `robot` as SVG text, its layout declared.
pub fn workspaces(robot: &str, regions: &Workspaces) -> Result<String, DrawError> {
    let columns = regions.locking.joints.len() as i32 + 1;
    let width = LEFT + columns * (PANEL + GAP_X);
    let caption = draw_caption(robot, regions, width);
    let bottom = TOP + 3 * PANEL + 2 * GAP_Y + axes::TICK_ROOM.0 + axes::LABEL_ROOM + 12;
    let height = bottom + LINE * caption.len() as i32 + 8;
    let mut text = String::new();
    let mut layout = Layout::default();
    {
        let root =
            SVGBackend::with_string(&mut text, (width as u32, height as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(DrawError::of)?;
        draw(&root, regions, &mut layout).map_err(DrawError::of)?;
        crate::draw::lines(&root, &caption, (8, bottom), CAPTION_FONT).map_err(DrawError::of)?;
        root.present().map_err(DrawError::of)?;
    }
    Ok(layout.insert_into(text))
}

/// The caption's lines.
fn draw_caption(robot: &str, regions: &Workspaces, width: i32) -> Vec<String> {
    let any = |kind: Kind| regions.get(kind).any.area;
    let text = format!(
        "Fig. 4: {robot}'s guaranteed post-failure workspaces, per failed joint and for any joint (their intersection): free-swinging {:.1} m², locking {:.1} m², switching {:.1} m² for any joint. The dot marks the base, the grey circle the arm's reach ({:.2} m).",
        any(Kind::FreeSwinging),
        any(Kind::Locking),
        any(Kind::Switching),
        reach_of(&regions.locking.any.grid)
    );
    crate::draw::wrap(&text, width - 16, CAPTION_FONT)
}

/// The reach `ΣL` of the arm whose workspace `grid` is: the raster spans the reach about
/// the base and one cell more on each side (`swingarm::workspace::WorkspaceOptions`).
fn reach_of(grid: &swingarm::workspace::Grid) -> f64 {
    0.5 * grid.width as f64 * grid.cell - grid.cell
}

/// The names of the columns and rows and every panel.
fn draw(root: &Area<'_>, regions: &Workspaces, layout: &mut Layout) -> Result<(), AreaError> {
    let font = ("sans-serif", NAME_FONT).into_font().color(&INK);
    let columns = regions.locking.joints.len() + 1;
    for c in 0..columns {
        let title = if c + 1 == columns {
            "any joint".to_owned()
        } else {
            format!("joint {}", c + 1)
        };
        let x = LEFT + c as i32 * (PANEL + GAP_X) + PANEL / 2;
        let centred = font.pos(Pos::new(HPos::Center, VPos::Top));
        root.draw(&Text::new(title, (x, 6), centred))?;
    }
    for (row, (kind, (name, colour))) in Kind::ALL.iter().zip(KINDS).enumerate() {
        let workspace = regions.get(*kind);
        let y0 = TOP + row as i32 * (PANEL + GAP_Y);
        let left = font.pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(name, (8, y0 + PANEL / 2), left))?;
        let all = workspace
            .joints
            .iter()
            .chain(core::iter::once(&workspace.any));
        for (c, region) in all.enumerate() {
            let origin = (LEFT + c as i32 * (PANEL + GAP_X), y0);
            let labels = Labels {
                x_numbers: true,
                y_numbers: true,
                x_label: row + 1 == Kind::ALL.len(),
                y_label: c == 0,
            };
            let frame = panel(root, region, origin, colour, labels)?;
            frame.declare(layout);
        }
    }
    Ok(())
}

/// One region in the panel whose top-left corner is `origin`: axes, region, reach
/// circle, base, and the area above it. Returns the panel's frame.
fn panel(
    root: &Area<'_>,
    region: &Region,
    origin: (i32, i32),
    colour: RGBColor,
    labels: Labels,
) -> Result<Frame, AreaError> {
    let grid = &region.grid;
    let side = grid.width.max(grid.height).max(1) as f64 * grid.cell;
    let frame = Frame {
        origin,
        x: (grid.origin[0], grid.origin[0] + side),
        y: (grid.origin[1], grid.origin[1] + side),
        scale: f64::from(PANEL) / side,
    };
    axes::metric(root, &frame, labels, 1.0)?;
    cells(root, region, &frame, colour)?;
    let corner = (origin.0 + PANEL, origin.1 + PANEL);
    root.draw(&Rectangle::new([origin, corner], FRAME.stroke_width(1)))?;
    let base = frame.pixel([0.0, 0.0]);
    let reach = (reach_of(grid) * frame.scale).round() as i32;
    root.draw(&Circle::new(base, reach.max(1), REACH.stroke_width(1)))?;
    root.draw(&Circle::new(base, 3, BASE.filled()))?;
    let small = ("sans-serif", AREA_FONT).into_font().color(&INK);
    root.draw(&Text::new(
        format!("{:.2} m²", region.area),
        (origin.0, origin.1 - 4),
        small.pos(Pos::new(HPos::Left, VPos::Bottom)),
    ))?;
    Ok(frame)
}

/// The region's cells as runs of filled rectangles, downsampled to at most
/// [`MAX_CELLS`] a side (a coarse cell is filled when any of its fine ones is).
fn cells(
    root: &Area<'_>,
    region: &Region,
    frame: &Frame,
    colour: RGBColor,
) -> Result<(), AreaError> {
    let grid = &region.grid;
    let step = grid.width.max(grid.height).div_ceil(MAX_CELLS).max(1);
    let (cols, rows) = (grid.width.div_ceil(step), grid.height.div_ceil(step));
    let scale = f64::from(PANEL) / cols.max(rows).max(1) as f64;
    let px = |cells: usize| (cells as f64 * scale).round() as i32;
    let (x0, y0) = frame.origin;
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
    Ok(())
}
