#!/bin/sh
# t_run_crush.sh — aems run with the crush model (issue 13): --tuning paper and
# <springs tuning="paper"> give byte-identical files to the default; --tuning crush and
# <springs tuning="crush"> give the same run; design.json/summary.json/report hold the crush
# check, the warnings and the two tunings side by side.
set -u
AEMS=${AEMS:-build/aems}
PY=/usr/bin/python3
[ -x "$PY" ] || { echo "no $PY"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$AEMS" run -o "$tmp/def" >/dev/null || fail "run exit $?"
"$AEMS" run --tuning paper -o "$tmp/pap" >/dev/null || fail "run --tuning paper exit $?"
sed 's/<springs>/<springs tuning="paper">/' examples/paper-validation.xml >"$tmp/paper.xml"
sed 's/<springs>/<springs tuning="crush">/' examples/paper-validation.xml >"$tmp/crush.xml"
grep -q 'tuning="crush"' "$tmp/crush.xml" || fail "example has no <springs>"
"$AEMS" run "$tmp/paper.xml" -o "$tmp/pfile" >/dev/null || fail "run paper.xml exit $?"
for f in $(ls "$tmp/def"); do
  cmp -s "$tmp/def/$f" "$tmp/pap/$f" || fail "$f differs with --tuning paper"
  case "$f" in summary.json|report.*) continue ;; esac # these name the design source
  case "$f" in # the crash decks name the design source too (issue 16's header)
    *.k|*.inp) DECK_SAME_DESIGN=any sh tests/deck_same.sh "$tmp/def/$f" "$tmp/pfile/$f" >/dev/null ||
                 fail "$f differs with <springs tuning=\"paper\">"; continue ;;
  esac
  cmp -s "$tmp/def/$f" "$tmp/pfile/$f" || fail "$f differs with <springs tuning=\"paper\">"
done

"$AEMS" run --tuning crush -o "$tmp/cr" >/dev/null 2>&1
rc=$?; [ "$rc" -eq 1 ] || fail "run --tuning crush exit $rc (the 0.05 mm gauge misses eq. 24: 1)"
"$AEMS" run "$tmp/crush.xml" -o "$tmp/cfile" >/dev/null 2>&1
for f in lms_history.csv design.json aems_crash.k; do
  case "$f" in # the deck's header names the design source (issue 16)
    *.k) DECK_SAME_DESIGN=any sh tests/deck_same.sh "$tmp/cr/$f" "$tmp/cfile/$f" >/dev/null ||
           fail "$f: --tuning crush and tuning=\"crush\" differ"; continue ;;
  esac
  cmp -s "$tmp/cr/$f" "$tmp/cfile/$f" || fail "$f: --tuning crush and tuning=\"crush\" differ"
done
"$PY" - "$tmp/def/summary.json" "$tmp/cr/summary.json" "$tmp/cr/design.json" <<'EOF2' || fail "crush JSON"
import json, sys
p = json.load(open(sys.argv[1])); c = json.load(open(sys.argv[2])); d = json.load(open(sys.argv[3]))
assert p["spring_tunings"]["used"] == "paper" and c["spring_tunings"]["used"] == "crush"
# the side-by-side columns are the same in both runs
for k in ("paper", "crush"):
    a, b = p["spring_tunings"][k], c["spring_tunings"][k]
    assert a["available"] and b["available"]
    assert a["fp_N"] == b["fp_N"] and a["x1_max_m"] == b["x1_max_m"], k
pt, ct = c["spring_tunings"]["paper"], c["spring_tunings"]["crush"]
assert pt["s"] == [3, 3] and ct["s"][0] > 3 and ct["iterations"] >= 2
assert pt["t_m"]["k1p"] == 0.0015  # Table 5 walls in the paper tuning
# the run used the crush springs: its tuning is the crush side's
assert c["tuning"]["fp1_N"] == ct["fp_N"][0] and c["metrics"]["x1_max_m"] == ct["x1_max_m"]
assert c["inputs"]["springs"]["k1"]["s"] == ct["s"][0] if "springs" in c["inputs"] else True
k = d["crush"]
assert k["spring_tuning"] == "crush" and k["crush_tuning"]["converged"] is True
assert len(k["members"]) == 4 and len(k["regions"]) == 2
assert max(k["crush_tuning"]["energy_residual_rel"]) <= 1e-9
kp = p["columns"]["crush"]
assert kp["spring_tuning"] == "paper"
# paper tuning at the LMS closing speeds: region 1's tubes above F̄s,1 by more than 10 %
assert kp["regions"][0]["force_ok"] is False and kp["regions"][1]["force_ok"] is True
assert any("usable stroke" in w for w in kp["warnings"])
EOF2
for t in "Mean crushing force of the members" "Tubes against their LMS springs" \
         "crush tuning side by side" "crush-tuning iterations"; do
  grep -q "$t" "$tmp/cr/report.md" || fail "report.md lacks '$t'"
  grep -q "$t" "$tmp/cr/report.html" || fail "report.html lacks '$t'"
done
"$AEMS" run --tuning bogus -o "$tmp/bad" >"$tmp/out" 2>"$tmp/err"
[ $? -eq 2 ] || fail "run --tuning bogus exit"
grep -q -- "--tuning: 'bogus' is not a tuning: paper or crush" "$tmp/err" || fail "bogus message"
[ ! -e "$tmp/bad" ] || fail "run --tuning bogus created its folder"
# <crush><verdict>: the crush check counts in the verdict (exit 1, report written) only when
# the design file asks; region 1's tubes give 78.67 kN at the run's closing speeds, 17.6 %
# above F̄s,1 = 66.91 kN
sed 's#</aems-design>#<crush><verdict>force</verdict></crush></aems-design>#' \
  examples/paper-validation.xml >"$tmp/force.xml"
"$AEMS" run "$tmp/force.xml" -o "$tmp/force" >"$tmp/out" 2>&1
rc=$?; [ "$rc" -eq 1 ] || fail "run force.xml exit $rc (crush check counts: 1)"
grep -q "verdict: FAIL: crush check: region 1's tubes give Σ n Pm,dyn = 78.67 kN, 17.6 % above F̄s,1 = 66.91 kN (tolerance 10 %)" "$tmp/out" \
  || fail "run force.xml verdict line"
[ -s "$tmp/force/report.html" ] || fail "run force.xml wrote no report"
for f in lms_history.csv aems_crash.k; do
  case "$f" in # the deck's header names the design and the verdict (issue 16): the rest
    *.k) DECK_SAME_DESIGN=any sh tests/deck_same.sh "$tmp/def/$f" "$tmp/force/$f" >/dev/null ||
           fail "$f differs when the crush check counts"; continue ;;
  esac
  cmp -s "$tmp/def/$f" "$tmp/force/$f" || fail "$f differs when the crush check counts"
done
"$AEMS" design "$tmp/force.xml" >/dev/null 2>"$tmp/err"
rc=$?; [ "$rc" -eq 1 ] || fail "design force.xml exit $rc"
grep -q "aems design: verdict FAIL: crush check: region 1" "$tmp/err" || fail "design force.xml message"
sed 's#</aems-design>#<crush><verdict>force</verdict><tolerance unit="%">20</tolerance></crush></aems-design>#' \
  examples/paper-validation.xml >"$tmp/tol.xml"
"$AEMS" run "$tmp/tol.xml" -o "$tmp/tol" >/dev/null 2>&1 || fail "run tol.xml exit $? (20 %: passes)"
"$PY" - "$tmp/tol/summary.json" <<'EOF3' || fail "tol.xml summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["verdict"]["pass"] is True
assert s["inputs"]["crush"] == {"verdict": "force", "tolerance": 0.2, "rate_d_per_s": 6844,
                                "rate_q": 3.91}, s["inputs"]["crush"]
assert s["columns"]["crush"]["tolerance"] == 0.2
EOF3
sed 's#</aems-design>#<crush><verdict>all</verdict><tolerance unit="%">20</tolerance></crush></aems-design>#' \
  examples/paper-validation.xml >"$tmp/all.xml"
"$AEMS" run "$tmp/all.xml" -o "$tmp/all" >"$tmp/out" 2>&1
rc=$?; [ "$rc" -eq 1 ] || fail "run all.xml exit $rc (the usable stroke counts: 1)"
grep -q "verdict: FAIL: crush check: region 1: Lc1 = 350.0 mm exceeds the tubes' usable stroke 255.5 mm" "$tmp/out" \
  || fail "run all.xml verdict line"
exit 0
