//! The command line.

use std::fmt::Write;
use std::path::PathBuf;

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};

use crate::app::{Screen, bindings};
use crate::report::shard::Shard;
use crate::report::sweep::Axis;
use crate::sim::lab::experiment::MOST_HELD;
use crate::sim::model::agent::policy::Policy;
use crate::sim::model::choice::Choice;
use crate::sim::model::preset::RunMode;

/// Watch, probe and reproduce Ackley's ALVIS (Associative Learning Via
/// Inhibitory Search, 1988).
///
/// With no arguments, opens the explorer on the `paper` preset with the
/// shipped network, running ALVIS at once. `--headless` runs the paper's
/// Figure 7 experiment instead (or, with --steps, one run without a terminal).
#[derive(Debug, Parser)]
#[command(name = "alvis-tui", version, about, long_about, max_term_width = 100)]
#[command(group(clap::ArgGroup::new("single_run").args(["steps", "replay"]).multiple(true)))]
#[command(group(clap::ArgGroup::new("screens").args(["render", "cast"]).multiple(true)))]
#[command(group(clap::ArgGroup::new("checksummed").args(["load", "replay"]).multiple(false)))]
pub struct Cli {
    /// What to do instead of opening the explorer.
    #[command(subcommand)]
    pub(crate) command: Option<Command>,
    /// Which run.
    #[command(flatten)]
    pub(crate) setup: SetupArgs,
    /// Headless mode.
    #[command(flatten)]
    pub(crate) headless: HeadlessArgs,
    /// Snapshots.
    #[command(flatten)]
    pub(crate) snapshot: SnapshotArgs,
    /// Sharding across machines.
    #[command(flatten)]
    pub(crate) shard: ShardArgs,
    /// The top-level and global options given on the command line (long
    /// names), for the combination check: a default is not given.
    #[arg(skip)]
    pub(crate) given: Vec<String>,
}

/// `--preset`'s help, naming every shipped preset.
fn preset_help() -> String {
    format!(
        "A shipped preset ({}) or a preset file",
        crate::sim::model::preset::builtin_names()
    )
}

/// The values of a named enum, with their descriptions, as clap offers
/// them: the same spelling as `--set` and preset files take.
fn choice<T: Choice + Send + Sync + Clone>() -> impl TypedValueParser<Value = T> {
    let values = T::NAMES
        .iter()
        .map(|(_, name, about)| PossibleValue::new(*name).help(*about));
    PossibleValuesParser::new(values).map(|name| T::from_name(&name).expect("clap checked the name"))
}

/// The names of `--compare`'s sets of contenders.
fn contender_sets() -> PossibleValuesParser {
    PossibleValuesParser::new(
        crate::report::compare::SETS
            .iter()
            .map(|set| PossibleValue::new(set.name)),
    )
}

/// Choosing the preset and changing it for one run.
#[derive(Debug, Args)]
pub struct SetupArgs {
    #[arg(long, global = true, value_name = "NAME|FILE", default_value = "paper", help = preset_help())]
    pub preset: String,
    /// Seed of the run (overrides the preset's); the base seed of an experiment.
    #[arg(long, global = true, value_name = "N")]
    pub seed: Option<u64>,
    /// The controller (overrides the preset's).
    #[arg(long, global = true, value_parser = choice::<Policy>())]
    pub policy: Option<Policy>,
    /// Start in ALVIS or in reaching mode (overrides the preset's).
    #[arg(long, global = true, value_parser = choice::<RunMode>())]
    pub mode: Option<RunMode>,
    /// Override one preset parameter, e.g. `--set alvis.k_r=2 --set alvis.q=0.1`.
    #[arg(long = "set", global = true, value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

/// The headless front end.
#[derive(Debug, Args)]
// Each bool is an independent command-line flag.
#[allow(clippy::struct_excessive_bools)]
pub struct HeadlessArgs {
    /// Run without a terminal: the Figure 7 experiment, or one run with --steps.
    #[arg(long)]
    pub headless: bool,
    /// Repetitions of the experiment.
    #[arg(long, default_value_t = 75, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=i64::from(MOST_HELD)),
          requires = "headless", conflicts_with_all = ["steps", "load"])]
    pub reps: u32,
    /// Goals per repetition.
    #[arg(long, default_value_t = 500, value_name = "N", value_parser = clap::value_parser!(u32).range(1..),
          requires = "headless", conflicts_with_all = ["steps", "load"])]
    pub goals: u32,
    /// Worker threads (default: all cores).
    #[arg(long, global = true, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub threads: Option<u32>,
    /// Print the summary as one JSON object (with --compare: an array).
    #[arg(long, requires = "headless", conflicts_with = "render")]
    pub json: bool,
    /// Headless: the random baseline, ALVIS and each ablation on the same
    /// seeds as a table (--out FILE.md or FILE.csv writes it; --plot draws
    /// all). Explorer: ALVIS and the random baseline side by side on the same
    /// goals.
    #[arg(long, conflicts_with_all = ["load", "steps", "render"])]
    pub compare: bool,
    /// Headless: train on nine keys, then time the first success on the other
    /// three and on targets between keys, local ALVIS against the goal network
    /// (alvis.goals_as=inputs), as a table (--out FILE.md or FILE.csv; --plot draws it).
    #[arg(long, requires = "headless", conflicts_with_all = ["compare", "load", "steps", "render", "replay", "per_key", "shard"])]
    pub generalise: bool,
    /// Run the experiment (or --generalise, --compare, --per-key) once per base seed A..B (both
    /// included) and print each seed's headline figures and their mean with
    /// a 95% interval over seeds; ratios are to a random baseline run on the
    /// same seeds. --json gives the pooled and per-seed figures, --out and
    /// --plot the pooled curve (or table) and its plot, bands over seeds.
    #[arg(long, value_name = "A..B", requires = "headless",
          conflicts_with_all = ["seed", "steps", "load", "render", "plot_keys", "shard"])]
    pub seeds: Option<crate::sim::lab::seeds::Seeds>,
    /// Write the time-per-goal curve (goal, mean, 95% band) as CSV; with --compare, the table (.md or .csv).
    #[arg(long, value_name = "FILE.csv", requires = "headless", conflicts_with_all = ["steps", "load", "render"])]
    pub out: Option<PathBuf>,
    /// Draw Figure 7 (with the random baseline run on the same seeds) as SVG.
    #[arg(long, value_name = "FILE.svg", requires = "headless", conflicts_with_all = ["steps", "load", "render"])]
    pub plot: Option<PathBuf>,
    /// One run of N iterations instead of the experiment (reaching: the bound).
    #[arg(long, value_name = "N", requires = "headless",
          value_parser = clap::value_parser!(u64).range(..=crate::sim::model::limits::ITERATIONS))]
    pub steps: Option<u64>,
    /// Print the explorer's screen as text (after --steps, or the reach).
    #[arg(long, requires = "headless")]
    pub render: bool,
    /// Write the explorer's screens as an asciinema v2 recording (a frame
    /// every N iterations, N chosen so the run plays in about a minute).
    #[arg(long, value_name = "FILE.cast")]
    pub cast: Option<PathBuf>,
    /// Headless: the edge of the target per key (steady time per goal, how
    /// far inside its key the do-be's recorded tip lies, relapses), as a
    /// table (--json, --out FILE.csv, --plot-keys).
    #[arg(long, requires = "headless", conflicts_with_all = ["steps", "load", "render", "compare", "plot", "shard"])]
    pub per_key: bool,
    /// With --per-key: the keypad as an SVG heat map.
    #[arg(long, value_name = "FILE.svg", requires = "per_key")]
    pub plot_keys: Option<PathBuf>,
    /// With --headless --compare: which contenders (ablations: the default;
    /// edge: step 5.1's recording rules, with a per-key table).
    #[arg(long, value_name = "SET", requires = "compare", requires = "headless", value_parser = contender_sets())]
    pub contenders: Option<String>,
    /// Screen size for --render and --cast, WIDTHxHEIGHT.
    #[arg(long, default_value = "120x40", value_name = "WxH", value_parser = parse_size, requires = "screens")]
    pub size: (u16, u16),
}

/// Saving and loading runs.
#[derive(Debug, Args)]
pub struct SnapshotArgs {
    /// Start from a saved snapshot (explorer; headless: one run of --steps N
    /// more iterations, none by default).
    #[arg(long, value_name = "SNAPSHOT", conflicts_with_all = ["preset", "seed", "policy", "mode", "set"])]
    pub load: Option<PathBuf>,
    /// Headless with --steps or --replay: save the final state to FILE.
    #[arg(long, value_name = "FILE", requires = "single_run")]
    pub save: Option<PathBuf>,
    /// Write the session's journal (its changes and when) to FILE as it goes.
    #[arg(long, value_name = "FILE", conflicts_with = "compare")]
    pub record: Option<PathBuf>,
    /// Run a recorded journal again (explorer, or headless to its last
    /// change; --steps N to iteration N).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["load", "compare"])]
    pub replay: Option<PathBuf>,
    /// Where the explorer's `s` key saves snapshots.
    #[arg(long, value_name = "DIR", default_value = "snapshots", conflicts_with = "headless")]
    pub snapshot_dir: PathBuf,
    /// Load a snapshot or replay a journal whose checksums do not match (one
    /// edited by hand); every other check still applies.
    #[arg(long, requires = "checksummed")]
    pub allow_edited: bool,
}

/// The `--shard` option.
#[derive(Debug, clap::Args)]
pub struct ShardArgs {
    /// Run only share I of N (from 0) of the repetitions (of a sweep: of its
    /// grid points' repetitions) and print them as JSON lines for `alvis-tui
    /// merge`.
    #[arg(long, global = true, value_name = "I/N")]
    pub shard: Option<Shard>,
}

/// The `merge` command's options.
#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// Shard files written by `--shard`: every shard of one experiment (and,
    /// for --plot, of its random baseline) or of one sweep.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Print the experiment's summary as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write the experiment's time-per-goal curve as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Draw the experiment's Figure 7 as SVG (needs the random baseline's shards).
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// `sensitivity`'s options.
#[derive(Debug, Clone, clap::Args)]
pub struct SensitivityArgs {
    /// A base preset (repeatable; the first is also the grid's).
    #[arg(long, value_name = "PRESET", default_values_t = ["paper".to_string(), "fast".to_string()])]
    pub around: Vec<String>,
    /// One parameter and its values, `name=v1,v2,...` (repeatable; `x0.5`
    /// is half the base preset's value, a list scaled element by element)
    /// [default: the study's nine, k_r to the segment lengths].
    #[arg(long, value_name = "NAME=V1,V2")]
    pub vary: Vec<Axis>,
    /// Repetitions per point.
    #[arg(long, default_value_t = 20, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=i64::from(MOST_HELD)))]
    pub reps: u32,
    /// Goals per repetition.
    #[arg(long, default_value_t = 500, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub goals: u32,
    /// Leave out the grid over the two parameters that move the first base's ratio most.
    #[arg(long)]
    pub no_grid: bool,
    /// Run the study once per base seed A..B (both included) and pool each
    /// parameter's swing over seeds with a 95% interval (needs --no-grid:
    /// the grid's two parameters are one seed's choice).
    #[arg(long, value_name = "A..B")]
    pub seeds: Option<crate::sim::lab::seeds::Seeds>,
    /// Write the tables as Markdown (they are printed in any case).
    #[arg(long, value_name = "FILE.md")]
    pub out: Option<PathBuf>,
    /// Draw the tornado chart as SVG.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
}

/// Other jobs.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Train the forward-kinematics network for the preset's trunk.
    Train {
        /// Where to write the network (RON) [default: the preset's network
        /// file name, e.g. trunk-net.ron, in the current directory]
        #[arg(long, value_name = "FILE")]
        out: Option<PathBuf>,
        /// Replace FILE if it exists (regenerating a shipped network is
        /// `--out presets/trunk-net.ron --force`).
        #[arg(long)]
        force: bool,
        /// Adam steps (16 random configurations each).
        #[arg(long, default_value_t = 300_000, value_name = "N")]
        steps: u64,
    },
    /// Run the experiment over a grid of parameter values and print a table.
    Sweep {
        /// One axis of the grid, `name=v1,v2,...` (repeatable; names as for --set).
        #[arg(long, required = true, value_name = "NAME=V1,V2")]
        grid: Vec<Axis>,
        /// Repetitions per grid point.
        #[arg(long, default_value_t = 20, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=i64::from(MOST_HELD)))]
        reps: u32,
        /// Goals per repetition.
        #[arg(long, default_value_t = 500, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
        goals: u32,
    },
    /// Which open values move the steady ratio: each varied one at a time
    /// around each base, then a grid over the top two, as a table and a chart.
    Sensitivity(SensitivityArgs),
    /// Combine the JSON lines of `--shard` runs into one run's summary, CSV and plot, or sweep table.
    Merge(MergeArgs),
    /// Print a shell's completion script, e.g. `alvis-tui completions bash >
    /// ~/.local/share/bash-completion/completions/alvis-tui`.
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff), e.g. `alvis-tui man > alvis-tui.1; man -l alvis-tui.1`.
    Man,
}

const EXAMPLES: &[(&str, &str)] = &[
    ("alvis-tui", "the explorer on the paper preset"),
    ("alvis-tui --preset figure4-literal", "watch Figure 4 as printed stall"),
    ("alvis-tui --headless", "Figure 7: 75 runs x 500 goals"),
    ("alvis-tui --headless --policy random", "the random baseline"),
    (
        "alvis-tui --headless --plot fig7.svg --out fig7.csv",
        "Figure 7 as SVG and CSV",
    ),
    (
        "alvis-tui --headless --steps 3000 --render --size 120x40",
        "the screen as text",
    ),
    (
        "alvis-tui --record session.journal",
        "the explorer, its changes written down",
    ),
    (
        "alvis-tui --headless --replay session.journal --save s.ron",
        "that session again",
    ),
    (
        "alvis-tui --headless --steps 3000 --cast run.cast",
        "an asciinema recording",
    ),
    (
        "alvis-tui --headless --per-key --plot-keys keys.svg",
        "the edge of the target, per key",
    ),
    (
        "alvis-tui sweep --grid alvis.k_r=0.5,1,2 --reps 20",
        "a parameter sweep",
    ),
    (
        "alvis-tui sensitivity --out s.md --plot s.svg",
        "what moves the steady ratio",
    ),
];

/// The text after `--help`: the explorer's keys and a few examples.
fn epilogue() -> String {
    let mut text = String::from("Explorer keys:\n");
    let rows: Vec<_> = bindings::rows(Screen::Alvis).collect();
    // As wide as the widest keys, so every description starts in one column.
    let width = rows.iter().map(|b| b.keys.chars().count()).max().unwrap_or(0);
    for b in rows {
        let _ = writeln!(text, "  {:<width$} {}", b.keys, b.help);
    }
    text.push_str("\nExamples:\n");
    for (command, what) in EXAMPLES {
        let _ = writeln!(text, "  {command:<58} {what}");
    }
    text
}

impl Cli {
    /// The command definition, with the key table after the options.
    pub fn command_with_help() -> clap::Command {
        Cli::command().after_long_help(epilogue())
    }

    /// Parse the process's arguments (exits with usage on error).
    /// A refused command line is clap's first line, without its `error: `
    /// and usage lines: one line, as every other refusal (help and
    /// `--version` print and exit as clap does).
    pub fn parse_args() -> Result<Self, String> {
        Self::parse_from_args(std::env::args_os()).map_err(|e| {
            if !e.use_stderr() {
                e.exit()
            }
            let text = e.to_string();
            let first = text.lines().next().unwrap_or_default();
            format!("{} (--help lists the options)", first.trim_start_matches("error: "))
        })
    }

    /// Parse `args` (the program's name first), noting which options were given.
    pub(crate) fn parse_from_args<I, T>(args: I) -> Result<Self, clap::Error>
    where
        I: IntoIterator<Item = T>,
        T: Into<std::ffi::OsString> + Clone,
    {
        let command = Self::command_with_help();
        let matches = command.clone().try_get_matches_from(args)?;
        let mut cli = Self::from_arg_matches(&matches)?;
        cli.given = command
            .get_arguments()
            .filter(|a| given(&matches, a.get_id().as_str(), a.is_global_set()))
            .filter_map(|a| a.get_long().map(str::to_string))
            .collect();
        Ok(cli)
    }
}

/// Whether option `id` was typed at the top level or, a global one, after
/// the subcommand (a subcommand's own option of the same name is its own).
fn given(matches: &clap::ArgMatches, id: &str, global: bool) -> bool {
    let typed = |m: &clap::ArgMatches| {
        m.try_contains_id(id).unwrap_or(false) && m.value_source(id) == Some(clap::parser::ValueSource::CommandLine)
    };
    typed(matches) || (global && matches.subcommand().is_some_and(|(_, sub)| typed(sub)))
}

fn parse_size(s: &str) -> Result<(u16, u16), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or("expected WIDTHxHEIGHT, e.g. 120x40")?;
    let parse = |v: &str| v.parse::<u16>().ok().filter(|n| (1..=1000).contains(n));
    match (parse(w), parse(h)) {
        (Some(w), Some(h)) => Ok((w, h)),
        _ => Err(format!("'{s}' is not a size between 1x1 and 1000x1000")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn argument_definitions_are_consistent() {
        Cli::command_with_help().debug_assert();
    }

    #[test]
    fn the_help_keys_line_up() {
        let text = epilogue();
        let keys: Vec<&str> = text.lines().skip(1).take_while(|l| !l.is_empty()).collect();
        let column = |line: &str| {
            let b = bindings::rows(Screen::Alvis)
                .find(|b| line[2..].starts_with(b.keys))
                .unwrap();
            line[2 + b.keys.len()..].len() - line[2 + b.keys.len()..].trim_start().len() + b.keys.chars().count()
        };
        assert!(keys.len() > 10, "{text}");
        assert!(keys.iter().all(|l| column(l) == column(keys[0])), "{text}");
    }

    #[test]
    fn sizes_parse() {
        assert_eq!(parse_size("80x24"), Ok((80, 24)));
        assert!(parse_size("80").is_err());
        assert!(parse_size("0x10").is_err());
    }
}
