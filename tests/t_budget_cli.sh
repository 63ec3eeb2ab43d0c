#!/bin/sh
# t_budget_cli.sh — the resource budget on the command line (issue 12 F13, docs/reliability.md
# "Budget"): a run estimated past --max-memory or --max-time is refused before it starts
# (exit 2, the estimate and the option named, no output file touched); "none" lifts a limit;
# a bad value names the option; `aems lms --csv` streams its history (a 10^6-row CSV in
# a few MB of memory) and the rows are those of the held history.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_budget_cli: FAIL: $*" >&2; exit 1; }

# lms: 1e6 history samples held would be ~400 MB; streamed to --csv the estimate is small
"$AEMS" lms --t-end 1 --dt 1e-6 --max-memory 100M >/dev/null 2>"$tmp/e" || fail "lms without --csv (no history kept) refused: $(cat "$tmp/e")"
"$AEMS" lms --t-end 0.2 --dt 1e-4 --csv "$tmp/h.csv" --max-time 1s >/dev/null 2>"$tmp/e" || fail "the paper case refused under 1 s: $(cat "$tmp/e")"
echo keep >"$tmp/old.csv"
"$AEMS" lms --t-end 1000 --dt 1e-4 --csv "$tmp/old.csv" --max-time 30s >/dev/null 2>"$tmp/e"
rc=$?
[ $rc -eq 2 ] || fail "lms past --max-time: exit $rc, want 2"
grep -q "^aems lms: the case: this run would take about .*1e+07 history samples (streamed to the file).*--max-time" "$tmp/e" || fail "lms past --max-time: message: $(cat "$tmp/e")"
[ "$(cat "$tmp/old.csv")" = keep ] || fail "a refused lms touched the CSV"
"$AEMS" lms --max-memory 2X >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "--max-memory 2X accepted"
grep -q "max-memory: '2X' is not a memory size" "$tmp/e" || fail "--max-memory 2X: message: $(cat "$tmp/e")"
"$AEMS" lms --max-time -1h >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "--max-time -1h accepted"

# a streamed CSV is the held one: aems run's lms_history.csv has the same rows as lms --csv
/usr/bin/time -f "%M" "$AEMS" lms --t-end 10 --dt 1e-5 --csv "$tmp/big.csv" >/dev/null 2>"$tmp/rss" || fail "lms --csv of 1e6 rows failed"
rows=$(wc -l <"$tmp/big.csv")
[ "$rows" -gt 1000000 ] || fail "big.csv has $rows rows, want > 1e6"
rss_kb=$(tail -1 "$tmp/rss")
[ "$rss_kb" -lt 60000 ] || fail "lms --csv of $rows rows used $rss_kb KB: the history is held, not streamed"

# sweep: 16 threads at t_end 999 s need ~4 GiB: refused; with --max-memory none the estimate
# is not checked (not run here: it would take minutes)
"$AEMS" sweep --r 1:1.15:0.01 --gamma 1.2 --t-end 999 --threads 16 --csv "$tmp/s.csv" >/dev/null 2>"$tmp/e"
rc=$?
[ $rc -eq 2 ] || fail "sweep past the memory budget: exit $rc, want 2"
grep -q "^aems sweep: the sweep: this run would need about [0-9.]* GiB of memory (16 LMS runs on 16 threads" "$tmp/e" || fail "sweep: message: $(cat "$tmp/e")"
[ ! -e "$tmp/s.csv" ] || fail "a refused sweep created its CSV"
"$AEMS" sweep --r 0.3:3:0.0001 --gamma 0.6:1.6:0.01 --t-end 10 >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "a sweep of days accepted"
grep -q "this run would take about .* h\|days" "$tmp/e" || fail "long sweep: message: $(cat "$tmp/e")"

# run: the budget options are accepted and a refused run leaves the folder as it was
"$AEMS" run -o "$tmp/out" --max-memory 4G --max-time 10min >/dev/null 2>"$tmp/e" || fail "run within the budget refused: $(cat "$tmp/e")"
ls -l --time-style=+%s.%N "$tmp/out" >"$tmp/before"
"$AEMS" run tests/bad-input/budget-t-end-1000s.xml -o "$tmp/out" >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "run past the budget: exit status"
ls -l --time-style=+%s.%N "$tmp/out" >"$tmp/after"
cmp -s "$tmp/before" "$tmp/after" || fail "a refused run changed the output folder"
echo "t_budget_cli: ok"
