#!/bin/sh
# t_doe_cli.sh — `aems doe` without Slurm (issue 15): a Latin hypercube study generated and
# run with `aems doe run --jobs 2` (solver none: LMS and columns only, seconds), its manifest
# and point design files, collect's table, resubmit's array list, and the FILE:LINE errors of
# bad <doe> factors (exit 2, no study folder written).
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_doe_cli: FAIL: $*"; exit 1; }

# the study: a Latin hypercube of 5 points over k1p's wall and rho, no solver
sed -e 's|<doe method="full-factorial" max-parallel="2">|<doe method="latin-hypercube" points="5" seed="7">|' \
    -e 's|<factor quantity="thickness-scale" levels="0.9 1.0 1.1"/>|<factor quantity="thickness" member="k1p" unit="mm" from="1.3" to="1.7"/>|' \
    -e 's|<factor quantity="v0" unit="km/h" levels="36 40"/>|<factor quantity="rho" from="0.2" to="0.3"/>|' \
    -e 's|<solver>calculix</solver>|<solver>none</solver>|' examples/doe-validation.xml > "$tmp/lhs.xml"
cp "$tmp/lhs.xml" "$tmp/lhs0.xml"
"$AEMS" doe "$tmp/lhs.xml" -o "$tmp/s" --quiet > "$tmp/gen.txt" || fail "generate: $(cat "$tmp/gen.txt")"
grep -q "5 points (Latin hypercube, 2 factors)" "$tmp/gen.txt" || fail "generate said: $(cat "$tmp/gen.txt")"
[ "$(tail -n +2 "$tmp/s/doe.csv" | wc -l)" -eq 5 ] || fail "doe.csv rows"
head -n 1 "$tmp/s/doe.csv" | grep -q '^id,folder,state,t_k1p_mm,rho,x1_max_m' || fail "doe.csv header: $(head -n 1 "$tmp/s/doe.csv")"
# each point's design file holds its values (k1p's t in mm, rho) and no <doe>
python3 - "$tmp/s" <<'PY' || fail "point design files"
import csv, sys, xml.etree.ElementTree as ET
d = sys.argv[1]
rows = list(csv.DictReader(open(d + "/doe.csv")))
strata = set()
for r in rows:
    root = ET.parse(f"{d}/{r['folder']}/design.xml").getroot()
    assert root.find("doe") is None
    t = [m.find("t") for m in root.find("columns").findall("member") if m.get("name") == "k1p"][0]
    assert t.get("unit") == "mm" and abs(float(t.text) / float(r["t_k1p_mm"]) - 1) < 1e-9, (t.text, r)
    assert abs(float(root.find("vehicle/rho").text) / float(r["rho"]) - 1) < 1e-9
    strata.add(int((float(r["rho"]) - 0.2) / 0.1 * 5))
assert strata == {0, 1, 2, 3, 4}, strata
PY
# the same seed gives the same study
"$AEMS" doe "$tmp/lhs.xml" -o "$tmp/s2" --quiet >/dev/null || fail "generate again"
cmp -s "$tmp/s/doe.csv" "$tmp/s2/doe.csv" || fail "same seed, another doe.csv"

"$AEMS" doe resubmit "$tmp/s" --dry-run > "$tmp/dry.txt" || fail "resubmit --dry-run"
grep -q -- "--array=0-4 " "$tmp/dry.txt" || fail "resubmit before any run: $(cat "$tmp/dry.txt")"
"$AEMS" doe collect "$tmp/s" > "$tmp/c0.txt"; [ $? -eq 1 ] || fail "collect before the run exits 0"
grep -q "5 points: 0 ok, 0 failed, 5 not run" "$tmp/c0.txt" || fail "collect: $(tail -n 1 "$tmp/c0.txt")"
"$AEMS" doe run "$tmp/s" --jobs 2 2> "$tmp/run.txt" || fail "doe run: $(cat "$tmp/run.txt")"
grep -q "(5/5 done, 0 failed)" "$tmp/run.txt" || fail "progress: $(cat "$tmp/run.txt")"
"$AEMS" doe collect "$tmp/s" > "$tmp/c1.txt" || fail "collect: $(cat "$tmp/c1.txt")"
grep -q "5 points: 5 ok, 0 failed, 0 not run, 0 invalid" "$tmp/c1.txt" || fail "collect: $(tail -n 1 "$tmp/c1.txt")"
"$AEMS" doe resubmit "$tmp/s" --dry-run | grep -q "nothing to submit" || fail "resubmit after all ok"

# the OpenRadioss task where no OpenRadioss is installed: each point fails with why, and
# collect lists them failed with that reason
sed -e 's|<solver>calculix</solver>|<solver>openradioss</solver>|' \
    -e 's|levels="0.9 1.0 1.1"|levels="1.0"|' examples/doe-validation.xml > "$tmp/orad.xml"
"$AEMS" doe "$tmp/orad.xml" -o "$tmp/o" --quiet >/dev/null || fail "generate (openradioss)"
env -u AEMS_OPENRADIOSS PATH=/usr/bin:/bin "$AEMS" doe run "$tmp/o" --jobs 2 2> "$tmp/orun.txt"
[ $? -eq 1 ] || fail "doe run without OpenRadioss: exit not 1"
grep -q "(2/2 done, 2 failed)" "$tmp/orun.txt" || fail "progress: $(cat "$tmp/orun.txt")"
grep -q '"reason":.*OpenRadioss' "$tmp/o/points/0000/status.json" || fail "reason: $(cat "$tmp/o/points/0000/status.json")"
"$AEMS" doe collect "$tmp/o" > "$tmp/oc.txt"; [ $? -eq 1 ] || fail "collect: exit"
grep -q "2 points: 0 ok, 2 failed" "$tmp/oc.txt" || fail "collect: $(tail -n 1 "$tmp/oc.txt")"

# an OpenRadioss point's results as its task writes them (status.json "fe"): collect puts
# them in its table and draws the FE-against-LMS crush scatter
cat > "$tmp/o/points/0001/status.json" <<'JSON'
{"state": "ok", "solver": "openradioss", "slurm_array_job_id": 12, "slurm_array_task_id": 1,
 "fe": {"completed": true, "crush_max_region1_m": 0.561, "crush_max_region2_m": 0.735,
        "energy_region1_J": 11200, "energy_region2_J": 33200, "energy_share_region2": 0.748,
        "crash_mode": "CM1"}}
JSON
"$AEMS" doe collect "$tmp/o" > "$tmp/oc2.txt"; [ $? -eq 1 ] || fail "collect 2: exit"
grep -q "2 points: 1 ok, 1 failed" "$tmp/oc2.txt" || fail "collect 2: $(tail -n 1 "$tmp/oc2.txt")"
/usr/bin/python3 - "$tmp/o" <<'PY' || fail "collect's FE crush"
import csv, sys, xml.etree.ElementTree as ET
d = sys.argv[1]
rows = {r["id"]: r for r in csv.DictReader(open(d + "/collect.csv"))}
assert rows["1"]["fe_crush_region1_m"] == "0.561" and rows["1"]["fe_crush_region2_m"] == "0.735", rows["1"]
assert rows["0"]["fe_crush_region1_m"] == "", rows["0"]
assert rows["1"]["slurm_array_job_id"] == "12"
root = ET.parse(d + "/doe_report.html").getroot()
caps = [c.text for c in root.iter("{http://www.w3.org/1999/xhtml}figcaption")]
assert any("FE crush of region 1 (m) against LMS crush of k1 (m)" in c for c in caps), caps
PY

# bad factors: FILE:LINE at the <factor>, exit 2, nothing written
bad() { # NAME SED-EXPR EXPECTED-SUBSTRING
  sed -e "$2" examples/doe-validation.xml > "$tmp/$1.xml"
  "$AEMS" doe "$tmp/$1.xml" -o "$tmp/out-$1" --quiet 2> "$tmp/$1.err"; rc=$?
  [ $rc -eq 2 ] || fail "$1: exit $rc"
  grep -qF -- "$3" "$tmp/$1.err" || fail "$1: said: $(cat "$tmp/$1.err")"
  [ ! -e "$tmp/out-$1" ] || fail "$1: wrote $tmp/out-$1"
}
line=$(grep -n 'quantity="thickness-scale"' examples/doe-validation.xml | cut -d: -f1)
bad member 's|quantity="thickness-scale"|quantity="thickness" member="k9"|' \
  "$tmp/member.xml:$line: error: element 'factor', attribute 'member': 'k9' is not a <member> of the design"
bad unit 's|quantity="v0" unit="km/h"|quantity="v0" unit="mm"|' "attribute 'unit': 'mm' is not a unit of v0"
bad range 's|levels="36 40"|from="40" to="36"|' "from and to must be numbers with from < to"
bad twice 's|quantity="v0" unit="km/h"|quantity="thickness-scale"|' "thickness-scale is varied twice"
bad quantity 's|quantity="v0"|quantity="mass"|' "error:"
bad lhs 's|method="full-factorial"|method="latin-hypercube"|' "a Latin hypercube needs points="
sed -e '/<doe/,/<\/doe>/d' examples/doe-validation.xml > "$tmp/nodoe.xml"
"$AEMS" doe "$tmp/nodoe.xml" -o "$tmp/out-nodoe" 2> "$tmp/nodoe.err"; [ $? -eq 2 ] || fail "no <doe>: exit"
grep -q "no <doe> element" "$tmp/nodoe.err" || fail "no <doe>: $(cat "$tmp/nodoe.err")"
# generating into a folder that holds a study (or anything) is refused, the folder untouched
# (issue 12 fresh attack: it replaced the points' files and left the old plan's extra points)
ls -lR --time-style=+%s.%N "$tmp/s" > "$tmp/s.before"
"$AEMS" doe "$tmp/lhs0.xml" -o "$tmp/s" --quiet 2> "$tmp/again.err"; rc=$?
[ $rc -eq 2 ] || fail "generate over a study: exit $rc, want 2"
grep -q "the folder exists and is not empty" "$tmp/again.err" || fail "generate over a study: $(cat "$tmp/again.err")"
ls -lR --time-style=+%s.%N "$tmp/s" > "$tmp/s.after"
cmp -s "$tmp/s.before" "$tmp/s.after" || fail "generate over a study changed it"
echo "t_doe_cli: ok"
