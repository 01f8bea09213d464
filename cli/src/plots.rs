//! Line plots of time series and paths (the paper's Figs. 3, 6 and 7) as SVG, with
//! plotters' chart builder on its SVG backend and its built-in fallback text (no font
//! library): ticked axes with units, one colour per series, a legend beside the data
//! (never over it) whose marks are drawn as the lines are, a caption below; paths of
//! positions at one scale on both axes.

use plotters::backend::SVGBackend;
use plotters::chart::ChartBuilder;
use plotters::coord::Shift;
use plotters::drawing::{DrawingArea, IntoDrawingArea};
use plotters::element::{PathElement, Rectangle, Text};
use plotters::series::{DashedLineSeries, LineSeries};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, IntoFont, RGBColor, WHITE};

use crate::CliError;
use crate::draw::layout::{Axis, Layout, PixelBox};
use crate::draw::{self, Area, AreaError, CAPTION_FONT, DrawError, GRID, INK, LINE};
use crate::files::Output;

/// One line of a plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Its legend entry.
    pub label: String,
    /// The points `(x, y)`, in order; non-finite ones are left out.
    pub points: Vec<(f64, f64)>,
    /// A reference (a prediction, a plan): drawn dashed in ink instead of in a colour.
    pub reference: bool,
}

/// How the two axes of a plot are scaled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Aspect {
    /// Each axis fills the plot: for quantities of different kinds (time and angle).
    Free,
    /// One scale (px per unit) on both axes, the data centred: for positions, so that a
    /// path is drawn with its true shape.
    Equal,
}

/// A plot: series on one pair of axes.
#[derive(Clone, Debug, PartialEq)]
pub struct Plot {
    /// Written above the axes.
    pub title: String,
    /// The x axis's quantity and unit, as `t (s)`.
    pub x_label: String,
    /// The y axis's quantity and unit, as `error (rad)`.
    pub y_label: String,
    /// The lines, drawn in order, coloured lines taking [`PALETTE`] in turn.
    pub series: Vec<Series>,
    /// Written below the axes (wrapped).
    pub caption: String,
    /// How the axes are scaled.
    pub aspect: Aspect,
}

/// The colours of the series, in turn (Tableau 10's first six).
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// Width of the whole plot (px).
const WIDTH: i32 = 800;
/// Height of the title, the axes and the legend beside them, without the caption (px).
const BODY: i32 = 440;
/// Height of the title row (px).
const TITLE: i32 = 30;
/// Font size of the title, as plotters takes it.
const TITLE_FONT: f64 = 18.0;
/// Font size of tick labels and legend entries.
const SMALL_FONT: f64 = 14.0;
/// Font size of the axis labels.
const AXIS_FONT: f64 = 15.0;
/// Room around the chart (px).
const MARGIN: i32 = 12;
/// Room below the axes for the x labels, and left of them for the y labels (px).
const LABEL_AREA: (i32, i32) = (44, 76);
/// Height of one legend entry (px).
const ENTRY: i32 = 20;
/// Length of a legend entry's mark (px).
const MARK: i32 = 26;

/// Writes `plot` as an SVG file to `output`, saying so on stderr.
pub fn write(plot: &Plot, output: &Output) -> Result<(), CliError> {
    draw::write_svg(svg(plot), output)
}

/// The plot as SVG text, its layout declared.
pub fn svg(plot: &Plot) -> Result<String, DrawError> {
    let caption = draw::wrap(&plot.caption, WIDTH - 40, CAPTION_FONT);
    let height = BODY + 10 + LINE * caption.len() as i32;
    let legend_width = legend_width(plot);
    let mut text = String::new();
    let mut layout = Layout::default();
    {
        let root =
            SVGBackend::with_string(&mut text, (WIDTH as u32, height as u32)).into_drawing_area();
        root.fill(&WHITE).map_err(DrawError::of)?;
        let (body, bottom) = root.split_vertically(BODY);
        let (head, chart_row) = body.split_vertically(TITLE);
        let title = ("sans-serif", TITLE_FONT).into_font().color(&INK);
        let centred = title.pos(Pos::new(HPos::Center, VPos::Center));
        head.draw(&Text::new(
            plot.title.as_str(),
            (WIDTH / 2, TITLE / 2 + 2),
            centred,
        ))
        .map_err(DrawError::of)?;
        let (chart_area, legend_area) = chart_row.split_horizontally(WIDTH - legend_width);
        let area = chart(&chart_area, plot, &mut layout)?;
        if !plot.series.is_empty() {
            let offset = legend_area.get_base_pixel();
            let at = (offset.0 + 4, area.y);
            let legend =
                legend(&root, plot, at, legend_width - 4 - MARGIN).map_err(DrawError::of)?;
            layout.legend(legend);
        }
        draw::lines(&bottom, &caption, (20, 4), CAPTION_FONT).map_err(DrawError::of)?;
        root.present().map_err(DrawError::of)?;
    }
    Ok(layout.insert_into(text))
}

/// The axes and the series on `area`, declared in `layout`: the plotting area's box.
fn chart(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    plot: &Plot,
    layout: &mut Layout,
) -> Result<PixelBox, DrawError> {
    let (mut x, mut y) = bounds(plot);
    let builder = |x: (f64, f64), y: (f64, f64)| {
        ChartBuilder::on(area)
            .margin(MARGIN)
            .x_label_area_size(LABEL_AREA.0)
            .y_label_area_size(LABEL_AREA.1)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(DrawError::of)
    };
    if plot.aspect == Aspect::Equal {
        // Building draws nothing: measure the plotting area, then build at one scale.
        let (w, h) = builder(x, y)?.plotting_area().dim_in_pixel();
        (x, y) = equal(x, y, f64::from(w), f64::from(h));
    }
    let mut chart = builder(x, y)?;
    chart
        .configure_mesh()
        .light_line_style(GRID.mix(0.5))
        .bold_line_style(GRID)
        .axis_style(INK)
        .label_style(("sans-serif", SMALL_FONT).into_font().color(&INK))
        .axis_desc_style(("sans-serif", AXIS_FONT).into_font().color(&INK))
        .x_desc(plot.x_label.as_str())
        .y_desc(plot.y_label.as_str())
        .x_labels(8)
        .y_labels(8)
        .draw()
        .map_err(DrawError::of)?;
    let mut colours = PALETTE.iter().cycle();
    for series in &plot.series {
        let points = series
            .points
            .iter()
            .copied()
            .filter(|(a, b)| a.is_finite() && b.is_finite());
        if series.reference {
            let line = DashedLineSeries::new(points, 6, 4, INK.stroke_width(1));
            chart.draw_series(line).map_err(DrawError::of)?;
        } else {
            let colour = colours.next().copied().unwrap_or(INK);
            let line = LineSeries::new(points, colour.stroke_width(2));
            chart.draw_series(line).map_err(DrawError::of)?;
        }
    }
    let (px, py) = chart.plotting_area().get_pixel_range();
    let drawn = PixelBox::corners((px.start, py.start), (px.end, py.end));
    layout.data(
        drawn,
        Axis::new(x.0, x.1, unit(&plot.x_label)),
        Axis::new(y.0, y.1, unit(&plot.y_label)),
    );
    Ok(drawn)
}

/// The unit an axis label names in its last parentheses: `m` of `x (m)`.
pub fn unit(label: &str) -> &str {
    label
        .rfind('(')
        .and_then(|open| {
            let rest = &label[open + 1..];
            rest.find(')').map(|close| &rest[..close])
        })
        .unwrap_or("")
}

/// The ranges `x`, `y` widened about their centres so that a plotting area of `w × h`
/// px shows both at one scale.
fn equal(x: (f64, f64), y: (f64, f64), w: f64, h: f64) -> ((f64, f64), (f64, f64)) {
    let scale = (w / (x.1 - x.0)).min(h / (y.1 - y.0));
    let around = |(lo, hi): (f64, f64), px: f64| {
        let half = 0.5 * px / scale;
        let centre = 0.5 * (lo + hi);
        (centre - half, centre + half)
    };
    (around(x, w), around(y, h))
}

/// The width of the legend column: the longest entry's estimated width and the mark.
fn legend_width(plot: &Plot) -> i32 {
    let longest = plot
        .series
        .iter()
        .map(|s| s.label.chars().count())
        .max()
        .unwrap_or(0);
    let char_px = 0.6 * SMALL_FONT / 1.24;
    (f64::from(MARK + 34 + MARGIN) + char_px * longest as f64).ceil() as i32
}

/// The legend with its top-left corner at `at`, `width` px wide: a framed box with one
/// entry per series, its mark solid and coloured or dashed in ink as the line is drawn.
fn legend(root: &Area<'_>, plot: &Plot, at: (i32, i32), width: i32) -> Result<PixelBox, AreaError> {
    let height = 8 + ENTRY * plot.series.len() as i32;
    let frame = PixelBox::corners(at, (at.0 + width, at.1 + height));
    root.draw(&Rectangle::new(
        [at, (at.0 + width, at.1 + height)],
        WHITE.filled(),
    ))?;
    root.draw(&Rectangle::new(
        [at, (at.0 + width, at.1 + height)],
        INK.stroke_width(1),
    ))?;
    let font = ("sans-serif", SMALL_FONT).into_font().color(&INK);
    let mut colours = PALETTE.iter().cycle();
    for (k, series) in plot.series.iter().enumerate() {
        let y = at.1 + 4 + ENTRY * k as i32 + ENTRY / 2;
        let x = at.0 + 8;
        if series.reference {
            for dash in 0..3 {
                let start = x + dash * 10;
                let end = (start + 6).min(x + MARK);
                root.draw(&PathElement::new(
                    vec![(start, y), (end, y)],
                    INK.stroke_width(1),
                ))?;
            }
        } else {
            let colour = colours.next().copied().unwrap_or(INK);
            root.draw(&PathElement::new(
                vec![(x, y), (x + MARK, y)],
                colour.stroke_width(2),
            ))?;
        }
        let left = font.pos(Pos::new(HPos::Left, VPos::Center));
        root.draw(&Text::new(series.label.as_str(), (x + MARK + 8, y), left))?;
    }
    Ok(frame)
}

/// The ranges of x and y over every finite point, y widened by 8 % each side; a range of
/// one value is widened to show it.
fn bounds(plot: &Plot) -> ((f64, f64), (f64, f64)) {
    let finite = plot
        .series
        .iter()
        .flat_map(|s| &s.points)
        .filter(|(a, b)| a.is_finite() && b.is_finite());
    let mut x = (f64::INFINITY, f64::NEG_INFINITY);
    let mut y = x;
    for &(a, b) in finite {
        x = (x.0.min(a), x.1.max(a));
        y = (y.0.min(b), y.1.max(b));
    }
    let widen = |(lo, hi): (f64, f64), margin: f64| {
        if !(lo.is_finite() && hi.is_finite()) {
            (0.0, 1.0)
        } else if hi - lo <= 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
            let pad = (0.1 * lo.abs()).max(1e-6);
            (lo - pad, hi + pad)
        } else {
            let pad = margin * (hi - lo);
            (lo - pad, hi + pad)
        }
    };
    (widen(x, 0.0), widen(y, 0.08))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plot(series: Vec<Series>) -> Plot {
        Plot {
            title: "title".into(),
            x_label: "t (s)".into(),
            y_label: "error (rad)".into(),
            series,
            caption: "caption".into(),
            aspect: Aspect::Free,
        }
    }

    #[test]
    fn one_polyline_per_series_and_a_legend() {
        let line = |label: &str, reference| Series {
            label: label.into(),
            points: (0..50)
                .map(|k| (k as f64 * 0.1, (k as f64).sin()))
                .collect(),
            reference,
        };
        let text = svg(&plot(vec![
            line("first line", false),
            line("second line", true),
        ]))
        .unwrap_or_default();
        assert!(text.starts_with("<svg"), "{text}");
        // The solid line and the legend marks, then the dashed line's dashes.
        assert!(text.matches("<polyline").count() > 3);
        for expected in [
            "first line",
            "second line",
            "t (s)",
            "error (rad)",
            "caption",
        ] {
            assert!(text.contains(expected), "{expected} missing");
        }
    }

    #[test]
    fn empty_and_flat_plots_still_draw() {
        assert!(svg(&plot(Vec::new())).is_ok());
        let flat = Series {
            label: "flat".into(),
            points: vec![(0.0, 0.0), (1.0, 0.0), (f64::NAN, 2.0)],
            reference: false,
        };
        assert_eq!(bounds(&plot(vec![flat])), ((0.0, 1.0), (-1e-6, 1e-6)));
    }
}
