//! Helpers shared by the integration tests.

use std::path::PathBuf;
use std::process::{Command, Output};

use alvis_tui::sim::model::net::fk_net::FkNet;
use alvis_tui::sim::model::preset::Preset;
use alvis_tui::sim::model::run::Run;

/// A shipped preset and its network.
pub fn preset(name: &str) -> (Preset, FkNet) {
    let preset = Preset::builtin(name).expect("shipped presets load");
    let net = preset.builtin_network().expect("shipped networks load");
    (preset, net)
}

/// A fresh run of a shipped preset.
pub fn run(name: &str) -> Run {
    let (preset, net) = preset(name);
    Run::new(preset, net)
}

/// The binary, run with `args` in `dir`, without colour.
pub fn alvis(args: &[&str], dir: &std::path::Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_alvis-tui"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("the binary runs")
}

/// The binary, run with `args` in `dir`, killed and reported if it has not
/// ended within `limit`: for inputs that once made it hang.
pub fn alvis_within(args: &[&str], dir: &std::path::Path, limit: std::time::Duration) -> Output {
    use std::io::Read;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_alvis-tui"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            let _ = pipe.read_to_end(&mut bytes);
            bytes
        })
    };
    let stdout = drain(Box::new(child.stdout.take().unwrap()));
    let stderr = drain(Box::new(child.stderr.take().unwrap()));
    let start = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("alvis-tui {args:?} still running after {limit:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    };
    Output {
        status,
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
    }
}

/// Make a FIFO at `path`.
pub fn fifo(path: &std::path::Path) {
    let made = Command::new("mkfifo").arg(path).status().expect("mkfifo runs");
    assert!(made.success(), "mkfifo {}", path.display());
}

/// A fresh, empty directory for one test.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("alvis-it-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Standard output as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// Standard error as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A worker's options for a test: paused, at 1 iteration a second, saving
/// into a fresh directory named for `name`, nothing loaded or recorded.
pub fn paused_options(name: &str) -> alvis_tui::app::Options {
    alvis_tui::app::Options {
        snapshot_dir: temp_dir(name),
        paused: true,
        speed: alvis_tui::app::Speed::PerSecond(1),
        allow_edited: false,
        journal: None,
        record: None,
        named: None,
    }
}

/// The binary, run with `args` in `dir`, refused as every bad input is:
/// exit code 2 and one line on standard error; its output.
pub fn refused(args: &[&str], dir: &std::path::Path) -> Output {
    let out = alvis(args, dir);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    out
}

/// A `--json` summary's machine-dependent fields (its wall time, rate and
/// SIMD level) shown as placeholders, so that its snapshot is the same on
/// every machine; a field the summary lacks stays absent.
pub fn placeholders(summary: &mut serde_json::Value) {
    for (field, shown) in [
        ("wall_seconds", "[wall time]"),
        ("iterations_per_second", "[rate]"),
        ("simd", "[simd]"),
    ] {
        if let Some(value) = summary.get_mut(field) {
            *value = shown.into();
        }
    }
}
