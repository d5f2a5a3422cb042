//! The command line (clap): commands, flags and their help.
#![allow(missing_docs)]

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;

mod lines;
mod studies;
pub use lines::{EnvelopeArgs, LeaderboardArgs, MergeArgs, SummarizeArgs};
pub use studies::{BenchArgs, CalibrateArgs, Executor as BenchExecutor, SensitivityArgs, SizeArgs};

/// Persistent surveillance by a UAV swarm under an alterable artificial potential
/// field, streamed to the Rerun viewer.
#[derive(Debug, Parser)]
#[command(name = "surveil", version, about, long_about = None)]
pub struct Cli {
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// The commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run one scenario; by default the paper's two-obstacle layout, 6 UAVs,
    /// composite scheme, writing `surveil.rrd`.
    Run(Box<RunArgs>),
    /// Fly an action log again (an episode of the Python package), bit for
    /// bit, into a recording with the usual layout (default: replay.rrd), and
    /// its metrics.
    Replay(Box<ReplayArgs>),
    /// Serve a recording (.rrd) to the Rerun web viewer this binary carries:
    /// prints the URL to open; the page stays up until Ctrl-C.
    View(ViewArgs),
    /// Run a grid of scenarios × schemes × UAV counts × speeds × Rc × seeds in
    /// parallel, one JSON line of metrics per run.
    Sweep(Box<SweepArgs>),
    /// Fly several schemes on the same scenario and seed, in parallel, into
    /// one recording side by side (default: compare.rrd).
    Compare(Box<CompareArgs>),
    /// Regenerate the article's experiments: PNG figures, one CSV per figure
    /// and REPORT.md, which says which of its claims hold in our runs.
    Reproduce(ReproduceArgs),
    /// Put the JSON lines of a sweep's shards back in grid order into one
    /// file; report the runs missing or there twice, and the --shard that
    /// re-flies them.
    Merge(MergeArgs),
    /// Read a sweep's runs: mean ± sd (and n) of the main metrics for each
    /// group of runs that differ only in the seed, as Markdown (stdout) and
    /// CSV, and PNG plots of a metric against an axis, one line per scheme.
    Summarize(SummarizeArgs),
    /// Every strategy on one scale: fly the leaderboard's grid (8 strategies
    /// × 4 scenarios × Rc 70, 100 × 3, 6 UAVs × 5 seeds, through the sweep
    /// queue) or read a sweep's lines, and write BENCHMARK.md (each group's
    /// mean age and p95 gap beside the bound no strategy can beat), its CSV
    /// and a figure. To shard it: `surveil sweep --grid
    /// scenarios/studies/leaderboard.toml --shard K/N` (or `--sbatch N`),
    /// `surveil merge`, then `surveil leaderboard MERGED.jsonl`.
    Leaderboard(LeaderboardArgs),
    /// Where the claim of collision-free paths stops holding: fly the
    /// article's three schemes over wind (0–12 m/s), turbulence (light,
    /// moderate, severe), packet loss (0–50 %) and latency (0–2 s), five
    /// seeds a cell (the sweep queue), or read a sweep's lines; write
    /// ENVELOPE.md (each scheme's mildest failing cell), envelope.csv and a
    /// heatmap. To shard it: `surveil sweep --grid
    /// scenarios/studies/envelope.toml --shard K/N` (or `--sbatch N`),
    /// `surveil merge`, then `surveil envelope MERGED.jsonl`.
    Envelope(EnvelopeArgs),
    /// Find the smallest number of UAVs that meets a target for a scenario and
    /// scheme (over several seeds): grows N, then bisects; prints the table,
    /// writes it as CSV and a PNG curve with the target line.
    Size(Box<SizeArgs>),
    /// Measure which parameters move which metrics over a sweep grid: Morris
    /// screening (μ*, μ, σ; the default) or, with `method = "sobol"` in the
    /// spec, first-order and total Sobol indices from Saltelli's sampling
    /// (with bootstrap intervals); the design, its runs (shardable), the
    /// table per metric and a chart per metric.
    Sensitivity(SensitivityArgs),
    /// Fit the declared parameters to the article's numbers (the `fit`
    /// targets; `holdout` ones are judged on the answer only): a Nelder–Mead
    /// search per combination of the categorical parameters' values,
    /// resumable from its journal and shardable by those combinations, the
    /// leaders flown again on more seeds; writes the answer as a profile for
    /// --params, the history, a convergence chart and a report.
    Calibrate(CalibrateArgs),
    /// Measure the step's throughput against swarm size (UAV-steps/s and
    /// real-time factor), with and without coverage, on 1 and all threads.
    Bench(BenchArgs),
    /// List the built-in scenarios, or print one as TOML with --dump.
    Scenarios {
        /// Print this built-in scenario as TOML, ready to edit.
        #[arg(long, value_name = "NAME")]
        dump: Option<String>,
    },
    /// Check scenario files: prints each problem, exits 1 if any file is invalid.
    Validate {
        /// Scenario files (or built-in names).
        #[arg(required = true, value_name = "FILE")]
        files: Vec<String>,
    },
}

/// `compare`'s schemes when `--schemes` is not given: the library's list.
fn default_schemes() -> Vec<String> {
    use surveil_core::named::Named;
    surveil::experiments::compare::DEFAULT_SCHEMES
        .iter()
        .map(|s| s.name().to_string())
        .collect()
}

fn parse_scheme(s: &str) -> Result<surveil::Scheme, surveil_core::named::UnknownName> {
    use surveil_core::named::Named;
    surveil::Scheme::parse(s)
}

/// `on` or `off`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OnOff {
    On,
    Off,
}

/// Flags that override a scenario's values.
#[derive(Debug, Clone, Args, Default)]
pub struct Overrides {
    /// A parameter profile: a TOML file of model sections ([schedule],
    /// [fields], …) whose keys replace the scenario's, or a built-in profile's
    /// name; the other flags apply on top of it. Without it a scenario flies
    /// the defaults, the fitted `article` profile's values, wherever it
    /// leaves a key out; `reconstruction` flies the first reconstruction of
    /// the article's lost choices.
    #[arg(long, value_name = "FILE|NAME")]
    pub params: Option<String>,
    /// Scheme: fixed, to-and-fro, quarter, composite, cell-based, age-seeking
    /// (beyond the article: the oldest band of the map) or external (a goal set
    /// from outside: the Python package, `surveil replay`).
    #[arg(long, value_parser = parse_scheme)]
    pub scheme: Option<surveil::Scheme>,
    /// Number of UAVs.
    #[arg(long, value_name = "N")]
    pub uavs: Option<u32>,
    /// Downward sensor radius Rc, metres.
    #[arg(long, value_name = "M")]
    pub rc: Option<f64>,
    /// Cruise speed, 1 to 100 m/s. The schedule's intervals scale with it
    /// (unless the scenario sets them), and so does the time step where the
    /// scenario leaves it to the time-step rule.
    #[arg(long, value_name = "M_PER_S")]
    pub speed: Option<f64>,
    /// Time step h, s (default: the scenario's, or the time-step rule's:
    /// 0.1 s, or shorter where the speed needs it).
    #[arg(long, value_name = "S")]
    pub dt: Option<f64>,
    /// Simulated time, seconds.
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Seed of the run's RNG.
    #[arg(long, value_name = "N")]
    pub seed: Option<u64>,
    /// Lose UAV ID at T seconds (an incident; repeatable): `--lose 2@1200`.
    #[arg(long, value_name = "ID@T", value_parser = parse_lose)]
    pub lose: Vec<(u32, f64)>,
}

fn parse_lose(s: &str) -> Result<(u32, f64), String> {
    let err = || format!("`{s}` is not a loss: write UAV@SECONDS, e.g. 2@1200");
    let (id, t) = s.split_once('@').ok_or_else(err)?;
    let id = id.trim().parse().map_err(|_| err())?;
    let t: f64 = t.trim().trim_end_matches('s').parse().map_err(|_| err())?;
    if !t.is_finite() {
        return Err(err());
    }
    Ok((id, t))
}

/// Where a recording goes.
#[derive(Debug, Clone, Args)]
pub struct SinkArgs {
    /// Write the recording to this .rrd file (the default, as surveil.rrd for
    /// `run` and compare.rrd for `compare`, when no other sink is given).
    #[arg(long, value_name = "FILE.rrd")]
    pub save: Option<PathBuf>,
    /// Start the Rerun viewer (a `rerun` on the PATH) and stream to it live.
    #[arg(long)]
    pub spawn: bool,
    /// Stream to a running viewer [default URL: rerun+http://127.0.0.1:9876/proxy].
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = surveil::viz::stream::DEFAULT_CONNECT_URL)]
    pub connect: Option<String>,
    /// Watch in a browser: serve the Rerun web viewer from this binary (nothing
    /// to install) and stream the run to it; prints the URL to open. After the
    /// run the page stays up until Ctrl-C.
    #[arg(long)]
    pub web: bool,
    /// Port of the web viewer's page.
    #[arg(long, value_name = "PORT", default_value_t = 9090, requires = "web")]
    pub web_port: u16,
    /// Port of the stream the page connects to.
    #[arg(long, value_name = "PORT", default_value_t = 9877, requires = "web")]
    pub web_grpc_port: u16,
    /// Address the web viewer listens on (0.0.0.0: every interface).
    #[arg(
        long,
        value_name = "ADDRESS",
        default_value = "127.0.0.1",
        requires = "web"
    )]
    pub web_bind: String,
    /// No recording at all: simulate and report only.
    #[arg(long, conflicts_with_all = ["save", "spawn", "connect", "web"])]
    pub no_viz: bool,
}

/// How fast a run plays.
#[derive(Debug, Clone, Args)]
pub struct PaceArgs {
    /// Simulated seconds per wall-clock second: 1 is real time, `max` as fast
    /// as the machine goes. Default: 30 when a viewer watches live (--spawn,
    /// --connect, --web: the default scenario's 4800 s then play in about 2 min
    /// 40 s), max otherwise (--save alone, --no-viz). With a live viewer and a
    /// terminal: space pauses and resumes, + and - double and halve the pace,
    /// q ends the run as Ctrl-C does.
    #[arg(long, value_name = "X|max")]
    pub pace: Option<surveil_core::driver::Pace>,
}

#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// A scenario file, or the name of a built-in scenario (see `surveil scenarios`).
    #[arg(value_name = "SCENARIO")]
    pub scenario: Option<String>,
    #[command(flatten)]
    pub overrides: Overrides,
    #[command(flatten)]
    pub flight: FlightArgs,
}

/// `surveil replay`'s arguments.
#[derive(Debug, Clone, Args)]
pub struct ReplayArgs {
    /// The action log (JSON lines), as the Python package writes it
    /// (`Simulation.save_actions`, the environments' `save_actions`).
    #[arg(value_name = "LOG.jsonl")]
    pub log: PathBuf,
    #[command(flatten)]
    pub flight: FlightArgs,
}

/// `surveil view`'s arguments.
#[derive(Debug, Clone, Args)]
pub struct ViewArgs {
    /// The recording to serve.
    #[arg(value_name = "FILE.rrd")]
    pub file: PathBuf,
    /// Port of the web viewer's page.
    #[arg(long, value_name = "PORT", default_value_t = 9090)]
    pub web_port: u16,
    /// Port of the stream the page connects to.
    #[arg(long, value_name = "PORT", default_value_t = 9877)]
    pub web_grpc_port: u16,
    /// Address the web viewer listens on (0.0.0.0: every interface).
    #[arg(long, value_name = "ADDRESS", default_value = "127.0.0.1")]
    pub web_bind: String,
}

/// How a run is flown and what it writes (`run`, `replay`).
#[derive(Debug, Clone, Args)]
pub struct FlightArgs {
    #[command(flatten)]
    pub sinks: SinkArgs,
    #[command(flatten)]
    pub pace: PaceArgs,
    /// Write the run's metrics as JSON.
    #[arg(long, value_name = "FILE.json")]
    pub metrics: Option<PathBuf>,
    /// Write the time series as CSV.
    #[arg(long, value_name = "FILE.csv")]
    pub timeseries: Option<PathBuf>,
    /// Write the flown paths as GeoJSON (a LineString per UAV in longitude
    /// and latitude, with each position's time), for QGIS; the scenario
    /// needs a `[place]`. A position every sim second (every logged frame
    /// when recording).
    #[arg(long, value_name = "FILE.geojson")]
    pub export_paths: Option<PathBuf>,
    /// Write each UAV's planned pattern (schemes loop and lawnmower) as
    /// missions ground stations load, before flying: DIR/uav-ID.plan
    /// (QGroundControl) and DIR/uav-ID.waypoints (QGC WPL 110, for Mission
    /// Planner and MAVProxy), each waypoint in longitude and latitude, then
    /// a jump back to the first; the scenario needs a `[place]`.
    #[arg(long, value_name = "DIR")]
    pub export_mission: Option<PathBuf>,
    /// The missions' height above home, m [default: a 3D scenario's cruise
    /// height, else 100].
    #[arg(long, value_name = "M", requires = "export_mission")]
    pub mission_alt: Option<f64>,
    /// Sim seconds between logged frames (the physics step never changes)
    /// [default: 2; 10 above 1000 UAVs, 30 above 20,000].
    #[arg(long, value_name = "SECONDS")]
    pub log_every: Option<f64>,
    /// Sim seconds between coverage/age heatmaps.
    #[arg(long, value_name = "SECONDS", default_value_t = 30.0)]
    pub heatmap_every: f64,
    /// Seconds of trail drawn behind each UAV (the full path is logged at the end).
    #[arg(long, value_name = "SECONDS", default_value_t = 300.0)]
    pub trail_window: f64,
    /// Draw the force arrows of every field.
    #[arg(long, value_enum, default_value_t = OnOff::On)]
    pub forces: OnOff,
    /// Follow one UAV: plot its speed, bank angle, turn radius, each field's
    /// magnitude and its clearance, and ring it in the 2D view.
    #[arg(long, value_name = "ID")]
    pub focus: Option<usize>,
    /// Threads stepping large swarms (those past the all-pairs limit) [default: all cores]; results
    /// are identical on any number.
    #[arg(long, value_name = "N", default_value_t = 0, hide_default_value = true)]
    pub threads: usize,
    /// No progress bar and no summary table.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Args)]
pub struct SweepArgs {
    /// Scenario files or built-in names (default: the built-in default).
    #[arg(value_name = "SCENARIO")]
    pub scenarios: Vec<String>,
    /// A sweep file (TOML with the keys scenarios, schemes, uavs, speeds, rc,
    /// seeds, duration); the flags below add to or override it.
    #[arg(long, value_name = "FILE.toml")]
    pub grid: Option<std::path::PathBuf>,
    /// Schemes, comma separated.
    #[arg(long, value_delimiter = ',', value_name = "A,B,..", value_parser = parse_scheme)]
    pub schemes: Vec<surveil::Scheme>,
    /// UAV counts, comma separated.
    #[arg(long, value_delimiter = ',', value_name = "N,..")]
    pub uavs: Vec<u32>,
    /// Cruise speeds (m/s), comma separated.
    #[arg(long, value_delimiter = ',', value_name = "V,..")]
    pub speeds: Vec<f64>,
    /// Downward sensor radii (m), comma separated.
    #[arg(long, value_delimiter = ',', value_name = "M,..")]
    pub rc: Vec<f64>,
    /// Seeds, comma separated, or a range FIRST..LAST (inclusive).
    #[arg(long, value_name = "S,.. | A..B")]
    pub seeds: Option<String>,
    /// A parameter profile every run flies under (a file or a built-in name).
    #[arg(long, value_name = "FILE|NAME")]
    pub params: Option<String>,
    /// Simulated time of every run, s.
    #[arg(long, value_name = "S")]
    pub duration: Option<f64>,
    /// Worker threads [default: all cores].
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Run only part K of N of the grid (for batch schedulers): runs whose
    /// index is K-1 modulo N.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<surveil::experiments::sweep::Shard>,
    /// Write the JSON lines here (default: standard output).
    #[arg(long, value_name = "FILE.jsonl")]
    pub out: Option<PathBuf>,
    /// Check every run of the grid and say how many there are; fly none.
    #[arg(long)]
    pub dry_run: bool,
    /// Write a Slurm job array of this many shards instead of flying: the
    /// grid (sweep.toml), the array (sweep.sbatch, printed) and a merge job
    /// (merge.sbatch) in --sbatch-dir.
    #[arg(long, value_name = "SHARDS", conflicts_with_all = ["shard", "dry_run"])]
    pub sbatch: Option<usize>,
    /// The job's folder (created): the grid, the scripts, the shards' lines, the logs.
    #[arg(
        long,
        value_name = "DIR",
        default_value = "sweep-job",
        requires = "sbatch"
    )]
    pub sbatch_dir: PathBuf,
    /// CPUs per array task [default: --threads, else 2].
    #[arg(long, value_name = "N", requires = "sbatch")]
    pub cpus_per_task: Option<usize>,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

/// `--scheme` stays accepted only to say that `--schemes` is meant: hidden.
#[derive(Debug, Clone, Args)]
#[command(mut_arg("scheme", |a| a.hide(true)))]
pub struct CompareArgs {
    /// A scenario file, or the name of a built-in scenario (default: the built-in default).
    #[arg(value_name = "SCENARIO")]
    pub scenario: Option<String>,
    /// Schemes, comma separated.
    #[arg(long, value_delimiter = ',', value_name = "A,B,..", default_values_t = default_schemes())]
    pub schemes: Vec<String>,
    #[command(flatten)]
    pub overrides: Overrides,
    #[command(flatten)]
    pub sinks: SinkArgs,
    #[command(flatten)]
    pub pace: PaceArgs,
    /// Write every scheme's metrics as JSON lines.
    #[arg(long, value_name = "FILE.jsonl")]
    pub metrics: Option<PathBuf>,
    /// Sim seconds between logged frames [default: 10].
    #[arg(long, value_name = "SECONDS")]
    pub log_every: Option<f64>,
    /// No summary table.
    #[arg(long, short)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Args)]
pub struct ReproduceArgs {
    /// Folder for the figures, CSVs and REPORT.md.
    #[arg(long, value_name = "DIR", default_value = "reproduce")]
    pub out: PathBuf,
    /// 300 s runs with one composite seed (a smoke test), instead of 4800 s and five seeds.
    #[arg(long)]
    pub quick: bool,
    /// The profile flown beside `reconstruction` (a file, or a built-in name;
    /// e.g. a calibration's best.toml).
    #[arg(long, value_name = "FILE|NAME", default_value = "article")]
    pub params: String,
    /// Worker threads [default: all cores].
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// No progress on stderr.
    #[arg(long, short)]
    pub quiet: bool,
}
