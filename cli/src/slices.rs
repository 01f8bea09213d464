//! Slices of a spatial arm's post-failure workspaces, drawn like Fig. 4's panels: the
//! voxel regions cut by the plane x–y, x–z or y–z through a chosen point, a row per kind
//! of failure, a column per failed joint and one for any joint, axes in metres, each
//! slice's area above its panel. One SVG per plane (`slice-xy.svg`, …); a section
//! `z = 0` (a planar arm) has only x–y.

use plotters::backend::SVGBackend;
use plotters::drawing::IntoDrawingArea;
use plotters::element::{Circle, Rectangle, Text};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, IntoFont, RGBColor, WHITE};
use swingarm::workspace::Kind;
use swingarm::workspace::spatial::{SpatialWorkspaces, Voxels};

use crate::draw::axes::{self, Frame, Labels};
use crate::draw::layout::Layout;
use crate::draw::{Area, AreaError, CAPTION_FONT, DrawError, INK, LINE};
// The layout of Fig. 4's figure, with smaller panels.
use crate::figure::{AREA_FONT, FRAME, GAP_X, GAP_Y, KINDS, LEFT, MAX_CELLS, NAME_FONT, TOP};

/// Side of one panel (px).
const PANEL: i32 = 170;
const BASE: RGBColor = RGBColor(0x22, 0x22, 0x22);

/// A cutting plane, by the two axes it spans.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Plane {
    /// x across, y up: `z` fixed.
    Xy,
    /// x across, z up: `y` fixed.
    Xz,
    /// y across, z up: `x` fixed.
    Yz,
}

impl Plane {
    /// Every plane.
    pub const ALL: [Plane; 3] = [Plane::Xy, Plane::Xz, Plane::Yz];

    /// The axes across and up, and the one held fixed (0 = x, 1 = y, 2 = z).
    fn axes(self) -> (usize, usize, usize) {
        match self {
            Plane::Xy => (0, 1, 2),
            Plane::Xz => (0, 2, 1),
            Plane::Yz => (1, 2, 0),
        }
    }

    /// The file its figure is written to.
    pub fn file(self) -> &'static str {
        match self {
            Plane::Xy => "slice-xy.svg",
            Plane::Xz => "slice-xz.svg",
            Plane::Yz => "slice-yz.svg",
        }
    }

    /// The planes a region has: all three, or only x–y for a section `z = 0`.
    pub fn of(section: bool) -> &'static [Plane] {
        if section {
            &Plane::ALL[..1]
        } else {
            &Plane::ALL
        }
    }
}

const NAMES: [&str; 3] = ["x", "y", "z"];

/// One region cut by a plane: a square of `width` voxels a side, row 0 at the bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Slice {
    /// Voxels along each side.
    pub width: usize,
    /// The voxel side (m).
    pub cell: f64,
    /// Lattice steps from the base to the edge: centre `k` is at `(k − half)·cell`.
    pub half: usize,
    /// `[row][column]`, whether the region holds the centre.
    pub set: Vec<Vec<bool>>,
}

impl Slice {
    /// The region `voxels` cut by `plane` at the layer `layer` of its fixed axis.
    pub fn of(voxels: &Voxels, plane: Plane, layer: usize) -> Slice {
        let (across, up, fixed) = plane.axes();
        let width = voxels.width;
        let set = (0..width)
            .map(|row| {
                (0..width)
                    .map(|column| {
                        let mut cell = [0; 3];
                        cell[across] = column;
                        cell[up] = row;
                        cell[fixed] = layer;
                        voxels.contains(cell)
                    })
                    .collect()
            })
            .collect();
        Slice {
            width,
            cell: voxels.cell,
            half: voxels.half(),
            set,
        }
    }

    /// The area of the slice (m²): its voxels set times `h²`.
    pub fn area(&self) -> f64 {
        let count: usize = self
            .set
            .iter()
            .map(|r| r.iter().filter(|&&b| b).count())
            .sum();
        count as f64 * self.cell * self.cell
    }
}

/// The layer of each axis nearest the point `through` (m) in a raster like `voxels`, or
/// `None` when the point is beyond it (a section: z ignored).
pub fn layers(voxels: &Voxels, through: [f64; 3]) -> Option<[usize; 3]> {
    let point = if voxels.is_section() {
        [through[0], through[1], 0.0]
    } else {
        through
    };
    voxels.nearest(point)
}

/// Where the slices cut: the layer of each axis and its coordinate (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cut {
    /// The layer index along x, y and z.
    pub layers: [usize; 3],
    /// The lattice coordinates of those layers (m).
    pub at: [f64; 3],
}

impl Cut {
    /// The cut of `voxels` nearest `through`, if within them.
    pub fn nearest(voxels: &Voxels, through: [f64; 3]) -> Option<Cut> {
        let layers = layers(voxels, through)?;
        Some(Cut {
            layers,
            at: voxels.centre(layers),
        })
    }
}

/// The slices by `plane` of every region of `found` at `cut`, as SVG text with its layout
/// declared.
pub fn figure(
    robot: &str,
    found: &SpatialWorkspaces,
    plane: Plane,
    cut: &Cut,
) -> Result<String, DrawError> {
    let columns = found.joints.len() as i32 + 1;
    let width = LEFT + columns * (PANEL + GAP_X);
    let (across, up, fixed) = plane.axes();
    let caption = crate::draw::wrap(
        &format!(
            "{robot}'s post-failure workspaces cut by the {}–{} plane {} = {:.3} m ({} m voxels): a row per kind of failure, a column per failed joint and one for any joint (their intersection); each slice's area above its panel, the base's projection as a dot. Every voxel drawn has its centre reached by a configuration within every limit.",
            NAMES[across], NAMES[up], NAMES[fixed], cut.at[fixed], found.voxel
        ),
        width - 16,
        CAPTION_FONT,
    );
    let bottom = TOP + 3 * PANEL + 2 * GAP_Y + axes::TICK_ROOM.0 + axes::LABEL_ROOM + 12;
    let height = bottom + LINE * caption.len() as i32 + 8;
    let mut text = String::new();
    let mut layout = Layout::default();
    {
        let root =
            SVGBackend::with_string(&mut text, (width as u32, height as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(DrawError::of)?;
        draw(&root, found, plane, cut, &mut layout).map_err(DrawError::of)?;
        crate::draw::lines(&root, &caption, (8, bottom), CAPTION_FONT).map_err(DrawError::of)?;
        root.present().map_err(DrawError::of)?;
    }
    Ok(layout.insert_into(text))
}

/// The names of the columns and rows, and every panel.
fn draw(
    root: &Area<'_>,
    found: &SpatialWorkspaces,
    plane: Plane,
    cut: &Cut,
    layout: &mut Layout,
) -> Result<(), AreaError> {
    let font = ("sans-serif", NAME_FONT).into_font().color(&INK);
    let columns = found.joints.len() + 1;
    for c in 0..columns {
        let title = if c + 1 == columns {
            "any joint".to_owned()
        } else {
            format!("joint {}", c + 1)
        };
        let x = LEFT + c as i32 * (PANEL + GAP_X) + PANEL / 2;
        root.draw(&Text::new(
            title,
            (x, 6),
            font.pos(Pos::new(HPos::Center, VPos::Top)),
        ))?;
    }
    let (_, _, fixed) = plane.axes();
    for (row, (&kind, (name, colour))) in Kind::ALL.iter().zip(KINDS).enumerate() {
        let y0 = TOP + row as i32 * (PANEL + GAP_Y);
        let left = font.pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(name, (8, y0 + PANEL / 2), left))?;
        let regions = found
            .joints
            .iter()
            .map(|j| j.get(kind))
            .chain(core::iter::once(found.any(kind)));
        for (c, voxels) in regions.enumerate() {
            let origin = (LEFT + c as i32 * (PANEL + GAP_X), y0);
            let labels = Labels {
                x_numbers: true,
                y_numbers: true,
                x_label: row + 1 == Kind::ALL.len(),
                y_label: c == 0,
            };
            let slice = Slice::of(voxels, plane, cut.layers[fixed]);
            panel(root, &slice, plane, origin, colour, labels)?.declare(layout);
        }
    }
    Ok(())
}

/// One slice in the panel whose top-left corner is `origin`: axes, voxels, the base, the
/// area above. Returns the panel's frame.
fn panel(
    root: &Area<'_>,
    slice: &Slice,
    plane: Plane,
    origin: (i32, i32),
    colour: RGBColor,
    labels: Labels,
) -> Result<Frame, AreaError> {
    let edge = (slice.half as f64 + 0.5) * slice.cell;
    let frame = Frame {
        origin,
        x: (-edge, edge),
        y: (-edge, edge),
        scale: f64::from(PANEL) / (2.0 * edge),
    };
    let (across, up, _) = plane.axes();
    let step = axes::round_step(2.0 * edge / 4.0);
    axes::metric_named(root, &frame, labels, step, (NAMES[across], NAMES[up]))?;
    cells(root, slice, &frame, colour)?;
    let corner = (origin.0 + PANEL, origin.1 + PANEL);
    root.draw(&Rectangle::new([origin, corner], FRAME.stroke_width(1)))?;
    root.draw(&Circle::new(frame.pixel([0.0, 0.0]), 3, BASE.filled()))?;
    let small = ("sans-serif", AREA_FONT).into_font().color(&INK);
    root.draw(&Text::new(
        format!("{:.2} m²", slice.area()),
        (origin.0, origin.1 - 4),
        small.pos(Pos::new(HPos::Left, VPos::Bottom)),
    ))?;
    Ok(frame)
}

/// The slice's voxels as runs of filled rectangles, downsampled to at most
/// [`MAX_CELLS`] a side (a coarse cell is filled when any of its fine ones is).
fn cells(root: &Area<'_>, slice: &Slice, frame: &Frame, colour: RGBColor) -> Result<(), AreaError> {
    let step = slice.width.div_ceil(MAX_CELLS).max(1);
    let n = slice.width.div_ceil(step);
    let scale = f64::from(PANEL) * step as f64 / slice.width.max(1) as f64;
    let px = |cells: usize| ((cells as f64 * scale).round() as i32).min(PANEL);
    let (x0, y0) = frame.origin;
    let holds = |r: usize, c: usize| {
        slice
            .set
            .get(r)
            .and_then(|row| row.get(c))
            .copied()
            .unwrap_or(false)
    };
    for r in 0..n {
        let filled =
            |c: usize| (0..step).any(|dr| (0..step).any(|dc| holds(r * step + dr, c * step + dc)));
        let mut run: Option<usize> = None;
        for c in 0..=n {
            match (c < n && filled(c), run) {
                (true, None) => run = Some(c),
                (false, Some(start)) => {
                    let (top, bottom) = (y0 + PANEL - px(r + 1), y0 + PANEL - px(r));
                    let corners = [(x0 + px(start), top), (x0 + px(c), bottom.max(top + 1))];
                    root.draw(&Rectangle::new(corners, colour.filled()))?;
                    run = None;
                }
                _ => {}
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_name_their_axes() {
        assert_eq!(Plane::Xz.axes(), (0, 2, 1));
        assert_eq!(Plane::of(true), [Plane::Xy]);
        assert_eq!(Plane::of(false).len(), 3);
    }
}
