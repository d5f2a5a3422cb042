//! `surveil size`: the smallest fleet that meets a target, with its table,
//! CSV and curve; or, for a cluster, a shard of the full scan and the pick
//! from the shards' lines.

use super::sweep::parse_seeds;
use crate::cli::SizeArgs;
use crate::load;
use crate::output::{Stop, check_writable, say, write_atomic};
use anyhow::{Context, Result, bail};
use surveil::experiments::plots::{Series, line_chart};
use surveil::experiments::size::{Found, Row, Sizing};
use surveil::experiments::sweep::Shard;
use surveil::experiments::table::Table;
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
    let sizing = Sizing {
        file: load::with_overrides(name, &args.overrides)?,
        source: name.to_string(),
        target: args.target,
        seeds,
        share: args.share,
        min: args.min_uavs,
        max: args.max_uavs,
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
    surveil::experiments::queue::run_indexed(mine.len(), threads, &|| stop.any(), &|k| {
        let mut sim = surveil::Simulation::new(&scenarios[k]);
        let Ok(_) = surveil_core::driver::drive(
            &mut sim,
            &mut surveil_core::driver::Drive::headless(&|| stop.any()),
            &mut surveil_core::driver::NoFrames,
        );
        let v = sizing.target.read(&sim.summary(), sim.samples());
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
    let t = sizing.target;
    let metric = format!("{t}: mean ± sd>");
    let mut table = Table::new(&["UAVs>", &metric, "min>", "max>", "seeds meeting it>"]);
    let mut csv = Table::new(&[
        "uavs",
        "seeds",
        "mean",
        "sd",
        "min",
        "max",
        "seeds_meeting",
        "meets",
    ]);
    for r in &found.rows {
        let (m, sd) = r.mean_sd();
        let lo = r.values.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = r.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        table.row([
            r.uavs.to_string(),
            format!("{m:.4} ± {sd:.4}"),
            format!("{lo:.4}"),
            format!("{hi:.4}"),
            format!(
                "{} of {}{}",
                r.met,
                r.values.len(),
                if r.meets { " ✓" } else { "" }
            ),
        ]);
        csv.row([
            r.uavs.to_string(),
            r.values.len().to_string(),
            m.to_string(),
            sd.to_string(),
            lo.to_string(),
            hi.to_string(),
            r.met.to_string(),
            r.meets.to_string(),
        ]);
    }
    say!("{}", table.markdown().trim_end());
    let need = if sizing.share >= 1.0 {
        format!("all {} seeds", sizing.seeds.len())
    } else {
        format!(
            "{:.0} % of the {} seeds",
            100.0 * sizing.share,
            sizing.seeds.len()
        )
    };
    let row = |n: u32| found.rows.iter().find(|r| r.uavs == n);
    let why = match (found.pick, found.below.and_then(row)) {
        (Some(p), Some(b)) => format!(
            "N = {p}: the smallest N at which {need} meet {t}; with {} UAVs {} of {} did",
            b.uavs,
            b.met,
            b.values.len()
        ),
        (Some(p), None) => format!("N = {p}: {need} meet {t} already at the smallest N tried"),
        (None, _) => format!(
            "no N up to {} meets {t} for {need}{}",
            found.rows.last().map_or(sizing.max, |r| r.uavs),
            found.capped_at.map_or(String::new(), |c| format!(
                " (the scenario's start layout holds at most {c} UAVs)"
            ))
        ),
    };
    say!("\n{why} ({} runs).", found.runs);
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    write_atomic(&args.out.join("size.csv"), &csv.csv())?;
    let finite = |v: f64| v.is_finite().then_some(v);
    let pts = |f: &dyn Fn(&Row) -> f64| -> Vec<(f64, f64)> {
        found
            .rows
            .iter()
            .filter_map(|r| finite(f(r)).map(|v| (f64::from(r.uavs), v)))
            .collect()
    };
    let (x0, x1) = (
        found.rows.first().map_or(1.0, |r| f64::from(r.uavs)),
        found.rows.last().map_or(2.0, |r| f64::from(r.uavs)),
    );
    let series = [
        Series {
            label: format!("{t}: mean over the seeds"),
            points: pts(&|r| r.mean_sd().0),
            color: [40, 100, 200, 255],
            markers: true,
            line: true,
        },
        Series {
            label: "± 1 sd".into(),
            points: pts(&|r| r.mean_sd().0 + r.mean_sd().1),
            color: [150, 180, 230, 255],
            markers: false,
            line: true,
        },
        Series {
            label: String::new(),
            points: pts(&|r| r.mean_sd().0 - r.mean_sd().1),
            color: [150, 180, 230, 255],
            markers: false,
            line: true,
        },
        Series {
            label: format!("target {t}"),
            points: vec![(x0, t.value), (x1, t.value)],
            color: [214, 69, 50, 255],
            markers: false,
            line: true,
        },
    ];
    line_chart(
        &args.out.join("size.png"),
        &format!(
            "{} · {}: fleet size against {t}",
            sizing.source, sizing.file.scheme
        ),
        "UAVs",
        &t.describe(),
        &series,
    )
    .map_err(|e| anyhow::anyhow!("{e}"))?;
    eprintln!(
        "wrote {} and {}",
        args.out.join("size.csv").display(),
        args.out.join("size.png").display()
    );
    Ok(())
}
