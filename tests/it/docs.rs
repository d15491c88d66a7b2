//! The README and the guide in docs/ say what is true: every relative link
//! and anchor resolves, and what the README shows that is cheap to make (the
//! grown-up run's screen, the reaches of Figures 2 and 3) is made again and
//! compared. The key tables are compared by `app::bindings`'s own test.

use crate::common;

use std::fs;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The README and every page of the guide.
fn pages() -> Vec<PathBuf> {
    let mut pages = vec![root().join("README.md")];
    let mut docs: Vec<PathBuf> = fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    pages.extend(docs);
    pages
}

/// GitHub's anchor for a heading: lower case, punctuation dropped, spaces
/// as hyphens.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of a Markdown file's headings (outside code blocks).
fn anchors(text: &str) -> Vec<String> {
    let mut fenced = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.starts_with("```") {
            fenced = !fenced;
        } else if !fenced && line.starts_with('#') {
            out.push(anchor(line.trim_start_matches('#')));
        }
    }
    out
}

/// The lines of `text` outside fenced code blocks.
fn unfenced(text: &str) -> impl Iterator<Item = &str> {
    let mut fenced = false;
    text.lines().filter(move |line| {
        if line.starts_with("```") {
            fenced = !fenced;
            return false;
        }
        !fenced
    })
}

/// Every `[text](target)` outside code blocks and inline code.
fn links(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in unfenced(text) {
        let prose: String = line.split('`').step_by(2).collect::<Vec<_>>().join(" ");
        let mut rest = prose.as_str();
        while let Some(i) = rest.find("](") {
            let after = &rest[i + 2..];
            let Some(end) = after.find(')') else { break };
            out.push(after[..end].to_string());
            rest = &after[end..];
        }
    }
    out
}

/// Pages linked before they land on this branch (none now); one that
/// exists must leave this list, so it is checked like any other.
const PENDING: &[&str] = &[];

/// What is wrong with `target` written in `page`, if anything.
fn broken(page: &Path, target: &str) -> Option<String> {
    if target.starts_with("http://") || target.starts_with("https://") {
        return None;
    }
    let (file, fragment) = target.split_once('#').unwrap_or((target, ""));
    let path = if file.is_empty() {
        page.to_path_buf()
    } else {
        page.parent().unwrap().join(file)
    };
    let pending = PENDING.iter().any(|p| root().join(p) == normalised(&path));
    if !path.exists() {
        return (!pending).then(|| format!("{} does not exist", path.display()));
    }
    if pending {
        return Some(format!("{} exists now: take it out of PENDING", path.display()));
    }
    if fragment.is_empty() {
        return None;
    }
    let text = fs::read_to_string(&path).ok()?;
    (!anchors(&text).iter().any(|a| a == fragment)).then(|| format!("{} has no heading #{fragment}", path.display()))
}

/// `path` without its `.` and `..` parts.
fn normalised(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for part in path.components() {
        match part {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

#[test]
fn every_relative_link_and_anchor_resolves() {
    let mut problems = Vec::new();
    let mut checked = 0;
    for page in pages() {
        let text = fs::read_to_string(&page).unwrap();
        for target in links(&text) {
            checked += 1;
            if let Some(problem) = broken(&page, &target) {
                problems.push(format!("{}: ({target}): {problem}", page.display()));
            }
        }
    }
    assert!(checked > 50, "only {checked} links found");
    assert!(problems.is_empty(), "broken links:\n{}", problems.join("\n"));
}

#[test]
fn the_link_check_catches_a_broken_link() {
    let readme = root().join("README.md");
    assert!(broken(&readme, "docs/guide.md").is_none());
    assert!(broken(&readme, "docs/no-such-page.md").is_some());
    assert!(broken(&readme, "docs/explorer.md#no-such-heading").is_some());
    assert!(broken(&readme, "#usage").is_none());
    assert_eq!(anchor(" Results: Figure 7"), "results-figure-7");
    assert_eq!(
        anchor("Change it while it runs, and go back to the beginning"),
        "change-it-while-it-runs-and-go-back-to-the-beginning"
    );
}

/// The README's block of text after `marker`, up to the closing fence.
fn block_after<'a>(text: &'a str, marker: &str) -> &'a str {
    let start = text.find(marker).expect("the README shows it");
    let open = text[start..].find("```text\n").unwrap() + start + "```text\n".len();
    let close = text[open..].find("```\n").unwrap() + open;
    &text[open..close]
}

#[test]
fn the_readme_screen_is_the_programs() {
    let readme = fs::read_to_string(root().join("README.md")).unwrap();
    let command = "alvis-tui --headless --steps 49928 --render --size 120x40";
    assert!(readme.contains(&format!("`{command}`")), "the README names its command");
    let dir = common::temp_dir("readme-screen");
    let args: Vec<&str> = command.split(' ').skip(1).collect();
    let out = common::alvis(&args, &dir);
    assert!(out.status.success(), "{}", common::stderr(&out));
    let shown = block_after(&readme, "## A grown-up run");
    let made = common::stdout(&out);
    assert!(
        shown == made,
        "the README's screen differs from `{command}`; it should read:\n{made}"
    );
}

/// Each reach the guide shows with its outcome in a comment prints that outcome.
#[test]
fn the_guides_reaches_are_the_programs() {
    let paper = fs::read_to_string(root().join("docs/paper.md")).unwrap();
    let dir = common::temp_dir("guide-reaches");
    let mut checked = 0;
    for line in paper
        .lines()
        .filter(|l| l.starts_with("alvis-tui --headless --preset figure"))
    {
        let (command, said) = line.split_once('#').unwrap();
        let args: Vec<&str> = command.split_whitespace().skip(1).collect();
        let out = common::alvis(&args, &dir);
        let printed = common::stdout(&out);
        assert!(printed.contains(said.trim()), "`{}` printed {printed}", command.trim());
        checked += 1;
    }
    assert_eq!(checked, 3);
}

/// The journal example names the shipped network's digest, as a real journal would.
#[test]
fn the_journal_example_names_the_shipped_network() {
    use alvis_tui::sim::{model::preset::Preset, store::journal_file::net_digest};
    let preset = Preset::builtin("paper").unwrap();
    let digest = net_digest(&preset.builtin_network().unwrap());
    let explorer = fs::read_to_string(root().join("docs/explorer.md")).unwrap();
    assert!(
        explorer.contains(&format!("Start(format_version:1,net:\"{digest}\"")),
        "{digest}"
    );
}

/// The commands in inline code of `text` (fenced blocks left out) that
/// pool over seeds.
fn pooled_commands(text: &str) -> Vec<String> {
    let mut commands = Vec::new();
    for line in unfenced(text) {
        let code = line.split('`').skip(1).step_by(2);
        commands.extend(
            code.filter(|c| c.starts_with("alvis-tui ") && c.contains("--seeds "))
                .map(str::to_string),
        );
    }
    commands
}

/// docs/regenerate.sh runs every pooled command the results pages quote, as
/// they spell it, and none they do not.
#[test]
fn regenerate_runs_the_pooled_commands_the_pages_quote() {
    let script = fs::read_to_string(root().join("docs/regenerate.sh")).unwrap();
    let run: Vec<String> = script
        .lines()
        .filter_map(|l| l.strip_prefix("pooled "))
        .map(|l| {
            l.split_once(' ')
                .unwrap()
                .1
                .split(" #")
                .next()
                .unwrap()
                .trim()
                .to_string()
        })
        .collect();
    assert!(run.len() >= 7, "{run:?}");
    let seeds_page = fs::read_to_string(root().join("docs/results-seeds.md")).unwrap();
    for command in pooled_commands(&seeds_page) {
        assert!(run.contains(&command), "regenerate.sh does not run `{command}`");
    }
    let quoted: Vec<String> = pages()
        .iter()
        .flat_map(|p| pooled_commands(&fs::read_to_string(p).unwrap()))
        .collect();
    for command in &run {
        assert!(
            quoted.contains(command),
            "regenerate.sh runs `{command}`, which no page quotes"
        );
    }
}

/// Every sweep docs/regenerate.sh checks is quoted on the page it checks, as
/// the page spells it, and every sweep command docs/calibration.md quotes is
/// checked.
#[test]
fn regenerate_checks_the_sweeps_the_pages_print() {
    let script = fs::read_to_string(root().join("docs/regenerate.sh")).unwrap();
    let checked: Vec<(String, String)> = script
        .lines()
        .filter_map(|l| l.trim().strip_prefix("sweep docs/"))
        .map(|l| {
            let (page, rest) = l.split_once(' ').unwrap();
            let args = rest.split_once(' ').unwrap().1.split(" #").next().unwrap().trim();
            (format!("docs/{page}"), format!("alvis-tui sweep {args}"))
        })
        .collect();
    assert!(checked.len() >= 5, "{checked:?}");
    for (page, command) in &checked {
        let text = fs::read_to_string(root().join(page)).unwrap();
        assert!(text.contains(command), "{page} does not quote `{command}`");
    }
    let calibration = fs::read_to_string(root().join("docs/calibration.md")).unwrap();
    for quoted in calibration.lines().filter(|l| l.starts_with("alvis-tui sweep ")) {
        assert!(
            checked.iter().any(|(_, c)| c == quoted.trim()),
            "regenerate.sh does not check `{quoted}`"
        );
    }
}
