#!/bin/sh
# t_doe_slurm.sh — issue 15 against a real Slurm: start a single-node cluster on this machine
# (tools/slurm-local.sh: munged, slurmctld, slurmd from Debian's packages, state in a temp
# folder), generate the study of examples/doe-validation.xml (6 points, CalculiX task),
# submit its job array, kill one running task with scancel, check that every other task ran
# under Slurm (its array job and task ids in its status.json), that `aems doe resubmit` runs
# just the killed point, and that `aems doe collect` lists every point ok. About a minute.
# Skipped (77) when not root (slurmd runs jobs as their user) or Slurm is not installed.
set -u
AEMS=${AEMS:-build/aems}
case "$AEMS" in /*) ;; *) AEMS=$(pwd)/$AEMS ;; esac
PATH=$PATH:/usr/sbin
if [ "$(id -u)" -ne 0 ]; then echo "t_doe_slurm: skipped: needs root"; exit 77; fi
for b in munged slurmctld slurmd sbatch squeue scancel ccx; do
  command -v "$b" >/dev/null 2>&1 || { echo "t_doe_slurm: skipped: $b not installed"; exit 77; }
done
tmp=$(mktemp -d)
cleanup() { sh tools/slurm-local.sh stop "$tmp/slurm" >/dev/null 2>&1; rm -rf "$tmp"; }
trap cleanup EXIT
fail() { echo "t_doe_slurm: FAIL: $*"; for f in "$tmp"/slurm/log/*.log; do echo "== $f"; tail -n 15 "$f"; done; exit 1; }

conf=$(sh tools/slurm-local.sh start "$tmp/slurm") || fail "the local cluster did not start"
eval "$conf"
export SLURM_CONF
study=$tmp/study
"$AEMS" doe examples/doe-validation.xml -o "$study" --quiet >/dev/null || fail "aems doe"
grep -q '^#SBATCH --array=0-5%2$' "$study/submit.sbatch" || fail "submit.sbatch array line"

# wait (at most 300 s) until the job has left the queue
wait_job() {
  i=0
  while [ -n "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]; do
    i=$((i + 1)); [ $i -gt 1500 ] && fail "job $1 still queued after 300 s"
    sleep 0.2
  done
}

out=$(sbatch "$study/submit.sbatch") || fail "sbatch: $out"
job=${out##* }
echo "t_doe_slurm: submitted array job $job"
# kill the first task seen running whose status says so (it has started its solver)
killed=""
i=0
while [ -z "$killed" ]; do
  for t in $(squeue -h -j "$job" -t R -o %K 2>/dev/null); do
    grep -q '"state":[[:space:]]*"running"' "$study/points/000$t/status.json" 2>/dev/null \
      && { killed=$t; break; }
  done
  i=$((i + 1)); [ $i -gt 1200 ] && fail "no task of $job ran within 120 s"
  [ -z "$killed" ] && sleep 0.1
done
scancel "${job}_${killed}" || fail "scancel ${job}_${killed}"
echo "t_doe_slurm: cancelled task ${job}_${killed}"
wait_job "$job"

n_ok=0
for id in 0 1 2 3 4 5; do
  st=$study/points/000$id/status.json
  [ -f "$st" ] || fail "point $id has no status.json"
  state=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['state'])" "$st")
  aj=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['slurm_array_job_id'])" "$st")
  at=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['slurm_array_task_id'])" "$st")
  [ "$aj" = "$job" ] || fail "point $id: slurm_array_job_id $aj, expected $job"
  [ "$at" = "$id" ] || fail "point $id: slurm_array_task_id $at, expected $id"
  if [ "$id" = "$killed" ]; then
    [ "$state" = "running" ] || fail "the killed point $id says '$state', expected 'running'"
  else
    [ "$state" = "ok" ] || fail "point $id: state $state"
    n_ok=$((n_ok + 1))
  fi
done
[ $n_ok -eq 5 ] || fail "$n_ok points ok, expected 5"
"$AEMS" doe collect "$study" > "$tmp/collect1.txt"; rc=$?
[ $rc -eq 1 ] || fail "collect with a killed point exits $rc, expected 1"
grep -q "6 points: 5 ok, 1 failed" "$tmp/collect1.txt" || fail "collect: $(tail -n 1 "$tmp/collect1.txt")"

# resubmit: just the killed point
"$AEMS" doe resubmit "$study" --dry-run > "$tmp/dry.txt" || fail "resubmit --dry-run"
grep -q -- "--array=$killed " "$tmp/dry.txt" || fail "resubmit would run: $(cat "$tmp/dry.txt")"
out=$("$AEMS" doe resubmit "$study") || fail "resubmit: $out"
job2=$(echo "$out" | sed -n 's/^Submitted batch job \([0-9]*\).*/\1/p')
[ -n "$job2" ] || fail "resubmit did not submit: $out"
wait_job "$job2"
for id in 0 1 2 3 4 5; do
  aj=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['slurm_array_job_id'])" \
    "$study/points/000$id/status.json")
  if [ "$id" = "$killed" ]; then want=$job2; else want=$job; fi
  [ "$aj" = "$want" ] || fail "after resubmit point $id ran in job $aj, expected $want"
done
"$AEMS" doe collect "$study" > "$tmp/collect2.txt" || fail "collect after resubmit: $(tail -n 3 "$tmp/collect2.txt")"
grep -q "6 points: 6 ok, 0 failed, 0 not run, 0 invalid" "$tmp/collect2.txt" || fail "collect: $(tail -n 1 "$tmp/collect2.txt")"
rows=$(tail -n +2 "$study/collect.csv" | grep -c ',ok,')
[ "$rows" -eq 6 ] || fail "collect.csv has $rows ok rows"
[ -f "$study/doe_report.html" ] || fail "no doe_report.html"
python3 -c "import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])" "$study/doe_report.html" \
  || fail "doe_report.html is not well-formed"
ls "$study"/logs/${job}_*.out >/dev/null 2>&1 || fail "no per-task logs %A_%a"
echo "t_doe_slurm: ok (job $job, killed task $killed, resubmitted as job $job2)"
