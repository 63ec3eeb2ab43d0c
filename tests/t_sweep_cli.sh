#!/bin/sh
# t_sweep_cli.sh — `aems sweep` end to end: the Table 2 default grid as JSON (chosen r 1.6,
# gamma 1.2, runner-up r 1.5, mode change at r 1.8), CSV identical for 1 and 2 threads with a
# header with units, bad input (exit 2, existing CSV untouched), no feasible point (exit 1,
# the rule named), --help.
set -u
AEMS=${AEMS:-build/aems}
PY=/usr/bin/python3
[ -x "$AEMS" ] || { echo "no $AEMS"; exit 1; }
[ -x "$PY" ] || { echo "no $PY: skipped"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$AEMS" sweep --help >"$tmp/help" || fail "--help exit $?"
grep -q -- "--max-cfc-g" "$tmp/help" || fail "--help lacks the threshold options"

# 1. the default grid (Table 2), JSON on stdout, CSV beside it; stderr is not a tty: silent
"$AEMS" sweep --json --threads 2 --csv "$tmp/t2.csv" >"$tmp/t2.json" 2>"$tmp/t2.err" \
  || fail "default sweep exit $?: $(cat "$tmp/t2.err")"
[ -s "$tmp/t2.err" ] && fail "stderr not silent without a terminal: $(cat "$tmp/t2.err")"
"$PY" - "$tmp/t2.json" <<'PYEOF' || fail "JSON summary"
import json, sys
d = json.load(open(sys.argv[1]))
c, u = d["chosen"], d["runner_up"]
assert abs(c["r"] - 1.6) < 1e-9 and abs(c["gamma"] - 1.2) < 1e-9, c
assert abs(u["r"] - 1.5) < 1e-9 and abs(u["gamma"] - 1.2) < 1e-9, u
assert abs(c["metrics"]["peak_decel_g"] - 34.93645) < 1e-4, c
assert c["metrics"]["crash_mode"] == "CM1" and c["crash_mode_r_plus_dr"] == 1, c
assert abs(c["cfc60_peak_g"] - 23.4) < 0.05, c
assert d["points"] == 308, d["points"]
assert 2 <= d["feasible"] < 308, d["feasible"]
mc = {round(m["gamma"], 6): m["r_first_cm2"] for m in d["mode_change"]}
assert len(mc) == 11 and abs(mc[1.0] - 1.8) < 1e-9 and abs(mc[1.2] - 1.8) < 1e-9, mc
assert "runner-up r 1.5, gamma 1.2" in d["reason"], d["reason"]
PYEOF

# 2. CSV: header with units, one row per point, identical on 1 thread
head -n 1 "$tmp/t2.csv" | grep -q "^index,r,gamma,rho,v0_m_per_s,.*peak_decel_g,.*cfc60_peak_g,clip3ms_g,olc_g,x1_max_m" \
  || fail "CSV header: $(head -n 1 "$tmp/t2.csv")"
[ "$(wc -l <"$tmp/t2.csv")" -eq 309 ] || fail "CSV has $(wc -l <"$tmp/t2.csv") lines, want 309"
"$AEMS" sweep --threads 1 --csv "$tmp/t1.csv" >"$tmp/t1.out" || fail "1-thread sweep exit $?"
cmp -s "$tmp/t1.csv" "$tmp/t2.csv" || fail "CSV differs between 1 and 2 threads"
grep -q "^chosen     r 1.6, gamma 1.2" "$tmp/t1.out" || fail "text summary: $(head -n 3 "$tmp/t1.out")"
grep -q "crash-mode map" "$tmp/t1.out" || fail "no crash-mode map in the text output"

# 3. bad input: exit 2, message names the option, the existing CSV is untouched
cp "$tmp/t1.csv" "$tmp/keep.csv"
"$AEMS" sweep --r 1:0:0.1 --csv "$tmp/t1.csv" >/dev/null 2>"$tmp/bad.err"
rc=$?
[ "$rc" -eq 2 ] || fail "bad --r: exit $rc, want 2"
grep -q -- "--r: range 1:0:0.1: B must be >= A" "$tmp/bad.err" || fail "bad --r message: $(cat "$tmp/bad.err")"
cmp -s "$tmp/t1.csv" "$tmp/keep.csv" || fail "bad input touched the CSV"
"$AEMS" sweep --gamma 1.2 --m1 -5 >/dev/null 2>"$tmp/bad2.err"
[ $? -eq 2 ] || fail "--m1 -5 accepted"
grep -q "m1" "$tmp/bad2.err" || fail "--m1 message: $(cat "$tmp/bad2.err")"
"$AEMS" sweep --bogus >/dev/null 2>&1
[ $? -eq 2 ] || fail "unknown option accepted"

# a CSV path that cannot be written is refused before the runs (exit 2, path named)
"$AEMS" sweep --r 1.6 --gamma 1.2 --csv "$tmp/no/such/dir/x.csv" >/dev/null 2>"$tmp/path.err"
rc=$?
[ "$rc" -eq 2 ] || fail "unwritable --csv: exit $rc, want 2"
grep -q "no/such/dir/x.csv" "$tmp/path.err" || fail "unwritable --csv message: $(cat "$tmp/path.err")"
# a sweep that fails its configuration leaves the existing CSV as it was, and no temporary
"$AEMS" sweep --gamma 1.2 --max-cfc-g -3 --csv "$tmp/t1.csv" >/dev/null 2>&1
[ $? -eq 2 ] || fail "--max-cfc-g -3 accepted"
cmp -s "$tmp/t1.csv" "$tmp/keep.csv" || fail "a failed sweep touched the CSV"
ls -a "$tmp" | grep -q "\.tmp" && fail "temporary file left behind: $(ls -a "$tmp")"

# --method: CVODE gives the same choice as the default Taylor series; a bad name is refused
"$AEMS" sweep --r 1.4:1.7:0.1 --gamma 1.1,1.2 --method adams --json >"$tmp/ad.json" 2>/dev/null || fail "--method adams"
"$AEMS" sweep --r 1.4:1.7:0.1 --gamma 1.1,1.2 --json >"$tmp/ty.json" 2>/dev/null || fail "default method"
"$PY" -c "import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); assert (a['chosen']['r'], a['chosen']['gamma']) == (b['chosen']['r'], b['chosen']['gamma']) == (1.6, 1.2), (a['chosen'], b['chosen']); assert abs(a['chosen']['cfc60_peak_g'] - b['chosen']['cfc60_peak_g']) < 1e-3" "$tmp/ad.json" "$tmp/ty.json" \
  || fail "adams and taylor sweeps differ"
"$AEMS" sweep --method euler >/dev/null 2>"$tmp/m.err"
[ $? -eq 2 ] && grep -q "'euler' is not a method" "$tmp/m.err" || fail "--method euler: $(cat "$tmp/m.err")"

# 4. nothing feasible: exit 1 and the rule that removed the most points is named
"$AEMS" sweep --r 1.4:1.6:0.1 --gamma 1.2 --max-cfc-g 5 --json >"$tmp/none.json" 2>"$tmp/none.err"
rc=$?
[ "$rc" -eq 1 ] || fail "infeasible sweep: exit $rc, want 1"
grep -q "no feasible point among 3: rule 5: CFC 60 peak payload deceleration <= 5 g removed the most (3 points)" "$tmp/none.err" \
  || fail "infeasible message: $(cat "$tmp/none.err")"
"$PY" -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['chosen'] is None and d['feasible'] == 0" "$tmp/none.json" \
  || fail "infeasible JSON"
exit 0
