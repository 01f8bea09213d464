//! Line plots of time series and paths (the paper's Figs. 3, 6 and 7) as SVG, with
//! plotters' chart builder on its SVG backend and its built-in fallback text (no font
//! library): ticked axes with units, a legend, one colour per series, a caption below.

use plotters::backend::SVGBackend;
use plotters::chart::{ChartBuilder, SeriesLabelPosition};
use plotters::drawing::IntoDrawingArea;
use plotters::element::PathElement;
use plotters::series::{DashedLineSeries, LineSeries};
use plotters::style::{Color, IntoFont, RGBColor, WHITE};

use crate::CliError;
use crate::draw::{self, CAPTION_FONT, DrawError, GRID, INK, LINE};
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

/// Plot size without the caption (px).
const SIZE: (u32, u32) = (720, 440);

/// Writes `plot` as an SVG file to `output`, saying so on stderr.
pub fn write(plot: &Plot, output: &Output) -> Result<(), CliError> {
    draw::write_svg(svg(plot), output)
}

/// The plot as SVG text.
pub fn svg(plot: &Plot) -> Result<String, DrawError> {
    let caption = draw::wrap(&plot.caption, SIZE.0 as i32 - 40, CAPTION_FONT);
    let height = SIZE.1 + 10 + (LINE * caption.len() as i32) as u32;
    let (x, y) = bounds(plot);
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (SIZE.0, height)).into_drawing_area();
        root.fill(&WHITE).map_err(DrawError::of)?;
        let (top, bottom) = root.split_vertically(SIZE.1);
        let mut chart = ChartBuilder::on(&top)
            .caption(&plot.title, ("sans-serif", 18).into_font().color(&INK))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(DrawError::of)?;
        chart
            .configure_mesh()
            .light_line_style(GRID.mix(0.5))
            .bold_line_style(GRID)
            .axis_style(INK)
            .label_style(("sans-serif", 13).into_font().color(&INK))
            .axis_desc_style(("sans-serif", 14).into_font().color(&INK))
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
            let (colour, annotation) = if series.reference {
                let style = INK.stroke_width(1);
                let line = DashedLineSeries::new(points, 6, 4, style);
                (INK, chart.draw_series(line).map_err(DrawError::of)?)
            } else {
                let colour = colours.next().copied().unwrap_or(INK);
                let line = LineSeries::new(points, colour.stroke_width(2));
                (colour, chart.draw_series(line).map_err(DrawError::of)?)
            };
            annotation
                .label(series.label.as_str())
                .legend(move |(px, py)| {
                    PathElement::new(vec![(px, py), (px + 20, py)], colour.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(INK)
            .label_font(("sans-serif", 13).into_font().color(&INK))
            .draw()
            .map_err(DrawError::of)?;
        draw::lines(&bottom, &caption, (20, 4), CAPTION_FONT).map_err(DrawError::of)?;
        root.present().map_err(DrawError::of)?;
    }
    Ok(text)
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
