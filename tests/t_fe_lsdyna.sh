#!/bin/sh
# t_fe_lsdyna.sh — `aems fe DIR` on LS-DYNA ASCII output (issue 16 item 3): the deck of the
# shared validation run (tests/data/fe/validation-h20/aems_crash.k: history nodes 3265
# engine, 3266 body, parts 1 k2p region 2, 2 k1p region 1, units mm ms kg, gap 1 mm) with the
# six files of tests/data/lsdyna (three output times 0, 0.1, 0.2 ms) and design.json of
# `aems run` (the crush model's Pm,dyn). Expected, by hand from the files:
#   engine x = 0, 0.99, 1.98 mm; body x = 0, 1, 2 mm: region 1 crush 0.01, 0.02 mm; region 2
#   crush = engine x - min(engine x, gap) = 0, 0, 0.98 mm; region energies IE(2) = 3 J,
#   IE(1) = 8 J at the end; wall force |FN| peak 149.1 kN; mean section force over the crush
#   (loading steps, trapezoid): k1p (1/0.02)(0.5*61.25*0.01 + 0.5*(61.25+12.5)*0.01) =
#   33.75 kN, k2p (1/0.98)(0.5*(42.5+38.75)*0.98) = 40.625 kN.
# Then a matsum with other output times than nodout: exit 2, FILE: error, fe.json untouched.
set -u
AEMS=${AEMS:-build/aems}
PY=/usr/bin/python3
tmp=$(mktemp -d /tmp/aems-fels-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_fe_lsdyna: FAIL: $*"; exit 1; }

"$AEMS" run -o "$tmp/run" >/dev/null || fail "aems run failed"
mkdir "$tmp/out"
cp tests/data/fe/validation-h20/aems_crash.k "$tmp/run/design.json" "$tmp/out/" || fail "copy"
for f in glstat matsum rwforc nodout secforc rbdout; do
  cp "tests/data/lsdyna/$f" "$tmp/out/$f" || fail "copy $f"
done
"$AEMS" fe "$tmp/out" >"$tmp/fe.txt" 2>"$tmp/fe.err"; rc=$?
[ "$rc" -eq 0 ] || { cat "$tmp/fe.txt" "$tmp/fe.err"; fail "aems fe exited $rc"; }
$PY - "$tmp/out" "$tmp/run/design.json" <<'PYEOF' || fail "fe.json values"
import json, sys
j = json.load(open(sys.argv[1] + "/fe.json"))
dj = json.load(open(sys.argv[2]))
def close(got, want, tol, what):
    if got is None or abs(got - want) > tol:
        raise SystemExit("%s: got %r, want %r (tol %g)" % (what, got, want, tol))
assert j["solver"]["name"] == "LS-DYNA", j["solver"]
assert j["lsdyna_ascii_rows"] == {"glstat": 3, "matsum": 3, "rwforc": 3, "nodout": 3,
                                  "secforc": 3}, j["lsdyna_ascii_rows"]
r1, r2 = j["regions"]
close(r1["crush_max_m_fe"], 0.02e-3, 1e-12, "region 1 crush")
close(r2["crush_max_m_fe"], 0.98e-3, 1e-12, "region 2 crush")
close(r1["energy_J_fe"], 3.0, 1e-9, "region 1 energy (part 2 IE)")
close(r2["energy_J_fe"], 8.0, 1e-9, "region 2 energy (part 1 IE)")
close(j["wall_force_peak_N_fe"], 149.1e3, 1e-6, "wall force peak")
mem = {m["name"]: m for m in j["members"]}
assert set(mem) == {"k2p", "k1p"}, mem.keys()
close(mem["k1p"]["section_force_mean_N_fe"], 33.75e3, 1e-6, "k1p mean section force")
close(mem["k2p"]["section_force_mean_N_fe"], 40.625e3, 1e-6, "k2p mean section force")
pm = {m["name"]: m["pm_dynamic_N"] for m in dj["crush"]["members"]}
for n in ("k1p", "k2p"):
    close(mem[n]["pm_dynamic_N_crush"], pm[n], 0, n + " Pm,dyn")
    close(mem[n]["section_force_over_pm_dynamic"], mem[n]["section_force_mean_N_fe"] / pm[n],
          1e-12, n + " ratio")
PYEOF
grep -q "mean section force (kN, secforc)" "$tmp/out/fe_report.html" || fail "report has no section force column"

# matsum cut to two output times: not nodout's three
cp "$tmp/out/fe.json" "$tmp/fe.json.before"
sed -n '1,/time =   2.0000E-01/p' tests/data/lsdyna/matsum | sed '$d' >"$tmp/out/matsum"
"$AEMS" fe "$tmp/out" >"$tmp/fe.txt" 2>"$tmp/fe.err"; rc=$?
[ "$rc" -eq 2 ] || { cat "$tmp/fe.err"; fail "mismatched matsum: exit $rc, want 2"; }
grep -q "$tmp/out/matsum: error: its 2 output times are not those of nodout (3)" "$tmp/fe.err" ||
  { cat "$tmp/fe.err"; fail "message"; }
cmp -s "$tmp/out/fe.json" "$tmp/fe.json.before" || fail "fe.json changed by a failed run"
echo "t_fe_lsdyna: ok"
