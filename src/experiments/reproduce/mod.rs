//! `surveil reproduce`: the article's experiments (docs/MODEL.md §7–8)
//! regenerated under two parameter profiles side by side, as PNG figures
//! (plotters), one CSV per figure (a folder per profile) and `REPORT.md`,
//! which states for each claim of docs/MODEL.md §8 whether it holds under
//! each profile, and marks the parts a calibration fitted and those it held out.
//!
//! Each figure's runs are set up as the article's were where its text fixes
//! them (the header of REPORT.md states them). Composite draws random goals,
//! so it is flown over several seeds and reported as mean ± sd; the other
//! schemes are deterministic. `--quick` flies 300 s with one seed (for the
//! tests), the full set 4800 s with five.

mod beyond;
mod claims;
mod envelope;
mod figures;
mod fitted;
mod runs;

use claims::{Inputs, Safety};
use figures::{Figures, write};
use runs::{FIG11_LENGTH, RC_AREA, Results, fly, loss_time};
use std::path::{Path, PathBuf};
use surveil_core::scenario::ScenarioError;
use surveil_core::scenario::profile::Profile;

/// Why a reproduction failed.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// A scenario did not validate.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A file could not be written.
    #[error("cannot write {0}: {1}")]
    Write(PathBuf, std::io::Error),
    /// A plot could not be drawn.
    #[error("plot: {0}")]
    Plot(String),
    /// Stopped by a signal.
    #[error("interrupted")]
    Interrupted,
}

/// The sizes of a reproduction.
#[derive(Debug, Clone, Copy)]
pub struct Plan {
    /// Simulated time of every run, s (Figure 11's runs fly four times as long).
    pub duration: f64,
    /// Composite seeds.
    pub seeds: u64,
}

impl Plan {
    /// The article's runs: 4800 s, composite over five seeds.
    pub const FULL: Plan = Plan {
        duration: 4800.0,
        seeds: 5,
    };
    /// A smoke test: 300 s, one seed.
    pub const QUICK: Plan = Plan {
        duration: 300.0,
        seeds: 1,
    };
}

/// A profile the experiments are flown under, and its name in the report
/// (also its folder's).
#[derive(Debug, Clone)]
pub struct Flown {
    /// Its name: `article`, `reconstruction`, or a file's stem.
    pub name: String,
    /// The profile.
    pub profile: Profile,
}

/// The numbers of one profile's runs that the claims are judged on; writes
/// its figures and CSVs into `dir`.
fn judge(dir: &Path, plan: Plan, r: &Results) -> Result<Inputs, ReproduceError> {
    std::fs::create_dir_all(dir).map_err(|e| ReproduceError::Write(dir.to_path_buf(), e))?;
    let figs = Figures {
        dir,
        r,
        duration: plan.duration,
    };
    let mut safety = Safety {
        runs: r.runs.len(),
        ..Safety::default()
    };
    for (k, o) in &r.runs {
        let s = &o.summary.safety;
        // The claim is the three schemes': the cell-based baseline is counted
        // apart, and age-seeking (beyond the article) in its own section.
        if k.cfg.scheme == surveil_core::swarm::schedule::Scheme::AgeSeeking {
            safety.runs -= 1;
            continue;
        }
        if k.cfg.scheme == surveil_core::swarm::schedule::Scheme::CellBased {
            safety.runs -= 1;
            safety.baseline_collisions += s.collisions;
            safety.baseline_incursions += s.incursions;
            continue;
        }
        let speed = o.summary.run.speed_mps;
        safety.collisions += s.collisions;
        safety.incursions += s.incursions;
        safety.max_turn_ratio = safety.max_turn_ratio.max(s.max_turn_rate_ratio);
        if s.collisions + s.incursions > 0 {
            let c = &k.cfg;
            safety.unsafe_runs.push(format!(
                "{} {} UAVs {}, Rc {} m, {} m/s, seed {}: {} collision(s), {} incursion(s)",
                c.scheme, c.uavs, c.layout, c.rc, speed, k.seed, s.collisions, s.incursions
            ));
        }
    }
    Ok(Inputs {
        duration: plan.duration,
        fig11_duration: plan.duration * FIG11_LENGTH,
        seeds: plan.seeds,
        coverage: figs.coverage()?,
        safety,
        sensed: figs.sensed()?,
        t90: figs.time_to_90()?,
        fig12: figs.versus_cell_based()?,
        turns: figs.turns()?,
        robustness: figs.robustness(loss_time(plan))?,
        loss_at: loss_time(plan),
    })
}

/// The header: how each figure's runs were set up.
fn header(plan: Plan, runs: usize, flown: &[Flown], steps: &[f64]) -> String {
    let names: Vec<String> = flown.iter().map(|f| format!("`{}`", f.name)).collect();
    format!(
        "# surveil reproduce: the article's experiments\n\n\
         {runs} runs under {} profiles ({}; docs/MODEL.md §9a), composite over {} seed(s) as \
         mean ± sd, time steps {} s (the time-step rule). Regenerate with `surveil reproduce{}`. \
         The figures and CSVs of each profile are in its folder.\n\n\
         How the runs are set up, figure by figure (the article's words where they fix it); \
         \"v\" is the profile's cruise speed, which the text does not state ({speeds}):\n\n\
         - **Figures 5-6, turns** (l.74): two obstacles, 3 and 6 UAVs, v, {d} s \
         (\"in the simulation time of 4800 s\").\n\
         - **Figures 8-9, coverage**: both layouts, 3 and 6 UAVs, v, {d} s; Rc = 70 m \
         (Figure 8, \"we assume that the sensing radius Rc is 70 m\") and 100 m (Figure 9, \"when \
         the sensing radius Rc becomes 100 m\").\n\
         - **Figure 10, real-time sensed area**: both layouts, 3 and 6 UAVs, v, {d} s, Rc = \
         {RC_AREA} m: six disks of 70 m cover at most 92,363 m², less than the article's 124,450 \
         m², so Figure 10 was not flown at 70 m; 100 m is the other radius the article names.\n\
         - **Figure 11, time to 90 %**: both layouts, 3 and 6 UAVs, 5, 10, 15 and 20 m/s (\"from 5 \
         to 20 m/s\"), Rc = 70 m (the stated evaluation radius), runs of {long} s ({FIG11_LENGTH} \
         × {d} s: the article gives a time for every scheme at every speed); a cell not reached \
         is reported as never, with its coverage.\n\
         - **Figure 12, against the cell-based method**: both layouts, 3, 6, 9 and 12 UAVs, v, \
         {d} s, Rc = {RC_AREA} m (the same real-time area as Figure 10).\n\
         - **Robustness**: two obstacles, composite, 6 UAVs losing 1 or 2 at {loss} s, Rc = 70 m, v.\n\n",
        flown.len(),
        names.join(" and "),
        plan.seeds,
        steps
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(" and "),
        if plan.seeds == 1 { " --quick" } else { "" },
        d = plan.duration,
        long = plan.duration * FIG11_LENGTH,
        loss = loss_time(plan),
        speeds = flown
            .iter()
            .map(|f| {
                let v = surveil_core::scenario::builtin::file(runs::LAYOUTS[0].0)
                    .and_then(|b| f.profile.apply(&b))
                    .map_or(f64::NAN, |b| b.swarm.speed_mps);
                format!("`{}` {v} m/s", f.name)
            })
            .collect::<Vec<_>>()
            .join(", "),
    )
}

/// Where docs/MODEL.md's §8a opens and closes the text REPORT.md quotes.
const QUOTED: [&str; 2] = ["<!-- REPORT.md quotes from here -->", "<!-- to here -->"];

/// docs/MODEL.md §8a, the sensitivity evidence on the claims no profile
/// reproduces, as the report's last section: quoted from the specification
/// (its own study and date) between its [`QUOTED`] marks, not computed from
/// this report's runs.
fn findings() -> String {
    const MODEL: &str = include_str!("../../../docs/MODEL.md");
    let text = MODEL
        .split_once(QUOTED[0])
        .and_then(|(_, rest)| rest.split_once(QUOTED[1]))
        .map_or("", |(text, _)| text);
    format!(
        "## What no profile reproduces (quoted from docs/MODEL.md §8a; its own runs, not this \
         report's)\n{text}"
    )
}

/// Runs the plan under each profile on `threads` threads and writes the
/// figures and CSVs (a folder per profile) and `REPORT.md` into `dir`;
/// returns the report's text.
pub fn reproduce(
    dir: &Path,
    plan: Plan,
    flown: &[Flown],
    threads: usize,
    stop: &(dyn Fn() -> bool + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<String, ReproduceError> {
    std::fs::create_dir_all(dir).map_err(|e| ReproduceError::Write(dir.to_path_buf(), e))?;
    let profiles: Vec<Profile> = flown.iter().map(|f| f.profile.clone()).collect();
    let results = fly(plan, &profiles, threads, stop, progress)?;
    let inputs = flown
        .iter()
        .zip(&results)
        .map(|(f, r)| judge(&dir.join(&f.name), plan, r))
        .collect::<Result<Vec<_>, _>>()?;
    let steps: Vec<f64> = {
        let mut v: Vec<f64> = results
            .iter()
            .flat_map(|r| r.runs.iter().map(|(_, o)| o.summary.run.dt_s))
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v
    };
    let runs: usize = results.iter().map(|r| r.runs.len()).sum();
    let mut report = header(plan, runs, flown, &steps);
    let names: Vec<&str> = flown.iter().map(|f| f.name.as_str()).collect();
    let sbs = claims::side_by_side(&names, &inputs);
    report += "## The claims under each profile\n\n\
               *fit*: a calibration target (scenarios/studies/article.toml) is made of this \
               part's numbers; *held out*: no calibration read them.\n\n";
    report += &sbs.table;
    let held_text: Vec<String> = names
        .iter()
        .zip(&sbs.held)
        .map(|(n, h)| format!("`{n}` {h}"))
        .collect();
    report += &format!(
        "\nHeld-out parts that hold, of {}: {}.\n\n",
        sbs.parts,
        held_text.join(", ")
    );
    if !sbs.nowhere.is_empty() {
        report += &format!(
            "Under no profile flown here: {}. The sensitivity study of what would move them is \
             docs/MODEL.md §8a, quoted at the end of this report.\n\n",
            sbs.nowhere.join("; ")
        );
    }
    report += &fitted::section(flown);
    for (f, i) in flown.iter().zip(&inputs) {
        report += &format!("## The claims under `{}`\n\n", f.name);
        report += &claims::section(i);
    }
    report += beyond::INTRO;
    for (f, r) in flown.iter().zip(&results) {
        report += &beyond::section(&dir.join(&f.name), &f.name, r)?;
    }
    let quick = (plan.seeds == 1).then_some(plan.duration);
    report += &envelope::section(dir, &envelope::grid(quick), threads, stop)?;
    if !sbs.nowhere.is_empty() {
        report += &findings();
    }
    write(dir, "REPORT.md", &report)?;
    Ok(report)
}

#[cfg(test)]
mod quoted {
    #[test]
    fn the_report_quotes_model_section_8a_between_its_marks() {
        let text = super::findings();
        assert!(text.contains("Figure 10"), "{text}");
        assert!(!text.contains("## 9."), "it runs past §8a: {text}");
        assert!(!text.contains("<!--"), "{text}");
    }
}
