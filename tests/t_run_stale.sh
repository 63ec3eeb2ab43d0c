#!/bin/sh
# t_run_stale.sh — a new `aems run` into an old folder removes the files the previous run
# wrote (listed in its summary.json "files") that this run does not write, and nothing else
# (issue 14 item 10): the *_left / *_right CalculiX decks of a mirrored layout go, a user's
# file, a hidden file, a symlink and anything outside the folder stay; a summary.json that
# aems did not write removes nothing; a failed run removes nothing.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_run_stale: FAIL: $*"; exit 1; }

# the validation case on the mirrored layout (every member twice)
sed -e 's|<layout>front-half</layout>|<layout>front-half-mirrored</layout>|' \
    -e 's|<member name="\([a-z0-9]*\)" region="\([12]\)">|<member name="\1" region="\2" count="2">|' \
    examples/paper-validation.xml > "$tmp/mirrored.xml"
grep -q 'count="2"' "$tmp/mirrored.xml" || fail "could not write the mirrored design"
"$AEMS" run "$tmp/mirrored.xml" -o "$tmp/d" > /dev/null || fail "mirrored run"
[ -f "$tmp/d/ccx_axial_k1p_left.inp" ] && [ -f "$tmp/d/ccx_axial_k2pp_right.inp" ] \
  || fail "the mirrored run wrote no _left/_right decks: $(ls "$tmp/d")"
echo mine > "$tmp/d/mynotes.txt"
echo hidden > "$tmp/d/.hidden"

# the built-in (front-half) case into the same folder: exactly a fresh run's files remain,
# plus the user's own
"$AEMS" run -o "$tmp/d" > /dev/null || fail "second run"
"$AEMS" run -o "$tmp/fresh" > /dev/null || fail "fresh run"
ls "$tmp/fresh" > "$tmp/want.txt"
echo mynotes.txt >> "$tmp/want.txt"
ls "$tmp/d" | sort > "$tmp/got.txt"
sort "$tmp/want.txt" | cmp -s - "$tmp/got.txt" || fail "files after the second run: $(diff "$tmp/got.txt" "$tmp/want.txt")"
[ "$(cat "$tmp/d/mynotes.txt")" = mine ] && [ -f "$tmp/d/.hidden" ] || fail "a user's file was touched"
for f in $(cat "$tmp/want.txt"); do
  [ "$f" = mynotes.txt ] || cmp -s "$tmp/d/$f" "$tmp/fresh/$f" || fail "$f differs from a fresh run's"
done

# a manifest that names what aems never wrote: only regular files inside the folder go
echo outside > "$tmp/outside.txt"
ln -s "$tmp/outside.txt" "$tmp/d/link.txt"
echo victim > "$tmp/d/victim.txt"
mkdir "$tmp/d/sub" && echo x > "$tmp/d/sub/x"
/usr/bin/python3 - "$tmp/d/summary.json" <<'PY' || fail "manifest rewrite"
import json, sys
p = sys.argv[1]
s = json.load(open(p))
s["files"] += ["../outside.txt", "sub/x", "sub", ".hidden", "link.txt", "victim.txt"]
json.dump(s, open(p, "w"))
PY
"$AEMS" run -o "$tmp/d" > /dev/null || fail "third run"
[ -e "$tmp/d/victim.txt" ] && fail "a file the previous manifest listed was not removed"
[ "$(cat "$tmp/outside.txt")" = outside ] || fail "a file outside the folder was touched"
[ -L "$tmp/d/link.txt" ] && [ -f "$tmp/d/sub/x" ] && [ -f "$tmp/d/.hidden" ] \
  || fail "a symlink, a subfolder's file or a hidden file was removed"

# a summary.json aems did not write (another format): nothing is removed
echo victim > "$tmp/d/victim2.txt"
printf '{"format": "someone-else", "files": ["victim2.txt"]}\n' > "$tmp/d/summary.json"
"$AEMS" run -o "$tmp/d" > /dev/null || fail "fourth run"
[ -f "$tmp/d/victim2.txt" ] || fail "a foreign summary.json's list was used"

# a failed run removes nothing: point the manifest at victim2 and fail the run
/usr/bin/python3 - "$tmp/d/summary.json" <<'PY' || fail "manifest rewrite 2"
import json, sys
p = sys.argv[1]
s = json.load(open(p))
s["files"].append("victim2.txt")
json.dump(s, open(p, "w"))
PY
sed 's|<m1 unit="kg">820</m1>|<m1 unit="kg">-1</m1>|' examples/paper-validation.xml > "$tmp/bad.xml"
"$AEMS" run "$tmp/bad.xml" -o "$tmp/d" > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "bad design: exit $rc"
[ -f "$tmp/d/victim2.txt" ] || fail "a failed run removed a file"
echo "t_run_stale: ok"
