#!/bin/sh
# t_pulse_cli.sh — `aems pulse` (issue 14 item 2): the include and CSV of the built-in case
# (card layout, units line, curve and stub, the CSV's speed against the LMS V0), the OLC
# line, and bad options (exit 2, an existing output file left as it was).
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_pulse_cli: FAIL: $*"; exit 1; }

"$AEMS" pulse -o "$tmp/p.k" --csv "$tmp/p.csv" --kind deceleration --filter cfc180 > "$tmp/out.txt" \
  || fail "aems pulse: $(cat "$tmp/out.txt")"
grep -q '^OLC [0-9.]* g (CFC 180; free flight to t1 = ' "$tmp/out.txt" || fail "OLC line: $(cat "$tmp/out.txt")"
grep -q '^pulse: 2001 samples every 0.0001 s (CFC 180)' "$tmp/out.txt" || fail "pulse line: $(cat "$tmp/out.txt")"
[ "$(grep -c '^\*DEFINE_CURVE_TITLE$' "$tmp/p.k")" -eq 2 ] || fail "two curves expected"
grep -q '^\$ units: time ms, velocity mm/ms, acceleration mm/ms^2 (mm-ms-kg)$' "$tmp/p.k" || fail "units line"
grep -q '^         1         1         0      9001       1.0         0 1.000E+28       0.0$' "$tmp/p.k" \
  || fail "the stub card"
head -n 1 "$tmp/p.k" | grep -q '^\*KEYWORD$' || fail "no *KEYWORD"
tail -n 1 "$tmp/p.k" | grep -q '^\*END$' || fail "no *END"
/usr/bin/python3 - "$tmp/p.k" "$tmp/p.csv" <<'PY' || fail "include and CSV disagree"
import sys
k = open(sys.argv[1]).read().split("\n")
pairs = [l for l in k if len(l) == 40 and not l.startswith(("$", "*"))]
assert len(pairs) == 2 * 2001, len(pairs)
rows = [l.split(",") for l in open(sys.argv[2]) if l[0].isdigit()]
assert len(rows) == 2001
assert float(rows[0][1]) == 10.0                     # V0 of the validation case, m/s
for i in (0, 500, 2000):
    t_ms, v = float(pairs[i][:20]), float(pairs[i][20:])
    assert abs(t_ms - 1e3 * float(rows[i][0])) < 1e-9 and abs(v - float(rows[i][1])) < 1e-9
    a = float(pairs[2001 + i][20:])                  # mm/ms^2 = 1e3 m/s^2
    assert abs(a + float(rows[i][2]) * 9.81e-3) < 1e-9
PY
# bad options: exit 2, the existing file untouched
cp "$tmp/p.k" "$tmp/p.k.before"
for opt in "--filter cfc100" "--kind jerk" "--units in-s-lb" "--dt 0" "--sled-pid x"; do
  # shellcheck disable=SC2086
  "$AEMS" pulse -o "$tmp/p.k" $opt 2> "$tmp/err.txt"; rc=$?
  [ $rc -eq 2 ] || fail "$opt: exit $rc"
  grep -q -- "${opt%% *}" "$tmp/err.txt" || fail "$opt: said $(cat "$tmp/err.txt")"
done
cmp -s "$tmp/p.k" "$tmp/p.k.before" || fail "a failed call changed the include"
"$AEMS" pulse --help | grep -q '^exit status:' || fail "--help has no exit-status line"
# --output and --csv naming one file (also as ./NAME, or through dir/..): refused before the
# run, the file untouched (issue 12 fresh attack: the CSV silently replaced the include)
case "$AEMS" in /*) abs=$AEMS ;; *) abs=$(pwd)/$AEMS ;; esac
for pair in "p.k p.k" "p.k ./p.k" "p.k sub/../p.k"; do
    set -- $pair
    mkdir -p "$tmp/sub"
    (cd "$tmp" && "$abs" pulse -o "$1" --csv "$2") >/dev/null 2>"$tmp/err.txt"
    rc=$?
    [ $rc -eq 2 ] || fail "-o $1 --csv $2: exit $rc, want 2"
    grep -q "is also the --output file" "$tmp/err.txt" || fail "-o $1 --csv $2: said $(cat "$tmp/err.txt")"
    cmp -s "$tmp/p.k" "$tmp/p.k.before" || fail "-o $1 --csv $2 changed the include"
done
# hexadecimal is not a decimal number (0x1p-10 was read as 1/1024 s)
"$AEMS" pulse --dt 0x1p-10 -o "$tmp/hex.k" >/dev/null 2>&1 && fail "--dt 0x1p-10 accepted"
[ ! -e "$tmp/hex.k" ] || fail "--dt 0x1p-10 wrote a file"
echo "t_pulse_cli: ok"
