#!/usr/bin/env bash
# .ci/slurm-sweep.sh [SURVEIL_BIN]
#
# A sweep on a real single-node Slurm: installs slurm-wlm and munge from
# Debian's packages when missing, starts munged, slurmctld and slurmd with a
# private configuration (nothing under /etc/slurm is touched), submits the job
# array that `surveil sweep --sbatch 4` writes for a small grid (2 scenarios
# x 3 schemes x 2 seeds x 300 s) and its merge job, waits for both, checks
# that the merged lines equal a one-process `surveil sweep` of the same grid
# (every key but the timing), summarizes them; then runs a small calibration
# as a job array (`surveil calibrate --sbatch 2`) and checks its answer
# against a one-process calibration; and stops every daemon it started by its
# PID, whether it passed or failed. Skips (exit 0) only where
# no package manager can install Slurm.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$(realpath "${1:-$root/target/release/surveil}")
[ -x "$bin" ] || { echo "slurm-sweep: no surveil binary at $bin" >&2; exit 1; }
started=$(date +%s)
say() { printf 'slurm-sweep: %s (%ss)\n' "$*" "$(( $(date +%s) - started ))" >&2; }

if ! command -v slurmctld >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
  if command -v apt-get >/dev/null 2>&1 && [ "$(id -u)" = 0 ]; then
    say "installing slurm-wlm and munge"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
  else
    echo "slurm-sweep: skipped: Slurm is not installed and no apt-get (as root) can install it" >&2
    exit 0
  fi
fi

work=$(mktemp -d /tmp/surveil-slurm.XXXXXX)
mkdir -p "$work/state" "$work/spool"
ours=()   # the PID files of the daemons this script started, in start order
stop_daemons() {
  local status=$?
  for (( i=${#ours[@]}-1; i>=0; i-- )); do
    local pf=${ours[$i]} pid
    pid=$(cat "$pf" 2>/dev/null) || continue
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && { echo "slurm-sweep: $pf ($pid) would not stop; killing it" >&2; kill -KILL "$pid" 2>/dev/null || true; }
  done
  [ $status -ne 0 ] && [ -f "$work/slurmctld.log" ] && { echo "--- slurmctld.log" >&2; tail -20 "$work/slurmctld.log" >&2; }
  rm -rf "$work"
  exit $status
}
trap stop_daemons EXIT

[ -f /etc/munge/munge.key ] || mungekey --create >/dev/null
if [ -f /run/munge/munged.pid ] && kill -0 "$(cat /run/munge/munged.pid)" 2>/dev/null; then
  say "munged is already running"
else
  install -d -o munge -g munge -m 0755 /run/munge
  runuser -u munge -- /usr/sbin/munged
  ours+=(/run/munge/munged.pid)
fi

export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=surveil-ci
SlurmctldHost=localhost
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
CONF
/usr/sbin/slurmctld -c -f "$SLURM_CONF"
ours+=("$work/slurmctld.pid")
/usr/sbin/slurmd -N localhost -f "$SLURM_CONF"
ours+=("$work/slurmd.pid")
for _ in $(seq 300); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  case "$state" in drain*|down*) scontrol update nodename=localhost state=resume >/dev/null 2>&1 || true ;; esac
  sleep 0.1
done
[ "$state" = idle ] || { echo "slurm-sweep: the node is not idle: '$state'" >&2; exit 1; }
say "slurm is up"

# wait_jobs IDS WHAT: waits up to 3 min for the comma-separated jobs to leave the queue.
wait_jobs() {
  for _ in $(seq 1800); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.1
  done
  echo "slurm-sweep: $2 did not finish in 3 min" >&2
  exit 1
}

cd "$work"
"$bin" sweep paper-two-obstacles paper-five-obstacles --schemes to-and-fro,quarter,composite \
  --seeds 1..2 --duration 300 --sbatch 4 --sbatch-dir job --cpus-per-task 1 >/dev/null 2>&1
jid=$(sbatch --parsable job/sweep.sbatch)
mjid=$(sbatch --parsable --dependency=afterok:"$jid" job/merge.sbatch)
say "submitted the array $jid and the merge $mjid"
wait_jobs "$jid,$mjid" "the jobs"
[ -s job/runs.jsonl ] || { echo "slurm-sweep: the merge job wrote no runs.jsonl" >&2; cat job/slurm-*.out >&2 || true; exit 1; }
say "the array and the merge ran ($(wc -l < job/runs.jsonl) runs)"

"$bin" sweep --grid job/sweep.toml -q --out one.jsonl 2>/dev/null
# `surveil merge` of the two: every run twice, never with other results (its
# comparison leaves out the core's timing keys), or it fails.
runs=$(wc -l < job/runs.jsonl)
[ "$(wc -l < one.jsonl)" = "$runs" ] || { echo "slurm-sweep: the one-process sweep has other runs" >&2; exit 1; }
"$bin" merge job/runs.jsonl one.jsonl --out both.jsonl 2> merge.err \
  || { echo "slurm-sweep: the merged sweep differs from the one-process sweep" >&2; cat merge.err >&2; exit 1; }
[ "$(grep -c 'with the same results' merge.err)" = "$runs" ] || { echo "slurm-sweep: not every run matched" >&2; cat merge.err >&2; exit 1; }
say "the merged sweep equals the one-process sweep ($runs runs)"
"$bin" summarize job/runs.jsonl --csv summary.csv --plot coverage_final:uavs --plot-dir . >/dev/null 2>&1
[ -s summary.csv ] && [ -s job/summary.md ] && [ -s coverage_final-vs-uavs.png ] || { echo "slurm-sweep: summarize wrote nothing" >&2; exit 1; }
say "the sweep passed"

# A calibration as a job array: one task per start (calibrate-small has two,
# one per reading of the to-and-fro goal), then the final job that reads both
# journals and flies the leaders; its answer must be the one-process answer.
"$bin" calibrate "$root/scenarios/studies/calibrate-small.toml" --sbatch 2 --sbatch-dir cal \
  --cpus-per-task 1 >/dev/null 2>&1
cjid=$(sbatch --parsable cal/calibrate.sbatch)
bjid=$(sbatch --parsable --dependency=afterok:"$cjid" cal/best.sbatch)
say "submitted the calibration's array $cjid and its final job $bjid"
wait_jobs "$cjid,$bjid" "the calibration jobs"
[ -s cal/best.toml ] && [ -s cal/report.md ] && [ -s cal/journal-1.jsonl ] && [ -s cal/journal-2.jsonl ] \
  || { echo "slurm-sweep: the calibration jobs wrote no answer" >&2; cat cal/slurm-*.out >&2 || true; exit 1; }
"$bin" calibrate "$root/scenarios/studies/calibrate-small.toml" --out cal-one -q >/dev/null 2>&1
if ! diff <(grep -v '^#' cal/best.toml) <(grep -v '^#' cal-one/best.toml) >&2; then
  echo "slurm-sweep: the cluster's calibration differs from the one-process calibration" >&2
  exit 1
fi
say "the calibration's array and final job reached the one-process answer"
say "passed"
