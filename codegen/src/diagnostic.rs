//! Errors and warnings about a description, each pointing at a file, line and column.
//!
//! They print the way compilers print them, one per line:
//! `FILE:LINE:COLUMN: error: MESSAGE` or `FILE:LINE:COLUMN: warning: MESSAGE`.

use std::fmt;

/// Whether a diagnostic stops compilation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// The description is rejected.
    Error,
    /// The description is accepted, but probably does not say what its author meant.
    Warning,
}

impl Severity {
    /// `"error"` or `"warning"`, as printed.
    pub fn name(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        }
    }
}

/// One error or warning at a place in a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// The file name, as given by the caller (printed as is).
    pub file: String,
    /// 1-based line; 0 when the diagnostic is about the whole file (it cannot be read).
    pub line: usize,
    /// 1-based column, counted in characters; 0 together with `line == 0`.
    pub column: usize,
    /// What is wrong and what would be right.
    pub message: String,
    /// Error or warning.
    pub severity: Severity,
}

impl Diagnostic {
    /// A diagnostic at byte `offset` of `text` (the contents of `file`); an offset past
    /// the end points just after the last character.
    pub fn at_offset(
        file: &str,
        text: &str,
        offset: usize,
        severity: Severity,
        message: impl Into<String>,
    ) -> Diagnostic {
        let (line, column) = line_column(text, offset);
        Diagnostic {
            file: file.to_owned(),
            line,
            column,
            message: message.into(),
            severity,
        }
    }

    /// Diagnostics at byte offsets of `text` (the contents of `file`), in the order
    /// given: one pass over the text for all of them, however many there are.
    pub fn at_offsets(
        file: &str,
        text: &str,
        located: impl IntoIterator<Item = (usize, Severity, String)>,
    ) -> Vec<Diagnostic> {
        let located: Vec<(usize, Severity, String)> = located.into_iter().collect();
        let offsets: Vec<usize> = located.iter().map(|(offset, ..)| *offset).collect();
        let places = line_columns(text, &offsets);
        (located.into_iter().zip(places))
            .map(|((_, severity, message), (line, column))| Diagnostic {
                file: file.to_owned(),
                line,
                column,
                message,
                severity,
            })
            .collect()
    }

    /// An error about the whole of `file`, with no position (line and column 0).
    pub fn whole_file(file: &str, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            file: file.to_owned(),
            line: 0,
            column: 0,
            message: message.into(),
            severity: Severity::Error,
        }
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let severity = self.severity.name();
        if self.line == 0 {
            write!(f, "{}: {severity}: {}", self.file, self.message)
        } else {
            let (file, line, column) = (&self.file, self.line, self.column);
            write!(f, "{file}:{line}:{column}: {severity}: {}", self.message)
        }
    }
}

/// One or more errors that rejected a description, in the order they occur in the file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Errors {
    diagnostics: Vec<Diagnostic>,
}

impl Errors {
    /// The errors in `diagnostics`, sorted by position (stably); `None` when it is empty.
    pub fn new(mut diagnostics: Vec<Diagnostic>) -> Option<Errors> {
        if diagnostics.is_empty() {
            return None;
        }
        diagnostics.sort_by_key(|d| (d.line, d.column));
        Some(Errors { diagnostics })
    }

    /// The errors, in file order; never empty.
    pub fn diagnostics(&self) -> &[Diagnostic] {
        &self.diagnostics
    }

    /// The errors, in file order; never empty.
    pub fn into_diagnostics(self) -> Vec<Diagnostic> {
        self.diagnostics
    }
}

impl From<Diagnostic> for Errors {
    fn from(diagnostic: Diagnostic) -> Errors {
        Errors {
            diagnostics: vec![diagnostic],
        }
    }
}

impl<'a> IntoIterator for &'a Errors {
    type Item = &'a Diagnostic;
    type IntoIter = std::slice::Iter<'a, Diagnostic>;

    fn into_iter(self) -> Self::IntoIter {
        self.diagnostics.iter()
    }
}

impl fmt::Display for Errors {
    /// One diagnostic per line, no trailing newline.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, diagnostic) in self.diagnostics.iter().enumerate() {
            if i > 0 {
                f.write_str("\n")?;
            }
            write!(f, "{diagnostic}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Errors {}

/// 1-based line and character column of byte `offset` in `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.as_bytes().get(..offset).unwrap_or_default();
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
    // Count characters, not bytes: every byte that does not continue a UTF-8 sequence
    // starts one.
    let column = 1 + before[line_start..]
        .iter()
        .filter(|&&b| (b & 0xC0) != 0x80)
        .count();
    (line, column)
}

/// [`line_column`] of each of `offsets`, in one pass over `text` (offsets sorted first).
fn line_columns(text: &str, offsets: &[usize]) -> Vec<(usize, usize)> {
    let mut order: Vec<usize> = (0..offsets.len()).collect();
    order.sort_by_key(|&i| offsets[i]);
    let bytes = text.as_bytes();
    let mut places = vec![(1, 1); offsets.len()];
    let (mut at, mut line, mut column) = (0, 1, 1);
    for i in order {
        let offset = offsets[i].min(bytes.len());
        for &b in &bytes[at..offset] {
            if b == b'\n' {
                (line, column) = (line + 1, 1);
            } else if (b & 0xC0) != 0x80 {
                column += 1;
            }
        }
        at = offset;
        places[i] = (line, column);
    }
    places
}

#[cfg(test)]
mod tests {
    use super::{line_column, line_columns};

    #[test]
    fn one_pass_agrees_with_each_offset_alone() {
        let text = "ab\nµx = 1\n\nlast";
        let offsets = [9, 0, 3, 5, 2, 99, 12, 5];
        let alone: Vec<_> = offsets.iter().map(|&o| line_column(text, o)).collect();
        assert_eq!(line_columns(text, &offsets), alone);
    }

    #[test]
    fn lines_and_columns_are_one_based_and_count_characters() {
        let text = "ab\nµx = 1\n";
        for (offset, expected) in [
            (0, (1, 1)),
            (2, (1, 3)),
            (3, (2, 1)),
            (5, (2, 2)),
            (99, (3, 1)),
        ] {
            assert_eq!(line_column(text, offset), expected, "offset {offset}");
        }
    }
}
