#!/bin/sh
# t_fe_motion.sh — the design file's <export><motion> (issue 16 item 1) through aems run: the
# default (axial) writes the engine and body as *CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA
# (CMO 1, CON1 5, CON2 7) and the Abaqus deck holds ENGINE_REF/BODY_REF/BUMPER_REF to x
# (*BOUNDARY 2, 6); <motion>free</motion> writes _INERTIA without the SPC card and no
# *BOUNDARY on them; <motion>sideways</motion> is FILE:LINE: error naming 'motion', exit 2,
# the output folder not created.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d /tmp/aems-motion-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_fe_motion: FAIL: $*"; exit 1; }
opts="--format all --element-size 0.03"
"$AEMS" run examples/paper-validation.xml -o "$tmp/axial" $opts >"$tmp/a.txt" 2>&1 ||
  { cat "$tmp/a.txt"; fail "aems run (axial) exited $?"; }
[ "$(grep -c '^\*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA$' "$tmp/axial/aems_crash.k")" = 2 ] ||
  fail "axial: not two _SPC_INERTIA rigid bodies"
grep -q '^       1.0         5         7$' "$tmp/axial/aems_crash.k" || fail "axial: SPC card"
grep -q '^ENGINE_REF, 2, 6$' "$tmp/axial/aems_crash.inp" || fail "axial: Abaqus *BOUNDARY"
sed 's|</wall-gap>|</wall-gap>\n    <motion>free</motion>|' examples/paper-validation.xml \
  >"$tmp/free.xml"
grep -q '<motion>free</motion>' "$tmp/free.xml" || fail "example has no wall-gap to insert after"
"$AEMS" run "$tmp/free.xml" -o "$tmp/free" $opts >"$tmp/f.txt" 2>&1 ||
  { cat "$tmp/f.txt"; fail "aems run (free) exited $?"; }
[ "$(grep -c '^\*CONSTRAINED_NODAL_RIGID_BODY_INERTIA$' "$tmp/free/aems_crash.k")" = 2 ] ||
  fail "free: not two _INERTIA rigid bodies"
grep -q '_SPC' "$tmp/free/aems_crash.k" && fail "free: an SPC option"
grep -q '^ENGINE_REF, 2, 6$' "$tmp/free/aems_crash.inp" && fail "free: Abaqus *BOUNDARY"
python3 -c 'import json,sys; f=[json.load(open(p))["fe_model"] for p in sys.argv[1:]]; assert (f[0]["motion"], f[1]["motion"], f[0]["trigger"], f[0]["element_size_m"]) == ("axial", "free", "none", 0.03), f' \
  "$tmp/axial/summary.json" "$tmp/free/summary.json" || fail "summary.json fe_model.motion"
sed 's|<motion>free</motion>|<motion>sideways</motion>|' "$tmp/free.xml" >"$tmp/bad.xml"
line=$(grep -n '<motion>' "$tmp/bad.xml" | cut -d: -f1)
"$AEMS" run "$tmp/bad.xml" -o "$tmp/bad" $opts >"$tmp/b.txt" 2>&1
rc=$?
[ "$rc" = 2 ] || { cat "$tmp/b.txt"; fail "bad motion: exit $rc, want 2"; }
grep -q "bad.xml:$line: error: .*'motion'" "$tmp/b.txt" || { cat "$tmp/b.txt"; fail "bad motion: no FILE:LINE"; }
[ -e "$tmp/bad" ] && fail "bad motion: output folder created"
echo "t_fe_motion: ok"
