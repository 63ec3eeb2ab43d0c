#!/bin/sh
# t_deck_fields_si.sh — fields never run together (issue 16 item 1): with --units si the
# LS-DYNA deck's *MAT_PIECEWISE_LINEAR_PLASTICITY once read "0.3180000000." (ν = 0.3 and
# Sy = 1.8e8 Pa with no blank between). Every 10-column real field now starts with a blank:
# the card reads back as ρ 7850, E 2.1e11, ν 0.3, Sy 1.8e8, C 40.4 1/s, P 5, the curve
# 1.8e8 / 3e8 / 3e8 Pa, and no data line of the deck has a field without a leading blank.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d /tmp/aems-si-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
"$AEMS" export --format lsdyna --units si -o "$tmp" >/dev/null 2>&1 || { echo "t_deck_fields_si: export failed"; exit 1; }
/usr/bin/python3 - "$tmp/aems_crash.k" <<'PYEOF' || exit 1
import sys
lines = open(sys.argv[1]).read().split("\n")
i = lines.index("*MAT_PIECEWISE_LINEAR_PLASTICITY")
data = [l for l in lines[i + 1:i + 9] if not l.startswith("$")]
f = lambda l, k: float(l[10 * k:10 * k + 10])
want = [(0, [1, 7850, 2.1e11, 0.3, 1.8e8, 0, 0, 0]), (1, [40.4, 5, 0, 0, 0]),
        (3, [1.8e8, 3e8, 3e8, 0, 0, 0, 0, 0])]
for row, vals in want:
    got = [f(data[row], k) for k in range(len(vals))]
    if got != [float(v) for v in vals]:
        raise SystemExit("t_deck_fields_si: MAT_024 row %d reads %r, want %r" % (row, got, vals))
# every 10-column field of the material and section cards starts with a blank
for l in data:
    for k in range(len(l) // 10):
        if l[10 * k] != " ":
            raise SystemExit("t_deck_fields_si: field %d of %r has no leading blank" % (k, l))
print("t_deck_fields_si: ok")
PYEOF
