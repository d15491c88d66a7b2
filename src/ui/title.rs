//! A pane's title in the longest of its forms that fits the pane's top
//! border, so that a narrow pane says less rather than losing the end
//! (at 80 columns "Don't-be · winner [4]" lost its number).

use ratatui::text::Span;

/// The first of `forms`, longest first, whose text fits the top border of a
/// pane `width` cells wide (its two corners kept); the last when none does.
pub fn fitting<const N: usize>(width: u16, forms: [String; N]) -> String {
    let room = usize::from(width).saturating_sub(2);
    let mut forms = forms.into_iter();
    let mut last = forms.next().unwrap_or_default();
    while Span::raw(last.as_str()).width() > room {
        match forms.next() {
            Some(shorter) => last = shorter,
            None => break,
        }
    }
    last
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_longest_form_that_fits_is_chosen_and_the_last_when_none_does() {
        let forms = || [" Don't-be · winner [4] ".to_string(), " Don't-be [4] ".to_string()];
        assert_eq!(fitting(25, forms()), " Don't-be · winner [4] ", "23 cells in 23");
        assert_eq!(fitting(24, forms()), " Don't-be [4] ");
        assert_eq!(fitting(5, forms()), " Don't-be [4] ");
    }
}
