//! Doc comments of generated items (and of the struct a description implies), wrapped
//! so that a reviewer reads them without scrolling.

use proc_macro2::TokenStream;
use quote::quote;

/// The widest line of doc text emitted (prettyplease adds `/// ` and the indentation).
const WIDTH: usize = 84;

/// `text` as `#[doc]` attributes, one per line, wrapped at word boundaries; an empty
/// line of `text` is a paragraph break.
pub fn doc(text: &str) -> TokenStream {
    lines(text)
        .into_iter()
        .map(|line| quote!(#[doc = #line]))
        .collect()
}

/// The values of `text`'s `#[doc]` attributes (see [`doc`]): each wrapped line with the
/// space that follows `///`.
pub fn lines(text: &str) -> Vec<String> {
    wrap(text, WIDTH)
        .into_iter()
        .map(|line| {
            if line.is_empty() {
                line
            } else {
                format!(" {line}")
            }
        })
        .collect()
}

/// The lines of `text` broken at spaces so that none is wider than `width` characters
/// (a longer word stands alone); its own line breaks are kept.
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    for paragraph in text.split('\n') {
        let mut line = String::new();
        for word in paragraph.split_whitespace() {
            let wide = line.chars().count() + 1 + word.chars().count() > width;
            if !line.is_empty() && wide {
                lines.push(std::mem::take(&mut line));
            }
            if !line.is_empty() {
                line.push(' ');
            }
            line.push_str(word);
        }
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::wrap;

    #[test]
    fn long_lines_break_at_spaces() {
        let text = "one two three four five six";
        assert_eq!(wrap(text, 9), ["one two", "three", "four five", "six"]);
        assert_eq!(wrap("a\n\nb", 9), ["a", "", "b"]);
        assert_eq!(wrap("unbreakable-word x", 5), ["unbreakable-word", "x"]);
    }
}
