#!/bin/sh
# t_olc_outputs.sh — the occupant load criterion in every output (issue 14 item 1) and the
# sled pulse of `aems run` (item 2): olc_g in `aems lms --json` and summary.json's metrics,
# the report line, the sweep CSV column and JSON key, the optional rule 6 (--max-olc-g) and
# its filter class (--olc-cfc); `aems run` writes pulse.k and pulse.csv, byte-identical to
# `aems pulse -o pulse.k --csv pulse.csv` on the same design.
set -u
AEMS=${AEMS:-build/aems}
PY=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_olc_outputs: FAIL: $*"; exit 1; }

# the built-in validation case (V0 10 m/s, t_end 0.2 s): OLC 7.4142 g in aems lms, aems run
# and aems pulse alike (docs/pulse.md)
"$AEMS" lms --json > "$tmp/lms.json" || fail "aems lms --json"
"$AEMS" lms > "$tmp/lms.txt" || fail "aems lms"
grep -q '^  occupant load criterion (OLC, TB 027, CFC 180 pulse) 7.4142 g$' "$tmp/lms.txt" \
  || fail "aems lms summary line: $(grep -i olc "$tmp/lms.txt")"
"$AEMS" run -o "$tmp/run" > /dev/null || fail "aems run"
"$AEMS" pulse -o "$tmp/pulse.k" --csv "$tmp/pulse.csv" > "$tmp/pulse.txt" || fail "aems pulse"
grep -q '^OLC 7.41 g (CFC 180' "$tmp/pulse.txt" || fail "aems pulse OLC: $(cat "$tmp/pulse.txt")"
cmp -s "$tmp/pulse.k" "$tmp/run/pulse.k" || fail "aems run's pulse.k differs from aems pulse's"
cmp -s "$tmp/pulse.csv" "$tmp/run/pulse.csv" || fail "aems run's pulse.csv differs from aems pulse's"
"$PY" - "$tmp/lms.json" "$tmp/run/summary.json" <<'PY' || fail "olc_g in the JSON"
import json, sys
lms = json.load(open(sys.argv[1]))["metrics"]["olc_g"]
s = json.load(open(sys.argv[2]))
run = s["metrics"]["olc_g"]
assert abs(lms - 7.414225) < 1e-5, lms
assert abs(run - lms) < 1e-9 * lms, (run, lms)   # the same LMS run, the same pulse
assert "pulse.k" in s["files"] and "pulse.csv" in s["files"], s["files"]
PY
grep -q '^| occupant load criterion OLC (TB 027, CFC 180) | 7.414 | g |$' "$tmp/run/report.md" \
  || fail "report.md OLC line"
grep -q '^| OLC free flight ends t1 / restraint ends t2 | 50.72 / 196.39 | ms |$' "$tmp/run/report.md" \
  || fail "report.md t1/t2 line"
grep -q 'occupant load criterion OLC (TB 027, CFC 180)' "$tmp/run/report.html" || fail "report.html OLC line"

# the preliminary case (t_end 0.1 s): the occupant travels < 300 mm, no OLC (null, not 0)
"$AEMS" lms --r 1.6 --gamma 1.2 --lc1 0.25 --lc2 0.25 --t-end 0.1 --json > "$tmp/p.json" || fail "lms prelim"
"$PY" -c "import json,sys; assert json.load(open(sys.argv[1]))['metrics']['olc_g'] is None" "$tmp/p.json" \
  || fail "not-reached OLC is not null"

# the sweep at t_end 0.2 s: the CSV column and JSON key agree with aems lms on the same point
"$AEMS" lms --r 1.6 --gamma 1.2 --lc1 0.25 --lc2 0.25 --t-end 0.2 --method taylor --json > "$tmp/p2.json" \
  || fail "lms t_end 0.2"
"$AEMS" sweep --t-end 0.2 --csv "$tmp/s.csv" --json > "$tmp/s.json" || fail "sweep t_end 0.2"
"$PY" - "$tmp/p2.json" "$tmp/s.csv" "$tmp/s.json" <<'PY' || fail "sweep OLC"
import csv, json, sys
one = json.load(open(sys.argv[1]))["metrics"]["olc_g"]
rows = list(csv.DictReader(open(sys.argv[2])))
pt = [r for r in rows if r["r"] == "1.6" and r["gamma"] == "1.2"][0]
assert abs(float(pt["olc_g"]) - one) < 1e-8, (pt["olc_g"], one)
assert abs(one - 13.91101) < 1e-4, one
s = json.load(open(sys.argv[3]))
assert abs(s["chosen"]["metrics"]["olc_g"] - one) < 1e-12 and s["rules"]["olc_max_g"] == 0
assert s["rule_fail_count"]["rule6"] == 0
assert abs(s["runner_up"]["metrics"]["olc_g"] - 14.0105) < 1e-3, s["runner_up"]
PY
# rule 6 at 13.95 g keeps the choice (13.91 g) and removes the runner-up (14.01 g)
"$AEMS" sweep --t-end 0.2 --max-olc-g 13.95 --json > "$tmp/s6.json" || fail "sweep --max-olc-g"
"$PY" - "$tmp/s6.json" <<'PY' || fail "rule 6"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["chosen"]["r"] == 1.6 and s["chosen"]["gamma"] == 1.2, s["chosen"]
assert s["runner_up"] is None and s["feasible"] == 1, (s["runner_up"], s["feasible"])
assert s["rule_fail_count"]["rule6"] == 127, s["rule_fail_count"]
PY
# on the CFC 60 pulse the OLC of a smooth LMS pulse moves little (< 1 %)
"$AEMS" sweep --t-end 0.2 --r 1.6 --gamma 1.2 --olc-cfc 60 --json > "$tmp/s60.json" || fail "--olc-cfc 60"
"$PY" -c "import json,sys; v=json.load(open(sys.argv[1]))['chosen']['metrics']['olc_g']; assert abs(v-13.911)/13.911 < 0.01 and v != 13.911010029524386, v" "$tmp/s60.json" \
  || fail "--olc-cfc 60 value"
for opt in "--olc-cfc 100" "--max-olc-g -1" "--max-olc-g x"; do
  # shellcheck disable=SC2086
  "$AEMS" sweep --r 1.6 --gamma 1.2 $opt > /dev/null 2> "$tmp/err.txt"; rc=$?
  [ $rc -eq 2 ] || fail "$opt: exit $rc"
done
echo "t_olc_outputs: ok"
