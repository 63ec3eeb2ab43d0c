#!/bin/sh
# t_run_sweep.sh — `aems run examples/paper-preliminary.xml`: the sweep over the paper's
# Table 2 grid chooses r = 1.6, gamma = 1.2 (spec "Choosing r and gamma"), sweep.csv is
# written with one row per point, the chosen case is simulated (x1_max 0.3692526 m, spec
# reference row gamma 1.2, r 1.6, e 0.5), and two runs are byte-identical.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_run_sweep: FAIL: $*" >&2; exit 1; }
"$AEMS" run examples/paper-preliminary.xml -o "$tmp/a" >"$tmp/out" 2>"$tmp/err"
rc=$?
[ $rc -le 1 ] || { cat "$tmp/err"; fail "exit $rc"; }
state=$(/usr/bin/python3 -c 'import json,sys; print([x["state"] for x in json.load(open(sys.argv[1]))["stages"] if x["stage"]=="sweep"][0])' "$tmp/a/summary.json")
if [ "$state" = "missing" ]; then
  echo "t_run_sweep: the sweep stage is not in this build"; exit 77
fi
[ "$state" = "done" ] || fail "sweep state $state"
[ -s "$tmp/a/sweep.csv" ] || fail "sweep.csv missing"
rows=$(($(wc -l <"$tmp/a/sweep.csv") - 1))
[ "$rows" -eq 308 ] || fail "sweep.csv has $rows rows, want 28 x 11 = 308"
/usr/bin/python3 - "$tmp/a/summary.json" <<'PY' || fail "summary values"
import json, sys
s = json.load(open(sys.argv[1]))
e = s["inputs"]["energy"]
assert (e["r"], e["gamma"]) == (1.6, 1.2), e
m = s["metrics"]
assert abs(m["x1_max_m"] - 0.3692526) < 1e-5, m["x1_max_m"]
assert abs(m["peak_decel_g"] - 34.93645) < 1e-3, m["peak_decel_g"]
assert m["crash_mode"] == "CM1"
# spec: "For gamma = 1.2, r = 1.6 the filtered peak is about 23.4 g"; the sweep's own value
assert abs(m["peak_decel_cfc_g"] - 23.4) < 0.05, m["peak_decel_cfc_g"]
ch = s["sweep"]["chosen"]
# the sweep point (Taylor series) and the chosen case's own run (CVODE) agree to 1e-4 g
assert abs(ch["cfc60_peak_g"] - m["peak_decel_cfc_g"]) < 1e-4, (ch["cfc60_peak_g"], m["peak_decel_cfc_g"])
assert abs(ch["metrics"]["x1_max_m"] - m["x1_max_m"]) < 1e-7, (ch["metrics"]["x1_max_m"], m["x1_max_m"])
# one metrics object everywhere (issue 11): the same keys in the sweep point and summary.json
assert set(ch["metrics"]) == set(m) - {"peak_decel_cfc_g", "clip3ms_cfc_g", "cfc_class"}, set(m) ^ set(ch["metrics"])
assert m["n_impacts"] >= 0 and "b1_N_per_m" in s["tuning"] and s["solver"]["method"] in ("Adams", "BDF")
assert "sweep" in s and s["inputs"]["sweep"]["swept"] is True
PY
"$AEMS" run examples/paper-preliminary.xml -o "$tmp/b" >/dev/null 2>&1
for f in "$tmp"/a/*; do
  cmp "$f" "$tmp/b/$(basename "$f")" || fail "$(basename "$f") differs between two runs"
done
echo "t_run_sweep: ok (r 1.6, gamma 1.2 chosen of 308 points)"
