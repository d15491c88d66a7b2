//! The signals that end the program from outside: no temporary file is left
//! behind, and the process dies of the signal it was sent.

use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use alvis_tui::sim::store::temporaries::Temporary;

/// Set in the child copy of this test binary: the directory to write in.
const CHILD_DIR: &str = "ALVIS_SIGNAL_CHILD_DIR";

/// This test as libtest names it (its module in the test crate, then its
/// own name), which the child copy runs alone.
const THIS_TEST: &str = "signals::a_signal_removes_the_temporary_of_a_write_in_progress";

/// The child: handle signals, open a temporary as a write in progress does,
/// and wait to be killed.
fn child(dir: &Path) -> ! {
    alvis_tui::install_signal_handlers().unwrap();
    let _temp = Temporary::create(dir, "out.csv".as_ref()).unwrap();
    loop {
        std::thread::sleep(Duration::from_secs(1));
    }
}

fn wait_for(what: &str, mut ready: impl FnMut() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "timed out waiting for {what}"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn a_signal_removes_the_temporary_of_a_write_in_progress() {
    if let Some(dir) = std::env::var_os(CHILD_DIR) {
        child(Path::new(&dir));
    }
    for (signal, name) in [(2, "INT"), (15, "TERM"), (1, "HUP")] {
        let dir = tempfile::tempdir().unwrap();
        let mut process = Command::new(std::env::current_exe().unwrap())
            .args(["--exact", THIS_TEST])
            .env(CHILD_DIR, dir.path())
            .stdout(Stdio::null())
            .spawn()
            .unwrap();
        let entries = || std::fs::read_dir(dir.path()).unwrap().count();
        wait_for("the temporary", || entries() == 1);
        let killed = Command::new("kill")
            .args([format!("-{name}"), process.id().to_string()])
            .status()
            .unwrap();
        assert!(killed.success());
        let status = process.wait().unwrap();
        assert_eq!(status.signal(), Some(signal), "SIG{name}: {status:?}");
        assert_eq!(entries(), 0, "SIG{name} left the temporary");
    }
}
