#!/usr/bin/env bash
# forehand batch --slurm on a one-node Slurm cluster that this test starts and stops itself
# (tests/integration/slurm_cluster.sh, in its own network namespace): a 12-run experiment through
# a job array gives the local runner's rows exactly; a task killed with scancel leaves its runs
# missing, --collect names them, and the same --slurm command resubmits only that task, so every
# run is done exactly once. Needs root (slurmd runs jobs as their user): CI runs as root here.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/slurm_cluster.sh"
if [ "$(id -u)" -ne 0 ]; then echo "slurm: skipped, needs root (slurmd; CI runs as root)"; exit 77; fi
command -v slurmctld > /dev/null || fail "slurmctld not installed (scripts/setup.sh installs slurm-wlm and munge)"
if [ "${FOREHAND_IN_NETNS:-}" != 1 ]; then exec unshare -n env FOREHAND_IN_NETNS=1 bash "$0" "$@"; fi
trap 'slurm_stop; if [ "${FOREHAND_KEEP_WORK:-}" = 1 ]; then echo "work directory kept: $WORK" >&2; else rm -rf "$WORK"; fi' EXIT
slurm_start "$WORK/cluster" || fail "the one-node cluster did not start"

EXP="$SRC/tests/integration/fixtures/batch12.yaml"
F="$BIN/forehand"
"$F" batch "$EXP" --jobs 2 --out "$WORK/local" -q > "$WORK/local.txt" 2>&1 || fail "local batch: $(cat "$WORK/local.txt")"

# 1. The whole batch as a job array of 2-run tasks, waited for: the same rows as the local runner.
"$F" batch "$EXP" --slurm --wait --chunk 2 --out "$WORK/sl" -q > "$WORK/sl.txt" 2>&1 || fail "--slurm --wait: $(cat "$WORK/sl.txt")"
grep -q 'submitting 6 array tasks (0-5)' "$WORK/sl.txt" || fail "not 6 tasks: $(cat "$WORK/sl.txt")"
grep -q 'all 12 runs finished' "$WORK/sl.txt" || fail "not collected: $(cat "$WORK/sl.txt")"
cmp "$WORK/local/runs.csv" "$WORK/sl/runs.csv" || fail "runs.csv differs between --slurm and the local runner"
cmp "$WORK/local/runs.json" "$WORK/sl/runs.json" || fail "runs.json differs between --slurm and the local runner"
cmp "$WORK/local/summary.json" "$WORK/sl/summary.json" || fail "summary.json differs between --slurm and the local runner"
for r in "$WORK"/local/runs/*/row.json; do
  run=$(basename "$(dirname "$r")")
  cmp "$r" "$WORK/sl/runs/$run/row.json" || fail "$run: row.json differs"
done
[ "$(ls "$WORK"/sl/slurm/*.out | wc -l)" = 6 ] || fail "not one output file per task: $(ls "$WORK/sl/slurm")"

# 2. Three tasks of 4 runs, one at a time; task 1 is killed with scancel after its first run.
K="$WORK/k"
"$F" batch "$EXP" --slurm --chunk 4 --array-limit 1 --out "$K" -q > "$WORK/k1.txt" 2>&1 || fail "--slurm: $(cat "$WORK/k1.txt")"
job=$(cut -d' ' -f1 "$K/slurm/jobs.log")
[ -n "$job" ] || fail "no job id in jobs.log"
capture "$F" batch "$EXP" --slurm --chunk 4 --array-limit 1 --out "$K" -q
want_rc 2 "a second submission while the job runs"
grep -q "job $job of this batch is still queued or running" "$WORK/err" || fail "refusal does not name the job: $(cat "$WORK/err")"
task1=$(awk -F'\t' '$1 == 1 {print $2}' "$K/slurm/tasks.tsv")
[ "$(wc -w <<< "$task1")" = 4 ] || fail "tasks.tsv: $(cat "$K/slurm/tasks.tsv")"
rows_of() { local n=0 r; for r in $1; do [ -s "$K/runs/$r/row.json" ] && n=$((n + 1)); done; echo "$n"; }
task1_started() { [ "$(rows_of "$task1")" -ge 1 ]; }
wait_until 120 "task 1 finishing its first run" task1_started
scancel "${job}_1"
job_gone() { [ -z "$(squeue -h -j "$job" 2> /dev/null)" ]; }
wait_until 120 "job $job ending" job_gone
done1=$(rows_of "$task1")
[ "$done1" -lt 4 ] || fail "task 1 finished all its runs before scancel reached it"
all=$(find "$K/runs" -name row.json | wc -l)
[ "$all" = $((8 + done1)) ] || fail "after the kill: $all rows, want tasks 0 and 2 whole and $done1 of task 1"
capture "$F" batch "$EXP" --collect --out "$K" -q
want_rc 1 "--collect with missing runs"
grep -q "$((4 - done1)) of 12 runs have no row yet" "$WORK/err" || fail "--collect: $(cat "$WORK/err")"
[ ! -e "$K/runs.csv" ] || fail "--collect wrote runs.csv with runs missing"
mkdir "$WORK/before"
for r in "$K"/runs/*/row.json; do cp -p "$r" "$WORK/before/$(basename "$(dirname "$r")").json"; done

# 3. The same command again: only task 1 is resubmitted, and only its missing runs are done.
"$F" batch "$EXP" --slurm --wait --chunk 4 --array-limit 1 --out "$K" -q > "$WORK/k2.txt" 2>&1 || fail "resubmission: $(cat "$WORK/k2.txt")"
grep -q "submitting 1 array task (1%1) of at most 4 runs" "$WORK/k2.txt" || fail "resubmitted more than task 1: $(cat "$WORK/k2.txt")"
job2=$(tail -n 1 "$K/slurm/jobs.log" | cut -d' ' -f1)
grep -q "4 runs ($done1 already finished)" "$K/slurm/${job2}_1.out" || fail "task 1 redid finished runs: $(cat "$K/slurm/${job2}_1.out")"
grep -q "Throughput: $((4 - done1)) runs" "$K/slurm/${job2}_1.out" || fail "task 1 ran other than its missing runs: $(cat "$K/slurm/${job2}_1.out")"
for b in "$WORK"/before/*.json; do
  run=$(basename "$b" .json)
  [ "$(stat -c %Y "$b")" = "$(stat -c %Y "$K/runs/$run/row.json")" ] && cmp -s "$b" "$K/runs/$run/row.json" || fail "$run was redone"
done
cmp "$WORK/local/runs.csv" "$K/runs.csv" || fail "the resubmitted batch's runs.csv differs from the local runner's"
python3 - "$K" <<'PY' || fail "runs.json does not hold every run exactly once"
import json, sys
ids = sorted((r["group"], r["index"]) for r in json.load(open(sys.argv[1] + "/runs.json")))
assert ids == sorted((g, i) for g in ("control", "density") for i in range(6)), ids
PY
# 4. Collected: the same --slurm command submits nothing more.
"$F" batch "$EXP" --slurm --chunk 4 --out "$K" -q > "$WORK/k3.txt" 2>&1 || fail "third --slurm: $(cat "$WORK/k3.txt")"
grep -q 'all 12 runs finished' "$WORK/k3.txt" || fail "third --slurm did not just collect: $(cat "$WORK/k3.txt")"
[ "$(wc -l < "$K/slurm/jobs.log")" = 2 ] || fail "third --slurm submitted a job: $(cat "$K/slurm/jobs.log")"
echo "slurm: ok (12 rows identical to the local runner's; task 1 killed after $done1 of its 4 runs, resubmitted alone, every run done once)"
