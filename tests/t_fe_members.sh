#!/bin/sh
# t_fe_members.sh — member crush decks and the mesh study (issue 16 items 4 and 5,
# docs/fe-study.md). `aems fe --members OUT` on the built-in case: one deck per member
# (k1p, k1ppp, k2p, k2pp), checked card by card against the design's crush check (design.json
# of aems run): closing speed, mass share, plate mass, t_end, node and shell counts, unique
# ids, every referenced node / set defined, rigid-body masses adding up. Then the read-back
# on made-up LS-DYNA ASCII results (tests/lsdyna_fixture.py; values invented, hand-checked
# below): first peak, mean crushing force, ratios. `aems fe --mesh-study OUT`: three sizes
# H/5, 2H/5, 4H/5 of the shortest H, and the converged size on made-up results.
# These decks have NOT been run in a solver (no OpenRadioss here).
set -u
AEMS=${AEMS:-build/aems}
PY=/usr/bin/python3
tmp=$(mktemp -d /tmp/aems-members-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_fe_members: FAIL: $*" >&2; exit 1; }
"$AEMS" run -o "$tmp/run" >/dev/null 2>&1 || fail "aems run"
"$AEMS" fe --members "$tmp/m" >"$tmp/w.txt" 2>&1 || fail "aems fe --members: $(cat "$tmp/w.txt")"
grep -q "not run in a solver" "$tmp/w.txt" || fail "no 'not run in a solver' note"
PYTHONPATH=tests $PY - "$tmp" <<'PYEOF' || fail "member decks"
import json, sys
tmp = sys.argv[1]
man = json.load(open(tmp + "/m/members.json"))
crush = json.load(open(tmp + "/run/design.json"))["crush"]
assert man["format"] == "aems-member-decks 1"
names = [m["name"] for m in man["members"]]
assert names == ["k1p", "k1ppp", "k2p", "k2pp"], names
cm = {m["name"]: m for m in crush["members"]}
def close(got, want, rel, what):
    if abs(got - want) > rel * abs(want):
        raise SystemExit("%s: got %r, want %r" % (what, got, want))
# built-in case: m1 820 kg, m2 205 kg (Table 4); steel 7850 kg/m3; 10 mm elements; gap 1 mm
for m in man["members"]:
    c = cm[m["name"]]
    reg = [x for x in crush["members"] if x["region"] == c["region"]]
    share = c["pm_dynamic_N"] / sum(x["count"] * x["pm_dynamic_N"] for x in reg)
    close(m["mass_share"], share, 1e-12, m["name"] + " share")
    close(m["mass_kg"], (820.0 if c["region"] == 1 else 1025.0) * share, 1e-12, m["name"] + " mass")
    close(m["pcr_N"], c["pcr_N"], 1e-12, "pcr")
    close(m["pm_dynamic_N"], c["pm_dynamic_N"], 1e-12, "pm")
    close(m["stroke_m"], c["usable_stroke_m"], 1e-12, "stroke")
    close(m["t_end_s"], (0.001 + m["stroke_m"]) / m["closing_speed_m_per_s"], 1e-12, "t_end")
# by hand: k1p, Pm,dyn 46566.10 / (46566.10 + 32103.56) = 0.591919 of m1 = 485.374 kg; its
# plate = one element row: 7850 * (2*0.0015*0.24 - 4*0.0015^2) * 0.35 / 35 = 0.0558135 kg
k1p = man["members"][0]
close(k1p["mass_kg"], 485.374, 1e-5, "k1p mass by hand")
close(k1p["plate_kg"], 0.0558135, 1e-6, "k1p plate by hand")
# region 2: k2p and k2pp equal: half of m1 + m2 = 512.5 kg
close(man["members"][2]["mass_kg"], 512.5, 1e-12, "k2p mass")
# the closing speeds are the crush check's (summary.json's crush regions)
# (design.json: V1 7.4716, V2 9.4690 m/s) and F̄s,j share = F̄s,j x the mass share
reg = crush["regions"]
assert [r["region"] for r in reg] == [1, 2]
for m in man["members"]:
    close(m["closing_speed_m_per_s"], reg[m["region"] - 1]["closing_speed_m_per_s"], 1e-12, "V")
    close(m["fs_share_N"], reg[m["region"] - 1]["fs_N"] * m["mass_share"], 1e-12, "Fs share")
    deck = open(tmp + "/m/" + m["folder"] + "/aems_crash.k").read()
    lines = deck.split("\n")
    assert lines[0] == "*KEYWORD" and deck.rstrip("\n").endswith("*END"), "keyword frame"
    assert deck.count("\n*END") == 1
    # LS-DYNA keyword sanity: every line a keyword, a comment or data; cards by block
    cards, cur = {}, None
    for l in lines:
        if l.startswith("*"):
            cur = l
            cards.setdefault(cur, []).append([])
        elif l.startswith("$") or not l:
            continue
        else:
            assert cur, "data before the first keyword"
            cards[cur][-1].append(l)
    nodes = [int(l[0:8]) for l in cards["*NODE"][0]]
    assert len(nodes) == len(set(nodes)) == m["nodes"], (len(nodes), m["nodes"])
    assert nodes == list(range(1, len(nodes) + 1))
    els = [[int(l[k:k + 8]) for k in range(0, 48, 8)] for l in cards["*ELEMENT_SHELL"][0]]
    assert len(els) == m["elements"] and len({e[0] for e in els}) == len(els)
    node_set = set(nodes)
    assert all(n in node_set for e in els for n in e[2:6]), "element node not defined"
    # node sets: ids defined, each set id once
    sets = {}
    for blk in cards.get("*SET_NODE_LIST", []) + cards.get("*SET_PART_LIST", []):
        sid = int(blk[0][0:10])
        assert sid not in sets, "set %d twice" % sid
        sets[sid] = [int(x) for l in blk[1:] for x in l.split()]
    parts = [int(b[1][0:10]) for b in cards["*PART"]]
    assert parts == [1], parts  # the tube alone
    for blk in cards["*SET_NODE_LIST"]:
        assert all(n in node_set for n in sets[int(blk[0][0:10])] if n), "set node undefined"
    # rigid bodies: front plate (engine rb) and mass (body rb); their TM add to the mass +
    # the plate + the tied rings' shell share; the tube's shells make up the rest
    rb = cards["*CONSTRAINED_NODAL_RIGID_BODY_SPC_INERTIA"]
    assert len(rb) == 2
    tm = [float(b[2][30:40]) for b in rb]
    shell = float([l for l in lines if "region-1 shells" in l][0].split("region-1 shells")[1].split()[0])
    # TM: the plate's and the mass's lumped part + the tied ring's nodal share (< the shells)
    assert m["plate_kg"] < tm[0] < m["plate_kg"] + shell, (tm, m["plate_kg"], shell)
    assert m["mass_kg"] - shell < tm[1] < m["mass_kg"], (tm, m["mass_kg"], shell)
    # velocity: -V (m/s = mm/ms) on every node and both rigid bodies
    vx = float(cards["*INITIAL_VELOCITY"][0][1][0:10])
    close(vx, -m["closing_speed_m_per_s"], 1e-6, "vx")
    for b in rb:
        close(float(b[4][0:10]), -m["closing_speed_m_per_s"], 1e-6, "rigid body vtx")
    close(float(cards["*CONTROL_TERMINATION"][0][0][0:10]), m["t_end_s"] * 1e3, 1e-6, "endtim")
    # the output the read-back needs: section force, wall force, history nodes
    for k in ("*DATABASE_CROSS_SECTION_PLANE_ID", "*DATABASE_SECFORC", "*DATABASE_RWFORC",
              "*DATABASE_NODOUT", "*RIGIDWALL_PLANAR_ID", "*DATABASE_HISTORY_NODE"):
        assert k in cards, k
    hist = [int(x) for x in cards["*DATABASE_HISTORY_NODE"][0][0].split()]
    assert hist == [len(nodes) - 1, len(nodes)], hist  # front plate CG, mass CG
print("decks ok")
PYEOF
# read-back before any result: the table says not run
"$AEMS" fe "$tmp/m" >"$tmp/r0.txt" 2>&1 || fail "aems fe on decks without results: $(cat "$tmp/r0.txt")"
grep -q "(0 of 4 with results)" "$tmp/r0.txt" || fail "no '0 of 4' line"
# made-up results for k1p (values invented): the front plate still (engine DX 0), the mass
# 0.5 mm further every 0.1 ms for 100 steps; wall force 0, 100 kN, then 40 kN.
# By hand: first peak 100 kN at 0.5 mm crush (inside 2H = 55.1 mm); mean = work / 50 mm =
# (0.5*(0+100) + 0.5*(100+40) + 98*40) * 0.5 / 50 = 40.4 kN.
PYTHONPATH=tests $PY - "$tmp/m/members/k1p" <<'PYEOF' || fail "fixture"
import sys, lsdyna_fixture as f
d = sys.argv[1]
hist, parts = f.deck_info(d + "/aems_crash.k")
times = [0.1 * j for j in range(101)]
f.nodout(d + "/nodout", hist, times, [[0.0, -0.5 * j] for j in range(101)])
f.rwforc(d + "/rwforc", times, [0.0, 100.0] + [40.0] * 99)
# the section force (secforc, section id = part id 1, compression = -FX) the same profile,
# with matsum naming the part: its mean is 40.4 kN as well
f.matsum(d + "/matsum", parts, times, [[0.0] for j in range(101)])
f.secforc(d + "/secforc", [(1, "k1p section")], times, [[0.0], [-100.0]] + [[-40.0]] * 99)
PYEOF
"$AEMS" fe "$tmp/m" >"$tmp/r1.txt" 2>&1 || fail "aems fe read-back: $(cat "$tmp/r1.txt")"
grep -q "(1 of 4 with results)" "$tmp/r1.txt" || fail "no '1 of 4' line: $(cat "$tmp/r1.txt")"
$PY - "$tmp/m" <<'PYEOF' || fail "member read-back values"
import json, sys
j = json.load(open(sys.argv[1] + "/fe.json"))
assert j["format"] == "aems-fe-study 1" and j["mesh_study"] is None
m = {x["name"]: x for x in j["member_crush"]}
k = m["k1p"]
assert k["results"] is True and k["solver"] == "LS-DYNA", k
def close(got, want, tol, what):
    if got is None or abs(got - want) > tol:
        raise SystemExit("%s: got %r, want %r" % (what, got, want))
close(k["first_peak_N_fe"], 100e3, 1e-6, "first peak")
close(k["crush_at_first_peak_m_fe"], 0.5e-3, 1e-12, "crush at peak")
close(k["mean_force_N_fe"], 40.4e3, 1e-6, "mean")
close(k["crush_max_m_fe"], 0.05, 1e-12, "crush max")
close(k["section_force_mean_N_fe"], 40.4e3, 1e-6, "section mean (secforc)")
close(k["first_peak_over_pcr"], 100e3 / k["pcr_N"], 1e-12, "peak / Pcr")
close(k["mean_over_pm_dynamic"], 40.4e3 / k["pm_dynamic_N"], 1e-12, "mean / Pm")
close(k["mean_over_fs_share"], 40.4e3 / k["fs_share_N"], 1e-12, "mean / Fs share")
assert m["k2p"]["results"] is False and m["k2p"]["first_peak_N_fe"] is None
html = open(sys.argv[1] + "/fe_report.html").read()
assert 'id="table-member-crush"' in html and "100.00" in html and "40.40" in html
PYEOF
# the mesh study: three sizes from the shortest H (k2p: H = 24.09 mm at t = 1 mm)
"$AEMS" fe --mesh-study "$tmp/s" >"$tmp/s.txt" 2>&1 || fail "aems fe --mesh-study: $(cat "$tmp/s.txt")"
PYTHONPATH=tests $PY - "$tmp/s" <<'PYEOF' || fail "mesh study"
import json, sys, lsdyna_fixture as f
d = sys.argv[1]
s = json.load(open(d + "/mesh_study.json"))
assert s["format"] == "aems-mesh-study 1"
h = s["fold_half_wavelength_min_m"]
sizes = [z["element_size_m"] for z in s["sizes"]]
assert [z["folder"] for z in s["sizes"]] == ["size-1", "size-2", "size-3"]
assert all(abs(sizes[k] - h / 5 * 2 ** k) < 1e-15 for k in range(3)), (h, sizes)
assert 0.0240 < h < 0.0242 and s["fold_half_wavelength_member"] == "k2p", (h, s)
el = [z["elements"] for z in s["sizes"]]
assert el[0] > el[1] > el[2], el
assert json.load(open(d + "/members.json"))["members"][0]["element_size_m"] == sizes[0]
# made-up results per size (invented): bumper still, engine 50 mm and body 70 mm further
# every ms for 10 ms (crush 2 = 500 mm, crush 1 = 200 mm); part IE at the end split evenly
# over each region's parts. Region mean force = energy / crush:
#   size-1: F1 60, F2 50 kN (E1 12, E2 25 kJ; share 25/37 = 0.675676)
#   size-2: F1 61.5, F2 51 (E1 12.3, E2 25.5; share 0.674603): change 2.5 % -> below 5 %
#   size-3: F1 66, F2 52 (E1 13.2, E2 26; share 0.663265): change 7.317 % (66/61.5 - 1)
# so the converged size is size-2's.
F = [(60.0, 50.0), (61.5, 51.0), (66.0, 52.0)]
for z, (f1, f2) in zip(s["sizes"], F):
    sub = d + "/" + z["folder"]
    hist, parts = f.deck_info(sub + "/aems_crash.k")
    assert len(hist) == 3, hist
    times = [float(j) for j in range(11)]
    f.nodout(sub + "/nodout", hist, times, [[-50.0 * j, -70.0 * j, 0.0] for j in range(11)])
    r1 = [p for p in parts if "region 1" in p[1]]
    r2 = [p for p in parts if "region 2" in p[1]]
    e = {1: f1 * 200.0, 2: f2 * 500.0}  # kN * mm = J
    ie = [[e[1 if p in r1 else 2] * j / 10 / (len(r1) if p in r1 else len(r2))
           for p in r1 + r2] for j in range(11)]
    f.matsum(sub + "/matsum", r1 + r2, times, ie)
PYEOF
"$AEMS" fe "$tmp/s" >"$tmp/sr.txt" 2>&1 || fail "aems fe on the study: $(cat "$tmp/sr.txt")"
$PY - "$tmp/s" <<'PYEOF' || fail "mesh study read-back"
import json, sys
d = sys.argv[1]
j = json.load(open(d + "/fe.json"))
ms = j["mesh_study"]
def close(got, want, tol, what):
    if got is None or abs(got - want) > tol:
        raise SystemExit("%s: got %r, want %r" % (what, got, want))
z = ms["sizes"]
close(z[0]["mean_force_N_region1"], 60e3, 1e-6, "F1 size-1")
close(z[1]["mean_force_N_region2"], 51e3, 1e-6, "F2 size-2")
close(z[0]["energy_share_region2"], 25 / 37, 1e-9, "share size-1")
assert z[0]["change_to_finer"] is None
close(z[1]["change_to_finer"], 0.025, 1e-9, "change size-2")
close(z[2]["change_to_finer"], 66 / 61.5 - 1, 1e-9, "change size-3")
close(ms["converged_element_size_m"], z[1]["element_size_m"], 0, "converged size")
assert len(j["member_crush"]) == 4
# each size folder got its own aems fe outputs
for k in z:
    assert json.load(open(d + "/" + k["folder"] + "/fe.json"))["solver"]["name"] == "LS-DYNA"
html = open(d + "/fe_report.html").read()
assert 'id="table-mesh-study"' in html and "7.32" in html
PYEOF
grep -q "^converged from " "$tmp/sr.txt" || fail "no converged line: $(cat "$tmp/sr.txt")"
# bad input: exit 2, the file named
: >"$tmp/afile"
"$AEMS" fe --members "$tmp/afile" 2>"$tmp/e1" && fail "--members onto a file succeeded"
[ $? -eq 2 ] || fail "--members onto a file: exit not 2"
grep -q "afile: cannot create the folder" "$tmp/e1" || fail "message: $(cat "$tmp/e1")"
mkdir "$tmp/bad" && echo '{"format": "aems-member-decks 1", "members": [{"name": "a", "folder": "../x"}]}' >"$tmp/bad/members.json"
"$AEMS" fe "$tmp/bad" 2>"$tmp/e2"; [ $? -eq 2 ] || fail "folder outside: exit not 2"
grep -q "members.json: error: member 1: no name or a folder outside" "$tmp/e2" || fail "message: $(cat "$tmp/e2")"
echo "t_fe_members: ok"
