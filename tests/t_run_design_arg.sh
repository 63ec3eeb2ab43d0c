#!/bin/sh
# t_run_design_arg.sh — the optional DESIGN argument of `aems lms`, `aems sweep` and
# `aems export` (through cli_load_design): the same case, grids and decks as `aems run`,
# options on top of the file, and the loader's FILE:LINE errors with exit status 2.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_run_design_arg: FAIL: $*" >&2; exit 1; }
"$AEMS" run examples/paper-validation.xml -o "$tmp/run" >/dev/null 2>&1 || fail "aems run"
"$AEMS" export examples/paper-validation.xml --format all -o "$tmp/exp" >/dev/null 2>&1 || fail "aems export DESIGN"
for f in aems_crash.k aems_crash.inp aems_crash_mesh.inp aems_model.vtu ccx_mass.inp; do
  # the same but for aems run's verdict line (tests/deck_same.sh)
  sh tests/deck_same.sh "$tmp/exp/$f" "$tmp/run/$f" || fail "aems export DESIGN: $f differs from aems run's"
done
"$AEMS" lms examples/paper-validation.xml --json >"$tmp/lms.json" 2>/dev/null || fail "aems lms DESIGN"
/usr/bin/python3 - "$tmp/lms.json" "$tmp/run/summary.json" <<'PY' || fail "aems lms DESIGN metrics"
import json, sys
l = json.load(open(sys.argv[1]))
s = json.load(open(sys.argv[2]))
assert l["metrics"]["x1_max_m"] == s["metrics"]["x1_max_m"], (l["metrics"]["x1_max_m"], s["metrics"]["x1_max_m"])
assert l["tuning"]["fp1_N"] == s["tuning"]["fp1_N"]
PY
# an option on top of the file: --gamma 1.0 (spec reference row: Lc 0.25/0.25, r 1.6, e 0.5)
"$AEMS" lms examples/paper-preliminary.xml --r 1.6 --gamma 1.0 --json >"$tmp/g1.json" 2>/dev/null || fail "aems lms DESIGN --gamma"
/usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1]))["metrics"]; assert abs(m["x1_max_m"]-0.4383695)<1e-5, m["x1_max_m"]' "$tmp/g1.json" || fail "option over the design"
"$AEMS" sweep examples/paper-preliminary.xml --json >"$tmp/sw.json" 2>/dev/null || fail "aems sweep DESIGN"
/usr/bin/python3 -c 'import json,sys; c=json.load(open(sys.argv[1]))["chosen"]; assert (c["r"], c["gamma"]) == (1.6, 1.2), c' "$tmp/sw.json" || fail "aems sweep DESIGN choice"
printf '<?xml version="1.0"?>\n<aems-design version="1">\n<vehicle/>\n</aems-design>\n' >"$tmp/bad.xml"
for cmd in lms sweep export; do
  opts=; [ $cmd = export ] && opts="--format all -o $tmp/x"
  "$AEMS" $cmd "$tmp/bad.xml" $opts >/dev/null 2>"$tmp/e"
  rc=$?
  [ $rc -eq 2 ] || fail "aems $cmd BAD: exit $rc"
  grep -q "bad.xml:3: error: Element 'vehicle'" "$tmp/e" || { cat "$tmp/e"; fail "aems $cmd BAD: message"; }
done
echo "t_run_design_arg: ok"
