#!/bin/sh
# t_fe_cli.sh — `aems fe DIR` on the real OpenRadioss run of tests/data/fe/validation-h20
# laid over the LMS of `aems run` (the same built-in validation design), read back with
# /usr/bin/python3: fe.json's solver block, regions (FE values hand-read from the run's CSV,
# see tests/test_feresults.c; LMS values those of summary.json), energy shares, crash modes,
# fe_history.csv and fe_report.html (XHTML with the four plots). Then the refusals: a folder
# without results (exit 2, existing outputs untouched), `--run` where no OpenRadioss can be
# found (exit 3, the three ways of finding it named), a bad --openradioss (exit 3).
set -u
AEMS=${AEMS:-build/aems}
PY=/usr/bin/python3
DATA=tests/data/fe/validation-h20
tmp=$(mktemp -d /tmp/aems-fe-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_fe_cli: FAIL: $*"; exit 1; }

"$AEMS" run -o "$tmp/out" >/dev/null || fail "aems run failed"
for f in aems_crash.k aems_crashT01 aems_crashT01_TITLES aems_crash_0000.out aems_crash_0001.out; do
  cp "$DATA/$f" "$tmp/out/$f" || fail "copy $f"
done
"$AEMS" fe "$tmp/out" >"$tmp/fe.txt" 2>"$tmp/fe.err"; rc=$?
cat "$tmp/fe.txt"
[ "$rc" -eq 0 ] || { cat "$tmp/fe.err"; fail "aems fe exited $rc"; }
for f in fe.json fe_history.csv fe_report.html; do
  [ -s "$tmp/out/$f" ] || fail "no $f"
done
grep -q '^crash mode  *CM2  *CM1$' "$tmp/fe.txt" || fail "crash mode line is not FE CM2, LMS CM1"
grep -q '^  Engine wall time: 9.28 s per simulated ms (1856.00 s for 200 ms)$' "$tmp/fe.txt" ||
  fail "no wall time per simulated ms line"
$PY - "$tmp/out" <<'PYEOF' || fail "fe.json values"
import csv, json, sys, xml.dom.minidom
d = sys.argv[1]
j = json.load(open(d + "/fe.json"))
s = json.load(open(d + "/summary.json"))
def close(got, want, tol, what):
    if got is None or abs(got - want) > tol:
        raise SystemExit("%s: got %r, want %r (tol %g)" % (what, got, want, tol))
sv = j["solver"]
assert sv["name"] == "OpenRadioss" and sv["completed"] is True, sv
assert sv["starter_errors"] == 0 and sv["starter_warnings"] == 5, sv
close(sv["wall_s"], 4.43 + 1856.0, 1e-9, "wall_s")
assert sv["cycles"] == 162625
# cost (issue 16 item 5), hand-read in aems_crash_0001.out: "ELAPSED TIME     =       1856.00 s"
# and the last cycle line "162600   200.0 ..." (ms): 1856.00 / 200.0 = 9.28 s per simulated ms
close(sv["engine_t_end_s"], 0.2, 1e-12, "engine_t_end_s")
close(sv["wall_s_per_ms"], 9.28, 1e-12, "wall_s_per_ms")
r1, r2 = j["regions"]
assert r1["region"] == 1 and r2["region"] == 2
# FE: hand-read from the run's CSV (tests/test_feresults.c)
close(r1["crush_max_m_fe"], 0.5611146, 1e-6, "region 1 crush FE")
close(r2["crush_max_m_fe"], 0.7339074, 1e-6, "region 2 crush FE")
close(r1["energy_J_fe"], 11226.523, 5e-3, "region 1 energy FE")
close(r2["energy_J_fe"], 33175.57, 5e-2, "region 2 energy FE")
close(r1["mean_force_N_fe"], 11226.523 / 0.5611146, 0.5, "region 1 mean force FE")
# LMS: what aems run wrote (the README's 159 mm / 10.9 kJ, 750 mm / 37.7 kJ)
m = s["metrics"]
close(r1["crush_max_m_lms"], m["d1_max_m"], 0, "region 1 crush LMS")
close(r2["crush_max_m_lms"], m["d2_max_m"], 0, "region 2 crush LMS")
close(r1["energy_J_lms"], m["absorbed1_J"], 0, "region 1 energy LMS")
close(r2["energy_J_lms"], m["absorbed2_J"], 0, "region 2 energy LMS")
close(r1["crush_max_m_lms"], 0.1593, 1e-4, "LMS d1 max")
close(r2["energy_J_lms"], 37722, 1, "LMS region 2 energy")
close(j["energy_share_region2_fe"], 33175.57 / (33175.57 + 11226.523), 1e-6, "share FE")
close(j["energy_share_region2_lms"], m["absorbed2_J"] / (m["absorbed1_J"] + m["absorbed2_J"]), 1e-12, "share LMS")
assert j["crash_mode_fe"] == "CM2" and j["crash_mode_lms"] == "CM1", (j["crash_mode_fe"], j["crash_mode_lms"])
assert j["body_reached_wall_fe"] is True
close(j["wall_force_peak_N_fe"], 7669474, 1.0, "wall force peak")
close(j["body_travel_max_m_lms"], m["x1_max_m"], 0, "x1 max LMS")
q = {x["quantity"]: x for x in j["differences"]}
close(q["region 1 crush max"]["fe_minus_lms"], 561.1146 - m["d1_max_m"] * 1e3, 1e-3, "diff crush 1")
rows = list(csv.DictReader(open(d + "/fe_history.csv")))
assert len(rows) == 1000, len(rows)
close(max(float(r["crush1_m"]) for r in rows), 0.5611146, 1e-6, "history crush1")
close(float(rows[-1]["e2_J"]), 33175.57, 5e-2, "history e2")
close(max(float(r["crush2_lms_m"]) for r in rows), m["d2_max_m"], 1e-6, "history LMS crush2 max")
doc = xml.dom.minidom.parse(d + "/fe_report.html")
ids = [e.getAttribute("id") for e in doc.getElementsByTagName("svg")]
for want in ("plot-fe-crush", "plot-fe-energy", "plot-fe-wall", "plot-fe-decel"):
    assert want in ids, (want, ids)
tabs = [e.getAttribute("id") for e in doc.getElementsByTagName("table")]
assert "table-fe-diff" in tabs and "table-fe-solver" in tabs, tabs
PYEOF

# a folder without a deck or time history: exit 2, nothing written, fe.json of before intact
mkdir "$tmp/empty"
echo keep > "$tmp/empty/fe.json"
"$AEMS" fe "$tmp/empty" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] || fail "empty folder: exit $rc, want 2"
grep -q 'aems_crash.k' "$tmp/err" || fail "empty folder: message does not name the deck"
[ "$(cat "$tmp/empty/fe.json")" = keep ] || fail "empty folder: fe.json was touched"
cp "$DATA/aems_crash.k" "$tmp/empty/"
"$AEMS" fe "$tmp/empty" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 2 ] || fail "no time history: exit $rc, want 2"
grep -q 'aems_crashT01' "$tmp/err" || fail "no time history: message does not name the T01"

# --run without any OpenRadioss: exit 3 and the ways to give one
PATH=/nonexistent-bin:/usr/bin:/bin AEMS_OPENRADIOSS= "$AEMS" fe "$tmp/out" --run 2>"$tmp/err"; rc=$?
[ "$rc" -eq 3 ] || fail "--run without a solver: exit $rc, want 3"
for w in --openradioss AEMS_OPENRADIOSS starter_linux64_gf PATH; do
  grep -q -- "$w" "$tmp/err" || { cat "$tmp/err"; fail "--run refusal does not mention $w"; }
done
"$AEMS" fe "$tmp/out" --run --openradioss "$tmp/nowhere" 2>"$tmp/err"; rc=$?
[ "$rc" -eq 3 ] || fail "--openradioss nowhere: exit $rc, want 3"
grep -q 'not an OpenRadioss install' "$tmp/err" || fail "--openradioss nowhere: message"
"$AEMS" fe --help | grep -q -- '--openradioss DIR' || fail "--help lacks --openradioss"
"$AEMS" fe "$tmp/out" --bogus 2>/dev/null; [ $? -eq 2 ] || fail "unknown option: exit, want 2"
echo "t_fe_cli: ok"
