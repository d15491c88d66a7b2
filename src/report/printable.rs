//! Text from files (a preset's name, goal labels, a path, a parser's quote of
//! a bad token) made safe to print: control characters and the Unicode
//! direction overrides are written as escapes such as `\u{1b}`, so no file
//! can move the cursor, recolour or retitle the terminal, or hide text.

use std::borrow::Cow;
use std::fmt::Write;

/// Characters that reorder the text around them on screen.
fn is_direction_override(c: char) -> bool {
    matches!(c, '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
}

fn escaped(text: &str, keep: impl Fn(char) -> bool) -> Cow<'_, str> {
    let unsafe_char = |c: char| (c.is_control() || is_direction_override(c)) && !keep(c);
    if !text.chars().any(unsafe_char) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if unsafe_char(c) {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// One line: every control character escaped, line breaks included.
pub fn line(text: &str) -> Cow<'_, str> {
    escaped(text, |_| false)
}

/// Text of several lines: line feeds and tabs kept, every other control
/// character escaped.
pub fn text(text: &str) -> Cow<'_, str> {
    escaped(text, |c| c == '\n' || c == '\t')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_text_is_borrowed_unchanged() {
        assert!(matches!(line("paper · 12 goals"), Cow::Borrowed(_)));
        assert_eq!(text("a\n\tb\n"), "a\n\tb\n");
    }

    #[test]
    fn escapes_cannot_reach_the_terminal() {
        assert_eq!(line("evil\u{1b}[2J\u{7}name"), "evil\\u{1b}[2J\\u{7}name");
        assert_eq!(line("two\nlines\r"), "two\\u{a}lines\\u{d}");
        assert_eq!(text("kept\nbut \u{9b}31m not"), "kept\nbut \\u{9b}31m not");
        assert_eq!(line("abc\u{202e}fed"), "abc\\u{202e}fed");
        assert_eq!(line("\u{7f}"), "\\u{7f}");
    }
}
