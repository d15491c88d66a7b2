//! Which options each command and mode takes: the one table the
//! combination check refuses everything else by, so no option given on the
//! command line is silently ignored.

use crate::cli::{Cli, Command};
use crate::sim::model::preset::RunMode;

/// What a command line asks for, as far as the options it takes go.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Context {
    Explorer,
    ExplorerCompare,
    ExplorerReplay,
    ExplorerReach,
    Experiment,
    Shard,
    Compare,
    PerKey,
    Generalise,
    SingleRun,
    Replay,
    Reach,
    Train,
    Sweep,
    Sensitivity,
    Merge,
    Manual,
}

/// Choosing and changing the preset.
const SETUP: &[&str] = &["preset", "seed", "policy", "mode", "set"];

/// Each context, how messages name it, and the options (long names) it
/// takes beyond `SETUP` when `setup` is true. A subcommand's own options are
/// its own and not listed.
const TABLE: &[(Context, &str, bool, &[&str])] = &[
    (
        Context::Explorer,
        "the explorer",
        true,
        &["load", "allow-edited", "record", "snapshot-dir"],
    ),
    (
        Context::ExplorerCompare,
        "the explorer's --compare (ALVIS and the random baseline on the preset's goals)",
        false,
        &["compare", "preset", "seed", "set", "snapshot-dir"],
    ),
    (
        Context::ExplorerReplay,
        "the explorer's --replay (the journal names its preset)",
        false,
        &["replay", "allow-edited", "record", "snapshot-dir"],
    ),
    (
        Context::ExplorerReach,
        "the explorer in reaching mode",
        true,
        &["record", "snapshot-dir"],
    ),
    (
        Context::Experiment,
        "the headless experiment",
        true,
        &["headless", "reps", "goals", "threads", "json", "out", "plot", "seeds"],
    ),
    (
        Context::Shard,
        "a shard of the experiment (--shard prints JSON lines for `alvis-tui merge`)",
        true,
        &["headless", "reps", "goals", "threads", "shard"],
    ),
    (
        Context::Compare,
        "--headless --compare (every policy and ablation)",
        false,
        &[
            "headless",
            "compare",
            "preset",
            "seed",
            "set",
            "mode",
            "reps",
            "goals",
            "threads",
            "json",
            "out",
            "plot",
            "contenders",
            "seeds",
        ],
    ),
    (
        Context::PerKey,
        "--headless --per-key",
        true,
        &[
            "headless",
            "per-key",
            "reps",
            "goals",
            "threads",
            "json",
            "out",
            "plot-keys",
            "seeds",
        ],
    ),
    (
        Context::Generalise,
        "--headless --generalise (local ALVIS and the goal network)",
        false,
        &[
            "headless",
            "generalise",
            "preset",
            "seed",
            "set",
            "mode",
            "reps",
            "goals",
            "threads",
            "json",
            "out",
            "plot",
            "seeds",
        ],
    ),
    (
        Context::SingleRun,
        "a headless single run (--steps, --load, --render or --cast)",
        true,
        &[
            "headless",
            "steps",
            "render",
            "cast",
            "size",
            "json",
            "load",
            "allow-edited",
            "save",
        ],
    ),
    (
        Context::Replay,
        "a headless --replay (the journal names its preset)",
        false,
        &[
            "headless",
            "replay",
            "allow-edited",
            "steps",
            "render",
            "cast",
            "size",
            "json",
            "save",
        ],
    ),
    (
        Context::Reach,
        "a headless reach (a preset in reaching mode)",
        false,
        &["headless", "preset", "mode", "set", "steps", "render", "json", "size"],
    ),
    (
        Context::Train,
        "`train` (only the preset's robot matters)",
        false,
        &["preset", "set"],
    ),
    (
        Context::Sweep,
        "`sweep` (the ALVIS experiment at each point)",
        false,
        &["preset", "seed", "policy", "set", "threads", "shard"],
    ),
    (
        Context::Sensitivity,
        "`sensitivity` (bases from --around, both policies at every point)",
        false,
        &["seed", "set", "threads"],
    ),
    (
        Context::Merge,
        "`merge` (everything comes from the shard files)",
        false,
        &[],
    ),
    (
        Context::Manual,
        "`completions` and `man` (made from the option definitions alone)",
        false,
        &[],
    ),
];

impl Context {
    /// Every context, in the table's order.
    #[cfg(test)]
    pub(crate) fn all() -> impl Iterator<Item = Context> {
        TABLE.iter().map(|(c, ..)| *c)
    }

    fn row(self) -> &'static (Context, &'static str, bool, &'static [&'static str]) {
        TABLE
            .iter()
            .find(|(c, ..)| *c == self)
            .expect("every context has a row")
    }

    /// How a refusal names it.
    pub(crate) fn name(self) -> &'static str {
        self.row().1
    }

    /// Whether it takes the option (by its long name).
    pub(crate) fn takes(self, option: &str) -> bool {
        let (_, _, setup, own) = self.row();
        own.contains(&option) || (*setup && SETUP.contains(&option))
    }

    /// The options it takes, as `--a, --b`.
    pub(crate) fn taken(self) -> String {
        let (_, _, setup, own) = self.row();
        let setup = if *setup { SETUP } else { &[] };
        let all: Vec<String> = own.iter().chain(setup).map(|o| format!("--{o}")).collect();
        if all.is_empty() {
            "none".to_string()
        } else {
            all.join(", ")
        }
    }

    /// What the command line asks for; `mode` is the preset's run mode
    /// after the overrides (`None` before it is loaded, for a subcommand).
    pub(crate) fn of(cli: &Cli, mode: Option<RunMode>) -> Context {
        let (h, s) = (&cli.headless, &cli.snapshot);
        let reach = mode == Some(RunMode::Reach) && s.replay.is_none() && s.load.is_none();
        match &cli.command {
            Some(Command::Train { .. }) => Context::Train,
            Some(Command::Sweep { .. }) => Context::Sweep,
            Some(Command::Sensitivity(_)) => Context::Sensitivity,
            Some(Command::Merge(_)) => Context::Merge,
            Some(Command::Completions { .. } | Command::Man) => Context::Manual,
            None if !h.headless && h.compare => Context::ExplorerCompare,
            None if !h.headless && s.replay.is_some() => Context::ExplorerReplay,
            None if !h.headless && reach => Context::ExplorerReach,
            None if !h.headless => Context::Explorer,
            None if s.replay.is_some() => Context::Replay,
            None if reach => Context::Reach,
            None if h.steps.is_some() || h.render || h.cast.is_some() || s.load.is_some() => Context::SingleRun,
            None if cli.shard.shard.is_some() => Context::Shard,
            None if h.generalise => Context::Generalise,
            None if h.per_key => Context::PerKey,
            None if h.compare => Context::Compare,
            None => Context::Experiment,
        }
    }
}
