//! Slurm job scripts for a sweep: a job array with one task per shard, each
//! flying `sweep --grid FILE --shard K/N`, and a merge job to run after them
//! (`--dependency=afterok`). The grid is a file beside the scripts, so the
//! jobs do not depend on the command line that wrote them.

use std::path::Path;

/// What the scripts run.
#[derive(Debug, Clone)]
pub struct Job<'a> {
    /// Shards, one array task each.
    pub shards: usize,
    /// CPUs per task (the sweep's threads).
    pub cpus: usize,
    /// The folder of the grid, the scripts, the shards' lines and the logs.
    pub dir: &'a Path,
    /// The surveil binary the tasks run.
    pub surveil: &'a Path,
    /// The runs in the grid (for the comments and the merge's check).
    pub runs: usize,
}

/// Quotes `s` for a POSIX shell.
fn sh(s: &Path) -> String {
    format!("'{}'", s.display().to_string().replace('\'', r"'\''"))
}

/// The job array: task K of N flies shard K/N into `runs-K.jsonl`.
pub fn sweep_script(job: &Job) -> String {
    let (dir, surveil) = (sh(job.dir), sh(job.surveil));
    format!(
        "#!/bin/bash
# A surveil sweep of {runs} runs in {n} shards, one Slurm array task each.
# Written by `surveil sweep ... --sbatch {n}`; the grid is sweep.toml beside it.
# Submit both jobs (the merge runs once every shard succeeded):
#   jid=$(sbatch --parsable {dir}/sweep.sbatch) && sbatch --dependency=afterok:$jid {dir}/merge.sbatch
#SBATCH --job-name=surveil-sweep
#SBATCH --array=1-{n}
#SBATCH --cpus-per-task={cpus}
#SBATCH --output={log}/slurm-sweep-%a.out
set -euo pipefail
cd {dir}
exec {surveil} sweep --grid sweep.toml --threads \"$SLURM_CPUS_PER_TASK\" \\
    --shard \"$SLURM_ARRAY_TASK_ID/{n}\" --out \"runs-$SLURM_ARRAY_TASK_ID.jsonl\" -q
",
        runs = job.runs,
        n = job.shards,
        cpus = job.cpus,
        log = job.dir.display(),
    )
}

/// The merge job: the shards' lines into `runs.jsonl`, in grid order; it
/// fails, naming the shards to re-run, when any run is missing.
pub fn merge_script(job: &Job) -> String {
    let (dir, surveil) = (sh(job.dir), sh(job.surveil));
    let n = job.shards;
    format!(
        "#!/bin/bash
# Merges the {n} shards of sweep.sbatch into runs.jsonl and summarizes it.
#SBATCH --job-name=surveil-merge
#SBATCH --cpus-per-task=1
#SBATCH --output={log}/slurm-merge.out
set -euo pipefail
cd {dir}
{surveil} merge runs-*.jsonl --grid sweep.toml --shards {n} --out runs.jsonl
{surveil} summarize runs.jsonl --csv summary.csv > summary.md
",
        log = job.dir.display(),
    )
}

/// A sensitivity study's job array: task K of N flies shard K/N of
/// `study.toml`'s runs into `runs-K.jsonl` in the job's folder.
pub fn sensitivity_script(job: &Job) -> String {
    let (dir, surveil) = (sh(job.dir), sh(job.surveil));
    format!(
        "#!/bin/bash
# A surveil sensitivity study of {runs} runs in {n} shards, one Slurm array task each.
# Written by `surveil sensitivity ... --sbatch {n}`; the study is study.toml beside it.
# Submit both jobs (the analysis runs once every shard succeeded):
#   jid=$(sbatch --parsable {dir}/study.sbatch) && sbatch --dependency=afterok:$jid {dir}/analyse.sbatch
#SBATCH --job-name=surveil-study
#SBATCH --array=1-{n}
#SBATCH --cpus-per-task={cpus}
#SBATCH --output={log}/slurm-study-%a.out
set -euo pipefail
cd {dir}
exec {surveil} sensitivity study.toml --out . --threads \"$SLURM_CPUS_PER_TASK\" \\
    --shard \"$SLURM_ARRAY_TASK_ID/{n}\" -q
",
        runs = job.runs,
        n = job.shards,
        cpus = job.cpus,
        log = job.dir.display(),
    )
}

/// The analysis job: the shards' lines into the screening (it fails, saying
/// how many runs are missing, when a shard is).
pub fn analyse_script(job: &Job) -> String {
    let (dir, surveil) = (sh(job.dir), sh(job.surveil));
    format!(
        "#!/bin/bash
# Analyses the {n} shards of study.sbatch: sensitivity.md, sensitivity.csv, the charts.
#SBATCH --job-name=surveil-analyse
#SBATCH --cpus-per-task=1
#SBATCH --output={log}/slurm-analyse.out
set -euo pipefail
cd {dir}
{surveil} sensitivity study.toml --out . --from runs-*.jsonl -q > /dev/null
",
        n = job.shards,
        log = job.dir.display(),
    )
}

/// A calibration's job array: task K of N searches the starts of shard K/N
/// of `calibration.toml`, journaled in `journal-K.jsonl` in the job's folder.
pub fn calibrate_script(job: &Job) -> String {
    let (dir, surveil) = (sh(job.dir), sh(job.surveil));
    format!(
        "#!/bin/bash
# A surveil calibration of {runs} starts in {n} shards, one Slurm array task each.
# Written by `surveil calibrate ... --sbatch {n}`; the calibration is calibration.toml beside it.
# Submit both jobs (the final one runs once every shard succeeded):
#   jid=$(sbatch --parsable {dir}/calibrate.sbatch) && sbatch --dependency=afterok:$jid {dir}/best.sbatch
#SBATCH --job-name=surveil-calibrate
#SBATCH --array=1-{n}
#SBATCH --cpus-per-task={cpus}
#SBATCH --output={log}/slurm-calibrate-%a.out
set -euo pipefail
cd {dir}
exec {surveil} calibrate calibration.toml --out . --threads \"$SLURM_CPUS_PER_TASK\" \\
    --shard \"$SLURM_ARRAY_TASK_ID/{n}\" -q
",
        runs = job.runs,
        n = job.shards,
        cpus = job.cpus,
        log = job.dir.display(),
    )
}

/// The final job of a calibration: every shard's journal read back (no
/// search flown again), the leaders flown, best.toml and report.md written.
pub fn best_script(job: &Job) -> String {
    let (dir, surveil) = (sh(job.dir), sh(job.surveil));
    format!(
        "#!/bin/bash
# Reads the {n} journals of calibrate.sbatch, flies the leaders: best.toml, report.md.
#SBATCH --job-name=surveil-best
#SBATCH --cpus-per-task={cpus}
#SBATCH --output={log}/slurm-best.out
set -euo pipefail
cd {dir}
{surveil} calibrate calibration.toml --out . --threads \"$SLURM_CPUS_PER_TASK\" -q > /dev/null
",
        n = job.shards,
        cpus = job.cpus,
        log = job.dir.display(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scripts_name_the_array_the_shards_and_the_dependency() {
        let job = Job {
            shards: 4,
            cpus: 8,
            dir: Path::new("/scratch/it's here"),
            surveil: Path::new("/opt/surveil"),
            runs: 96,
        };
        let s = sweep_script(&job);
        for want in [
            "#SBATCH --array=1-4",
            "#SBATCH --cpus-per-task=8",
            "--threads \"$SLURM_CPUS_PER_TASK\"",
            "--shard \"$SLURM_ARRAY_TASK_ID/4\"",
            "--out \"runs-$SLURM_ARRAY_TASK_ID.jsonl\"",
            "cd '/scratch/it'\\''s here'",
            "sbatch --dependency=afterok:$jid",
            "--grid sweep.toml",
        ] {
            assert!(s.contains(want), "{want}:\n{s}");
        }
        let m = merge_script(&job);
        assert!(
            m.contains("merge runs-*.jsonl --grid sweep.toml --shards 4 --out runs.jsonl"),
            "{m}"
        );
    }
}
