//! The explorer in a real terminal, run in tmux: killed by SIGTERM, SIGHUP or
//! SIGQUIT it leaves the terminal as it found it (`stty -a` unchanged, main
//! screen, cursor shown, no mouse reports) and dies of the signal; `l` on a
//! FIFO is refused at once and `q` still ends the program; a stop (SIGTSTP or
//! `^Z`) gives the terminal back and a continue takes it again.

use crate::common;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// A private tmux server with one session, killed when dropped.
struct Tmux {
    server: String,
}

impl Tmux {
    /// Start `script` (a shell script in `dir`) in a 120x40 terminal.
    fn start(name: &str, dir: &Path, script: &str) -> Self {
        fs::write(dir.join("script.sh"), script).unwrap();
        let tmux = Self {
            server: format!("alvis-{name}-{}", std::process::id()),
        };
        let dir = dir.display().to_string();
        let out = tmux.run(&[
            "new-session",
            "-d",
            "-s",
            "t",
            "-x",
            "120",
            "-y",
            "40",
            "-c",
            &dir,
            "sh script.sh",
        ]);
        assert!(out.status.success(), "tmux: {}", String::from_utf8_lossy(&out.stderr));
        tmux
    }

    fn run(&self, args: &[&str]) -> Output {
        Command::new("tmux")
            .args(["-L", &self.server, "-f", "/dev/null"])
            .args(args)
            .output()
            .expect("tmux is installed (Debian's tmux package)")
    }

    /// A tmux format for the pane, such as `#{alternate_on}`.
    fn pane(&self, format: &str) -> String {
        String::from_utf8_lossy(&self.run(&["display-message", "-p", "-t", "t", format]).stdout)
            .trim()
            .to_string()
    }

    fn screen(&self) -> String {
        String::from_utf8_lossy(&self.run(&["capture-pane", "-p", "-t", "t"]).stdout).into_owned()
    }

    fn keys(&self, keys: &[&str]) {
        assert!(
            self.run(&[&["send-keys", "-t", "t"][..], keys].concat())
                .status
                .success()
        );
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        let _ = self.run(&["kill-server"]);
    }
}

fn wait_for(what: &str, mut ready: impl FnMut() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "timed out waiting for {what}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Record the terminal, run the explorer (its pid in pid.txt), record its
/// status and the terminal again, then idle so the pane stays inspectable.
fn script(args: &str) -> String {
    let bin = env!("CARGO_BIN_EXE_alvis-tui");
    format!(
        "ulimit -c 0\nstty -a > before.txt\nsh -c 'echo $$ > pid.txt; exec \"$0\" \"$@\"' '{bin}' {args}\n\
         echo $? > status.txt\nstty -a > after.txt\nexec sleep 600\n"
    )
}

fn read(path: PathBuf) -> Option<String> {
    fs::read_to_string(path).ok().filter(|s| s.ends_with('\n'))
}

#[test]
fn a_fatal_signal_leaves_the_terminal_as_it_was() {
    for (signal, name) in [(15, "TERM"), (1, "HUP"), (3, "QUIT")] {
        let dir = common::temp_dir(&format!("terminal-{name}"));
        let tmux = Tmux::start(name, &dir, &script(""));
        wait_for("the explorer", || {
            tmux.pane("#{alternate_on} #{mouse_any_flag}") == "1 1" && read(dir.join("pid.txt")).is_some()
        });
        let pid = read(dir.join("pid.txt")).unwrap();
        let killed = Command::new("kill")
            .args([format!("-{name}"), pid.trim().to_string()])
            .status();
        assert!(killed.unwrap().success());
        wait_for("the explorer to end", || read(dir.join("after.txt")).is_some());
        let status = read(dir.join("status.txt")).unwrap();
        assert_eq!(status.trim(), (128 + signal).to_string(), "SIG{name}");
        assert_eq!(
            read(dir.join("before.txt")),
            read(dir.join("after.txt")),
            "SIG{name}: stty -a"
        );
        let state = tmux.pane("alternate #{alternate_on} cursor #{cursor_flag} mouse #{mouse_any_flag}");
        assert_eq!(state, "alternate 0 cursor 1 mouse 0", "SIG{name}");
    }
}

#[test]
fn loading_a_fifo_is_refused_at_once_and_quitting_still_works() {
    let dir = common::temp_dir("terminal-fifo");
    common::fifo(&dir.join("pipe.ron"));
    fs::write(dir.join("not-a-dir"), "").unwrap();
    let tmux = Tmux::start("fifo", &dir, &script("--snapshot-dir not-a-dir"));
    wait_for("the explorer", || tmux.screen().contains("Time per goal"));
    tmux.keys(&["s"]);
    wait_for("the failed save", || {
        tmux.screen().contains("not-a-dir' is not a directory")
    });
    tmux.keys(&["l"]);
    tmux.keys(&["-l", "pipe.ron"]);
    tmux.keys(&["Enter"]);
    wait_for("the refused load", || {
        tmux.screen().contains("it is a FIFO, not a regular file")
    });
    tmux.keys(&["q"]);
    wait_for("the explorer to end", || read(dir.join("after.txt")).is_some());
    assert_eq!(read(dir.join("status.txt")).unwrap().trim(), "0");
    assert_eq!(read(dir.join("before.txt")), read(dir.join("after.txt")));
}

/// Whether process `pid` is stopped (state `T` in /proc).
fn stopped(pid: &str) -> bool {
    fs::read_to_string(format!("/proc/{pid}/stat"))
        .ok()
        .and_then(|s| s.rsplit(')').next().map(|rest| rest.trim_start().starts_with('T')))
        .unwrap_or(false)
}

/// The explorer as a job of an interactive shell with job control, in a
/// subshell that records the terminal before and after and its status.
fn job(bin: &str) -> String {
    format!(
        "(stty -a > before.txt; sh -c 'echo $$ > pid.txt; exec \"$0\"' '{bin}'; echo $? > status.txt; stty -a > after.txt)"
    )
}

#[test]
fn a_stop_gives_the_terminal_back_and_a_continue_takes_it_again() {
    let dir = common::temp_dir("terminal-stop");
    let tmux = Tmux::start("stop", &dir, "exec bash --norc --noprofile -i\n");
    tmux.keys(&["-l", &job(env!("CARGO_BIN_EXE_alvis-tui"))]);
    tmux.keys(&["Enter"]);
    let held = "alternate 1 mouse 1";
    let state = || tmux.pane("alternate #{alternate_on} mouse #{mouse_any_flag}");
    wait_for("the explorer", || {
        state() == held && read(dir.join("pid.txt")).is_some()
    });
    let pid = read(dir.join("pid.txt")).unwrap().trim().to_string();
    let signal = |name: &str| {
        let sent = Command::new("kill").args([format!("-{name}"), pid.clone()]).status();
        assert!(sent.unwrap().success());
    };
    // From outside (`kill -TSTP`, continued by `kill -CONT`), and by the
    // explorer's own ^Z key (the shell reports the job stopped, `fg`
    // continues it).
    for stop in ["kill", "key"] {
        if stop == "kill" {
            signal("TSTP");
        } else {
            tmux.keys(&["C-z"]);
        }
        wait_for("the stop", || stopped(&pid));
        wait_for("the terminal given back", || state() == "alternate 0 mouse 0");
        assert_eq!(tmux.pane("#{cursor_flag}"), "1", "{stop}: the cursor shown");
        if stop == "kill" {
            signal("CONT");
        } else {
            wait_for("the shell's prompt", || tmux.screen().contains("Stopped"));
            tmux.keys(&["fg", "Enter"]);
        }
        let taken = || state() == held && !stopped(&pid);
        let start = Instant::now();
        while !taken() && start.elapsed() < Duration::from_secs(30) {
            std::thread::sleep(Duration::from_millis(20));
        }
        assert!(
            taken(),
            "{stop}: the terminal not taken again: {} stopped {}\n{}",
            state(),
            stopped(&pid),
            tmux.screen()
        );
        wait_for("the screen drawn again", || tmux.screen().contains("Time per goal"));
    }
    // Raw mode again: `q` acts without Enter, and the terminal ends as it began.
    tmux.keys(&["q"]);
    wait_for("the explorer to end", || read(dir.join("after.txt")).is_some());
    assert_eq!(read(dir.join("status.txt")).unwrap().trim(), "0");
    assert_eq!(read(dir.join("before.txt")), read(dir.join("after.txt")));
}

/// Started as the terminal's own command, with no shell to continue it, the
/// explorer ignores a stop, as the kernel would, and says so for ^Z.
#[test]
fn with_no_shell_to_continue_it_a_stop_is_ignored() {
    let dir = common::temp_dir("terminal-orphan");
    let tmux = Tmux::start("orphan", &dir, &script(""));
    let state = || tmux.pane("alternate #{alternate_on} mouse #{mouse_any_flag}");
    wait_for("the explorer", || {
        state() == "alternate 1 mouse 1" && read(dir.join("pid.txt")).is_some()
    });
    let pid = read(dir.join("pid.txt")).unwrap().trim().to_string();
    tmux.keys(&["C-z"]);
    wait_for("the notice", || tmux.screen().contains("^Z ignored"));
    let sent = Command::new("kill").args(["-TSTP", &pid]).status();
    assert!(sent.unwrap().success());
    std::thread::sleep(Duration::from_millis(300));
    assert!(!stopped(&pid), "not stopped for good");
    assert_eq!(state(), "alternate 1 mouse 1");
    tmux.keys(&["q"]);
    wait_for("the explorer to end", || read(dir.join("after.txt")).is_some());
    assert_eq!(read(dir.join("status.txt")).unwrap().trim(), "0");
}
