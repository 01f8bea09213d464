//! Axes of drawn positions: a plot frame at one scale in both directions (px per metre),
//! light grid lines at a round step, tick labels in metres and the axis labels `x (m)`
//! and `y (m)`, and the frame's entry in the figure's [`Layout`].

use plotters::element::Text;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, FontTransform, IntoFont};
use plotters_backend::BackendCoord;

use super::layout::{Axis, Layout, PixelBox};
use super::{Area, AreaError, GRID, INK, Rule};

/// Font size of tick labels as plotters takes it (it writes `size / 1.24` px).
pub(crate) const TICK_FONT: f64 = 14.0;
/// Font size of axis labels.
pub(crate) const AXIS_FONT: f64 = 15.0;
/// Room beside a frame for its tick labels (px): below it, and left of it.
pub(crate) const TICK_ROOM: (i32, i32) = (18, 34);
/// Room beyond the tick labels for an axis label (px).
pub(crate) const LABEL_ROOM: i32 = 18;

/// A rectangle of the plane drawn at `scale` px per metre in both directions, its
/// top-left corner at the pixel `origin`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Frame {
    /// The top-left corner (px).
    pub(crate) origin: BackendCoord,
    /// The x range shown (m).
    pub(crate) x: (f64, f64),
    /// The y range shown (m).
    pub(crate) y: (f64, f64),
    /// px per metre, the same along both axes.
    pub(crate) scale: f64,
}

impl Frame {
    /// The frame's size (px).
    pub(crate) fn size(&self) -> (i32, i32) {
        (
            ((self.x.1 - self.x.0) * self.scale).round() as i32,
            ((self.y.1 - self.y.0) * self.scale).round() as i32,
        )
    }

    /// The pixel of the point `p` (m).
    pub(crate) fn pixel(&self, p: [f64; 2]) -> BackendCoord {
        (
            self.origin.0 + ((p[0] - self.x.0) * self.scale).round() as i32,
            self.origin.1 + ((self.y.1 - p[1]) * self.scale).round() as i32,
        )
    }

    /// The frame as a pixel box.
    pub(crate) fn area(&self) -> PixelBox {
        let (w, h) = self.size();
        PixelBox::corners(self.origin, (self.origin.0 + w, self.origin.1 + h))
    }

    /// Declares the frame in `layout` as a data area in metres; the ranges are those of
    /// the rounded pixel box, so that its scale is exactly the same along both axes.
    pub(crate) fn declare(&self, layout: &mut Layout) {
        let (w, h) = self.size();
        let x1 = self.x.0 + f64::from(w) / self.scale;
        let y0 = self.y.1 - f64::from(h) / self.scale;
        layout.data(
            self.area(),
            Axis::new(self.x.0, x1, "m"),
            Axis::new(y0, self.y.1, "m"),
        );
    }
}

/// Which of a frame's axes are numbered and labelled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Labels {
    /// Tick numbers below the frame.
    pub(crate) x_numbers: bool,
    /// Tick numbers left of the frame.
    pub(crate) y_numbers: bool,
    /// `x (m)` below the numbers.
    pub(crate) x_label: bool,
    /// `y (m)` left of the numbers, turned upright.
    pub(crate) y_label: bool,
}

impl Labels {
    /// Every axis numbered and labelled.
    pub(crate) const ALL: Labels = Labels {
        x_numbers: true,
        y_numbers: true,
        x_label: true,
        y_label: true,
    };
}

/// Grid lines at a round step with ticks on the frame's edges, numbered and labelled as
/// `labels` says; `step` 0 chooses one of about six to the longer side.
pub(crate) fn metric(
    root: &Area<'_>,
    frame: &Frame,
    labels: Labels,
    step: f64,
) -> Result<(), AreaError> {
    metric_named(root, frame, labels, step, ("x", "y"))
}

/// As [`metric`], the axes named `names` (horizontal, vertical: `x`, `z`) in their labels.
pub(crate) fn metric_named(
    root: &Area<'_>,
    frame: &Frame,
    labels: Labels,
    step: f64,
    names: (&str, &str),
) -> Result<(), AreaError> {
    let step = if step > 0.0 {
        step
    } else {
        round_step((frame.x.1 - frame.x.0).max(frame.y.1 - frame.y.0) / 6.0)
    };
    let (w, h) = frame.size();
    let (left, top) = frame.origin;
    let font = ("sans-serif", TICK_FONT).into_font().color(&INK);
    for x in ticks(frame.x, step) {
        let (px, _) = frame.pixel([x, 0.0]);
        rule(root, (px, top), (px, top + h), GRID)?;
        rule(root, (px, top + h), (px, top + h + 4), INK)?;
        if labels.x_numbers {
            let pos = Pos::new(HPos::Center, VPos::Top);
            root.draw(&Text::new(
                number(x, step),
                (px, top + h + 5),
                font.pos(pos),
            ))?;
        }
    }
    for y in ticks(frame.y, step) {
        let (_, py) = frame.pixel([0.0, y]);
        rule(root, (left, py), (left + w, py), GRID)?;
        rule(root, (left - 4, py), (left, py), INK)?;
        if labels.y_numbers {
            let pos = Pos::new(HPos::Right, VPos::Center);
            root.draw(&Text::new(number(y, step), (left - 6, py), font.pos(pos)))?;
        }
    }
    let axis = ("sans-serif", AXIS_FONT).into_font().color(&INK);
    if labels.x_label {
        let at = (left + w / 2, top + h + TICK_ROOM.0 + 2);
        let pos = Pos::new(HPos::Center, VPos::Top);
        root.draw(&Text::new(format!("{} (m)", names.0), at, axis.pos(pos)))?;
    }
    if labels.y_label {
        let at = (left - TICK_ROOM.1 - 4, top + h / 2);
        let upright = axis.transform(FontTransform::Rotate270);
        let pos = Pos::new(HPos::Center, VPos::Bottom);
        root.draw(&Text::new(format!("{} (m)", names.1), at, upright.pos(pos)))?;
    }
    Ok(())
}

/// A one-pixel line from `a` to `b`.
fn rule(
    root: &Area<'_>,
    a: BackendCoord,
    b: BackendCoord,
    colour: plotters::style::RGBColor,
) -> Result<(), AreaError> {
    root.draw(&Rule {
        ends: [a, b],
        style: colour.stroke_width(1),
    })
}

/// The round number (1, 2 or 5 times a power of ten) at or above `rough`.
pub(crate) fn round_step(rough: f64) -> f64 {
    if !(rough.is_finite() && rough > 0.0) {
        return 1.0;
    }
    let power = 10f64.powf(rough.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|&s| s >= rough)
        .unwrap_or(10.0 * power)
}

/// Multiples of `step` within `range`.
pub(crate) fn ticks(range: (f64, f64), step: f64) -> impl Iterator<Item = f64> {
    let first = (range.0 / step).ceil() as i64;
    let last = (range.1 / step).floor() as i64;
    (first..=last).map(move |k| k as f64 * step)
}

/// A tick label with as many decimals as the step needs.
pub(crate) fn number(value: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let text = format!("{value:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        format!("{:.decimals$}", 0.0)
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_round() {
        assert_eq!(round_step(0.7), 1.0);
        assert_eq!(round_step(0.3), 0.5);
        assert_eq!(round_step(0.15), 0.2);
        assert_eq!(round_step(0.0), 1.0);
        assert_eq!(number(-0.0, 0.5), "0.0");
        assert_eq!(number(-1.5, 0.5), "-1.5");
        assert_eq!(number(2.0, 1.0), "2");
    }

    #[test]
    fn a_declared_frame_has_one_scale() {
        let frame = Frame {
            origin: (50, 20),
            x: (-1.3, 2.1),
            y: (-3.05, 0.4),
            scale: 93.7,
        };
        let mut layout = Layout::default();
        frame.declare(&mut layout);
        let Some((area, x, y)) = layout.first_data() else {
            panic!("no data area");
        };
        let sx = (x.to - x.from) / f64::from(area.width);
        let sy = (y.to - y.from) / f64::from(area.height);
        assert!((sx - sy).abs() < 1e-12, "{sx} {sy}");
    }
}
