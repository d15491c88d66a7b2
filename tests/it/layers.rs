//! The house's rules, read from `src/` (docs/architecture.md quotes
//! [`RULES`]; this file is where they live): which layer may name which, no
//! import circle between files, and the size of files and functions.

use crate::house;

use std::fmt::Write;
use std::path::{Path, PathBuf};

use house::imports::{circles, graph, paths};
use house::source::{SourceFile, functions, read_tree};

/// One layer: the files under `folder`, the paths they must never name, and
/// why.
struct Rule {
    folder: &'static str,
    never: &'static [&'static str],
    why: &'static str,
}

/// Everything above the simulation, which no wing of it may name.
const ABOVE_SIM: &[&str] = &[
    "crate::app",
    "crate::ui",
    "crate::report",
    "crate::headless",
    "crate::explorer",
    "crate::cli",
    "crate::setup",
    "crate::error",
    "crate::combinations",
    "crate::signals",
];

/// The layer rules.
const RULES: &[Rule] = &[
    Rule {
        folder: "src/sim/model",
        never: &[
            "std::fs",
            "std::os",
            "std::thread",
            "std::process",
            "std::net",
            "crate::sim::store",
            "crate::sim::lab",
        ],
        why: "the paper: no disk, threads or processes, and nothing outside `model/`",
    },
    Rule {
        folder: "src/sim/store",
        never: &["crate::sim::lab", "std::thread"],
        why: "runs on disk: uses `model`, never `lab`",
    },
    Rule {
        folder: "src/sim/lab",
        never: &["crate::sim::store", "std::fs"],
        why: "experiments on threads and SIMD: uses `model`, never `store` or the disk",
    },
    Rule {
        folder: "src/report",
        never: &[
            "crate::cli",
            "crate::setup",
            "crate::error",
            "crate::headless",
            "crate::explorer",
            "crate::app",
            "crate::ui",
        ],
        why: "write-ups only: never a front end",
    },
    Rule {
        folder: "src/app",
        never: &[
            "crate::ui",
            "ratatui",
            "crate::explorer",
            "crate::headless",
            "crossterm::terminal",
            "crossterm::execute",
        ],
        why: "the explorer's brain without a terminal: no rendering, no terminal",
    },
    Rule {
        folder: "src/ui",
        never: &[
            "crossterm",
            "crate::explorer",
            "crate::headless",
            "crate::sim::store",
            "crate::sim::lab",
            "std::thread",
        ],
        why: "pure render functions from the app's view into a ratatui frame",
    },
];

/// Import circles allowed: one type's own split files, and nothing else.
const SPLIT_TYPES: &[(&str, &[&str])] = &[("App", &["src/app/panel.rs", "src/app/state.rs"])];

/// At most this many lines of non-test code in a file, and in a function.
const FILE_LINES: usize = 400;
const FUNCTION_LINES: usize = 60;

fn tree() -> Vec<SourceFile> {
    read_tree(Path::new(env!("CARGO_MANIFEST_DIR")))
}

fn in_folder(file: &SourceFile, folder: &str) -> bool {
    file.path.starts_with(folder)
}

/// Whether `path` starts with the segments of `prefix`.
fn names(path: &[String], prefix: &str) -> bool {
    let prefix: Vec<&str> = prefix.split("::").collect();
    path.len() >= prefix.len() && path.iter().zip(&prefix).all(|(a, b)| a == b)
}

/// Every broken layer rule, one line each.
fn broken_rules(files: &[SourceFile]) -> Vec<String> {
    let sim_rules = ["src/sim/model", "src/sim/store", "src/sim/lab"].map(|folder| Rule {
        folder,
        never: ABOVE_SIM,
        why: "the simulation knows nothing above it",
    });
    let mut broken = Vec::new();
    for rule in RULES.iter().chain(&sim_rules) {
        for file in files.iter().filter(|f| in_folder(f, rule.folder)) {
            for path in paths(&file.code, &file.module) {
                if let Some(never) = rule.never.iter().find(|n| names(&path, n)) {
                    broken.push(format!(
                        "{} names {} ({}): {} may not use {never}",
                        file.path.display(),
                        path.join("::"),
                        rule.why,
                        rule.folder
                    ));
                }
            }
        }
    }
    broken.sort();
    broken.dedup();
    broken
}

/// The circles no rule allows.
fn forbidden_circles(files: &[SourceFile]) -> Vec<Vec<PathBuf>> {
    let allowed = |circle: &[PathBuf]| {
        SPLIT_TYPES.iter().any(|(_, split)| {
            !circle.iter().any(|f| f.starts_with("src/sim/model"))
                && circle.iter().all(|f| split.iter().any(|s| f == Path::new(s)))
        })
    };
    circles(&graph(files)).into_iter().filter(|c| !allowed(c)).collect()
}

#[test]
fn every_layer_names_only_what_it_may() {
    let broken = broken_rules(&tree());
    assert!(broken.is_empty(), "layer rules broken:\n{}", broken.join("\n"));
}

#[test]
fn no_file_imports_in_a_circle() {
    let circles = forbidden_circles(&tree());
    let shown: Vec<String> = circles
        .iter()
        .map(|c| {
            c.iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(" -> ")
        })
        .collect();
    assert!(circles.is_empty(), "import circles:\n{}", shown.join("\n"));
}

#[test]
fn files_and_functions_stay_short() {
    let mut long = Vec::new();
    for file in tree() {
        let lines = file.code.lines().filter(|l| !l.trim().is_empty()).count();
        if lines > FILE_LINES {
            long.push(format!(
                "{}: {lines} non-blank lines of non-test code",
                file.path.display()
            ));
        }
        for (name, line, length) in functions(&file.code) {
            if length > FUNCTION_LINES {
                long.push(format!("{}:{line}: fn {name} is {length} lines", file.path.display()));
            }
        }
    }
    assert!(
        long.is_empty(),
        "over {FILE_LINES} lines a file or {FUNCTION_LINES} a function:\n{}",
        long.join("\n")
    );
}

/// The rules as docs/architecture.md shows them.
fn rules_table() -> String {
    let mut table = String::from("| layer | never names | because |\n|---|---|---|\n");
    for rule in RULES {
        let never: Vec<String> = rule.never.iter().map(|n| format!("`{n}`")).collect();
        let _ = writeln!(table, "| `{}` | {} | {} |", rule.folder, never.join(", "), rule.why);
    }
    table
}

#[test]
fn the_architecture_page_quotes_the_rules() {
    let page = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/architecture.md")).unwrap();
    let table = rules_table();
    assert!(
        page.contains(&table),
        "docs/architecture.md should hold the rules as this test states them:\n{table}"
    );
}

#[test]
fn the_reader_sees_what_the_rules_need() {
    let module = ["crate", "sim", "model", "run"].map(String::from);
    let code = "use std::{fs, io::Write};\nuse super::{error::FieldError, agent::{self, alvis::Alvis}};\nfn f() { crate::sim::store::snapshot::to_ron(x); }";
    let found: Vec<String> = paths(code, &module).iter().map(|p| p.join("::")).collect();
    for expected in [
        "std::fs",
        "std::io::Write",
        "crate::sim::model::error::FieldError",
        "crate::sim::model::agent",
        "crate::sim::model::agent::alvis::Alvis",
        "crate::sim::store::snapshot::to_ron",
    ] {
        assert!(found.iter().any(|f| f == expected), "{expected} not in {found:?}");
    }
    let test_only = house::source::without_tests(&house::source::blank(
        "fn a() {}\n#[cfg(test)]\nmod tests { use std::fs; fn b() { \"}\"; } }\n",
    ));
    assert!(!test_only.contains("std::fs") && test_only.contains("fn a"));
    let long = format!("fn long() {{\n{}}}\n", "    x();\n".repeat(70));
    assert_eq!(functions(&long), vec![("long".to_string(), 1, 72)]);
}
