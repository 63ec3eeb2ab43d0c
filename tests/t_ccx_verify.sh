#!/bin/sh
# t_ccx_verify.sh — the CalculiX checks of issue 3 in the real solver (ccx 2.20): `aems export
# --format calculix` then `aems verify --json`, read with /usr/bin/python3. On one column and
# on the default design at the default 10 mm elements, every member's FE axial stiffness
# equals E·A/l and its FE shell mass rho·A·l (hand-computed below) to 1e-4, and the model's FE
# mass equals the LMS mass m1 + m2 = 1025 kg to 1e-5: each member has its own end rings, so
# the mesh is exactly prismatic (docs/calculix-verification.md). A deck made 2 % thicker, a
# deck whose include is missing (ccx still exits 0), a folder without decks and a missing ccx
# are caught with their exit codes (src/cli.h). About 10 s. Skipped (77) only if ccx is
# absent; `make check` installs calculix-ccx, so in CI it runs.
set -u
AEMS=${AEMS:-build/aems}
if ! command -v ccx >/dev/null 2>&1; then
  echo "t_ccx_verify: ccx not on PATH (Debian package calculix-ccx): skipped"
  exit 77
fi
PY=/usr/bin/python3
tmp=$(mktemp -d /tmp/aems-ccx-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_ccx_verify: FAIL: $*"; exit 1; }

# 1. one member alone (layout single-column, default 10 mm elements), the table as printed.
#    k1p: b 0.09, h 0.15, t 1.5 mm, l 0.35 m, E 210 GPa, rho 7850;
#    A = b h - (b - 2t)(h - 2t) = 0.0135 - 0.087*0.147 = 7.11e-4 m2,
#    E A / l = 4.266e8 N/m, rho A l = 1.9534725 kg; the whole model m1 + m2 = 820 + 205 kg.
"$AEMS" export --format calculix --layout single-column -o "$tmp/one" >/dev/null ||
  fail "aems export --format calculix --layout single-column failed"
"$AEMS" verify "$tmp/one" >"$tmp/one.txt" 2>"$tmp/one.err"; rc=$?
cat "$tmp/one.txt"
[ "$rc" -eq 0 ] || fail "aems verify on the single column exited $rc, want 0"
# a progress line per ccx job on stderr (issue 14 item 10), ccx's scratch removed: only the
# decks, JOB.dat and JOB.log stay
[ "$(wc -l <"$tmp/one.err")" -eq 2 ] || fail "want 2 progress lines: $(cat "$tmp/one.err")"
grep -q '^aems verify: \[1/2\] ccx ccx_axial_k1p \.\.\. [0-9.]* s$' "$tmp/one.err" || fail "progress 1/2"
grep -q '^aems verify: \[2/2\] ccx ccx_mass \.\.\. [0-9.]* s$' "$tmp/one.err" || fail "progress 2/2"
for f in ccx_axial_k1p.dat ccx_axial_k1p.log ccx_mass.dat ccx_mass.log; do
  [ -s "$tmp/one/$f" ] || fail "$f removed"
done
for f in ccx_axial_k1p.frd ccx_axial_k1p.sta ccx_axial_k1p.cvg ccx_axial_k1p.12d ccx_mass.frd spooles.out; do
  [ -e "$tmp/one/$f" ] && fail "ccx scratch $f left without --keep"
done
cp -r "$tmp/one" "$tmp/keep"
"$AEMS" verify --keep --quiet "$tmp/keep" >/dev/null 2>"$tmp/keep.err" || fail "verify --keep"
[ -s "$tmp/keep.err" ] && fail "--quiet printed: $(cat "$tmp/keep.err")"
for f in ccx_axial_k1p.frd ccx_axial_k1p.sta ccx_mass.frd ccx_mass.sta; do
  [ -s "$tmp/keep/$f" ] || fail "--keep: $f missing"
done
grep -q '^k1p  *1  *426\.600000  *426\.600000  *+0\.000%  *1\.95347[23]  *1\.953473  *+0\.000%  PASS$' \
  "$tmp/one.txt" || fail "the single column's k1p row is not 426.6 MN/m, 1.953473 kg, PASS"
grep -q '^  total .* 1025\.000000 kg  *+0\.000%  PASS$' "$tmp/one.txt" ||
  fail "the single column's total mass is not 1025 kg"
grep -q '^verdict: PASS' "$tmp/one.txt" || fail "no PASS verdict on the single column"

# 2. the default design (front-half, Table 5: t 1.5/1.2/1.0/1.0 mm) at the default element
#    size: every member and the total mass exact (ccx prints 7 significant digits).
"$AEMS" export --format calculix -o "$tmp/out" >"$tmp/export.txt" ||
  fail "aems export --format calculix failed"
for f in ccx_verify.json ccx_mass.inp ccx_axial_k1p.inp ccx_axial_k1ppp.inp ccx_axial_k2p.inp \
         ccx_axial_k2pp.inp; do
  [ -s "$tmp/out/$f" ] || fail "export wrote no $f"
done
"$AEMS" verify --json "$tmp/out" >"$tmp/report.json"; rc=$?
[ "$rc" -eq 0 ] || { cat "$tmp/report.json"; fail "aems verify on the default design exited $rc, want 0"; }
$PY - "$tmp/report.json" "$tmp/export.txt" <<'PYEOF' || fail "default design values"
import json, re, sys
r = json.load(open(sys.argv[1]))
want = {  # name: (A m2, l m), A = b h - (b - 2t)(h - 2t), b 0.09, h 0.15
    "k1p": (7.11e-4, 0.35),      # t 1.5 mm: 0.0135 - 0.087*0.147
    "k1ppp": (5.7024e-4, 0.35),  # t 1.2 mm: 0.0135 - 0.0876*0.1476
    "k2p": (4.76e-4, 0.75),      # t 1.0 mm: 0.0135 - 0.088*0.148
    "k2pp": (4.76e-4, 0.75),
}
rows = {m["name"]: m for m in r["members"]}
assert sorted(rows) == sorted(want), rows.keys()
for name, (a, l) in want.items():
    m = rows[name]
    k, mass = 210e9 * a / l, 7850 * a * l
    assert m["count"] == 1, m
    assert abs(m["k_design_N_per_m"] / k - 1) < 1e-12, (name, m["k_design_N_per_m"], k)
    assert abs(m["m_design_kg"] / mass - 1) < 1e-12, (name, m["m_design_kg"], mass)
    # the FE values against the hand-computed ones, and the deviations aems reports
    assert abs(m["k_fe_N_per_m"] / k - 1) <= 1e-4, (name, m["k_fe_N_per_m"], k)
    assert abs(m["m_fe_kg"] / mass - 1) <= 1e-4, (name, m["m_fe_kg"], mass)
    assert abs(m["v_fe_m3"] / (a * l) - 1) <= 1e-4, (name, m["v_fe_m3"], a * l)
    assert abs(m["k_dev"]) <= 1e-4 and abs(m["m_dev"]) <= 1e-4, m
    assert abs(m["k_dev"] - (m["k_fe_N_per_m"] / k - 1)) < 1e-12, m
    assert m["pass"] is True and "note" not in m, m
b = r["mass"]
assert abs(b["total_design_kg"] - 1025.0) < 1e-9, b
assert abs(b["total_fe_kg"] / 1025.0 - 1) <= 1e-5, b
assert abs(b["dev"]) <= 1e-5, b
assert abs(b["shells_fe_kg"] / b["shells_design_kg"] - 1) <= 1e-5, b
assert abs(b["lumped_fe_kg"] / b["lumped_design_kg"] - 1) <= 1e-5, b
assert abs(b["shells_design_kg"] + b["lumped_design_kg"] - 1025.0) < 1e-5, b
assert abs(b["total_fe_kg"] - b["shells_fe_kg"] - b["lumped_fe_kg"]) < 1e-9, b
assert b["pass"] is True and r["pass"] is True, r
mesh = re.search(r"mesh: (\d+) nodes, (\d+) shells", open(sys.argv[2]).read())
print("t_ccx_verify: default design (%s nodes, %s shells), FE vs E A / l, rho A l: " % (
    mesh.group(1), mesh.group(2)) + ", ".join(
    "%s %+.1e / %+.1e" % (n, rows[n]["k_dev"], rows[n]["m_dev"]) for n in sorted(rows)) +
    "; total mass %.6f kg (%+.1e)" % (b["total_fe_kg"], b["dev"]))
PYEOF

# 3. a wall 2 % thicker than the design in k1p's deck: its row fails by +2 % in stiffness and
#    mass, exit 1
mkdir "$tmp/thick" && cp "$tmp/one/ccx_axial_k1p.inp" "$tmp/thick/"
$PY - "$tmp/one/ccx_verify.json" "$tmp/thick" <<'PYEOF' || fail "manifest rewrite"
import json, sys, re
m = json.load(open(sys.argv[1]))
del m["mass"]
json.dump(m, open(sys.argv[2] + "/ccx_verify.json", "w"))
p = sys.argv[2] + "/ccx_axial_k1p.inp"
s = open(p).read()
s2 = re.sub(r"(\*SHELL SECTION[^\n]*\n)([^\n]*)",
            lambda g: g.group(1) + "%.12g" % (float(g.group(2)) * 1.02), s)
assert s2 != s
open(p, "w").write(s2)
PYEOF
"$AEMS" verify --json "$tmp/thick" >"$tmp/thick.json"; rc=$?
[ "$rc" -eq 1 ] || { cat "$tmp/thick.json"; fail "a 2 % thicker wall: exit $rc, want 1"; }
$PY - "$tmp/thick.json" <<'PYEOF' || fail "a 2 % thicker wall is not reported as +2 %"
import json, sys
r = json.load(open(sys.argv[1]))
m = r["members"][0]
assert m["name"] == "k1p" and m["pass"] is False and r["pass"] is False, r
# membrane stiffness and mass are both linear in t
assert abs(m["k_dev"] - 0.02) < 1e-4 and abs(m["m_dev"] - 0.02) < 1e-4, m
assert "axial stiffness off by +2.000 % (tolerance 1 %)" in m["note"], m["note"]
print("t_ccx_verify: 2 %% thicker wall: k %+.4f %%, m %+.4f %%: %s" % (
    100 * m["k_dev"], 100 * m["m_dev"], m["note"]))
PYEOF

# 4. ccx exits 0 when an include is missing: the run must be rejected, exit 1
mkdir "$tmp/missing"
cp "$tmp/thick/ccx_verify.json" "$tmp/missing/"
{ echo '*INCLUDE, INPUT=not_there.inp'; cat "$tmp/one/ccx_axial_k1p.inp"; } \
  >"$tmp/missing/ccx_axial_k1p.inp"
"$AEMS" verify --json "$tmp/missing" >"$tmp/missing.json"; rc=$?
[ "$rc" -eq 1 ] || { cat "$tmp/missing.json"; fail "a missing include: exit $rc, want 1"; }
$PY - "$tmp/missing.json" <<'PYEOF' || fail "the run with a missing include was not rejected"
import json, sys
r = json.load(open(sys.argv[1]))
m = r["members"][0]
assert m["pass"] is False and r["pass"] is False, r
assert m["k_fe_N_per_m"] is None and m["m_fe_kg"] is None, m
assert "run rejected" in m["note"] and "not_there.inp" in m["note"], m["note"]
assert "ccx_axial_k1p.log" in m["note"], m["note"]
PYEOF

# 5. no decks: unusable input, exit 2, with the command that writes them
mkdir "$tmp/empty"
"$AEMS" verify "$tmp/empty" 2>"$tmp/empty.txt"; rc=$?
[ "$rc" -eq 2 ] || fail "no decks: exit $rc, want 2"
grep -q 'aems export --format calculix' "$tmp/empty.txt" || fail "no hint how to write the decks"
# a folder that does not exist, or a file: said so, exit 2
"$AEMS" verify "$tmp/nope" 2>"$tmp/nope.txt"; rc=$?
[ "$rc" -eq 2 ] || fail "missing folder: exit $rc, want 2"
grep -q "^aems verify: $tmp/nope: no such folder (write the decks with 'aems run -o $tmp/nope'" "$tmp/nope.txt" \
  || fail "missing folder message: $(cat "$tmp/nope.txt")"
"$AEMS" verify "$tmp/one/ccx_verify.json" 2>"$tmp/file.txt"; rc=$?
[ "$rc" -eq 2 ] || fail "a file as DIR: exit $rc, want 2"
grep -q "ccx_verify.json: not a folder" "$tmp/file.txt" || fail "file message: $(cat "$tmp/file.txt")"
# 6. ccx not on PATH: a clear message with the package to install, exit 3
PATH=/nonexistent "$AEMS" verify "$tmp/one" 2>"$tmp/noccx.txt"; rc=$?
[ "$rc" -eq 3 ] || fail "ccx missing: exit $rc, want 3"
grep -q "'ccx' not found on PATH.*calculix-ccx" "$tmp/noccx.txt" || fail "no clear message without ccx"
echo "t_ccx_verify: ok"
