//! Rust source read just far enough to see its house: the code without
//! comments, strings and test modules, the paths it names, and its
//! functions' lengths. A small lexer, not a parser: it knows strings, raw
//! strings, characters, lifetimes and comments, which is all that brace
//! matching and path spotting need.

use std::path::{Path, PathBuf};

/// One source file of `src/`, by its module path.
pub struct SourceFile {
    /// The file, relative to the crate root (`src/sim/model/run/mod.rs`).
    pub path: PathBuf,
    /// Its module path (`crate::sim::model::run`).
    pub module: Vec<String>,
    /// The code, test modules cut, comments and literals blanked (same
    /// line structure as the file).
    pub code: String,
}

/// Every `.rs` file under `root/src`, sorted by path.
pub fn read_tree(root: &Path) -> Vec<SourceFile> {
    let mut files = Vec::new();
    walk(&root.join("src"), &mut files);
    files.sort();
    files
        .into_iter()
        .map(|path| {
            let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let relative = path.strip_prefix(root).expect("under the root").to_path_buf();
            SourceFile {
                module: module_of(&relative),
                code: without_tests(&blank(&text)),
                path: relative,
            }
        })
        .collect()
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            walk(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `src/a/b.rs` and `src/a/b/mod.rs` are `crate::a::b`; `src/lib.rs` and
/// `src/main.rs` are `crate`.
pub fn module_of(relative: &Path) -> Vec<String> {
    let mut parts: Vec<String> = relative
        .iter()
        .skip(1)
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib" | "main")) {
        parts.pop();
    }
    std::iter::once("crate".to_string()).chain(parts).collect()
}

/// The text with comments, string and character literals replaced by
/// spaces (newlines kept), so braces and paths in them are not seen.
pub fn blank(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    let keep_lines = |s: &[char], out: &mut String| {
        for &c in s {
            out.push(if c == '\n' { '\n' } else { ' ' });
        }
    };
    while i < chars.len() {
        let end = literal_end(&chars, i);
        if end > i {
            keep_lines(&chars[i..end], &mut out);
            i = end;
        } else {
            out.push(chars[i]);
            i += 1;
        }
    }
    out
}

/// Where a comment or literal starting at `i` ends, or `i` when none starts.
fn literal_end(c: &[char], i: usize) -> usize {
    let at = |k: usize| c.get(k).copied().unwrap_or('\0');
    let word_before = i > 0 && (c[i - 1].is_alphanumeric() || c[i - 1] == '_');
    match (at(i), at(i + 1)) {
        ('/', '/') => (i..c.len()).find(|&k| c[k] == '\n').unwrap_or(c.len()),
        ('/', '*') => block_comment_end(c, i),
        ('"', _) => string_end(c, i + 1),
        ('r', '"' | '#') if !word_before => raw_string_end(c, i),
        ('b', '"') if !word_before => string_end(c, i + 2),
        ('\'', _) => char_end(c, i),
        _ => i,
    }
}

fn block_comment_end(c: &[char], start: usize) -> usize {
    let (mut depth, mut k) = (0, start);
    while k + 1 < c.len() {
        if c[k] == '/' && c[k + 1] == '*' {
            depth += 1;
            k += 2;
        } else if c[k] == '*' && c[k + 1] == '/' {
            depth -= 1;
            k += 2;
            if depth == 0 {
                return k;
            }
        } else {
            k += 1;
        }
    }
    c.len()
}

fn string_end(c: &[char], mut k: usize) -> usize {
    while k < c.len() {
        match c[k] {
            '\\' => k += 2,
            '"' => return k + 1,
            _ => k += 1,
        }
    }
    c.len()
}

fn raw_string_end(c: &[char], start: usize) -> usize {
    let hashes = c[start + 1..].iter().take_while(|&&h| h == '#').count();
    let open = start + 1 + hashes;
    if c.get(open) != Some(&'"') {
        return start;
    }
    let mut k = open + 1;
    while k < c.len() {
        if c[k] == '"' && c[k + 1..].iter().take(hashes).filter(|&&h| h == '#').count() == hashes {
            return k + 1 + hashes;
        }
        k += 1;
    }
    c.len()
}

/// A character literal (`'x'`, `'\n'`, `'\u{1F600}'`); a lifetime is left.
fn char_end(c: &[char], i: usize) -> usize {
    match (c.get(i + 1), c.get(i + 2)) {
        (Some('\\'), _) => (i + 2..c.len()).find(|&k| c[k] == '\'').map_or(c.len(), |k| k + 1),
        (Some(_), Some('\'')) => i + 3,
        _ => i,
    }
}

/// The code with every `#[cfg(test)]` item (a test module, a test-only
/// function) cut out, its lines kept blank.
pub fn without_tests(code: &str) -> String {
    let mut out = code.to_string();
    while let Some(start) = out.find("#[cfg(test)]") {
        let open = out[start..].find(['{', ';']).map(|k| start + k);
        let end = match open {
            Some(k) if out.as_bytes()[k] == b'{' => matching_brace(&out, k).map_or(out.len(), |e| e + 1),
            Some(k) => k + 1,
            None => out.len(),
        };
        let blanked: String = out[start..end]
            .chars()
            .map(|c| if c == '\n' { '\n' } else { ' ' })
            .collect();
        out.replace_range(start..end, &blanked);
    }
    out
}

/// The index of the brace closing the one at `open`.
pub fn matching_brace(code: &str, open: usize) -> Option<usize> {
    let mut depth = 0usize;
    for (k, b) in code.bytes().enumerate().skip(open) {
        match b {
            b'{' => depth += 1,
            b'}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(k);
                }
            }
            _ => {}
        }
    }
    None
}

/// Every function in the code with its first line (one-based) and length
/// in lines, from `fn` to its closing brace.
pub fn functions(code: &str) -> Vec<(String, usize, usize)> {
    let mut found = Vec::new();
    let mut from = 0;
    while let Some(k) = code[from..].find("fn ").map(|k| from + k) {
        from = k + 3;
        let before = code[..k].chars().next_back();
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let name: String = code[k + 3..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let Some(body) = code[k..].find(['{', ';']).map(|b| k + b) else {
            break;
        };
        if name.is_empty() || code.as_bytes()[body] == b';' {
            continue;
        }
        let Some(close) = matching_brace(code, body) else { break };
        let first = code[..k].matches('\n').count() + 1;
        let last = code[..close].matches('\n').count() + 1;
        found.push((name, first, last - first + 1));
    }
    found
}
