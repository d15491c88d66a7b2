//! The sharding documents in docs/sharding run as written: each one's
//! command body, run with its engine's variables set for every index
//! (`SLURM_ARRAY_TASK_ID`, `JOB_COMPLETION_INDEX`, GNU parallel's `{}`),
//! gives shards that merge into exactly the unsharded run. Only the size of
//! the experiment is made small (`--reps 20 --goals 500` and the like are
//! replaced, after checking the document says them), and the Kubernetes
//! volume's mount point is a temporary directory.

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::{alvis, stderr, stdout, temp_dir};

fn document(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/sharding").join(name);
    std::fs::read_to_string(path).unwrap()
}

/// `text` with `from` replaced by `to`, which it must contain `times` times.
fn replaced(text: &str, from: &str, to: &str, times: usize) -> String {
    assert_eq!(text.matches(from).count(), times, "the document says {from:?}");
    text.replace(from, to)
}

/// A directory whose `alvis-tui` is the binary under test (or, with
/// `failing`, a stand-in that fails after writing half a line).
fn bin_dir(dir: &Path, failing: bool) -> PathBuf {
    let bin = dir.join(if failing { "failing-bin" } else { "bin" });
    std::fs::create_dir_all(&bin).unwrap();
    let target = bin.join("alvis-tui");
    if failing {
        std::fs::write(&target, "#!/bin/sh\nprintf '{\"half'\nexit 2\n").unwrap();
        let made = Command::new("chmod").arg("+x").arg(&target).status().unwrap();
        assert!(made.success());
    } else {
        std::os::unix::fs::symlink(env!("CARGO_BIN_EXE_alvis-tui"), &target).unwrap();
    }
    bin
}

/// Run `program args` in `dir` with `alvis-tui` from `bin` first on the
/// PATH and the variables `vars`.
fn shell(program: &str, args: &[&str], (dir, bin): (&Path, &Path), vars: &[(&str, String)]) -> Output {
    let path = format!("{}:{}", bin.display(), std::env::var("PATH").unwrap_or_default());
    let mut command = Command::new(program);
    command
        .args(args)
        .current_dir(dir)
        .env("PATH", path)
        .env("NO_COLOR", "1");
    for (k, v) in vars {
        command.env(k, v);
    }
    command.output().unwrap()
}

fn succeeded(out: &Output, what: &str) {
    assert!(out.status.success(), "{what}: {}", stderr(out));
}

/// The number after `key` on the line that starts with it.
fn number_after(text: &str, key: &str) -> u32 {
    let line = text
        .lines()
        .map(str::trim)
        .find(|l| l.starts_with(key))
        .unwrap_or_else(|| panic!("no {key}"));
    line[key.len()..].trim().parse().unwrap()
}

/// The shard files `dir/prefix*.jsonl`, in order.
fn shard_files(dir: &Path, prefix: &str) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(prefix) && Path::new(n).extension().is_some_and(|e| e == "jsonl"))
        .map(|n| dir.join(n).display().to_string())
        .collect();
    files.sort();
    files
}

fn merged(files: &[String], dir: &Path) -> String {
    let args: Vec<&str> = std::iter::once("merge")
        .chain(files.iter().map(String::as_str))
        .collect();
    let out = alvis(&args, dir);
    succeeded(&out, "merge");
    stdout(&out)
}

/// The calibration sweep of the Slurm and Kubernetes documents, small.
fn small_sweep(text: &str) -> String {
    replaced(text, "--reps 20 --goals 500", "--reps 2 --goals 3", 1)
}

#[test]
fn the_slurm_script_gives_the_unsharded_sweep_and_a_rerun_keeps_its_shard() {
    let dir = temp_dir("doc-slurm");
    let bin = bin_dir(&dir, false);
    let script = small_sweep(&document("slurm-sweep.sbatch"));
    let tasks = script
        .lines()
        .find_map(|l| l.strip_prefix("#SBATCH --array=0-"))
        .map(|n| n.trim().parse::<u32>().unwrap() + 1)
        .expect("an array 0-N");
    std::fs::write(dir.join("job.sbatch"), &script).unwrap();
    std::fs::create_dir_all(dir.join("shards")).unwrap();
    let task = |i: u32, count: u32, bin: &Path| {
        let vars = [
            ("SLURM_ARRAY_TASK_ID", i.to_string()),
            ("SLURM_ARRAY_TASK_COUNT", count.to_string()),
            ("SLURM_CPUS_PER_TASK", "1".to_string()),
        ];
        shell("bash", &["job.sbatch"], (&dir, bin), &vars)
    };
    for i in 0..tasks {
        succeeded(&task(i, tasks, &bin), &format!("task {i}"));
    }
    // The unsharded sweep: the same body without its --shard.
    let whole_script = replaced(&script, " \\\n  --shard \"$i/$n\"", "", 1);
    std::fs::write(dir.join("whole.sbatch"), whole_script.replace("shards/", "whole-")).unwrap();
    let vars = [("SLURM_ARRAY_TASK_ID", "0".to_string())];
    succeeded(&shell("bash", &["whole.sbatch"], (&dir, &bin), &vars), "unsharded");
    let whole = std::fs::read_to_string(dir.join("whole-sweep-0.jsonl")).unwrap();
    let files = shard_files(&dir.join("shards"), "sweep-");
    assert_eq!(files.len(), tasks as usize);
    assert_eq!(merged(&files, &dir), whole);
    // `sbatch --array=5` reruns task 5 alone, in an array of one: the same
    // shard (its end line's wall time aside).
    succeeded(&task(5, 1, &bin), "task 5 rerun alone");
    assert_eq!(merged(&files, &dir), whole);
    // A rerun that fails (or is cancelled) leaves the finished shard alone.
    let five = dir.join("shards/sweep-5.jsonl");
    let before = std::fs::read_to_string(&five).unwrap();
    assert!(!task(5, 1, &bin_dir(&dir, true)).status.success());
    assert_eq!(std::fs::read_to_string(&five).unwrap(), before);
    assert!(dir.join("shards/sweep-5.jsonl.part").exists());
    assert_eq!(merged(&files, &dir), whole);
}

/// The folded (`>-`) command of the container named `container` in a
/// manifest: its lines joined by spaces.
fn folded_command(manifest: &str, container: &str) -> String {
    let from = manifest.find(&format!("- name: {container}")).expect("the container");
    let rest = &manifest[from..];
    let start = rest.find("- >-\n").expect("a folded command") + 5;
    let lines: Vec<&str> = rest[start..]
        .lines()
        .take_while(|l| l.starts_with("              "))
        .map(str::trim)
        .collect();
    lines.join(" ")
}

#[test]
fn the_kubernetes_job_and_its_merge_give_the_unsharded_sweep() {
    let dir = temp_dir("doc-k8s");
    let bin = bin_dir(&dir, false);
    let job = document("k8s-indexed-job.yaml");
    let merge = document("k8s-merge-job.yaml");
    for (text, needed) in [
        (&job, "kind: PersistentVolumeClaim"),
        (&job, "accessModes: [\"ReadWriteMany\"]"),
        (&job, "Kubernetes 1.29 or later"),
        (&job, "Complete|Failed"),
        (&job, "claimName: alvis-shards"),
        (&merge, "claimName: alvis-shards"),
    ] {
        assert!(text.contains(needed), "the manifest says {needed:?}");
    }
    let completions = number_after(&job, "completions:");
    let volume = dir.join("volume");
    std::fs::create_dir_all(&volume).unwrap();
    let mounted = |body: String| body.replace("/shards/", &format!("{}/", volume.display()));
    let pod = mounted(small_sweep(&folded_command(&job, "shard")));
    for i in 0..completions {
        let vars = [("JOB_COMPLETION_INDEX", i.to_string())];
        succeeded(
            &shell("/bin/sh", &["-c", &pod], (&dir, &bin), &vars),
            &format!("index {i}"),
        );
    }
    let unsharded = replaced(&pod, &format!("--shard \"$JOB_COMPLETION_INDEX/{completions}\""), "", 1);
    let unsharded = unsharded.replace(&format!("{}/sweep-", volume.display()), "whole-");
    let vars = [("JOB_COMPLETION_INDEX", "0".to_string())];
    succeeded(&shell("/bin/sh", &["-c", &unsharded], (&dir, &bin), &vars), "unsharded");
    let whole = std::fs::read_to_string(dir.join("whole-0.jsonl")).unwrap();
    let merge_pod = mounted(folded_command(&merge, "merge"));
    let out = shell("/bin/sh", &["-c", &merge_pod], (&dir, &bin), &[]);
    succeeded(&out, "the merge Job");
    assert_eq!(stdout(&out), whole);
    assert_eq!(std::fs::read_to_string(volume.join("sweep.md")).unwrap(), whole);
}

#[test]
fn the_parallel_script_gives_the_unsharded_figure_7() {
    let found = Command::new("parallel").arg("--version").output();
    if !found.is_ok_and(|o| o.status.success()) {
        eprintln!("skipped: GNU parallel is not installed (apt-get install parallel)");
        return;
    }
    let dir = temp_dir("doc-parallel");
    let bin = bin_dir(&dir, false);
    let small = ["--headless", "--reps", "5", "--goals", "4"];
    let script = replaced(
        &document("parallel-figure7.sh"),
        "--threads 1 --",
        "--threads 1 --reps 5 --goals 4 --",
        2,
    );
    std::fs::write(dir.join("figure7.sh"), script).unwrap();
    succeeded(&shell("bash", &["figure7.sh"], (&dir, &bin), &[]), "the script");
    let whole = [&small[..], &["--out", "whole.csv", "--plot", "whole.svg"]].concat();
    succeeded(&alvis(&whole, &dir), "unsharded");
    for (sharded, unsharded) in [("figure7.csv", "whole.csv"), ("figure7.svg", "whole.svg")] {
        let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
        assert_eq!(read(sharded), read(unsharded), "{sharded}");
    }
}
