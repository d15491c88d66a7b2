//! The paths a file names, in `use` declarations (groups expanded) and
//! inline (`crate::sim::store::snapshot::to_ron(..)`), resolved to the files
//! that define them: the edges of the house's import graph.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use super::source::SourceFile;

/// Every path the code names, as segments (`["std", "fs", "File"]`,
/// `["crate", "sim", "model", "run", "Run"]`), relative ones made absolute
/// from `module`.
pub fn paths(code: &str, module: &[String]) -> Vec<Vec<String>> {
    let mut found = Vec::new();
    let mut rest = code;
    while let Some(k) = find_word(rest, "use") {
        let Some(end) = rest[k..].find(';') else { break };
        let tree: String = rest[k + 3..k + end].split_whitespace().collect();
        expand(&tree, &mut Vec::new(), &mut found);
        rest = &rest[k + end..];
    }
    found.extend(inline_paths(code));
    found.into_iter().filter_map(|p| absolute(p, module)).collect()
}

/// The next `word` standing alone (not part of a longer name).
fn find_word(text: &str, word: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(k) = text[from..].find(word).map(|k| from + k) {
        let before = text[..k].chars().next_back();
        let after = text[k + word.len()..].chars().next();
        let alone = |c: Option<char>| !c.is_some_and(|c| c.is_alphanumeric() || c == '_');
        if alone(before) && alone(after) {
            return Some(k);
        }
        from = k + word.len();
    }
    None
}

/// `a::{b::C, d::{self, E}}` into `a::b::C`, `a::d`, `a::d::E`.
fn expand(tree: &str, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    let tree = tree.trim_start_matches("::");
    let Some(open) = tree.find('{') else {
        let path = tree.split(" as ").next().unwrap_or(tree);
        let mut whole = prefix.clone();
        whole.extend(
            path.split("::")
                .filter(|s| !s.is_empty() && *s != "self")
                .map(String::from),
        );
        out.push(whole);
        return;
    };
    let depth = prefix.len();
    prefix.extend(tree[..open].split("::").filter(|s| !s.is_empty()).map(String::from));
    let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
    for part in split_top(inner) {
        expand(part, prefix, out);
    }
    prefix.truncate(depth);
}

/// Split at the commas outside braces.
fn split_top(text: &str) -> Vec<&str> {
    let (mut parts, mut depth, mut start) = (Vec::new(), 0, 0);
    for (k, c) in text.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&text[start..k]);
                start = k + 1;
            }
            _ => {}
        }
    }
    parts.push(&text[start..]);
    parts.into_iter().filter(|p| !p.trim().is_empty()).collect()
}

/// `crate::x::y`, `super::x`, `std::x` and the like written inline.
fn inline_paths(code: &str) -> Vec<Vec<String>> {
    let mut found = Vec::new();
    let bytes = code.as_bytes();
    let name = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    let mut k = 0;
    while k < bytes.len() {
        if name(bytes[k]) && (k == 0 || !(name(bytes[k - 1]) || bytes[k - 1] == b':')) {
            let mut end = k;
            while end < bytes.len() && (name(bytes[end]) || code[end..].starts_with("::")) {
                end += if bytes[end] == b':' { 2 } else { 1 };
            }
            let path: Vec<String> = code[k..end]
                .split("::")
                .filter(|s| !s.is_empty())
                .map(String::from)
                .collect();
            if path.len() > 1 {
                found.push(path);
            }
            k = end.max(k + 1);
        } else {
            k += 1;
        }
    }
    found
}

/// `super::x` from `crate::a::b` is `crate::a::x`; `self::x` is
/// `crate::a::b::x`; a crate's own name (in the binary) is `crate`.
fn absolute(mut path: Vec<String>, module: &[String]) -> Option<Vec<String>> {
    let mut base = module.to_vec();
    match path.first().map(String::as_str) {
        Some("alvis_tui") => path[0] = "crate".into(),
        Some("self") => {
            path.remove(0);
            base.extend(path);
            return Some(base);
        }
        Some("super") => {
            while path.first().is_some_and(|s| s == "super") {
                path.remove(0);
                base.pop()?;
            }
            base.extend(path);
            return Some(base);
        }
        _ => {}
    }
    Some(path)
}

/// The file-level import graph: for each file, the files whose items it
/// names (itself left out).
pub fn graph(files: &[SourceFile]) -> BTreeMap<PathBuf, BTreeSet<PathBuf>> {
    let by_module: BTreeMap<&[String], &PathBuf> = files.iter().map(|f| (f.module.as_slice(), &f.path)).collect();
    files
        .iter()
        .map(|f| {
            let targets = paths(&f.code, &f.module)
                .iter()
                .filter(|p| p.first().is_some_and(|s| s == "crate"))
                .filter_map(|p| (1..=p.len()).rev().find_map(|n| by_module.get(&p[..n]).copied()))
                .filter(|&t| t != &f.path && !is_root(t))
                .cloned()
                .collect();
            (f.path.clone(), targets)
        })
        .collect()
}

/// The crate root is every path's ancestor, not a dependency.
fn is_root(path: &std::path::Path) -> bool {
    path.as_os_str() == "src/lib.rs" || path.as_os_str() == "src/main.rs"
}

/// The circles of the graph: its strongly connected parts of more than one
/// file (Tarjan's algorithm), each sorted.
pub fn circles(graph: &BTreeMap<PathBuf, BTreeSet<PathBuf>>) -> Vec<Vec<PathBuf>> {
    let nodes: Vec<&PathBuf> = graph.keys().collect();
    let index_of: BTreeMap<&PathBuf, usize> = nodes.iter().enumerate().map(|(i, p)| (*p, i)).collect();
    let edges: Vec<Vec<usize>> = nodes
        .iter()
        .map(|p| graph[*p].iter().filter_map(|t| index_of.get(t).copied()).collect())
        .collect();
    let mut tarjan = Tarjan::new(nodes.len());
    for v in 0..nodes.len() {
        if tarjan.index[v].is_none() {
            tarjan.visit(v, &edges);
        }
    }
    tarjan
        .parts
        .into_iter()
        .filter(|part| part.len() > 1)
        .map(|part| {
            let mut files: Vec<PathBuf> = part.into_iter().map(|v| nodes[v].clone()).collect();
            files.sort();
            files
        })
        .collect()
}

struct Tarjan {
    index: Vec<Option<usize>>,
    low: Vec<usize>,
    on_stack: Vec<bool>,
    stack: Vec<usize>,
    next: usize,
    parts: Vec<Vec<usize>>,
}

impl Tarjan {
    fn new(n: usize) -> Self {
        Self {
            index: vec![None; n],
            low: vec![0; n],
            on_stack: vec![false; n],
            stack: Vec::new(),
            next: 0,
            parts: Vec::new(),
        }
    }

    fn visit(&mut self, v: usize, edges: &[Vec<usize>]) {
        self.index[v] = Some(self.next);
        self.low[v] = self.next;
        self.next += 1;
        self.stack.push(v);
        self.on_stack[v] = true;
        for &w in &edges[v] {
            match self.index[w] {
                None => {
                    self.visit(w, edges);
                    self.low[v] = self.low[v].min(self.low[w]);
                }
                Some(i) if self.on_stack[w] => self.low[v] = self.low[v].min(i),
                Some(_) => {}
            }
        }
        if Some(self.low[v]) == self.index[v] {
            let mut part = Vec::new();
            while let Some(w) = self.stack.pop() {
                self.on_stack[w] = false;
                part.push(w);
                if w == v {
                    break;
                }
            }
            self.parts.push(part);
        }
    }
}
