#!/bin/sh
# t_run_outputs.sh — `aems run`: the outputs exist, the built-in default equals
# examples/paper-validation.xml (identical lms_history.csv and design.json, and decks),
# a re-run is byte-identical, no staging folder is left, the report path is printed.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_run_outputs: FAIL: $*" >&2; exit 1; }

"$AEMS" run -o "$tmp/a" >"$tmp/a.out" 2>"$tmp/a.err"
rc=$?
[ $rc -eq 0 ] || { cat "$tmp/a.err"; fail "aems run (built-in) exited $rc"; }
grep -q "report: $tmp/a/report.html" "$tmp/a.out" || fail "the report path is not printed"
for f in summary.json design.json report.html report.md; do
  [ -s "$tmp/a/$f" ] || fail "$f missing or empty"
done
# the simulation writes lms_history.csv when it is in the build
if grep -q '"stage": "simulate",' "$tmp/a/summary.json" &&
   /usr/bin/python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); sys.exit(0 if [x for x in s["stages"] if x["stage"]=="simulate"][0]["state"]=="done" else 1)' "$tmp/a/summary.json"; then
  [ -s "$tmp/a/lms_history.csv" ] || fail "simulate done but lms_history.csv missing"
  head -n 1 "$tmp/a/lms_history.csv" | grep -q '^t_s,x1_m,x2_m' || fail "lms_history.csv header"
fi
ls -a "$tmp/a" | grep -q '^\.aems-staging' && fail "a staging folder was left behind"
ls -a "$tmp/a" | grep -q '\.tmp' && fail "a temporary file was left behind"

# the same design from the example file
"$AEMS" run examples/paper-validation.xml -o "$tmp/b" >"$tmp/b.out" 2>"$tmp/b.err"
rc=$?
[ $rc -eq 0 ] || { cat "$tmp/b.err"; fail "aems run examples/paper-validation.xml exited $rc"; }
cmp "$tmp/a/design.json" "$tmp/b/design.json" || fail "design.json differs between built-in and example"
if [ -f "$tmp/a/lms_history.csv" ]; then
  cmp "$tmp/a/lms_history.csv" "$tmp/b/lms_history.csv" || fail "lms_history.csv differs"
fi
for f in "$tmp"/a/*.k "$tmp"/a/*.inp "$tmp"/a/*.vtu; do
  [ -f "$f" ] || continue
  # the same but for the provenance lines (design source "built-in" vs the example's path,
  # tests/deck_same.sh); the .vtu holds none
  DECK_SAME_DESIGN=any sh tests/deck_same.sh "$f" "$tmp/b/$(basename "$f")" ||
    fail "$(basename "$f") differs between built-in and example"
done

# the design.json holds the paper's Table 5 verdict: 0.739 vs 0.743, -0.6 %, pass
/usr/bin/python3 - "$tmp/a/design.json" <<'PY' || fail "design.json values"
import json, sys
d = json.load(open(sys.argv[1]))
m = d["matching"]
assert abs(m["pcr2_over_pcr1"] - 0.73858) < 5e-5, m["pcr2_over_pcr1"]
assert abs(m["fp2_over_fp1"] - 0.742989) < 5e-6, m["fp2_over_fp1"]
assert abs(100 * m["deviation"] + 0.59) < 0.01, m["deviation"]
assert m["pass"] is True
names = [x["name"] for x in d["members"]]
assert names == ["k1p", "k1ppp", "k2p", "k2pp"], names
assert abs(d["members"][0]["pcr_N"] - 1.29495e5) < 1.0, d["members"][0]["pcr_N"]
PY

# re-running gives byte-identical files (the same folder, replaced in place)
"$AEMS" run -o "$tmp/a" >/dev/null 2>&1 || fail "second run failed"
"$AEMS" run -o "$tmp/c" >/dev/null 2>&1 || fail "third run failed"
n=0
for f in "$tmp"/a/*; do
  cmp "$f" "$tmp/c/$(basename "$f")" || fail "$(basename "$f") differs between two runs"
  n=$((n + 1))
done
[ "$(ls "$tmp/c" | wc -l)" -eq "$n" ] || fail "the two runs wrote different file sets"
# summary.json lists exactly the files written
/usr/bin/python3 - "$tmp/a" <<'PY' || fail "summary.json files list"
import json, os, sys
d = sys.argv[1]
s = json.load(open(os.path.join(d, "summary.json")))
assert sorted(s["files"]) == sorted(os.listdir(d)), (s["files"], os.listdir(d))
assert s["inputs"]["vehicle"]["m1_kg"] == 820
assert s["inputs"]["springs"]["k2"]["lc_m"] == 0.75
assert s["tuning"]["fp1_N"] > 2.007e5 and s["tuning"]["fp1_N"] < 2.008e5
PY
echo "t_run_outputs: ok ($n files, identical across runs and with the example)"
