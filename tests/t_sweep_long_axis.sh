#!/bin/sh
# t_sweep_long_axis.sh — a sweep's setup is not quadratic in the axis length (issue 12 F14):
# 3e5 r values at t_end 3 ms. The rule-1 lookup of r + dr compared every r with every r
# (9e10 steps: about 100 s before the first point; 1e5 values took 10.9 s), now it sorts
# the axis once; the whole sweep runs in a few seconds. The timeout is a hang guard, far
# above the run's own time, not a speed assertion (bench/ measures speed).
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_sweep_long_axis: FAIL: $*" >&2; exit 1; }
limit=40
[ "${AEMS_SANITIZE:-0}" = 1 ] && limit=240
timeout "$limit" "$AEMS" sweep --r 0.3:3.0:9e-6 --gamma 1.2 --t-end 3e-3 --json >"$tmp/out.json" 2>"$tmp/err"
rc=$?
[ $rc -ne 124 ] || fail "3e5 r values: still setting up or running after $limit s"
[ $rc -eq 0 ] || [ $rc -eq 1 ] || fail "3e5 r values: exit $rc: $(head -c 300 "$tmp/err")"
python3 - "$tmp/out.json" <<'PY' || fail "summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["points"] == 300001, s["points"]
PY
echo "t_sweep_long_axis: ok"
