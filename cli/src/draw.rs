//! SVG drawings of an arm at key configurations (like the paper's Figs. 1 and 5): the
//! x–y projection of the frame origins as links, joints as circles, the base marked,
//! panels side by side on one scale, axes in metres, written with plotters' SVG backend;
//! the axes (`axes`) and the layout every figure declares (`layout`) are shared by the
//! other figures.

use plotters::backend::{DrawingBackend, SVGBackend};
use plotters::coord::Shift;
use plotters::drawing::{DrawingArea, IntoDrawingArea};
use plotters::element::{Circle, Drawable, PathElement, PointCollection, Polygon, Rectangle, Text};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, IntoFont, RGBColor, ShapeStyle, WHITE};
use plotters_backend::{BackendCoord, DrawingErrorKind};
use swingarm::{Arm, Config, Reference};

use crate::files::Output;
use crate::{CliError, note};

pub(crate) mod axes;
pub mod layout;

use axes::{Frame, Labels};
use layout::Layout;

/// One panel: an arm drawn at a few configurations, in one failure mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Written above the panel.
    pub title: String,
    /// Whether the failed joint swings freely here (else it is locked); sets the colour.
    pub free_swinging: bool,
    /// The configurations to draw, first to last, each the x–y projections of the frame
    /// origins `0..=n` (base to hand); later ones are drawn stronger.
    pub arms: Vec<Vec<[f64; 2]>>,
    /// Index (from 0) of the failed joint, whose circle is drawn red.
    pub failed: usize,
    /// A hand path drawn as a thin line (empty: none).
    pub hand_path: Vec<[f64; 2]>,
    /// A target drawn as crosshairs.
    pub target: Option<[f64; 2]>,
}

/// Panels side by side on one scale, with a caption below.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawing {
    /// Written below the panels.
    pub caption: String,
    /// The panels, left to right.
    pub panels: Vec<Panel>,
}

/// The x–y projections of the origins of frames `0..=N` of `arm` at `q`.
pub fn origins<const N: usize>(arm: &Reference<N>, q: &Config<N>) -> Vec<[f64; 2]> {
    let base = arm.chain().base.translation;
    std::iter::once([base[0], base[1]])
        .chain(
            arm.frames(q)
                .iter()
                .map(|frame| [frame.translation[0], frame.translation[1]]),
        )
        .collect()
}

/// Up to `count` indices into a sequence of `len`, evenly spaced, first and last included,
/// without repeats.
pub fn pick(len: usize, count: usize) -> Vec<usize> {
    if len == 0 || count == 0 {
        return Vec::new();
    }
    let mut picked: Vec<usize> = (0..count)
        .map(|k| match count {
            1 => len - 1,
            _ => (k * (len - 1) + (count - 1) / 2) / (count - 1),
        })
        .collect();
    picked.dedup();
    picked
}

/// Plotters' error, as its text (its type is generic over the backend).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct DrawError(pub String);

impl DrawError {
    /// The error plotters gave.
    pub(crate) fn of(error: impl std::fmt::Display) -> DrawError {
        DrawError(error.to_string())
    }
}

/// Writes `drawing` as an SVG file to `output`, saying so on stderr.
pub fn write(drawing: &Drawing, output: &Output) -> Result<(), CliError> {
    write_svg(svg(drawing), output)
}

/// The SVG drawn for the file `path` named by `argument`, or the error naming both.
pub(crate) fn drawn(
    svg: Result<String, DrawError>,
    argument: &'static str,
    path: &std::path::Path,
) -> Result<String, CliError> {
    svg.map_err(|why| CliError::Draw {
        argument,
        path: path.to_path_buf(),
        message: why.0,
    })
}

/// Writes an SVG drawn for `output` (or the error drawing it), saying so on stderr.
pub(crate) fn write_svg(svg: Result<String, DrawError>, output: &Output) -> Result<(), CliError> {
    let text = drawn(svg, output.argument(), output.path())?;
    output.write(text.as_bytes())?;
    note(format_args!("wrote {}", output.path().display()));
    Ok(())
}

/// Widest and tallest plot area of one panel of a drawing of several (px).
const PANEL_SIZE: (f64, f64) = (320.0, 380.0);
/// Widest and tallest plot area of a drawing's one panel when it is drawn large (px).
pub(crate) const LARGE: (f64, f64) = (620.0, 480.0);
/// Room left of a plot for the y tick numbers and the axis label (px).
const LEFT: i32 = axes::TICK_ROOM.1 + axes::LABEL_ROOM + 8;
/// Room right of a plot (px).
const RIGHT: i32 = 14;
/// Room below a plot for the x tick numbers and the axis label (px).
const BOTTOM: i32 = axes::TICK_ROOM.0 + axes::LABEL_ROOM + 6;
/// Font size of panel titles as plotters takes it (it writes `size / 1.24` px).
const TITLE_FONT: f64 = 18.0;
/// Font size of the caption.
pub(crate) const CAPTION_FONT: f64 = 16.0;
/// Height of a line of title or caption text (px).
pub(crate) const LINE: i32 = 19;

pub(crate) const LOCKED: RGBColor = RGBColor(31, 90, 160);
pub(crate) const FREE: RGBColor = RGBColor(200, 90, 0);
pub(crate) const FAILED: RGBColor = RGBColor(210, 20, 20);
pub(crate) const INK: RGBColor = RGBColor(60, 60, 60);
pub(crate) const GRID: RGBColor = RGBColor(225, 225, 225);
const PATH: RGBColor = RGBColor(0, 140, 70);

/// The metric bounds every panel shows, and the one scale (px per m) of both axes.
#[derive(Clone, Copy, Debug, PartialEq)]
struct View {
    x: (f64, f64),
    y: (f64, f64),
    scale: f64,
}

impl View {
    /// Bounds around everything drawn and the points `also`, with a margin, and the
    /// largest scale that fits a plot area of `size` px.
    fn fit(drawing: &Drawing, also: &[[f64; 2]], size: (f64, f64)) -> View {
        let points = drawing
            .panels
            .iter()
            .flat_map(|panel| {
                panel
                    .arms
                    .iter()
                    .flatten()
                    .chain(&panel.hand_path)
                    .chain(&panel.target)
            })
            .chain(also);
        let (mut x, mut y) = ((0.0f64, 0.0f64), (0.0f64, 0.0f64));
        for p in points.filter(|p| p[0].is_finite() && p[1].is_finite()) {
            x = (x.0.min(p[0]), x.1.max(p[0]));
            y = (y.0.min(p[1]), y.1.max(p[1]));
        }
        let margin = (0.08 * (x.1 - x.0).max(y.1 - y.0)).max(0.25);
        let (x, y) = ((x.0 - margin, x.1 + margin), (y.0 - margin, y.1 + margin));
        let scale = (size.0 / (x.1 - x.0)).min(size.1 / (y.1 - y.0));
        View { x, y, scale }
    }

    /// The frame of a panel whose plot's top-left corner is `origin`.
    fn frame(&self, origin: BackendCoord) -> Frame {
        Frame {
            origin,
            x: self.x,
            y: self.y,
            scale: self.scale,
        }
    }
}

/// A straight line in pixels, written as an SVG `<line>` (plotters' paths become
/// `<polyline>`s, which the arms' links use).
pub(crate) struct Rule {
    pub(crate) ends: [BackendCoord; 2],
    pub(crate) style: ShapeStyle,
}

impl<'a> PointCollection<'a, BackendCoord> for &'a Rule {
    type Point = &'a BackendCoord;
    type IntoIter = &'a [BackendCoord; 2];

    fn point_iter(self) -> Self::IntoIter {
        &self.ends
    }
}

impl<DB: DrawingBackend> Drawable<DB> for Rule {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut pos: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        match (pos.next(), pos.next()) {
            (Some(a), Some(b)) => backend.draw_line(a, b, &self.style),
            _ => Ok(()),
        }
    }
}

pub(crate) type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

/// What drawing on an [`Area`] may fail with.
pub(crate) type AreaError = plotters::drawing::DrawingAreaErrorKind<std::io::Error>;

/// A drawing as SVG text, with the frame of each panel (to draw more on it).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Rendered {
    /// The SVG text, its layout declared.
    pub(crate) svg: String,
    /// Each panel's frame, left to right.
    pub(crate) frames: Vec<Frame>,
}

/// The drawing as SVG text.
pub fn svg(drawing: &Drawing) -> Result<String, DrawError> {
    render(drawing, &[], PANEL_SIZE).map(|rendered| rendered.svg)
}

/// The drawing as SVG text with the frames of its panels, each at most `size` px, which
/// also show the points `also` (what will be drawn on them later).
pub(crate) fn render(
    drawing: &Drawing,
    also: &[[f64; 2]],
    size: (f64, f64),
) -> Result<Rendered, DrawError> {
    let view = View::fit(drawing, also, size);
    let (plot_w, plot_h) = view.frame((0, 0)).size();
    let panel_w = LEFT + plot_w + RIGHT;
    let count = drawing.panels.len().max(1) as i32;
    let width = (panel_w * count + RIGHT).max(420);
    let titles: Vec<Vec<String>> = drawing
        .panels
        .iter()
        .map(|panel| wrap(&panel.title, plot_w + RIGHT, TITLE_FONT))
        .collect();
    let title_lines = titles.iter().map(Vec::len).max().unwrap_or(0) as i32;
    let top = 10 + LINE * title_lines;
    let caption = wrap(&drawing.caption, width - LEFT - RIGHT, CAPTION_FONT);
    let height = top + plot_h + BOTTOM + 10 + LINE * caption.len() as i32;
    let mut text = String::new();
    let mut layout = Layout::default();
    let mut frames = Vec::with_capacity(drawing.panels.len());
    {
        let root =
            SVGBackend::with_string(&mut text, (width as u32, height as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(DrawError::of)?;
        for (k, (panel, title)) in drawing.panels.iter().zip(&titles).enumerate() {
            let frame = view.frame((k as i32 * panel_w + LEFT, top));
            draw_panel(&root, &frame, panel).map_err(DrawError::of)?;
            lines(&root, title, (frame.origin.0, 8), TITLE_FONT).map_err(DrawError::of)?;
            frame.declare(&mut layout);
            frames.push(frame);
        }
        let below = (LEFT, top + plot_h + BOTTOM + 6);
        lines(&root, &caption, below, CAPTION_FONT).map_err(DrawError::of)?;
        root.present().map_err(DrawError::of)?;
    }
    Ok(Rendered {
        svg: layout.insert_into(text),
        frames,
    })
}

/// Lines of text, the first with its top at `at`.
pub(crate) fn lines(
    root: &Area<'_>,
    lines: &[String],
    at: BackendCoord,
    size: f64,
) -> Result<(), AreaError> {
    let style = ("sans-serif", size).into_font().color(&INK);
    for (k, line) in lines.iter().enumerate() {
        root.draw(&Text::new(
            line.clone(),
            (at.0, at.1 + LINE * k as i32),
            style.pos(Pos::new(HPos::Left, VPos::Top)),
        ))?;
    }
    Ok(())
}

/// `text` broken at spaces into lines of about `width` px in a font of `size` (an
/// estimate: SVG text is measured by the viewer, not here).
pub(crate) fn wrap(text: &str, width: i32, size: f64) -> Vec<String> {
    let per_line = ((f64::from(width) / (0.5 * size / 1.24)) as usize).max(10);
    let mut out: Vec<String> = Vec::new();
    for word in text.split_whitespace() {
        match out.last_mut() {
            Some(line) if line.chars().count() + 1 + word.chars().count() <= per_line => {
                line.push(' ');
                line.push_str(word);
            }
            _ => out.push(word.to_owned()),
        }
    }
    out
}

/// One panel: grid, axes and labels, base, hand path, target, arms.
fn draw_panel(root: &Area<'_>, frame: &Frame, panel: &Panel) -> Result<(), AreaError> {
    let (plot_w, plot_h) = frame.size();
    axes::metric(root, frame, Labels::ALL, 0.0)?;
    let corner = (frame.origin.0 + plot_w, frame.origin.1 + plot_h);
    root.draw(&Rectangle::new([frame.origin, corner], INK.stroke_width(1)))?;
    if let Some(base) = panel.arms.first().and_then(|arm| arm.first()) {
        base_mark(root, frame.pixel(*base))?;
    }
    if panel.hand_path.len() > 1 {
        let path: Vec<_> = panel.hand_path.iter().map(|&p| frame.pixel(p)).collect();
        root.draw(&PathElement::new(path, PATH.stroke_width(2)))?;
    }
    if let Some(target) = panel.target {
        crosshairs(root, frame.pixel(target))?;
    }
    let color = if panel.free_swinging { FREE } else { LOCKED };
    let count = panel.arms.len();
    for (k, arm) in panel.arms.iter().enumerate() {
        let strength = if count > 1 {
            0.3 + 0.7 * k as f64 / (count - 1) as f64
        } else {
            1.0
        };
        let pixels: Vec<_> = arm.iter().map(|&p| frame.pixel(p)).collect();
        draw_arm(root, &pixels, color, strength, panel.failed)?;
    }
    Ok(())
}

/// The base: a dark triangle under the pixel `(x, y)`.
pub(crate) fn base_mark(root: &Area<'_>, (x, y): BackendCoord) -> Result<(), AreaError> {
    let triangle = vec![(x, y), (x - 9, y + 14), (x + 9, y + 14)];
    root.draw(&Polygon::new(triangle, INK.mix(0.8).filled()))?;
    Ok(())
}

/// One configuration: the links as a polyline, joints as circles (the failed one red),
/// the hand as a dot.
fn draw_arm(
    root: &Area<'_>,
    pixels: &[BackendCoord],
    color: RGBColor,
    strength: f64,
    failed: usize,
) -> Result<(), AreaError> {
    root.draw(&PathElement::new(
        pixels.to_vec(),
        color.mix(strength).stroke_width(3),
    ))?;
    let joints = pixels.len().saturating_sub(1);
    for (k, &p) in pixels.iter().take(joints).enumerate() {
        let ring = if k == failed { FAILED } else { color };
        root.draw(&Circle::new(p, 5, WHITE.filled()))?;
        root.draw(&Circle::new(p, 5, ring.mix(strength).stroke_width(2)))?;
    }
    if let Some(&hand) = pixels.last() {
        root.draw(&Circle::new(hand, 3, color.mix(strength).filled()))?;
    }
    Ok(())
}

/// A target: a cross and a ring.
fn crosshairs(root: &Area<'_>, (x, y): BackendCoord) -> Result<(), AreaError> {
    let style = FAILED.stroke_width(1);
    root.draw(&Rule {
        ends: [(x - 12, y), (x + 12, y)],
        style,
    })?;
    root.draw(&Rule {
        ends: [(x, y - 12), (x, y + 12)],
        style,
    })?;
    root.draw(&Circle::new((x, y), 7, style))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn picks_first_middle_and_last() {
        assert_eq!(pick(9, 3), [0, 4, 8]);
        assert_eq!(pick(2, 3), [0, 1]);
        assert_eq!(pick(1, 3), [0]);
        assert_eq!(pick(0, 3), Vec::<usize>::new());
        assert_eq!(pick(201, 5), [0, 50, 100, 150, 200]);
    }

    #[test]
    fn both_axes_have_one_scale() {
        let panel = Panel {
            title: "t".into(),
            free_swinging: false,
            arms: vec![vec![[0.0, 0.0], [3.0, 0.0], [3.0, -1.0]]],
            failed: 0,
            hand_path: Vec::new(),
            target: Some([-2.5, 0.0]),
        };
        let drawing = Drawing {
            caption: "c".into(),
            panels: vec![panel],
        };
        let view = View::fit(&drawing, &[], PANEL_SIZE);
        let (w, h) = view.frame((0, 0)).size();
        let metres = (view.x.1 - view.x.0, view.y.1 - view.y.0);
        assert!((w as f64 / metres.0 - h as f64 / metres.1).abs() < 1.0);
        let text = svg(&drawing).unwrap_or_default();
        assert!(text.starts_with("<svg"), "{text}");
        assert_eq!(text.matches("<polyline").count(), 1);
        assert!(text.contains("x (m)") && text.contains("y (m)"), "{text}");
        assert!(text.contains("<g class=\"layout\""), "{text}");
    }
}
