//! `completions` and `man`: shell completions and the manual page, made
//! from the clap definition itself, so they name every option there is.

use std::io::Write;

use clap_complete::Shell;

use crate::cli::Cli;
use crate::error::Result;
use crate::sim::model::error::LoadError;

/// The program's name as a shell and `man` know it.
const NAME: &str = "alvis-tui";

/// The completion script for `shell`.
pub(crate) fn completions(shell: Shell) -> Vec<u8> {
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut Cli::command_with_help(), NAME, &mut out);
    out
}

/// The manual page, in roff (`man -l` reads it).
pub(crate) fn page() -> Vec<u8> {
    let mut out = Vec::new();
    clap_mangen::Man::new(Cli::command_with_help())
        .render(&mut out)
        .expect("writing to memory cannot fail");
    out
}

/// Write `bytes` to standard output (a closed pipe is an error line, not a panic).
pub(crate) fn print(bytes: &[u8]) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(bytes).and_then(|()| out.flush()).map_err(|source| {
        LoadError::Io {
            path: "standard output".into(),
            action: "cannot write",
            source,
        }
        .into()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn completions_and_the_page_name_every_option() {
        let bash = String::from_utf8(completions(Shell::Bash)).unwrap();
        let page = String::from_utf8(page()).unwrap();
        for arg in Cli::command_with_help().get_arguments() {
            if let Some(long) = arg.get_long() {
                assert!(bash.contains(&format!("--{long}")), "bash lacks --{long}");
                assert!(
                    page.contains(&format!("\\-\\-{}", long.replace('-', "\\-"))),
                    "man lacks --{long}"
                );
            }
        }
        for sub in ["train", "sweep", "sensitivity", "merge", "completions", "man"] {
            assert!(bash.contains(sub), "bash lacks {sub}");
        }
        assert!(String::from_utf8(completions(Shell::Zsh)).unwrap().contains("--preset"));
        assert!(
            String::from_utf8(completions(Shell::Fish))
                .unwrap()
                .contains("-l preset")
        );
        assert!(page.starts_with(".ie \\n(.g .ds Aq"), "{}", &page[..80]);
    }
}
