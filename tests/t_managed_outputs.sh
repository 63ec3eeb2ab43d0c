#!/bin/sh
# t_managed_outputs.sh — files aems writes into a folder it manages (aems fe DIR's fe.json,
# fe_history.csv, fe_report.html; a study's doe.csv, collect.*) replace their final name
# itself: a symlink planted there is replaced, its target never written (issue 12, fresh
# attack: `ln -s /etc/passwd DIR/fe_report.html` had aems fe write its report over
# /etc/passwd when run as root). aems fe's three files commit as a set (a folder in the way
# of one: exit 2, none of them written). The victim here is a scratch file.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_managed_outputs: FAIL: $*" >&2; exit 1; }

echo "precious" >"$tmp/victim"
cp -r tests/data/fe/validation-h20 "$tmp/fe"
ln -s "$tmp/victim" "$tmp/fe/fe_report.html"
ln -s "$tmp/victim" "$tmp/fe/fe.json"
"$AEMS" fe "$tmp/fe" >/dev/null 2>"$tmp/e" || fail "aems fe: $(cat "$tmp/e")"
[ "$(cat "$tmp/victim")" = precious ] || fail "aems fe wrote through a symlink into its target"
[ -f "$tmp/fe/fe_report.html" ] && [ ! -L "$tmp/fe/fe_report.html" ] || fail "fe_report.html is not a regular file"
[ ! -L "$tmp/fe/fe.json" ] || fail "fe.json is still the symlink"
grep -q '"format":[[:space:]]*"aems-fe 1"' "$tmp/fe/fe.json" || fail "fe.json content"

# a folder in the way of fe.json: exit 2, and neither of the other two files is written
cp -r tests/data/fe/validation-h20 "$tmp/fe2"
mkdir "$tmp/fe2/fe.json"
"$AEMS" fe "$tmp/fe2" >/dev/null 2>"$tmp/e"
rc=$?
[ $rc -eq 2 ] || fail "fe.json a folder: exit $rc, want 2 ($(cat "$tmp/e"))"
[ ! -e "$tmp/fe2/fe_history.csv" ] && [ ! -e "$tmp/fe2/fe_report.html" ] || fail "fe.json a folder: a partial set was written"
ls -A "$tmp/fe2" | grep -q '^\.aems-staging' && fail "a staging folder was left"

# doe: a study's own files are replaced, never written through
sed -e 's|<solver>calculix</solver>|<solver>none</solver>|' examples/doe-validation.xml >"$tmp/doe.xml"
"$AEMS" doe "$tmp/doe.xml" -o "$tmp/s" --quiet >/dev/null 2>"$tmp/e" || fail "doe generate: $(cat "$tmp/e")"
ln -sf "$tmp/victim" "$tmp/s/collect.csv"
ln -sf "$tmp/victim" "$tmp/s/doe_report.html"
"$AEMS" doe collect "$tmp/s" >/dev/null 2>"$tmp/e"
[ "$(cat "$tmp/victim")" = precious ] || fail "doe collect wrote through a symlink into its target"
[ -f "$tmp/s/collect.csv" ] && [ ! -L "$tmp/s/collect.csv" ] || fail "collect.csv is not a regular file ($(cat "$tmp/e"))"
echo "t_managed_outputs: ok"
