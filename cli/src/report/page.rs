//! The report as one self-contained HTML page, `index.html`: a contents list, a section
//! per arm and one for the controller scenarios, figures inlined as SVG with captions,
//! formulas as MathML, the style and the playback script inlined. A content security
//! policy forbids every fetch, so the page reads nothing but itself.

use std::fmt::Write as _;

pub(crate) use crate::draw::layout::escape;

/// The page's style sheet.
const STYLE: &str = include_str!("page.css");
/// The page's script: the scenario playback (the page works without it).
const SCRIPT: &str = include_str!("page.js");

/// Whether a heading opens an arm's section (or the scenarios') or a part of one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Level {
    /// An `<h2>`: an arm, or the scenarios.
    Chapter,
    /// An `<h3>`: one stage of an arm, one scenario.
    Part,
}

/// One headed section of the page.
#[derive(Clone, Debug, PartialEq)]
struct Section {
    id: String,
    title: String,
    level: Level,
    body: String,
}

/// The page being assembled, section by section.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Page {
    sections: Vec<Section>,
}

impl Page {
    /// Adds a section headed `title` (plain text), its anchor `id`, its HTML `body`.
    pub(crate) fn push(&mut self, level: Level, id: &str, title: &str, body: String) {
        self.sections.push(Section {
            id: anchor(id),
            title: title.to_owned(),
            level,
            body,
        });
    }

    /// The whole document: `intro` (HTML) under the title, the contents, the sections.
    pub(crate) fn html(&self, intro: &str) -> String {
        let mut out = String::with_capacity(1 << 20);
        out.push_str(concat!(
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n",
            "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; ",
            "style-src 'unsafe-inline'; script-src 'unsafe-inline'; img-src data:\">\n",
            "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n",
            "<title>swingarm report</title>\n<style>\n"
        ));
        out.push_str(STYLE);
        out.push_str("</style>\n</head>\n<body>\n<header>\n<h1>swingarm report</h1>\n");
        out.push_str(intro);
        out.push_str("</header>\n");
        out.push_str(&self.contents());
        out.push_str("<main>\n");
        for section in &self.sections {
            let tag = match section.level {
                Level::Chapter => "h2",
                Level::Part => "h3",
            };
            let _ = write!(
                out,
                "<section id=\"{}\" class=\"{}\">\n<{tag}>{}</{tag}>\n{}</section>\n",
                section.id,
                tag,
                escape(&section.title),
                section.body
            );
        }
        out.push_str("</main>\n<script>\n");
        out.push_str(SCRIPT);
        out.push_str("</script>\n</body>\n</html>\n");
        out
    }

    /// The contents list: chapters, each with its parts.
    fn contents(&self) -> String {
        let mut out = String::from("<nav id=\"contents\">\n<h2>Contents</h2>\n<ol>\n");
        let mut open = false;
        for section in &self.sections {
            let link = format!("<a href=\"#{}\">{}</a>", section.id, escape(&section.title));
            match (section.level, open) {
                (Level::Chapter, true) => {
                    let _ = write!(out, "</ol></li>\n<li>{link}<ol>\n");
                }
                (Level::Chapter, false) => {
                    let _ = writeln!(out, "<li>{link}<ol>");
                    open = true;
                }
                (Level::Part, _) => {
                    let _ = writeln!(out, "<li>{link}</li>");
                }
            }
        }
        if open {
            out.push_str("</ol></li>\n");
        }
        out.push_str("</ol>\n</nav>\n");
        out
    }
}

/// An anchor made of `id`: lower-case letters, digits and `-` only.
fn anchor(id: &str) -> String {
    id.chars()
        .map(|c| match c {
            'a'..='z' | '0'..='9' | '-' => c,
            'A'..='Z' => c.to_ascii_lowercase(),
            _ => '-',
        })
        .collect()
}

/// A figure: the SVG inlined, its caption below (plain text, escaped).
pub(crate) fn figure(svg: &str, caption: &str) -> String {
    format!(
        "<figure>\n{}\n<figcaption>{}</figcaption>\n</figure>\n",
        svg_body(svg),
        escape(caption)
    )
}

/// An SVG document as an element to inline: from its `<svg` tag on.
pub(crate) fn svg_body(svg: &str) -> &str {
    svg.find("<svg")
        .map_or(svg, |start| svg[start..].trim_end())
}

/// A paragraph of plain text.
pub(crate) fn paragraph(text: &str) -> String {
    format!("<p>{}</p>\n", escape(text))
}

/// A table: the header cells, then the rows (cells already HTML).
pub(crate) fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut out = String::from("<table>\n<thead><tr>");
    for cell in header {
        let _ = write!(out, "<th>{}</th>", escape(cell));
    }
    out.push_str("</tr></thead>\n<tbody>\n");
    for row in rows {
        out.push_str("<tr>");
        for cell in row {
            let _ = write!(out, "<td>{cell}</td>");
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</tbody>\n</table>\n");
    out
}

/// A table of named facts, a name in each row's header cell (the value already HTML).
pub(crate) fn facts(rows: &[(&str, String)]) -> String {
    let mut out = String::from("<table class=\"facts\">\n<tbody>\n");
    for (name, value) in rows {
        let _ = writeln!(
            out,
            "<tr><th scope=\"row\">{}</th><td>{value}</td></tr>",
            escape(name)
        );
    }
    out.push_str("</tbody>\n</table>\n");
    out
}

/// A link to a file of the report, relative to the page.
pub(crate) fn file_link(path: &str) -> String {
    format!("<a href=\"{0}\"><code>{0}</code></a>", escape(path))
}

/// Pre-formatted text.
pub(crate) fn preformatted(text: &str) -> String {
    format!("<pre>{}</pre>\n", escape(text))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contents_nest_parts_under_chapters() {
        let mut page = Page::default();
        page.push(Level::Chapter, "Planar3R", "Planar3R", String::new());
        page.push(
            Level::Part,
            "planar3r-formulas",
            "Swing angles",
            "<p>x</p>".into(),
        );
        page.push(Level::Chapter, "scenarios", "Scenarios", String::new());
        let html = page.html("<p>intro</p>");
        assert!(html.contains(
            "<li><a href=\"#planar3r\">Planar3R</a><ol>\n<li><a href=\"#planar3r-formulas\">Swing angles</a></li>\n</ol></li>"
        ));
        assert!(html.contains("<section id=\"planar3r-formulas\" class=\"h3\">"));
        assert!(html.ends_with("</html>\n"));
        assert!(!html.contains("http://") && !html.contains("https://"));
    }

    #[test]
    fn captions_are_escaped_and_svg_inlined() {
        let figure = figure("<?xml?>\n<svg a=\"1\"></svg>\n", "a < b & c");
        assert!(figure.contains("<svg a=\"1\"></svg>\n<figcaption>a &lt; b &amp; c"));
        assert_eq!(anchor("K1207i joint/2"), "k1207i-joint-2");
    }
}
