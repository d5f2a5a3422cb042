//! The flags of the commands that read a sweep's JSON lines: `merge`,
//! `summarize` and `leaderboard` (which can also fly its own grid).

use clap::Args;
use std::path::PathBuf;

#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// The shards' JSON lines.
    #[arg(required = true, value_name = "FILE.jsonl")]
    pub files: Vec<PathBuf>,
    /// The merged lines, in grid order (written only when no run is missing).
    #[arg(long, value_name = "FILE.jsonl")]
    pub out: PathBuf,
    /// The sweep's grid, to find runs missing at its end too.
    #[arg(long, value_name = "FILE.toml")]
    pub grid: Option<PathBuf>,
    /// How many shards the sweep was split into, to name the --shard of a missing run.
    #[arg(long, value_name = "N")]
    pub shards: Option<usize>,
}

#[derive(Debug, Clone, Args)]
pub struct LeaderboardArgs {
    /// A sweep's JSON lines to read instead of flying (shards merged by `surveil merge`).
    #[arg(value_name = "FILE.jsonl")]
    pub files: Vec<PathBuf>,
    /// The grid to fly [default: scenarios/studies/leaderboard.toml, built in].
    #[arg(long, value_name = "FILE.toml", conflicts_with = "files")]
    pub grid: Option<PathBuf>,
    /// The folder for BENCHMARK.md, leaderboard.csv, leaderboard.png and
    /// (when flown) runs.jsonl.
    #[arg(long, value_name = "DIR", default_value = "leaderboard")]
    pub out: PathBuf,
    /// docs/LEARNING.md, whose learned policies (PPO, CEM) join the table
    /// at their dates (left out if the file is missing).
    #[arg(long, value_name = "FILE.md", default_value = "docs/LEARNING.md")]
    pub learning: PathBuf,
    /// One seed and 1200 s per run: a look in well under a minute.
    #[arg(long, conflicts_with = "files")]
    pub quick: bool,
    /// Worker threads [default: every core].
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// No progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

/// `surveil envelope`.
#[derive(Debug, Clone, Args)]
pub struct EnvelopeArgs {
    /// A sweep's JSON lines to read instead of flying (shards merged by `surveil merge`).
    #[arg(value_name = "FILE.jsonl")]
    pub files: Vec<PathBuf>,
    /// The grid to fly [default: scenarios/studies/envelope.toml, built in].
    #[arg(long, value_name = "FILE.toml", conflicts_with = "files")]
    pub grid: Option<PathBuf>,
    /// The folder for ENVELOPE.md, envelope.csv, envelope.png and (when
    /// flown) runs.jsonl.
    #[arg(long, value_name = "DIR", default_value = "envelope")]
    pub out: PathBuf,
    /// One seed and 1200 s per run: a look in under a minute.
    #[arg(long, conflicts_with = "files")]
    pub quick: bool,
    /// Worker threads [default: every core].
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// No progress bar.
    #[arg(short, long)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Args)]
pub struct SummarizeArgs {
    /// A sweep's JSON lines (one file, or several).
    #[arg(required = true, value_name = "FILE.jsonl")]
    pub files: Vec<PathBuf>,
    /// Also write the table as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    /// Plot METRIC against AXIS (keys of the lines), e.g. coverage_final:speed_mps; repeatable.
    #[arg(long, value_name = "METRIC:AXIS")]
    pub plot: Vec<String>,
    /// Folder for the plots (METRIC-vs-AXIS.png).
    #[arg(long, value_name = "DIR", default_value = ".")]
    pub plot_dir: PathBuf,
}
