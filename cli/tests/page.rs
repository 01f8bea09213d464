//! The report as a reader meets it: every figure it writes (axes with units, legends off
//! the data, one scale for positions, labels nothing covers) and its page, `index.html`
//! (self-contained, navigable, every figure captioned), checked in headless Chromium.
//!
//! The browser test needs tools from outside cargo: Debian's `chromium` and
//! `playwright-core` from the npm registry in `target/browser-test/` (both installed by
//! `.ci/run`). Without them it says what it skipped, unless `SWINGARM_CI` is set: then it
//! fails.

#![allow(clippy::panic, reason = "a test fails by panicking")]

mod common;
mod svg;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use serde_json::Value;

/// The report of the bundled robots, written once for all the tests here.
fn report() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("page-report");
        let _ = std::fs::remove_dir_all(&dir);
        let output = common::swingarm(&["report", "-o", &dir.display().to_string()]);
        assert!(output.status.success(), "{}", common::stderr(&output));
        let printed = common::stdout(&output);
        assert!(
            printed.contains("index.html"),
            "where the page is: {printed}"
        );
        dir
    })
}

/// Every SVG file under `dir`, with its path relative to `dir`.
fn svg_files(dir: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        let entries = std::fs::read_dir(&folder).unwrap_or_else(|why| panic!("{why}"));
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                folders.push(path);
            } else if path.extension().is_some_and(|e| e == "svg") {
                let text = std::fs::read_to_string(&path).unwrap_or_default();
                let name = path
                    .strip_prefix(dir)
                    .unwrap_or(&path)
                    .display()
                    .to_string();
                out.push((name, text));
            }
        }
    }
    out.sort();
    out
}

/// Every figure of the report: each SVG file, and each SVG inlined in the page.
fn figures() -> Vec<(String, svg::Figure)> {
    let mut out: Vec<(String, String)> = svg_files(report());
    let page = std::fs::read_to_string(report().join("index.html")).unwrap_or_default();
    for (k, piece) in page.split("<svg ").skip(1).enumerate() {
        let end = piece
            .find("</svg>")
            .map_or(piece.len(), |e| e + "</svg>".len());
        let text = format!("<svg {}", &piece[..end]);
        out.push((format!("index.html, figure {}", k + 1), text));
    }
    assert!(out.len() > 20, "{} figures", out.len());
    out.into_iter()
        .map(|(name, text)| match svg::read(&text) {
            Ok(figure) => (name, figure),
            Err(why) => panic!("{name}: {why}"),
        })
        .collect()
}

#[test]
fn every_axis_names_its_unit_and_has_ticks() {
    for (name, figure) in figures() {
        assert!(!figure.data.is_empty(), "{name}: no data area declared");
        for data in &figure.data {
            let x_label = format!("({})", data.x_unit);
            let y_label = format!("({})", data.y_unit);
            let across =
                |l: &svg::Label| l.area.right > data.area.left && l.area.left < data.area.right;
            let along =
                |l: &svg::Label| l.area.bottom > data.area.top && l.area.top < data.area.bottom;
            assert!(
                !data.x_unit.is_empty()
                    && figure.labels.iter().any(|l| {
                        l.text.contains(&x_label) && l.area.top >= data.area.bottom && across(l)
                    }),
                "{name}: no x axis label in {x_label} below the data"
            );
            assert!(
                !data.y_unit.is_empty()
                    && figure.labels.iter().any(|l| {
                        l.text.contains(&y_label) && l.area.right <= data.area.left && along(l)
                    }),
                "{name}: no y axis label in {y_label} left of the data"
            );
            let numeric = |l: &&svg::Label| l.text.replace('−', "-").parse::<f64>().is_ok();
            let below = figure.labels.iter().filter(numeric).filter(|l| {
                l.area.top >= data.area.bottom
                    && l.area.top <= data.area.bottom + 30.0
                    && l.area.left >= data.area.left - 20.0
                    && l.area.right <= data.area.right + 20.0
            });
            let left = figure.labels.iter().filter(numeric).filter(|l| {
                l.area.right <= data.area.left
                    && l.area.right >= data.area.left - 60.0
                    && l.area.top >= data.area.top - 12.0
                    && l.area.bottom <= data.area.bottom + 12.0
            });
            assert!(
                below.count() >= 2,
                "{name}: fewer than two x ticks numbered"
            );
            assert!(left.count() >= 2, "{name}: fewer than two y ticks numbered");
        }
    }
}

#[test]
fn positions_are_drawn_at_one_scale() {
    let mut positions = 0;
    for (name, figure) in figures() {
        for data in figure
            .data
            .iter()
            .filter(|d| d.x_unit == "m" && d.y_unit == "m")
        {
            let sx = (data.area.right - data.area.left) / (data.x.1 - data.x.0);
            let sy = (data.area.bottom - data.area.top) / (data.y.1 - data.y.0);
            assert!(
                (sx / sy - 1.0).abs() < 0.01,
                "{name}: {sx} px/m along x, {sy} along y"
            );
            positions += 1;
        }
    }
    assert!(positions > 10, "only {positions} drawings of positions");
}

#[test]
fn legends_never_cover_data() {
    let mut legends = 0;
    for (name, figure) in figures() {
        for legend in &figure.legends {
            legends += 1;
            assert!(
                figure.rects.iter().any(|r| r == legend),
                "{name}: no legend box drawn at {legend:?}"
            );
            for data in &figure.data {
                assert!(
                    !legend.overlaps(&data.area),
                    "{name}: legend {legend:?} over {data:?}"
                );
            }
            for line in figure
                .polylines
                .iter()
                .filter(|l| !l.iter().all(|&p| legend.contains(p)))
            {
                assert!(
                    !line.iter().any(|&p| legend.contains(p)),
                    "{name}: a line enters the legend {legend:?}"
                );
            }
        }
    }
    assert!(legends >= 8, "only {legends} legends");
}

#[test]
fn labels_are_not_covered() {
    for (name, figure) in figures() {
        for label in figure.labels.iter().filter(|l| !l.text.is_empty()) {
            for data in &figure.data {
                assert!(
                    !label.area.overlaps(&data.area),
                    "{name}: {:?} lies on the data area {:?}",
                    label.text,
                    data.area
                );
            }
            for legend in &figure.legends {
                assert!(
                    !label.area.overlaps(legend) || legend.holds(&label.area),
                    "{name}: {:?} crosses the legend's edge",
                    label.text
                );
            }
        }
    }
}

#[test]
fn the_page_is_self_contained_and_navigable() {
    let page = std::fs::read_to_string(report().join("index.html")).unwrap_or_default();
    for outside in ["http://", "https://", "<link", " src=", "@import", "url("] {
        let allowed = page.matches("xmlns=\"http://www.w3.org/").count();
        let found = page.matches(outside).count();
        let found = if outside == "http://" {
            found - allowed
        } else {
            found
        };
        assert_eq!(found, 0, "the page reaches outside itself: {outside}");
    }
    assert!(page.contains("Content-Security-Policy\" content=\"default-src 'none'"));
    for anchor in page.split("<a href=\"#").skip(1) {
        let id = anchor.split('"').next().unwrap_or("");
        assert!(
            page.contains(&format!("<section id=\"{id}\"")),
            "#{id} leads nowhere"
        );
    }
    for caption in page.split("<figcaption>").skip(1) {
        let caption = caption.split("</figcaption>").next().unwrap_or("");
        assert!(
            caption.contains("Fig. ") || caption.contains("Eq. "),
            "a caption names no figure or equation of the paper: {caption}"
        );
    }
    assert_eq!(
        page.matches("<figure").count(),
        page.matches("<figcaption>").count()
    );
    for arm in ["Planar3R", "K1207i", "Panda", "UR5", "XArm7"] {
        assert!(
            page.contains(&format!(">{arm}</h2>")),
            "no section for {arm}"
        );
    }
    assert!(page.contains("<math display=\"block\">"));
    assert_eq!(page.matches("<figure class=\"playback\"").count(), 4); // the four bundled scenarios, the grasp among them
    for file in [
        "planar3r/formulas.tex",
        "planar3r/ranges.json",
        "scenarios/planar-fig5.svg",
    ] {
        assert!(
            report().join(file).is_file(),
            "{file} missing beside the page"
        );
    }
}

/// What the browser test needs, or why it cannot run.
fn browser_tools() -> Result<(PathBuf, PathBuf), String> {
    let chromium = PathBuf::from("/usr/bin/chromium");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let playwright = root.join("target/browser-test/node_modules/playwright-core");
    let node = Command::new("node").arg("--version").output();
    match (
        chromium.is_file(),
        playwright.is_dir(),
        node.map(|o| o.status.success()),
    ) {
        (true, true, Ok(true)) => Ok((chromium, playwright)),
        (chromium, playwright, _) => Err(format!(
            "chromium {}, playwright-core {}, node: install them with `.ci/run`, or `apt-get install chromium nodejs npm` and `npm install --prefix target/browser-test playwright-core@1.66.0`",
            if chromium { "found" } else { "missing" },
            if playwright { "found" } else { "missing" },
        )),
    }
}

#[test]
fn the_page_works_in_a_browser() {
    let (chromium, playwright) = match browser_tools() {
        Ok(tools) => tools,
        Err(why) if std::env::var_os("SWINGARM_CI").is_some() => {
            panic!("SWINGARM_CI is set but the browser test cannot run: {why}")
        }
        Err(why) => {
            println!("skipped the browser test of index.html: {why}");
            return;
        }
    };
    let shots = Path::new(env!("CARGO_TARGET_TMPDIR")).join("page-screenshots");
    let _ = std::fs::remove_dir_all(&shots);
    std::fs::create_dir_all(&shots).unwrap_or_else(|why| panic!("{why}"));
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/page/check.js");
    let output = Command::new("node")
        .arg(&script)
        .arg(&playwright)
        .arg(&chromium)
        .arg(report().join("index.html"))
        .arg(&shots)
        .output()
        .unwrap_or_else(|why| panic!("cannot run node: {why}"));
    let printed = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{printed}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let seen: Value =
        serde_json::from_str(printed.trim()).unwrap_or_else(|why| panic!("{why}: {printed}"));
    assert_eq!(seen["errors"], Value::Array(Vec::new()), "console errors");
    assert_eq!(
        seen["requests"],
        Value::Array(Vec::new()),
        "requests beyond the page"
    );
    let figures = seen["figures"].as_array().cloned().unwrap_or_default();
    assert!(figures.len() >= 14, "{} figures", figures.len());
    for figure in &figures {
        let size = (figure["width"].as_f64(), figure["height"].as_f64());
        assert!(
            matches!(size, (Some(w), Some(h)) if w > 100.0 && h > 100.0),
            "a figure rendered at {size:?}: {figure}"
        );
    }
    let line = seen["lineHeight"].as_f64().unwrap_or(f64::NAN);
    let tallest = seen["tallestMath"].as_f64().unwrap_or(0.0);
    assert!(
        tallest > 1.5 * line,
        "the tallest formula is {tallest} px, a line {line} px"
    );
    assert_eq!(
        seen["mathDisplays"],
        serde_json::json!(["block math"]),
        "MathML rendered as math"
    );
    assert_eq!(seen["contentsResolved"], Value::Bool(true));
    assert_eq!(
        seen["before"]["controlsShown"],
        Value::Bool(true),
        "the script showed the slider"
    );
    assert_ne!(
        seen["before"]["points"], seen["after"]["points"],
        "the slider moved no arm"
    );
    assert_ne!(seen["before"]["readout"], seen["after"]["readout"]);
    for shot in ["page.png", "page-top.png", "playback.png"] {
        assert!(shots.join(shot).is_file(), "{shot} missing");
    }
    println!("screenshots of the page in {}", shots.display());
}
