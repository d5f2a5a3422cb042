//! `surveil size`: the smallest fleet that meets a target, with its table,
//! CSV and curve; or, for a cluster, a shard of the full scan and the pick
//! from the shards' lines.

use super::sweep::parse_seeds;
use crate::cli::SizeArgs;
use crate::load;
use crate::output::{Stop, check_writable, say, write_atomic};
use anyhow::{Context, Result, bail};
use surveil::experiments::size::report as size_report;
use surveil::experiments::size::{Found, Row, Sizing};
use surveil::experiments::sweep::Shard;
use surveil_core::scenario::builtin;

/// `surveil size`.
pub fn size(args: &SizeArgs, stop: &Stop) -> Result<i32> {
    if args.overrides.uavs.is_some() {
        bail!("size searches the number of UAVs: drop --uavs (give --min-uavs and --max-uavs)");
    }
    if !(args.share > 0.0 && args.share <= 1.0) {
        bail!(
            "--share {}: a share of the seeds, more than 0 and at most 1",
            args.share
        );
    }
    let max = surveil_core::scenario::MAX_UAVS as u32;
    if args.min_uavs == 0 || args.min_uavs > args.max_uavs || args.max_uavs > max {
        bail!(
            "--min-uavs {} --max-uavs {}: give 1 ≤ min ≤ max ≤ {max}",
            args.min_uavs,
            args.max_uavs
        );
    }
    let seeds: Vec<u64> = match args.seeds.parse::<u64>() {
        Ok(0) => bail!("--seeds 0: at least one seed"),
        Ok(n) if n <= 1000 => (1..=n).collect(),
        Ok(n) => bail!("--seeds {n}: at most 1000 seeds per N"),
        Err(_) => parse_seeds(&args.seeds)?,
    };
    let name = args.scenario.as_deref().unwrap_or(builtin::DEFAULT);
    let file = load::with_overrides(name, &args.overrides)?;
    // With [energy], N is the fleet: never fewer than start in the air.
    let min = match &file.energy {
        Some(_) => {
            let sc = surveil_core::Scenario::from_file(&file, name)?;
            args.min_uavs.max(sc.uavs() as u32)
        }
        None => args.min_uavs,
    };
    let sizing = Sizing {
        file,
        source: name.to_string(),
        target: args.target,
        seeds,
        share: args.share,
        min,
        max: args.max_uavs.max(min),
    };
    if args.threads == Some(0) {
        bail!("--threads must be at least 1");
    }
    let threads = super::threads(args.threads.unwrap_or(0));
    if let Some(shard) = args.shard {
        return scan_shard(&sizing, shard, args, threads, stop);
    }
    let found = if args.from.is_empty() {
        // Each N's first scenario checks the file before anything is flown.
        sizing.largest_valid()?;
        let quiet = args.quiet;
        let mut progress = |r: &Row| {
            if !quiet {
                let (m, sd) = r.mean_sd();
                eprintln!(
                    "  N = {}: {m:.4} ± {sd:.4}, {} of {} seeds meet {}",
                    r.uavs,
                    r.met,
                    r.values.len(),
                    sizing.target
                );
            }
        };
        match sizing.search(threads, &|| stop.any(), &mut progress) {
            Ok(found) => found,
            Err(surveil::experiments::size::SizeError::Interrupted) => return Ok(stop.code()),
            Err(e) => return Err(e.into()),
        }
    } else {
        from_lines(&sizing, &args.from)?
    };
    report(&sizing, &found, args)?;
    Ok(0)
}

/// One run of a shard: its N, seed and the target's metric.
#[derive(serde::Serialize, serde::Deserialize)]
struct Line {
    uavs: u32,
    seed: u64,
    value: f64,
}

fn scan_shard(
    sizing: &Sizing,
    shard: Shard,
    args: &SizeArgs,
    threads: usize,
    stop: &Stop,
) -> Result<i32> {
    let path = args
        .lines
        .as_ref()
        .context("--shard writes to --lines FILE.jsonl")?;
    check_writable(path)?;
    let top = sizing.largest_valid()?;
    let all: Vec<(u32, u64)> = (sizing.min..=top)
        .flat_map(|n| sizing.seeds.iter().map(move |&s| (n, s)))
        .collect();
    let mine: Vec<(u32, u64)> = all
        .iter()
        .enumerate()
        .filter(|(i, _)| shard.holds(*i))
        .map(|(_, r)| *r)
        .collect();
    let scenarios = mine
        .iter()
        .map(|&(n, s)| sizing.scenario(n, s))
        .collect::<Result<Vec<_>, _>>()?;
    let out = std::sync::Mutex::new(vec![None; mine.len()]);
    surveil_core::sim::exec::run_indexed(mine.len(), threads, &|| stop.any(), &|k| {
        let mut sim = surveil::Simulation::new(&scenarios[k]);
        let Ok(_) = surveil_core::driver::drive(
            &mut sim,
            &mut surveil_core::driver::Drive::headless(&|| stop.any()),
            &mut surveil_core::driver::NoFrames,
        );
        let v = sizing.value(&sim);
        if let Ok(mut out) = out.lock() {
            out[k] = Some(v);
        }
    });
    if stop.any() {
        return Ok(stop.code());
    }
    let mut text = String::new();
    for (&(uavs, seed), v) in mine.iter().zip(out.into_inner().unwrap_or_default()) {
        let Some(value) = v else { continue };
        text += &serde_json::to_string(&Line { uavs, seed, value }).unwrap_or_default();
        text.push('\n');
    }
    write_atomic(path, &text)?;
    eprintln!(
        "{} of {} runs (shard {}/{}) written to {}",
        mine.len(),
        all.len(),
        shard.k,
        shard.count,
        path.display()
    );
    Ok(0)
}

fn from_lines(sizing: &Sizing, files: &[std::path::PathBuf]) -> Result<Found> {
    let mut by_n: std::collections::BTreeMap<u32, Vec<(u64, f64)>> = Default::default();
    for f in files {
        let text =
            std::fs::read_to_string(f).with_context(|| format!("cannot read {}", f.display()))?;
        for (i, l) in text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
        {
            let line: Line = serde_json::from_str(l).map_err(|e| {
                anyhow::anyhow!("{}:{}: not a line of size --shard: {e}", f.display(), i + 1)
            })?;
            by_n.entry(line.uavs)
                .or_default()
                .push((line.seed, line.value));
        }
    }
    let mut rows = Vec::new();
    for (n, mut runs) in by_n {
        runs.sort_by_key(|r| r.0);
        runs.dedup_by_key(|r| r.0);
        let seeds: Vec<u64> = runs.iter().map(|r| r.0).collect();
        if seeds != sizing.seeds {
            bail!(
                "N = {n}: the lines hold seeds {seeds:?}, expected {:?}: a shard is missing or was \
                 run with other --seeds",
                sizing.seeds
            );
        }
        rows.push(sizing.row(n, runs.into_iter().map(|r| r.1).collect()));
    }
    if rows.is_empty() {
        bail!("the --from files hold no runs");
    }
    Ok(sizing.pick(rows))
}

/// The table on stdout, size.csv and size.png in --out, and the pick.
fn report(sizing: &Sizing, found: &Found, args: &SizeArgs) -> Result<()> {
    let r = size_report::report(sizing, found);
    say!("{}", r.table.markdown().trim_end());
    say!("\n{} ({} runs).", r.why, found.runs);
    if let Some(b) = sizing.fleet_bound() {
        say!(
            "The analytic bound (docs/MODEL.md §9d): a fleet of at least {b:.2}, so {} airframes.",
            b.ceil()
        );
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    write_atomic(&args.out.join("size.csv"), &r.csv.csv())?;
    size_report::chart(&args.out.join("size.png"), sizing, found).map_err(anyhow::Error::msg)?;
    eprintln!(
        "wrote {} and {}",
        args.out.join("size.csv").display(),
        args.out.join("size.png").display()
    );
    Ok(())
}
