#!/bin/sh
# t_run_bad_input.sh — unusable input: exit status 2, every error as FILE:LINE: error:,
# and the previous run's files in the output folder untouched (no file created or changed).
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_run_bad_input: FAIL: $*" >&2; exit 1; }

"$AEMS" run -o "$tmp/out" >/dev/null 2>&1 || fail "the first (good) run failed"
snapshot() { (cd "$tmp/out" && stat -c "%y %n" . && ls -lA --time-style=+%s.%N && cat ./* | cksum); }
snapshot >"$tmp/before"

# three errors in one file: all reported, each with its line
cat >"$tmp/bad.xml" <<'XML'
<?xml version="1.0"?>
<aems-design version="1">
  <vehicle><m1 unit="kg">820</m1><rho>0.25</rho><v0 unit="mph">22</v0></vehicle>
  <springs>
    <k1><lc unit="m">0.35</lc><p>0.01</p><q>0.015</q><s>3</s></k1>
    <k2><lc unit="m">0.75</lc><p>0.02</p><q>0.025</q><s>three</s></k2>
  </springs>
  <energy><r>1.6</r><gamma>1.2</gamma></energy>
  <columns>
    <material><yield unit="MPa">180</yield><modulus unit="GPa">210</modulus></material>
    <member name="k1p" region="1" colour="red"><b unit="mm">90</b><h unit="mm">150</h></member>
    <member name="k2p" region="2"><b unit="mm">90</b><h unit="mm">150</h></member>
  </columns>
</aems-design>
XML
"$AEMS" run "$tmp/bad.xml" -o "$tmp/out" >"$tmp/o" 2>"$tmp/e"
rc=$?
[ $rc -eq 2 ] || fail "bad design: exit $rc, want 2"
grep -q "^$tmp/bad.xml:3: error: Element 'v0', attribute 'unit'" "$tmp/e" || { cat "$tmp/e"; fail "unit error line"; }
grep -q "^$tmp/bad.xml:6: error: Element 's': the value 'three' is not a finite number" "$tmp/e" || { cat "$tmp/e"; fail "number error line"; }
grep -q "^$tmp/bad.xml:11: error: Element 'member', attribute 'colour'" "$tmp/e" || { cat "$tmp/e"; fail "attribute error line"; }
[ "$(grep -c ': error: ' "$tmp/e")" -ge 3 ] || fail "not every error reported"

# a DOCTYPE with an external entity: refused, the entity never read
cat >"$tmp/xxe.xml" <<'XML'
<?xml version="1.0"?>
<!DOCTYPE aems-design [ <!ENTITY x SYSTEM "file:///etc/hostname"> ]>
<aems-design version="1"><title>&x;</title></aems-design>
XML
"$AEMS" run "$tmp/xxe.xml" -o "$tmp/out" >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "DOCTYPE: exit status"
grep -q "xxe.xml:2: error: a DOCTYPE" "$tmp/e" || { cat "$tmp/e"; fail "DOCTYPE message"; }

# a value error found after the schema: p >= q, with line and element
sed -e 's|<p>0.01</p><q>0.015</q>|<p>0.02</p><q>0.015</q>|' -e 's|mph|km/h|' -e 's|three|3|' \
    -e 's| colour="red"||' "$tmp/bad.xml" >"$tmp/pq.xml"
"$AEMS" run "$tmp/pq.xml" -o "$tmp/out" >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "p >= q: exit status"
grep -q "pq.xml:5: error: element 'k1', element 'q': q = 0.015 must be greater than p = 0.02" "$tmp/e" || { cat "$tmp/e"; fail "p >= q message"; }

# a design that cannot be realised (10 x 10 mm sections: k2p buckles globally, eq. 23):
# exit 1, the member's line, nothing written
sed 's|<b unit="mm">90</b><h unit="mm">150</h>|<b unit="mm">10</b><h unit="mm">10</h>|' \
    examples/paper-validation.xml >"$tmp/slender.xml"
"$AEMS" run "$tmp/slender.xml" -o "$tmp/out" >/dev/null 2>"$tmp/e"
[ $? -eq 1 ] || fail "slender: exit status"
line=$(grep -n 'member name="k2p"' "$tmp/slender.xml" | cut -d: -f1)
grep -q "slender.xml:$line: error: member k2p: slenderness l/ε = 183.7 exceeds the limit l/ε1 = 151.753" "$tmp/e" || { cat "$tmp/e"; fail "slender message"; }

# a member beyond l/ε = 2π√(CE/Sy) in a forward design (8 x 8 mm: k2p l/ε = 229.6, eq. 17
# negative): a slender member at its line, exit 1 as in aems design, not a region's mean load
sed 's|<b unit="mm">90</b><h unit="mm">150</h>|<b unit="mm">8</b><h unit="mm">8</h>|' \
    examples/paper-validation.xml >"$tmp/zero-load.xml"
"$AEMS" run "$tmp/zero-load.xml" -o "$tmp/out" >/dev/null 2>"$tmp/e"
[ $? -eq 1 ] || { cat "$tmp/e"; fail "beyond 2π√(CE/Sy): exit status, want 1"; }
line=$(grep -n 'member name="k2p"' "$tmp/zero-load.xml" | cut -d: -f1)
grep -q "zero-load.xml:$line: error: member k2p: slenderness l/ε = 229.6 exceeds the limit l/ε1 = 151.753" "$tmp/e" || { cat "$tmp/e"; fail "beyond 2π√(CE/Sy) message"; }
grep -q "mean critical load" "$tmp/e" && fail "a region's mean load instead of the member"
"$AEMS" design "$tmp/zero-load.xml" >/dev/null 2>"$tmp/e2"
[ $? -eq 1 ] || { cat "$tmp/e2"; fail "aems design beyond 2π√(CE/Sy): exit status, want 1"; }
grep -q "zero-load.xml:$line: error: member k2p: slenderness" "$tmp/e2" || { cat "$tmp/e2"; fail "aems design: member line"; }

# a section that cannot carry its load (10 x 10 mm, sized): unusable input, exit 2 in both
# aems run and aems design, at the member's line
sed -e 's|<b unit="mm">90</b><h unit="mm">150</h>|<b unit="mm">10</b><h unit="mm">10</h>|' \
    -e 's|<t unit="mm">[0-9.]*</t>||' examples/paper-validation.xml >"$tmp/weak.xml"
line=$(grep -n 'member name="k1p"' "$tmp/weak.xml" | cut -d: -f1)
"$AEMS" run "$tmp/weak.xml" -o "$tmp/out" >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || { cat "$tmp/e"; fail "cannot carry: aems run exit status, want 2"; }
grep -q "weak.xml:$line: error: member k1p: cannot carry" "$tmp/e" || { cat "$tmp/e"; fail "cannot carry: aems run message"; }
"$AEMS" design "$tmp/weak.xml" >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || { cat "$tmp/e"; fail "cannot carry: aems design exit status, want 2"; }
grep -q "weak.xml:$line: error: member k1p: cannot carry" "$tmp/e" || { cat "$tmp/e"; fail "cannot carry: aems design message"; }

# a missing file, an unknown option
"$AEMS" run "$tmp/none.xml" -o "$tmp/out" >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "missing file: exit status"
grep -q "none.xml: error: cannot open" "$tmp/e" || fail "missing file message"
"$AEMS" run --frobnicate >/dev/null 2>&1
[ $? -eq 2 ] || fail "unknown option: exit status"

# an output folder that cannot be created: exit 2, message names the path
"$AEMS" run -o /proc/aems-cannot-write >/dev/null 2>"$tmp/e"
[ $? -eq 2 ] || fail "unwritable output: exit status"
grep -q "/proc/aems-cannot-write" "$tmp/e" || fail "unwritable output: message"

# an output path too long for the system: exit 2 (the user's to fix, not an internal error),
# and the reason stays in the message (issue 12 F12)
long=$tmp/$(printf 'a%.0s' $(seq 1 5000))
"$AEMS" run -o "$long" >/dev/null 2>"$tmp/e"
rc=$?
[ $rc -eq 2 ] || fail "5000-character -o path: exit $rc, want 2"
grep -q "output path too long" "$tmp/e" || fail "5000-character -o path: reason lost: $(cut -c1-200 "$tmp/e")"
"$AEMS" export --format all -o "$long" >/dev/null 2>"$tmp/e"
rc=$?
[ $rc -eq 2 ] || fail "export to a 5000-character path: exit $rc, want 2"

# a later stage's error about a design element is reported at that element's line, also by
# aems export (issue 12 F11): the title and the element size
for c in title-non-ascii:7 element-size-id-overflow:49; do
    n=${c%%:*} line=${c##*:}
    "$AEMS" export "tests/bad-input/$n.xml" --format all -o "$tmp/exp" >/dev/null 2>"$tmp/e"
    rc=$?
    [ $rc -eq 2 ] || fail "export $n: exit $rc, want 2"
    grep -q "^tests/bad-input/$n.xml:$line: error: " "$tmp/e" || fail "export $n: no FILE:$line: $(cat "$tmp/e")"
    [ ! -e "$tmp/exp" ] || fail "export $n: created the output folder"
done

snapshot >"$tmp/after"
cmp -s "$tmp/before" "$tmp/after" || { diff "$tmp/before" "$tmp/after"; fail "the previous run's files changed"; }
echo "t_run_bad_input: ok"
