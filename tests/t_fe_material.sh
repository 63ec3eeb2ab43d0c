#!/bin/sh
# t_fe_material.sh — the FE decks' material from the design file (issue 16 item 4):
# <material><flow-curve unit="MPa">0 180 0.02 215 0.1 260 0.3 300 1.0 330</flow-curve>
# <rate-d unit="1/s">6844</rate-d><rate-q>3.91</rate-q> through aems run: the LS-DYNA deck's
# MAT_024 EPS1..5 / ES1..5 (GPa in mm-ms-kg: 0.18 ... 0.33) and C = 6844 1/s = 6.844 1/ms,
# P = 3.91; the Abaqus deck's *PLASTIC (MPa, strain) and *RATE DEPENDENT 6844., 3.91.
# Without them: the 3-point curve (0, Sy) (0.2, Su) (1, Su) and mild steel's 0.0404 1/ms, 5.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d /tmp/aems-material-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_fe_material: FAIL: $*"; exit 1; }
sed 's|<modulus unit="GPa">210</modulus>|<modulus unit="GPa">210</modulus><flow-curve unit="MPa">0 180  0.02 215  0.1 260  0.3 300  1.0 330</flow-curve><rate-d unit="1/s">6844</rate-d><rate-q>3.91</rate-q>|' \
  examples/paper-validation.xml >"$tmp/m.xml"
grep -q '<flow-curve' "$tmp/m.xml" || fail "example has no <modulus> 210 GPa"
"$AEMS" run "$tmp/m.xml" -o "$tmp/a" --format all --element-size 0.03 >"$tmp/a.txt" 2>&1 ||
  { cat "$tmp/a.txt"; fail "aems run exited $?"; }
k="$tmp/a/aems_crash.k"
grep -qx '     6.844      3.91         0         0       0.0' "$k" || fail "C, P card"
grep -qx '       0.0      0.02       0.1       0.3       1.0       0.0       0.0       0.0' "$k" || fail "EPS card"
grep -qx '      0.18     0.215      0.26       0.3      0.33       0.0       0.0       0.0' "$k" || fail "ES card"
i="$tmp/a/aems_crash.inp"
awk '/^\*PLASTIC$/{p=1; next} p && /^\*/{exit} p' "$i" >"$tmp/plastic"
printf '180., 0.\n215., 0.02\n260., 0.1\n300., 0.3\n330., 1.\n' | cmp -s - "$tmp/plastic" ||
  { cat "$tmp/plastic"; fail "*PLASTIC"; }
grep -A1 -x '\*RATE DEPENDENT, TYPE=POWER LAW' "$i" | grep -qx '6844., 3.91' || fail "*RATE DEPENDENT"
"$AEMS" run examples/paper-validation.xml -o "$tmp/b" --format lsdyna --element-size 0.03 >/dev/null 2>&1 ||
  fail "aems run (example) exited $?"
grep -qx '    0.0404       5.0         0         0       0.0' "$tmp/b/aems_crash.k" || fail "default C, P"
grep -qx '      0.18       0.3       0.3       0.0       0.0       0.0       0.0       0.0' "$tmp/b/aems_crash.k" ||
  fail "default ES card"
# summary.json echoes what the decks carry (fe_model.material, SI: Pa, 1/s)
python3 - "$tmp/a/summary.json" "$tmp/b/summary.json" <<'PYEOF' || fail "summary.json fe_model"
import json, sys
a = json.load(open(sys.argv[1]))["fe_model"]["material"]
b = json.load(open(sys.argv[2]))["fe_model"]["material"]
assert a["flow_curve"] == [[0, 180e6], [0.02, 215e6], [0.1, 260e6], [0.3, 300e6], [1.0, 330e6]], a
assert (a["rate_d_per_s"], a["rate_q"]) == (6844, 3.91), a
assert b["flow_curve"] == [[0, 180e6], [0.2, 300e6], [1, 300e6]], b
assert (b["rate_d_per_s"], b["rate_q"]) == (40.4, 5), b
PYEOF
echo "t_fe_material: ok"
