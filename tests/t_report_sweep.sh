#!/bin/sh
# t_report_sweep.sh — the report's sweep table (issue 14 item 7, part): every rule with its
# threshold and the number of points that fail it, and the crash-mode change of every γ
# row, on the paper's preliminary study (the counts of `aems sweep`: 154, 173, 240, 0, 4).
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_report_sweep: FAIL: $*"; exit 1; }
"$AEMS" run examples/paper-preliminary.xml -o "$tmp/o" > /dev/null || fail "aems run"
md="$tmp/o/report.md"
for l in '| rule 1: CM1 and still CM1 at r + 0.1 | fails 154 of 308 | points |' \
         '| rule 2: interior structure k1 not fully crushed | fails 173 of 308 | points |' \
         '| rule 3: impact (bottoming-out) loss <= 5 % of 1/2 m V0^2 | fails 240 of 308 | points |' \
         '| rule 4: kinetic energy left at t_end <= 1 % of 1/2 m V0^2 | fails 0 of 308 | points |' \
         '| rule 5: CFC 60 peak payload deceleration <= 30 g | fails 4 of 308 | points |' \
         '| rule 6: off (no OLC limit) | fails 0 of 308 | points |' \
         '| mode change, γ 1, ρ 0.25, V0 10 m/s | first CM2 at r = 1.8 | — |' \
         '| mode change, γ 1.2, ρ 0.25, V0 10 m/s | first CM2 at r = 1.8 | — |'; do
  grep -qxF "$l" "$md" || fail "report.md lacks: $l"
done
[ "$(grep -c '^| mode change, γ ' "$md")" -eq 11 ] || fail "want one mode-change row per γ (11)"
grep -q 'fails 240 of 308' "$tmp/o/report.html" || fail "report.html lacks the rule counts"
echo "t_report_sweep: ok"
