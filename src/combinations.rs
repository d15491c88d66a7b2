//! Options a command or mode would ignore are refused with one line and
//! exit code 2, by the table in [`crate::takes`]: clap refuses what it can
//! see alone (`requires`, `conflicts_with`); this refuses what depends on the
//! subcommand or on the preset's mode.

use crate::cli::Cli;
use crate::error::{Error, Result};
use crate::sim::model::preset::RunMode;
use crate::takes::Context;

/// Refuse every option given that the command line's context does not
/// take; `mode` is the preset's (`None` for a subcommand, checked before
/// any preset is loaded).
pub fn check(cli: &Cli, mode: Option<RunMode>) -> Result<()> {
    let context = Context::of(cli, mode);
    if let Some(option) = cli.given.iter().find(|o| !context.takes(o)) {
        return Err(Error::Options(format!(
            "--{option} does nothing to {}, which takes {}",
            context.name(),
            context.taken()
        )));
    }
    if context == Context::Generalise
        && let Some(set) = cli.setup.set.iter().find(|s| s.trim_start().starts_with("schedule"))
    {
        return Err(Error::Options(format!(
            "--set {set} does nothing to --generalise, which sets its own schedule (nine keys trained, three held out)"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::setup::Setup;

    /// A command line of each context.
    const BASES: &[(Context, &[&str])] = &[
        (Context::Explorer, &[]),
        (Context::ExplorerCompare, &["--compare"]),
        (Context::ExplorerReplay, &["--replay", "j"]),
        (Context::ExplorerReach, &["--mode", "reach"]),
        (Context::Experiment, &["--headless"]),
        (Context::Shard, &["--headless", "--shard", "0/2"]),
        (Context::Compare, &["--headless", "--compare"]),
        (Context::PerKey, &["--headless", "--per-key"]),
        (Context::Generalise, &["--headless", "--generalise"]),
        (Context::SingleRun, &["--headless", "--steps", "5"]),
        (Context::Replay, &["--headless", "--replay", "j"]),
        (Context::Reach, &["--headless", "--mode", "reach"]),
        (Context::Train, &["train"]),
        (Context::Sweep, &["sweep", "--grid", "alvis.k_r=1"]),
        (Context::Sensitivity, &["sensitivity"]),
        (Context::Merge, &["merge", "a.jsonl"]),
        (Context::Manual, &["man"]),
    ];

    /// A value each top-level option would accept, for those taking one.
    fn value(option: &str) -> Option<&'static str> {
        match option {
            "preset" => Some("fast"),
            "seed" | "reps" | "goals" | "threads" | "steps" => Some("3"),
            "policy" => Some("random"),
            "mode" => Some("alvis"),
            "set" => Some("alvis.k_r=2"),
            "out" => Some("o.csv"),
            "plot" | "plot-keys" => Some("p.svg"),
            "cast" => Some("c.cast"),
            "contenders" => Some("edge"),
            "size" => Some("80x24"),
            "load" => Some("s.ron"),
            "save" => Some("t.ron"),
            "record" => Some("r.journal"),
            "replay" => Some("j"),
            "snapshot-dir" => Some("d"),
            "shard" => Some("1/2"),
            "seeds" => Some("1..2"),
            _ => None,
        }
    }

    /// The command line's result: clap's refusal, the check's, or accepted.
    fn outcome(args: &[&str]) -> std::result::Result<Context, String> {
        let cli = Cli::parse_from_args(std::iter::once("alvis-tui").chain(args.iter().copied()))
            .map_err(|e| e.to_string())?;
        let mode = match cli.command {
            Some(_) => None,
            None => Some(Setup::preset_from_args(&cli.setup).map_err(|e| e.to_string())?.0.mode),
        };
        check(&cli, mode).map_err(|e| e.to_string())?;
        Ok(Context::of(&cli, mode))
    }

    /// The pooled commands (`--seeds`), each a context of its own single-seed
    /// command's: every option beside `--seeds` is checked as with the base.
    const POOLED: &[(Context, &[&str])] = &[
        (Context::Experiment, &["--headless", "--seeds", "1..2"]),
        (Context::Compare, &["--headless", "--compare", "--seeds", "1..2"]),
        (Context::Generalise, &["--headless", "--generalise", "--seeds", "1..2"]),
        (Context::PerKey, &["--headless", "--per-key", "--seeds", "1..2"]),
    ];

    /// Every top-level long option but help and version.
    fn options() -> Vec<String> {
        Cli::command_with_help()
            .get_arguments()
            .filter_map(|a| a.get_long().map(str::to_string))
            .filter(|o| !matches!(o.as_str(), "help" | "version"))
            .collect()
    }

    /// Each option given before `base` either works (the option is in the
    /// table of the context it ends in) or is refused: by clap, or in one
    /// line naming the option. Returns how many were accepted.
    fn every_option_with(context: Context, base: &[&str], options: &[String]) -> usize {
        assert_eq!(outcome(base), Ok(context), "{base:?}");
        let mut accepted = 0;
        for option in options {
            if base.contains(&format!("--{option}").as_str()) {
                assert!(context.takes(option), "{context:?} is made with --{option}");
                continue;
            }
            // Before a subcommand, so it is the top level's option.
            let long = format!("--{option}");
            let mut args: Vec<&str> = vec![&long];
            args.extend(value(option));
            args.extend(base.iter().copied());
            match outcome(&args) {
                Ok(ended) => {
                    assert!(
                        ended.takes(option),
                        "{args:?} accepted but {ended:?} ignores --{option}"
                    );
                    accepted += 1;
                }
                Err(message) if message.starts_with("error:") => {}
                Err(message) => {
                    let line = message.trim_end();
                    assert!(!line.contains('\n'), "{args:?}: {message}");
                    let named = args
                        .iter()
                        .any(|a| a.starts_with("--") && line.starts_with(&format!("{a} ")));
                    assert!(named, "{args:?}: {message}");
                }
            }
        }
        accepted
    }

    /// Every pair of a context and a top-level option, and of a pooled
    /// command and one, either works or is refused.
    #[test]
    fn every_option_in_every_context_takes_effect_or_is_refused() {
        let options = options();
        assert!(options.len() > 25, "{options:?}");
        assert_eq!(BASES.len(), Context::all().count(), "a base command line per context");
        let accepted: usize = BASES
            .iter()
            .chain(POOLED)
            .map(|(context, base)| every_option_with(*context, base, &options))
            .sum();
        assert!(accepted > 60, "{accepted} pairs accepted");
        for (context, base) in POOLED {
            let outputs: &[&str] = if *context == Context::PerKey {
                &["json", "out"]
            } else {
                &["json", "out", "plot"]
            };
            for option in outputs {
                let mut args = vec![format!("--{option}")];
                args.extend(value(option).map(str::to_string));
                args.extend(base.iter().map(ToString::to_string));
                let args: Vec<&str> = args.iter().map(String::as_str).collect();
                assert_eq!(outcome(&args), Ok(*context), "{args:?}");
            }
        }
    }

    /// The combinations found ignored (issues 20 and 22), each refused in
    /// one line naming an option; and ones that work, accepted.
    #[test]
    fn the_combinations_found_ignored_are_refused() {
        let refused: &[&[&str]] = &[
            &["--preset", "fast", "merge", "a.jsonl"],
            &["--policy", "random", "merge", "a.jsonl"],
            &["merge", "a.jsonl", "--seed", "3"],
            &["merge", "a.jsonl", "--set", "alvis.k_r=2"],
            &["merge", "a.jsonl", "--mode", "reach"],
            &["merge", "a.jsonl", "--threads", "2"],
            &["merge", "a.jsonl", "--shard", "0/2"],
            &["train", "--shard", "0/2"],
            &["train", "--threads", "2"],
            &["--headless", "--preset", "figure2", "--seed", "3"],
            &["--headless", "--preset", "figure2", "--threads", "2"],
            &["--headless", "--preset", "figure2", "--reps", "3"],
            &["--headless", "--preset", "figure2", "--goals", "3"],
            &["--headless", "--preset", "figure2", "--policy", "random"],
            &["--headless", "--preset", "figure2", "--cast", "c.cast"],
            &["--headless", "--preset", "figure2", "--shard", "0/2"],
            &["--headless", "--steps", "5", "--threads", "2"],
            &["--headless", "--steps", "5", "--record", "r.journal"],
            &["--headless", "--record", "r.journal"],
            &["--record", "r.journal", "sweep", "--grid", "alvis.k_r=1"],
            &["--headless", "--replay", "j", "--seed", "3"],
            &["--headless", "--replay", "j", "--set", "alvis.k_r=2"],
            &["--headless", "--replay", "j", "--preset", "fast"],
            &["--headless", "--replay", "j", "--policy", "random"],
            &["--headless", "--replay", "j", "--mode", "reach"],
            &["--headless", "--replay", "j", "--preset", "figure2"],
            &["--replay", "j", "--seed", "3"],
            &["--headless", "--cast", "c.cast", "--reps", "3"],
            &["--headless", "--cast", "c.cast", "--goals", "3"],
            &["--headless", "--cast", "c.cast", "--per-key"],
            &["--headless", "--cast", "c.cast", "--compare"],
            &["--headless", "--cast", "c.cast", "--generalise"],
            &["--headless", "--render", "--reps", "3"],
            &["--headless", "--steps", "5", "--shard", "0/2"],
            &["--headless", "--replay", "j", "--shard", "0/2"],
            &["--cast", "c.cast"],
            &["--threads", "2"],
            &["completions", "bash", "--seed", "3"],
        ];
        for args in refused {
            let message = outcome(args).expect_err(&format!("{args:?} is refused"));
            assert!(
                !message.trim_end().contains('\n') || message.starts_with("error:"),
                "{args:?}: {message}"
            );
        }
        let accepted: &[&[&str]] = &[
            &["--headless", "--seed", "3", "--threads", "2", "--reps", "3"],
            &["sweep", "--grid", "alvis.k_r=1", "--threads", "2", "--shard", "0/2"],
            &["train", "--preset", "pincer", "--set", "robot.anchor=(0,0)"],
            &["--headless", "--replay", "j", "--steps", "5", "--save", "t.ron"],
            &[
                "--headless",
                "--preset",
                "figure2",
                "--steps",
                "10",
                "--render",
                "--size",
                "80x24",
            ],
            &["--headless", "--steps", "5", "--cast", "c.cast", "--seed", "2"],
            &["--preset", "fast", "--seed", "2", "--record", "r.journal"],
            &["sensitivity", "--seed", "2", "--threads", "1"],
        ];
        for args in accepted {
            assert!(outcome(args).is_ok(), "{args:?}: {:?}", outcome(args));
        }
    }

    #[test]
    fn generalise_keeps_its_own_schedule() {
        let refused = outcome(&[
            "--headless",
            "--generalise",
            "--set",
            "schedule=(training_goals:1,held_out:[0])",
        ]);
        assert!(refused.unwrap_err().contains("sets its own schedule"));
        assert_eq!(
            outcome(&["--headless", "--generalise", "--set", "alvis.k_r=2"]),
            Ok(Context::Generalise)
        );
    }
}
