#!/bin/sh
# t_crush_cli.sh — `aems crush` (issue 13 item 2): the JSON keys and values for the paper's
# Table 5 member and an A&J 1986 test, the summary, --help from the option table, and every
# bad input exiting 2 with a message naming the option and nothing on stdout.
set -u
AEMS=${AEMS:-build/aems}
PY=/usr/bin/python3
[ -x "$PY" ] || { echo "no $PY"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. Table 5's k1p (90 x 150 x 1.5 mm, su 300 MPa) at 10 m/s, length 350 mm.
"$AEMS" crush --b 0.09 --h 0.15 --t 1.5e-3 --su 300e6 --sy 180e6 --v 10 --l 0.35 --json \
  >"$tmp/k1p.json" || fail "crush --json exit $?"
"$PY" - "$tmp/k1p.json" <<'EOF' || fail "k1p JSON"
import json, sys
d = json.load(open(sys.argv[1]))
for k in ["mode", "pm_static_N", "pm_dynamic_N", "fold_half_wavelength_m", "strain_rate_per_s",
          "flow_stress_Pa", "effective_crush_ratio", "usable_stroke_m", "c_over_t",
          "extrapolated", "rate_factor"]:
    assert k in d, k
assert d["mode"] == "symmetric" and d["mode_forced"] is False
assert round(d["pm_static_N"] / 1e3, 2) == 37.97, d["pm_static_N"]
assert round(d["pm_dynamic_N"] / d["pm_static_N"], 3) == 1.244
assert abs(d["strain_rate_per_s"] - 27.5) < 1e-12
assert d["flow_stress_Pa"] == 300e6 and d["effective_crush_ratio"] == 0.73
assert abs(d["usable_stroke_m"] - 0.2555) < 1e-12
assert round(d["fold_half_wavelength_m"] * 1e3, 2) == 27.57
assert d["c_over_t"] == 80 and d["extrapolated"] is True
EOF

# 2. A&J 1986 A9 (square, c 8.76 mm, t 1.25 mm, 502.9 MPa): extensional by the rule, 18.58 kN;
# V = 0 (the default) gives the static force; forcing symmetric changes the force.
"$AEMS" crush --b 8.76e-3 --h 8.76e-3 --t 1.25e-3 --su 502.9e6 --json >"$tmp/a9.json" \
  || fail "A9 exit $?"
"$AEMS" crush --b 8.76e-3 --h 8.76e-3 --t 1.25e-3 --su 502.9e6 --mode symmetric --json \
  >"$tmp/a9s.json" || fail "A9 symmetric exit $?"
"$PY" - "$tmp/a9.json" "$tmp/a9s.json" <<'EOF' || fail "A9 JSON"
import json, sys
d = json.load(open(sys.argv[1])); s = json.load(open(sys.argv[2]))
assert d["mode"] == "extensional", d["mode"]
assert round(d["pm_static_N"] / 1e3, 2) == 18.58, d["pm_static_N"]
assert d["pm_dynamic_N"] == d["pm_static_N"] and d["strain_rate_per_s"] == 0
assert d["usable_stroke_m"] is None
assert s["mode"] == "symmetric" and s["mode_forced"] is True
assert s["pm_static_N"] > d["pm_static_N"]
EOF

# 3. --flow mean, --rate: the flow stress and the rate law follow.
"$AEMS" crush --b 0.09 --h 0.15 --t 1e-3 --su 300e6 --sy 180e6 --flow mean --v 10 \
  --rate 40.4,5 --json >"$tmp/mean.json" || fail "flow mean exit $?"
"$PY" - "$tmp/mean.json" <<'EOF' || fail "flow mean JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["flow_stress_Pa"] == 240e6
assert abs(d["rate_factor"] - (1 + (0.33 * 10 / 0.12 / 40.4) ** 0.2)) < 1e-12
assert d["input"]["rate_d_per_s"] == 40.4 and d["input"]["rate_q"] == 5
EOF

# 4. The readable summary and --help (every option of the table listed).
"$AEMS" crush --b 0.09 --h 0.15 --t 1.5e-3 --su 300e6 --v 10 >"$tmp/sum.txt" || fail "summary"
grep -q "Pm static 37.9703 kN" "$tmp/sum.txt" || fail "summary: $(cat "$tmp/sum.txt")"
grep -q "extrapolated" "$tmp/sum.txt" || fail "summary does not say extrapolated"
"$AEMS" crush --help >"$tmp/help.txt" || fail "--help exit $?"
for o in --b --h --t --su --sy --l --e --v --rate --mode --flow --json --help; do
  grep -qE -- "(  |, )$o( |\$)" "$tmp/help.txt" || fail "--help lacks $o"
done

# 5. Bad input: exit 2, the option named on stderr, nothing on stdout.
ok="--b 0.09 --h 0.15 --t 1e-3 --su 300e6"
bad() {
  want=$1; shift
  "$AEMS" crush "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] || fail "crush $* exit $rc, want 2"
  [ ! -s "$tmp/out" ] || fail "crush $*: stdout not empty"
  grep -q -- "$want" "$tmp/err" || fail "crush $*: stderr '$(cat "$tmp/err")' lacks '$want'"
}
bad "--t: 0.045 m must be below min(b, h)/2" --b 0.09 --h 0.15 --t 0.045 --su 300e6
bad "--t: 0.08 m must be below" --b 0.09 --h 0.15 --t 0.08 --su 300e6
bad "--b: -0.09 must be a finite number > 0" --b -0.09 --h 0.15 --t 1e-3 --su 300e6
bad "--t: 'nan' is not a finite number" --b 0.09 --h 0.15 --t nan --su 300e6
bad "--h: 'x' is not a finite number" --b 0.09 --h x --t 1e-3 --su 300e6
bad "--su: 1.5e+08 Pa is below sy = 1.8e+08 Pa" $ok --su 150e6 --sy 180e6
bad "--mode: 'diamond' is not auto, symmetric, mixed or extensional" $ok --mode diamond
bad "--flow: 'tensile' is not ultimate, mean or yield" $ok --flow tensile
bad "--sy: flow stress 'yield' needs the yield stress" $ok --flow yield
bad "--v: -3 must be a finite number >= 0" $ok --v -3
bad "--rate: '6844' is not D,Q" $ok --rate 6844
bad "--rate D: 0 must be a finite number > 0" $ok --rate 0,3.91
bad "--su is required" --b 0.09 --h 0.15 --t 1e-3
bad "unknown option '--width'" $ok --width 3
bad "--v: missing value" $ok --v
bad "unexpected argument 'extra'" $ok extra
# 6. aems design: the crush table and JSON of the paper tuning (spec §1 region sums), and the
# crush tuning (energy identity, iterations, springs = the tubes' envelopes).
"$AEMS" design --json >"$tmp/dp.json" || fail "design --json exit $?"
"$AEMS" design --tuning paper --json >"$tmp/dp2.json" || fail "design --tuning paper exit $?"
cmp -s "$tmp/dp.json" "$tmp/dp2.json" || fail "--tuning paper differs from the default"
"$AEMS" design --tuning crush --json >"$tmp/dc.json" 2>"$tmp/dc.err"
rc=$?; [ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || fail "design --tuning crush exit $rc"
"$PY" - "$tmp/dp.json" "$tmp/dc.json" <<'EOF2' || fail "design crush JSON"
import json, sys
p = json.load(open(sys.argv[1])); c = json.load(open(sys.argv[2]))
assert p["tuning"] == "paper" and c["tuning"] == "crush"
k = p["crush"]
pm = [m["pm_static_N"] for m in k["members"]]
assert [round(x / 1e3, 2) for x in pm] == [37.97, 26.18, 19.32, 19.32], pm
r1, r2 = k["regions"]
assert round(r1["sum_pm_dynamic_N"] / 1e3, 1) == 79.8 and round(r2["sum_pm_dynamic_N"] / 1e3, 1) == 48.1
assert round(r1["fs_N"] / 1e3, 1) == 66.9 and round(r2["fs_N"] / 1e3, 1) == 49.7
assert r1["force_ok"] is False and r2["force_ok"] is True
assert r1["stroke_ok"] is False and abs(r1["usable_stroke_m"] - 0.2555) < 1e-12
assert any("region 1: tubes' Pm,dyn 79.79 kN above" in w for w in k["warnings"]), k["warnings"]
for m in k["members"]:
    for key in ["mode", "pm_static_N", "pm_dynamic_N", "fold_half_wavelength_m", "pcr_over_pm"]:
        assert key in m, key
ct = c["crush_tuning"]
assert ct["converged"] is True and 2 <= ct["iterations"] < 30, ct
assert max(ct["energy_residual_rel"]) <= 1e-9
for j, r in enumerate(c["crush"]["regions"]):
    # exact walls: the spring is the envelope of the sized tubes
    s = ct["s"][j]
    assert abs(r["fp_N"] / r["fs_N"] - s) < 1e-9 * s
    assert abs(r["closing_speed_m_per_s"] - ct["closing_speeds_m_per_s"][j]) == 0
EOF2
"$AEMS" design --tuning crush >"$tmp/dc.txt" 2>"$tmp/dc.err"
grep -q "crush tuning: [0-9]* iteration(s), closing speeds" "$tmp/dc.txt" || fail "design table: no tuning line"
grep -q "^region 1 (V " "$tmp/dc.txt" || fail "design table: no region line"

# 7. aems lms --tuning crush: the tuned springs are used; paper is the default, unchanged.
"$AEMS" lms --json >"$tmp/lp.json" || fail "lms exit $?"
"$AEMS" lms --tuning crush --json >"$tmp/lc.json" || fail "lms --tuning crush exit $?"
"$PY" - "$tmp/lp.json" "$tmp/lc.json" "$tmp/dc.json" <<'EOF2' || fail "lms crush JSON"
import json, sys
p = json.load(open(sys.argv[1])); c = json.load(open(sys.argv[2])); d = json.load(open(sys.argv[3]))
assert p["spring_tuning"] == "paper" and c["spring_tuning"] == "crush"
assert p["case"]["k1"]["s"] == 3 and p["case"]["k2"]["s"] == 3
assert c["case"]["k1"]["s"] == c["crush_tuning"]["s"][0] == d["crush_tuning"]["s"][0]
assert c["tuning"]["fp1_N"] == d["targets"]["fp1_N"]
for j in (1, 2):
    e = c["tuning"]["e%d_J" % j]; fs = c["tuning"]["fs%d_N" % j]; fp = c["tuning"]["fp%d_N" % j]
    k = c["case"]["k%d" % j]
    assert abs(0.5 * k["lc_m"] * (k["q"] * (fp - fs) + (2 - k["p"]) * fs) / e - 1) < 1e-9
EOF2
"$AEMS" lms --tuning bogus >"$tmp/out" 2>"$tmp/err"; [ $? -eq 2 ] || fail "lms --tuning bogus exit"
grep -q -- "--tuning: 'bogus' is not a tuning" "$tmp/err" || fail "lms --tuning bogus message"
"$AEMS" design --tuning bogus >"$tmp/out" 2>"$tmp/err"; [ $? -eq 2 ] || fail "design --tuning bogus exit"
[ ! -s "$tmp/out" ] || fail "design --tuning bogus: stdout not empty"
# 8. aems sweep --tuning crush: a point's springs are the tubes' envelopes, the same run as
# aems lms --tuning crush of that case (same integrator); the paper sweep is unchanged.
"$AEMS" sweep --tuning crush --r 1.6 --gamma 1.2 --lc1 0.35 --lc2 0.75 --t-end 0.2 \
  --method adams --json >"$tmp/sc.json" || fail "sweep --tuning crush exit $?"
"$AEMS" sweep --r 1.6 --gamma 1.2 --lc1 0.35 --lc2 0.75 --t-end 0.2 --method adams --json \
  >"$tmp/sp.json" || fail "sweep exit $?"
"$AEMS" sweep --tuning paper --r 1.6 --gamma 1.2 --lc1 0.35 --lc2 0.75 --t-end 0.2 \
  --method adams --json >"$tmp/sp2.json" || fail "sweep --tuning paper exit $?"
cmp -s "$tmp/sp.json" "$tmp/sp2.json" || fail "sweep --tuning paper differs from the default"
"$PY" - "$tmp/sc.json" "$tmp/sp.json" "$tmp/lc.json" "$tmp/lp.json" <<'EOF2' || fail "sweep crush JSON"
import json, sys
sc, sp, lc, lp = (json.load(open(f)) for f in sys.argv[1:5])
c, p = sc["chosen"], sp["chosen"]
assert c["metrics"] == lc["metrics"], (c["metrics"], lc["metrics"])
assert c["fp1_N"] == lc["tuning"]["fp1_N"] and c["fp2_N"] == lc["tuning"]["fp2_N"]
assert p["metrics"]["x1_max_m"] == lp["metrics"]["x1_max_m"] and p["fp1_N"] == lp["tuning"]["fp1_N"]
EOF2
"$AEMS" sweep --tuning nope >"$tmp/out" 2>"$tmp/err"; [ $? -eq 2 ] || fail "sweep --tuning nope exit"
# past the ceilings of the design file's quantities the laws give inf (issue 12 fresh
# attack: --b 1e300 printed H inf, --v 1e308 a dynamic force of inf kN, exit 0); a hex
# number is not decimal (--b 0x10 was read as 16 m)
for args in "--b 1e300 --h 0.15" "--b 0.09 --h 0.15 --v 1e308" "--b 0x10 --h 0.15"; do
    "$AEMS" crush $args --t 1e-3 --su 4e8 >"$tmp/out" 2>"$tmp/err"
    [ $? -eq 2 ] || fail "crush $args: exit status (want 2): $(cat "$tmp/err")"
    grep -q "too large: at most\|not a finite number" "$tmp/err" || fail "crush $args: said $(cat "$tmp/err")"
done
exit 0
