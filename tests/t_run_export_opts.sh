#!/bin/sh
# t_run_export_opts.sh — `aems run` takes the export overrides of `aems export` (issue 14
# item 9: --format, --element-size, --units, --layout, --templates, --gap) and a design's
# <layout> takes a layout file path as `aems export --layout` does (item 11), relative to the
# design file's folder; bad values: exit 2, the folder untouched.
set -u
AEMS=${AEMS:-build/aems}
case $AEMS in /*) AEMS_ABS=$AEMS ;; *) AEMS_ABS=$(pwd)/$AEMS ;; esac
top=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_run_export_opts: FAIL: $*"; exit 1; }

# 1. one format, coarser shells, SI units: the same deck as aems export with those options
"$AEMS" run --format lsdyna --element-size 0.02 --units si -o "$tmp/a" > /dev/null || fail "run with overrides"
"$AEMS" export --format lsdyna --element-size 0.02 --units si -o "$tmp/e" > /dev/null || fail "export"
sh tests/deck_same.sh "$tmp/a/aems_crash.k" "$tmp/e/aems_crash.k" >/dev/null ||
  fail "aems run's deck differs from aems export's (but for the verdict line)"
for f in aems_crash.inp aems_model.vtu ccx_verify.json; do
  [ -e "$tmp/a/$f" ] && fail "--format lsdyna also wrote $f"
done
"$AEMS" run -o "$tmp/d" > /dev/null || fail "default run"
/usr/bin/python3 - "$tmp/a/summary.json" "$tmp/d/summary.json" <<'PY' || fail "summary of the overridden run"
import json, sys
a, d = (json.load(open(p)) for p in sys.argv[1:3])
ea, ed = a["fe_mass_balance"]["elements"], d["fe_mass_balance"]["elements"]
assert ea < ed / 3, (ea, ed)            # 20 mm shells instead of 10 mm: about a quarter
assert abs(a["fe_mass_balance"]["total_kg"] - 1025) < 1e-6
PY
# 2. templates: an analyst's copy with one more comment line
cp -R templates "$tmp/tpl"
printf '$ site template of the crash group\n' >> "$tmp/tpl/lsdyna/main.k"
"$AEMS" run --format lsdyna --templates "$tmp/tpl" -o "$tmp/t" > /dev/null || fail "--templates"
grep -q '^\$ site template of the crash group$' "$tmp/t/aems_crash.k" || fail "--templates not used"
# 3. a layout file, given on the command line or as <layout> in a design beside it: the
#    same decks as the built-in layout of that name
"$AEMS" run --layout meshes/front-half.xml --format lsdyna -o "$tmp/l" > /dev/null || fail "--layout FILE"
"$AEMS" run --format lsdyna -o "$tmp/l0" > /dev/null || fail "builtin lsdyna run"
cmp -s "$tmp/l/aems_crash.k" "$tmp/l0/aems_crash.k" || fail "--layout meshes/front-half.xml differs"
mkdir -p "$tmp/car/layouts"
cp meshes/front-half.xml "$tmp/car/layouts/mine.xml"
sed 's|<layout>front-half</layout>|<layout>layouts/mine.xml</layout>|' examples/paper-validation.xml > "$tmp/car/car.xml"
grep -q 'layouts/mine.xml' "$tmp/car/car.xml" || fail "design rewrite"
cd /tmp && "$AEMS_ABS" run "$tmp/car/car.xml" --format lsdyna -o "$tmp/c" > /dev/null; rc=$?; cd "$top"
[ $rc -eq 0 ] || fail "a design with <layout>layouts/mine.xml</layout>, run from elsewhere: exit $rc"
"$AEMS" run examples/paper-validation.xml --format lsdyna -o "$tmp/c0" > /dev/null || fail "example run"
DECK_SAME_DESIGN=any sh tests/deck_same.sh "$tmp/c/aems_crash.k" "$tmp/c0/aems_crash.k" >/dev/null ||
  fail "the design's layout file gives other decks (but for the design file's name)"
# a missing layout file: FILE:LINE: error: at <layout>, exit 2, nothing written
sed 's|<layout>front-half</layout>|<layout>layouts/none.xml</layout>|' examples/paper-validation.xml > "$tmp/car/bad.xml"
line=$(grep -n '<layout>' "$tmp/car/bad.xml" | cut -d: -f1)
"$AEMS" run "$tmp/car/bad.xml" -o "$tmp/c" 2> "$tmp/err.txt" > /dev/null; rc=$?
[ $rc -eq 2 ] || fail "missing layout file: exit $rc"
grep -q "^$tmp/car/bad.xml:$line: error: element 'layout': .*layouts/none.xml" "$tmp/err.txt" \
  || fail "missing layout file message: $(cat "$tmp/err.txt")"
DECK_SAME_DESIGN=any sh tests/deck_same.sh "$tmp/c/aems_crash.k" "$tmp/c0/aems_crash.k" >/dev/null ||
  fail "a failed run changed the folder"
# 4. a mirrored layout needs count 2 in the design: said at the member, exit 2
"$AEMS" run --layout front-half-mirrored -o "$tmp/d" 2> "$tmp/err.txt" > /dev/null; rc=$?
[ $rc -eq 2 ] || fail "mirrored layout with count 1: exit $rc"
grep -q "count n = 1 but layout front-half-mirrored places 2" "$tmp/err.txt" || fail "count message: $(cat "$tmp/err.txt")"
# 5. bad values: exit 2, the folder untouched
cp "$tmp/d/summary.json" "$tmp/summary.before"
for opt in "--format step" "--units furlong-fortnight" "--element-size x" "--gap y"; do
  # shellcheck disable=SC2086
  "$AEMS" run $opt -o "$tmp/d" > /dev/null 2> "$tmp/err.txt"; rc=$?
  [ $rc -eq 2 ] || fail "$opt: exit $rc"
  grep -q "^aems run: ${opt%% *}: " "$tmp/err.txt" || fail "$opt said: $(cat "$tmp/err.txt")"
done
cmp -s "$tmp/d/summary.json" "$tmp/summary.before" || fail "a bad option changed the folder"
echo "t_run_export_opts: ok"
