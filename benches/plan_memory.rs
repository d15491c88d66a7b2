//! Plans that cost what the share costs: one shard of a ten-million-point
//! sweep, and one repetition of a hundred million, each run by the binary.
//! Prints the wall time to the end and the peak resident memory (VmHWM,
//! read from /proc while it runs). The shares must start at once and stay
//! small however large the plan (docs/reproducibility.md quotes the figures).

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The peak resident memory of `pid` so far, in KiB.
fn peak_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Run the binary with `args`; its wall time and peak memory.
fn measure(args: &[String]) -> (Duration, u64) {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_alvis-tui"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the binary runs");
    let mut peak = 0;
    loop {
        peak = peak.max(peak_kib(child.id()).unwrap_or(0));
        if let Some(status) = child.try_wait().expect("it can be waited for") {
            assert!(status.success(), "{args:?}: {status}");
            return (start.elapsed(), peak);
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn values(n: usize, scale: f64) -> String {
    (1..=n)
        .map(|v| format!("{:.6}", v as f64 * scale))
        .collect::<Vec<_>>()
        .join(",")
}

fn main() {
    let hundred = values(100, 1e-3);
    let thousand = values(1000, 1e-5);
    let sweep: Vec<String> = [
        "sweep",
        "--grid",
        &format!("alvis.q={hundred}"),
        "--grid",
        &format!("alvis.eta={hundred}"),
        "--grid",
        &format!("alvis.p_minus={thousand}"),
        "--reps",
        "1",
        "--goals",
        "2",
        "--shard",
        "0/100000",
    ]
    .map(String::from)
    .into();
    let reps: Vec<String> = [
        "--headless",
        "--reps",
        "100000000",
        "--goals",
        "1",
        "--shard",
        "0/100000000",
    ]
    .map(String::from)
    .into();
    for (what, args) in [
        ("sweep of 10^7 points, shard 0/100000 (100 units)", &sweep),
        ("10^8 repetitions, shard 0/10^8 (1 unit)", &reps),
    ] {
        let (wall, peak) = measure(args);
        println!(
            "{what}: {:.2} s to the end, peak RSS {:.1} MB",
            wall.as_secs_f64(),
            peak as f64 / 1024.0
        );
    }
}
