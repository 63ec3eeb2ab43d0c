#!/bin/sh
# t_mesh_fold_warning.sh — the element size against the fold half-wavelength (issue 16 item
# 1): H = 0.99 t^(1/3) C^(2/3), C = (b + h)/2; on the built-in case the shortest is k2p's
# (t 1 mm, C 120 mm): H = 0.99 * 0.1 * 120^(2/3) mm = 24.09 mm, so the default 10 mm gives
# 2.41 elements per H and aems run's mesh stage (stdout and summary.json) warns, naming the
# size crash practice wants (<= H/5 = 4.82 mm); at 4.8 mm it does not warn.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d /tmp/aems-fold-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_mesh_fold_warning: FAIL: $*"; exit 1; }
want="warning: element size 10 mm is 2.41 elements per fold half-wavelength H = 24.09 mm of k2p (crash practice: >= 5, <= 4.82 mm)"
"$AEMS" run -o "$tmp/a" >"$tmp/a.txt" 2>&1 || fail "aems run exited $?"
grep -qF "$want" "$tmp/a.txt" || { cat "$tmp/a.txt"; fail "no warning on stdout"; }
grep -qF "$want" "$tmp/a/summary.json" || fail "no warning in summary.json"
sed 's|<element-size unit="mm">10</element-size>|<element-size unit="mm">4.8</element-size>|' \
  examples/paper-validation.xml >"$tmp/fine.xml"
grep -q '4.8</element-size>' "$tmp/fine.xml" || fail "example has no element-size 10 mm"
"$AEMS" run "$tmp/fine.xml" -o "$tmp/b" >"$tmp/b.txt" 2>&1 || fail "aems run (4.8 mm) exited $?"
grep -q "mesh .*FE mass 1025 kg = m1 + m2$" "$tmp/b.txt" || { cat "$tmp/b.txt"; fail "4.8 mm: mesh line"; }
grep -q "fold half-wavelength" "$tmp/b.txt" && fail "4.8 mm warned"
# a design that gives no element size (issue 16): H/5 of k2p floored to 0.1 mm = 4.8 mm,
# said on the mesh line, in summary.json, and the same deck as an explicit 4.8 mm
sed '/<element-size/d' examples/paper-validation.xml >"$tmp/auto.xml"
grep -q '<element-size' "$tmp/auto.xml" && fail "auto.xml still gives an element size"
"$AEMS" run "$tmp/auto.xml" -o "$tmp/c" --format lsdyna >"$tmp/c.txt" 2>&1 || { cat "$tmp/c.txt"; fail "aems run (auto) exited $?"; }
grep -qF "element size 4.8 mm = H/5 of k2p (H = 24.09 mm), floored to 0.1 mm: the design gives none" "$tmp/c.txt" ||
  { cat "$tmp/c.txt"; fail "auto: mesh line"; }
grep -q "fold half-wavelength" "$tmp/c.txt" && fail "auto size warned"
grep -q '"element_size_m":[[:space:]]*0.0048' "$tmp/c/summary.json" || fail "auto: summary.json element_size_m"
"$AEMS" run "$tmp/fine.xml" -o "$tmp/d" --format lsdyna >/dev/null 2>&1 || fail "aems run (4.8 mm, lsdyna) exited $?"
DECK_SAME_DESIGN=any sh tests/deck_same.sh "$tmp/c/aems_crash.k" "$tmp/d/aems_crash.k" >/dev/null ||
  fail "auto: the deck differs from the explicit 4.8 mm one"
echo "t_mesh_fold_warning: ok"
