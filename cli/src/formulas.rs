//! `swingarm formulas`: each joint's swing angle and gradient as formulas, in text or
//! LaTeX, from the compiler's canonical trig form.

use swingarm_codegen::Model;
use swingarm_codegen::formulas::{Style, formulas};

/// The formulas of `model`, of joint `joint` only (numbered from 1, as the user typed
/// it) or of every joint for `None`, in LaTeX when `latex` is set.
///
/// A joint that does not exist is an error naming the valid range.
pub fn render(model: &Model, joint: Option<usize>, latex: bool) -> Result<String, String> {
    let n = model.dof();
    let joint = match joint {
        None => None,
        Some(j) if (1..=n).contains(&j) => Some(j - 1),
        Some(j) => {
            let range = if n == 1 {
                "1".to_string()
            } else {
                format!("1 to {n}")
            };
            return Err(format!(
                "error: {} has no joint {j}; its joints are numbered {range}",
                model.name
            ));
        }
    };
    let style = if latex { Style::Latex } else { Style::Text };
    formulas(model, joint, style).map_err(|e| format!("error: {}: {e}", model.name))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn planar() -> Result<Model, String> {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/planar3r.toml");
        swingarm_codegen::load(&path)
            .map(|d| d.model)
            .map_err(|e| e.to_string())
    }

    #[test]
    fn joints_are_numbered_from_one() -> Result<(), String> {
        let model = planar()?;
        let first = render(&model, Some(1), false)?;
        assert!(first.contains("\nJoint 1\n") && !first.contains("Joint 2"));
        assert!(render(&model, None, true)?.contains("\\operatorname{Atan2}"));
        for wrong in [0, 4] {
            assert_eq!(
                render(&model, Some(wrong), false),
                Err(format!(
                    "error: Planar3R has no joint {wrong}; its joints are numbered 1 to 3"
                ))
            );
        }
        Ok(())
    }
}
