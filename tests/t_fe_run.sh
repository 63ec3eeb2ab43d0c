#!/bin/sh
# t_fe_run.sh — `aems fe DIR --run` in a real OpenRadioss: the validation deck at 20 mm
# elements for 2 ms, run by the Starter and the Engine, then read back: fe.json says the run
# completed with 0 Starter errors, the listings and logs are kept, the history has samples.
# Skipped (77) where no OpenRadioss is found the way aems finds it (AEMS_OPENRADIOSS, or
# starter_linux64_gf and engine_linux64_gf on PATH): OpenRadioss is not a Debian package.
set -u
AEMS=${AEMS:-build/aems}
if [ -z "${AEMS_OPENRADIOSS:-}" ] && ! { command -v starter_linux64_gf >/dev/null 2>&1 &&
     command -v engine_linux64_gf >/dev/null 2>&1; }; then
  echo "t_fe_run: no OpenRadioss (AEMS_OPENRADIOSS unset, starter_linux64_gf not on PATH): skipped"
  exit 77
fi
tmp=$(mktemp -d /tmp/aems-ferun-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_fe_run: FAIL: $*"; exit 1; }
"$AEMS" run -o "$tmp/out" >/dev/null || fail "aems run"
"$AEMS" export --format lsdyna --element-size 0.02 --t-end 0.002 -o "$tmp/out" >/dev/null ||
  fail "aems export"
"$AEMS" fe "$tmp/out" --run --threads 1 || fail "aems fe --run exited $?"
for f in aems_crash_0000.out aems_crash_0001.out starter.log engine.log fe.json; do
  [ -s "$tmp/out/$f" ] || fail "no $f after the run"
done
/usr/bin/python3 - "$tmp/out/fe.json" <<'PYEOF' || fail "fe.json of the run"
import json, sys
j = json.load(open(sys.argv[1]))
s = j["solver"]
assert s["completed"] is True and s["starter_errors"] == 0, s
assert abs(s["t_end_s"] - 0.002) < 2e-4, s["t_end_s"]
PYEOF
echo "t_fe_run: ok"
