//! A scenario's playback figure: the hand's path and the target drawn by [`draw`], the
//! arm drawn over them at the last recorded sample, the samples embedded as JSON, and a
//! time slider (hidden until the page's script runs) that moves the arm and shows the
//! phase, the swing angle and the brake at each sample (Fig. 5, Eqs. 29, 32, 21).

use std::fmt::Write as _;

use plotters::style::RGBColor;
use serde_json::json;

use super::page::{escape, svg_body};
use crate::draw::{self, DrawError, Drawing, FAILED, FREE, LOCKED, Panel};
use crate::scenario::ScenarioOutcome;

/// Metres kept in the embedded samples: 0.1 mm.
const DECIMALS: f64 = 1e4;

/// The playback figure of the scenario `name` as HTML, captioned `caption`.
pub(crate) fn figure(
    name: &str,
    outcome: &ScenarioOutcome,
    caption: &str,
) -> Result<String, DrawError> {
    let report = &outcome.report;
    let failed = report.failed;
    let drawing = Drawing {
        caption: String::new(),
        panels: vec![Panel {
            title: format!("{name} played back"),
            free_swinging: false,
            arms: Vec::new(),
            failed: failed.saturating_sub(1),
            hand_path: outcome
                .frames
                .iter()
                .filter_map(|f| f.last().copied())
                .collect(),
            target: outcome.drawing.panels.first().and_then(|p| p.target),
        }],
    };
    let everything: Vec<[f64; 2]> = outcome.frames.iter().flatten().copied().collect();
    let rendered = draw::render(&drawing, &everything, draw::LARGE)?;
    let last = outcome.frames.len().saturating_sub(1);
    let svg = match (rendered.frames.first(), outcome.frames.last()) {
        (Some(frame), Some(arm)) => {
            let pixels: Vec<(i32, i32)> = arm.iter().map(|&p| frame.pixel(p)).collect();
            with_overlay(
                &rendered.svg,
                &overlay(&pixels, failed, braked(outcome, last)),
            )
        }
        _ => rendered.svg,
    };
    let mut out = format!("<figure class=\"playback\" id=\"playback-{name}\">\n");
    out.push_str(svg_body(&svg));
    let _ = write!(
        out,
        "\n<div class=\"controls\" hidden><button type=\"button\">Play</button><input type=\"range\" min=\"0\" max=\"{last}\" value=\"{last}\" step=\"1\" aria-label=\"time of the sample shown\"></div>\n<output>{}</output>\n",
        escape(&readout(outcome, last))
    );
    let _ = write!(
        out,
        "<script type=\"application/json\" class=\"samples\">{}</script>\n<figcaption>{}</figcaption>\n</figure>\n",
        samples(outcome).replace("</", "<\\/"),
        escape(caption)
    );
    Ok(out)
}

/// Whether the failed joint's brake holds it at sample `k`.
fn braked(outcome: &ScenarioOutcome, k: usize) -> bool {
    outcome.report.samples.get(k).is_some_and(|s| s.braked)
}

/// What the figure says of sample `k` (the script says the same of the others).
fn readout(outcome: &ScenarioOutcome, k: usize) -> String {
    let i = outcome.report.failed;
    match outcome.report.samples.get(k) {
        Some(s) => format!(
            "t = {:.2} s · {} · θ̂{i} = {:.3} rad · brake {i} {}",
            s.t,
            s.phase,
            s.swing_angle,
            if s.braked {
                "on (locked)"
            } else {
                "off (free-swinging)"
            }
        ),
        None => "no samples".to_owned(),
    }
}

/// The samples as the script reads them: times, flattened frames (m), swing angles,
/// brakes, phases, the failed joint and the two colours of the arm.
fn samples(outcome: &ScenarioOutcome) -> String {
    let report = &outcome.report;
    let round = |x: f64| (x * DECIMALS).round() / DECIMALS;
    let frames: Vec<Vec<f64>> = outcome
        .frames
        .iter()
        .map(|f| f.iter().flat_map(|p| [round(p[0]), round(p[1])]).collect())
        .collect();
    let data = json!({
        "failed": report.failed,
        "t": report.samples.iter().map(|s| round(s.t)).collect::<Vec<_>>(),
        "swing": report.samples.iter().map(|s| round(s.swing_angle)).collect::<Vec<_>>(),
        "braked": report.samples.iter().map(|s| s.braked).collect::<Vec<_>>(),
        "phase": report.samples.iter().map(|s| s.phase.as_str()).collect::<Vec<_>>(),
        "frames": frames,
        "colours": { "locked": hex(LOCKED), "free": hex(FREE) },
    });
    data.to_string()
}

/// `#rrggbb`.
fn hex(colour: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", colour.0, colour.1, colour.2)
}

/// The moving arm at the pixels `arm` (base to hand): the base, the links, a circle per
/// joint (the failed one ringed red) and the hand.
fn overlay(arm: &[(i32, i32)], failed: usize, braked: bool) -> String {
    let colour = hex(if braked { LOCKED } else { FREE });
    let mut out = String::from("<g class=\"moving\">");
    if let Some(&(x, y)) = arm.first() {
        let _ = write!(
            out,
            "<polygon points=\"{x},{y} {},{} {},{}\" fill=\"#3c3c3c\" opacity=\"0.8\"/>",
            x - 9,
            y + 14,
            x + 9,
            y + 14
        );
    }
    let points: Vec<String> = arm.iter().map(|(x, y)| format!("{x},{y}")).collect();
    let _ = write!(
        out,
        "<polyline class=\"arm\" points=\"{}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"3\"/>",
        points.join(" ")
    );
    let joints = arm.len().saturating_sub(1);
    for (k, (x, y)) in arm.iter().take(joints).enumerate() {
        let ring = if k + 1 == failed {
            hex(FAILED)
        } else {
            "#555555".to_owned()
        };
        let _ = write!(
            out,
            "<circle class=\"joint\" cx=\"{x}\" cy=\"{y}\" r=\"5\" fill=\"#ffffff\" stroke=\"{ring}\" stroke-width=\"2\"/>"
        );
    }
    if let Some((x, y)) = arm.last() {
        let _ = write!(
            out,
            "<circle class=\"hand\" cx=\"{x}\" cy=\"{y}\" r=\"4\" fill=\"#333333\"/>"
        );
    }
    out.push_str("</g>");
    out
}

/// `svg` with `overlay` drawn last, before its closing tag.
fn with_overlay(svg: &str, overlay: &str) -> String {
    match svg.rfind("</svg>") {
        Some(end) => format!("{}{overlay}\n{}", &svg[..end], &svg[end..]),
        None => svg.to_owned(),
    }
}
