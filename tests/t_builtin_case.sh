#!/bin/sh
# t_builtin_case.sh — one built-in case (issue 11 item 2): `aems export --format all -o A`
# and `aems run -o B` without a design file write byte-identical decks (the paper's
# validation case, aems_design_default: title "Paper validation case (Tables 4 and 5)",
# t_end 0.2 s). Before, export wrote its own Table 5 model: ENDTIM 100 ms and the title
# "aems front-half vehicle".
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_builtin_case: $*"; exit 1; }

"$AEMS" export --format all -o "$tmp/A" >/dev/null 2>"$tmp/e" || fail "export exit $?: $(cat "$tmp/e")"
"$AEMS" run -o "$tmp/B" >/dev/null 2>"$tmp/e" || fail "run exit $?: $(cat "$tmp/e")"
n=0
for f in "$tmp"/A/*; do
  b=$(basename "$f")
  [ -f "$tmp/B/$b" ] || fail "aems run did not write $b"
  # byte-identical but for aems run's "aems-run:" verdict line (issue 16's deck header:
  # the design source is in both, the verdict only where it was computed)
  sh tests/deck_same.sh "$f" "$tmp/B/$b" || fail "$b differs between export and run"
  n=$((n + 1))
done
[ "$n" -ge 10 ] || fail "export wrote $n files, want the 10 decks of every format"
grep -q "^Paper validation case (Tables 4 and 5)" "$tmp/A/aems_crash.k" || fail "deck title"
# the header: the design source in both, the verdict in aems run's decks only
grep -qx '\$ aems-design: built-in' "$tmp/A/aems_crash.k" || fail "export: no aems-design line"
grep -qx '\$ aems-design: built-in' "$tmp/B/aems_crash.k" || fail "run: no aems-design line"
grep -qx '\*\* aems-design: built-in' "$tmp/B/aems_crash.inp" || fail "run: Abaqus aems-design line"
grep -q '^\$ aems-run:' "$tmp/A/aems_crash.k" && fail "export wrote a verdict line"
grep -qx '\$ aems-run: verdict: PASS' "$tmp/B/aems_crash.k" || fail "run: no verdict line"
grep -qx '\*\* aems-run: verdict: PASS' "$tmp/B/aems_crash.inp" || fail "run: Abaqus verdict line"
# *CONTROL_TERMINATION in ms (the LS-DYNA deck is mm-ms-kg): 200 ms = t_end 0.2 s
awk '/^\*CONTROL_TERMINATION/{t=1; next} t && !/^\$/{print; exit}' "$tmp/A/aems_crash.k" | grep -q "^ *200\.0 " \
  || fail "ENDTIM is not 200 ms: $(grep -A1 CONTROL_TERMINATION "$tmp/A/aems_crash.k")"
echo "t_builtin_case: ok ($n decks identical)"
