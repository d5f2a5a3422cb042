//! The flags of the commands that fly many runs to answer one question:
//! `size`, `sensitivity`, `calibrate`, and `bench`.

use super::{OnOff, Overrides};
use clap::Args;
use std::path::PathBuf;

#[derive(Debug, Clone, Args)]
pub struct CalibrateArgs {
    /// The calibration: a TOML file with its [grid], leader_seeds,
    /// [[parameter]]s and [[target]]s.
    #[arg(value_name = "SPEC.toml")]
    pub spec: std::path::PathBuf,
    /// Folder for journal.jsonl (the resumable record), best.toml, history.csv,
    /// convergence.png and report.md.
    #[arg(long, value_name = "DIR", default_value = "calibration")]
    pub out: std::path::PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Search only the starts of shard K of N (a start is one combination of
    /// the categorical parameters' values), journaled in DIR/journal-K.jsonl,
    /// and stop; the same command without --shard then reads every journal in
    /// DIR, flies the leaders and reports.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<surveil::experiments::sweep::Shard>,
    /// Write a Slurm job array of this many shards and the final job into
    /// --sbatch-dir instead of searching.
    #[arg(long, value_name = "SHARDS", conflicts_with = "shard")]
    pub sbatch: Option<usize>,
    /// The job's folder (created): the calibration, the scripts, the journals,
    /// the logs and the results.
    #[arg(long, value_name = "DIR", default_value = "calibration-job")]
    pub sbatch_dir: std::path::PathBuf,
    /// CPUs per array task (default: --threads, or 2).
    #[arg(long, value_name = "N")]
    pub cpus_per_task: Option<usize>,
    /// No progress line.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Args)]
pub struct SensitivityArgs {
    /// The study: a TOML file with its [grid], [[parameter]]s and [[metric]]s.
    #[arg(value_name = "SPEC.toml")]
    pub spec: std::path::PathBuf,
    /// Folder for design.csv, runs.jsonl, sensitivity.md, sensitivity.csv
    /// and the charts.
    #[arg(long, value_name = "DIR", default_value = "sensitivity")]
    pub out: std::path::PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Fly only shard K of N of the runs into DIR/runs-K.jsonl, and stop
    /// (analyse with --from once every shard is flown).
    #[arg(long, value_name = "K/N", conflicts_with = "from")]
    pub shard: Option<surveil::experiments::sweep::Shard>,
    /// Analyse these lines (the shards') instead of flying.
    #[arg(long, value_name = "FILE.jsonl", num_args = 1..)]
    pub from: Vec<std::path::PathBuf>,
    /// Write a Slurm job array of this many shards and the analysis job
    /// into --sbatch-dir instead of flying.
    #[arg(long, value_name = "SHARDS", conflicts_with_all = ["shard", "from"])]
    pub sbatch: Option<usize>,
    /// The job's folder (created): the study, the scripts, the shards' lines,
    /// the logs and the results.
    #[arg(long, value_name = "DIR", default_value = "study-job")]
    pub sbatch_dir: std::path::PathBuf,
    /// CPUs per array task (default: --threads, or 2).
    #[arg(long, value_name = "N")]
    pub cpus_per_task: Option<usize>,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Args)]
pub struct BenchArgs {
    /// Swarm sizes, comma separated. 6 is the paper's default scenario; the
    /// others are generated at 100 UAVs and 2 obstacles per km² (stress-10k's density).
    #[arg(long, value_delimiter = ',', value_name = "N,..", default_values_t = [6, 100, 1000, 10000, 100000])]
    pub sizes: Vec<u32>,
    /// Thread counts, comma separated (0: all cores) [default: 1 and all cores].
    #[arg(long, value_delimiter = ',', value_name = "T,..")]
    pub threads: Vec<usize>,
    /// Only with (on) or without (off) coverage [default: both].
    #[arg(long, value_enum)]
    pub coverage: Option<OnOff>,
    /// What runs the step's chunks: the core's threads (the caller and parked
    /// workers), a scoped thread spawned per chunk, or a rayon pool (to compare
    /// them; docs/PERFORMANCE.md).
    #[arg(long, value_enum, default_value_t = Executor::Threads)]
    pub executor: Executor,
    /// Least wall time per row, s (with --pace: the wall time of each paced run).
    #[arg(long, value_name = "S", default_value_t = 2.0)]
    pub seconds: f64,
    /// Measure pacing instead: the default scenario played at each of these
    /// paces for --seconds of wall time, a frame every 2 sim s; reports the
    /// pace reached and the largest gap between two frames.
    #[arg(long, value_delimiter = ',', value_name = "X,..")]
    pub pace: Vec<f64>,
    /// Measure the speed targets instead: the paper run as a whole process
    /// (`surveil run --no-viz`, best of 5), a day of watch-24h, laying the
    /// plans, the cost of wind and links, stress-10k with 1000 UAVs on one
    /// thread (in 2D and over hills), stress-10k and stress-100k on all cores
    /// (each for --seconds), stress-100k's peak memory and its cost per
    /// UAV-step over stress-10k's, and every core's gain over one thread at
    /// 10,000 and 100,000 UAVs.
    #[arg(long, conflicts_with = "pace")]
    pub targets: bool,
    /// Measure all three (the targets, the sizes, the paces 10, 30, 100 unless
    /// --pace says otherwise) into one Markdown document dated with the
    /// machine it ran on: `surveil bench --markdown docs/PERFORMANCE.md`.
    #[arg(long, value_name = "FILE", conflicts_with = "targets")]
    pub markdown: Option<std::path::PathBuf>,
    /// No per-row progress on stderr.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `--uavs` stays accepted only to say that size chooses N: hidden.
#[derive(Debug, Clone, Args)]
#[command(mut_arg("uavs", |a| a.hide(true)))]
pub struct SizeArgs {
    /// A scenario file, or the name of a built-in scenario (default: the built-in default).
    #[arg(value_name = "SCENARIO")]
    pub scenario: Option<String>,
    /// What the fleet must reach: METRIC>=VALUE or METRIC<=VALUE, optionally
    /// @SECONDS, with METRIC one of coverage, time_to_90, sensed_area,
    /// age_mean, age_max, revisit_p95, old_fraction. E.g. "coverage>=0.9@3600",
    /// "age_mean<=600".
    #[arg(long, value_name = "TARGET", value_parser = parse_target)]
    pub target: surveil::experiments::size::Target,
    #[command(flatten)]
    pub overrides: Overrides,
    /// Seeds every N is flown with: a count (1..N), a list, or a range A..B.
    #[arg(long, value_name = "N | S,.. | A..B", default_value = "5")]
    pub seeds: String,
    /// The share of the seeds that must meet the target (1: every one).
    #[arg(long, value_name = "Q", default_value_t = 1.0)]
    pub share: f64,
    /// The smallest N tried.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub min_uavs: u32,
    /// The largest N tried (less if the scenario's start layout holds fewer).
    #[arg(long, value_name = "N", default_value_t = 64)]
    pub max_uavs: u32,
    /// Worker threads [default: all cores].
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Folder for size.csv and size.png.
    #[arg(long, value_name = "DIR", default_value = "size")]
    pub out: PathBuf,
    /// For a cluster: fly part K of N of the full scan (every N from
    /// --min-uavs to --max-uavs, every seed) into --lines; decide later with --from.
    #[arg(long, value_name = "K/N", requires = "lines")]
    pub shard: Option<surveil::experiments::sweep::Shard>,
    /// Where --shard writes its runs (JSON lines).
    #[arg(long, value_name = "FILE.jsonl")]
    pub lines: Option<PathBuf>,
    /// Decide from the lines of shards instead of flying.
    #[arg(long, value_name = "FILE.jsonl", num_args = 1.., conflicts_with = "shard")]
    pub from: Vec<PathBuf>,
    /// No progress on stderr.
    #[arg(long, short)]
    pub quiet: bool,
}

fn parse_target(s: &str) -> Result<surveil::experiments::size::Target, String> {
    s.parse()
}

/// `bench --executor`: what runs the step's chunks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Executor {
    /// The core's threads: the calling one and parked workers (what every command uses).
    Threads,
    /// A scoped thread spawned per chunk beside the calling one (the core's way before its pool).
    Scoped,
    /// A rayon pool of the same size running every chunk while the caller waits.
    Rayon,
}
