//! What a figure declares about its own layout, written into its SVG as a hidden group:
//! each data area with the ranges and units of its axes, each legend box. The report's
//! page reads it to place a scenario's moving arm, and the figure tests check the drawn
//! elements against it (legends off the data, units on every axis, one scale for
//! positions).

use std::fmt::Write as _;

/// A rectangle in pixels: left, top, width, height.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelBox {
    /// Left edge (px).
    pub x: i32,
    /// Top edge (px).
    pub y: i32,
    /// Width (px).
    pub width: i32,
    /// Height (px).
    pub height: i32,
}

impl PixelBox {
    /// The box from its top-left and bottom-right corners.
    pub fn corners(top_left: (i32, i32), bottom_right: (i32, i32)) -> PixelBox {
        PixelBox {
            x: top_left.0,
            y: top_left.1,
            width: bottom_right.0 - top_left.0,
            height: bottom_right.1 - top_left.1,
        }
    }

    /// Whether the two boxes share any interior point.
    pub fn overlaps(&self, other: &PixelBox) -> bool {
        self.x < other.x + other.width
            && other.x < self.x + self.width
            && self.y < other.y + other.height
            && other.y < self.y + self.height
    }
}

/// One axis of a data area: the values at its two ends and their unit.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The value at the left (x) or bottom (y) edge.
    pub from: f64,
    /// The value at the right (x) or top (y) edge.
    pub to: f64,
    /// The unit, as the axis label writes it in parentheses (`m`, `s`, `rad`).
    pub unit: String,
}

impl Axis {
    /// An axis from `from` to `to` in `unit`.
    pub fn new(from: f64, to: f64, unit: &str) -> Axis {
        Axis {
            from,
            to,
            unit: unit.to_owned(),
        }
    }
}

/// A part of the figure the layout names.
#[derive(Clone, Debug, PartialEq)]
enum Part {
    /// Where data is drawn, and what its axes mean.
    Data { area: PixelBox, x: Axis, y: Axis },
    /// A legend's box.
    Legend(PixelBox),
}

/// The named parts of one figure.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Layout {
    parts: Vec<Part>,
}

impl Layout {
    /// Declares a data area with its axes.
    pub fn data(&mut self, area: PixelBox, x: Axis, y: Axis) {
        self.parts.push(Part::Data { area, x, y });
    }

    /// Declares a legend box.
    pub fn legend(&mut self, area: PixelBox) {
        self.parts.push(Part::Legend(area));
    }

    /// The first data area and its axes, if any.
    pub fn first_data(&self) -> Option<(PixelBox, &Axis, &Axis)> {
        self.parts.iter().find_map(|part| match part {
            Part::Data { area, x, y } => Some((*area, x, y)),
            Part::Legend(_) => None,
        })
    }

    /// The hidden group that declares the parts: `<g class="layout" display="none">`
    /// holding a `<rect class="data">` (with `data-x`, `data-y` ranges and
    /// `data-x-unit`, `data-y-unit`) or `<rect class="legend">` per part.
    pub fn group(&self) -> String {
        let mut out = String::from("<g class=\"layout\" display=\"none\">");
        for part in &self.parts {
            let (class, area) = match part {
                Part::Data { area, .. } => ("data", area),
                Part::Legend(area) => ("legend", area),
            };
            let _ = write!(
                out,
                "<rect class=\"{class}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"",
                area.x, area.y, area.width, area.height
            );
            if let Part::Data { x, y, .. } = part {
                let _ = write!(
                    out,
                    " data-x=\"{} {}\" data-y=\"{} {}\" data-x-unit=\"{}\" data-y-unit=\"{}\"",
                    x.from,
                    x.to,
                    y.from,
                    y.to,
                    escape(&x.unit),
                    escape(&y.unit)
                );
            }
            out.push_str("/>");
        }
        out.push_str("</g>");
        out
    }

    /// `svg` (as plotters writes it) with the layout group after its opening tag.
    pub fn insert_into(&self, svg: String) -> String {
        match svg
            .find("<svg")
            .and_then(|start| svg[start..].find('>').map(|end| start + end + 1))
        {
            Some(at) => {
                let mut out = String::with_capacity(svg.len() + 256);
                out.push_str(&svg[..at]);
                out.push('\n');
                out.push_str(&self.group());
                out.push_str(&svg[at..]);
                out
            }
            None => svg,
        }
    }
}

/// Text safe inside an XML attribute or element.
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_group_follows_the_opening_tag() {
        let mut layout = Layout::default();
        let area = PixelBox::corners((10, 20), (110, 70));
        layout.data(area, Axis::new(-1.0, 1.0, "m"), Axis::new(0.0, 0.5, "m"));
        layout.legend(PixelBox::corners((120, 20), (200, 60)));
        let svg = layout.insert_into("<svg width=\"3\">\n<rect/></svg>".to_owned());
        assert!(
            svg.starts_with("<svg width=\"3\">\n<g class=\"layout\""),
            "{svg}"
        );
        assert!(svg.contains("data-x=\"-1 1\" data-y=\"0 0.5\" data-x-unit=\"m\""));
        assert!(svg.ends_with("<rect/></svg>"));
        assert!(!area.overlaps(&PixelBox::corners((110, 20), (200, 60))));
        assert!(area.overlaps(&PixelBox::corners((109, 69), (200, 90))));
    }
}
