//! A figure as the tests read it: the parts its layout declares (data areas with their
//! axes, legend boxes), and what it draws — texts with an estimate of their boxes,
//! polylines and rectangles — by their coordinates.
#![allow(
    dead_code,
    clippy::panic,
    reason = "a test helper fails the test by panicking"
)]

/// A rectangle: left, top, right, bottom (px).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Box2 {
    pub(crate) left: f64,
    pub(crate) top: f64,
    pub(crate) right: f64,
    pub(crate) bottom: f64,
}

impl Box2 {
    /// Whether the two share an interior point.
    pub(crate) fn overlaps(&self, other: &Box2) -> bool {
        self.left < other.right
            && other.left < self.right
            && self.top < other.bottom
            && other.top < self.bottom
    }

    /// Whether `other` lies within this box.
    pub(crate) fn holds(&self, other: &Box2) -> bool {
        self.left <= other.left
            && other.right <= self.right
            && self.top <= other.top
            && other.bottom <= self.bottom
    }

    /// Whether the point lies strictly inside.
    pub(crate) fn contains(&self, (x, y): (f64, f64)) -> bool {
        self.left < x && x < self.right && self.top < y && y < self.bottom
    }
}

/// A data area and its axes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Data {
    pub(crate) area: Box2,
    pub(crate) x: (f64, f64),
    pub(crate) y: (f64, f64),
    pub(crate) x_unit: String,
    pub(crate) y_unit: String,
}

/// A drawn text.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Label {
    pub(crate) text: String,
    /// An estimate from its anchor, font size and length: at most the drawn box.
    pub(crate) area: Box2,
}

/// What one figure declares and draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Figure {
    pub(crate) data: Vec<Data>,
    pub(crate) legends: Vec<Box2>,
    pub(crate) labels: Vec<Label>,
    pub(crate) polylines: Vec<Vec<(f64, f64)>>,
    pub(crate) rects: Vec<Box2>,
}

/// Reads the SVG text of one figure (an error names what is wrong).
pub(crate) fn read(svg: &str) -> Result<Figure, String> {
    let document = roxmltree::Document::parse(svg).map_err(|why| why.to_string())?;
    let root = document.root_element();
    if root.tag_name().name() != "svg" {
        return Err(format!("the root is <{}>", root.tag_name().name()));
    }
    let mut figure = Figure::default();
    for node in root.descendants().filter(|n| n.is_element()) {
        let declared = node
            .ancestors()
            .any(|a| a.attribute("class") == Some("layout"));
        match (node.tag_name().name(), declared) {
            ("rect", true) => declare(&mut figure, node)?,
            ("rect", false) => figure.rects.push(rect(node)?),
            ("text", false) => figure.labels.push(label(node)?),
            ("polyline", false) => figure.polylines.push(points(node)?),
            _ => {}
        }
    }
    Ok(figure)
}

fn number(node: roxmltree::Node<'_, '_>, name: &str) -> Result<f64, String> {
    node.attribute(name)
        .ok_or_else(|| format!("<{}> has no {name}", node.tag_name().name()))?
        .trim_end_matches("em")
        .trim_end_matches("ex")
        .parse()
        .map_err(|why| format!("{name}: {why}"))
}

fn rect(node: roxmltree::Node<'_, '_>) -> Result<Box2, String> {
    let (x, y) = (number(node, "x")?, number(node, "y")?);
    Ok(Box2 {
        left: x,
        top: y,
        right: x + number(node, "width")?,
        bottom: y + number(node, "height")?,
    })
}

fn pair(node: roxmltree::Node<'_, '_>, name: &str) -> Result<(f64, f64), String> {
    let text = node.attribute(name).ok_or(format!("no {name}"))?;
    let values: Vec<f64> = text
        .split_whitespace()
        .map(|v| v.parse().map_err(|_| format!("{name}: {text}")))
        .collect::<Result<_, _>>()?;
    match values[..] {
        [a, b] => Ok((a, b)),
        _ => Err(format!("{name}: {text}")),
    }
}

fn declare(figure: &mut Figure, node: roxmltree::Node<'_, '_>) -> Result<(), String> {
    let area = rect(node)?;
    match node.attribute("class") {
        Some("legend") => figure.legends.push(area),
        Some("data") => figure.data.push(Data {
            area,
            x: pair(node, "data-x")?,
            y: pair(node, "data-y")?,
            x_unit: node.attribute("data-x-unit").unwrap_or("").to_owned(),
            y_unit: node.attribute("data-y-unit").unwrap_or("").to_owned(),
        }),
        other => return Err(format!("a layout rect of class {other:?}")),
    }
    Ok(())
}

fn points(node: roxmltree::Node<'_, '_>) -> Result<Vec<(f64, f64)>, String> {
    let text = node.attribute("points").unwrap_or("");
    text.split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').ok_or(format!("points: {p}"))?;
            Ok((
                x.parse().map_err(|_| format!("points: {p}"))?,
                y.parse().map_err(|_| format!("points: {p}"))?,
            ))
        })
        .collect()
}

/// A text and its estimated box: about half an em per character (narrower than any
/// sans-serif face draws), as high as its font size, placed by its anchor and `dy`, and
/// turned with its `rotate(270)`.
fn label(node: roxmltree::Node<'_, '_>) -> Result<Label, String> {
    let text: String = node.text().unwrap_or("").trim().to_owned();
    let (x, y, size) = (
        number(node, "x")?,
        number(node, "y")?,
        number(node, "font-size")?,
    );
    let width = 0.5 * size * text.chars().count() as f64;
    let height = 0.8 * size;
    let (left, right) = match node.attribute("text-anchor") {
        Some("middle") => (x - width / 2.0, x + width / 2.0),
        Some("end") => (x - width, x),
        _ => (x, x + width),
    };
    let (top, bottom) = match node.attribute("dy") {
        Some("0.76em") => (y, y + height),
        Some("0.5ex") => (y - height / 2.0, y + height / 2.0),
        _ => (y - height, y),
    };
    let mut area = Box2 {
        left: left + 1.0,
        top: top + 1.0,
        right: right - 1.0,
        bottom: bottom - 1.0,
    };
    if node
        .attribute("transform")
        .is_some_and(|t| t.starts_with("rotate(270"))
    {
        // (x + dx, y + dy) turns to (x + dy, y − dx).
        area = Box2 {
            left: x + (area.top - y),
            right: x + (area.bottom - y),
            top: y - (area.right - x),
            bottom: y - (area.left - x),
        };
    }
    Ok(Label { text, area })
}
