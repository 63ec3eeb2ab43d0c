#!/bin/sh
# t_run_kill.sh — SIGKILL `aems run` while it writes a fine-mesh design (about 100 MB of
# decks) over a previous run: at whatever moment the kill lands, every file under a final
# name is whole — byte-identical to the previous run's or to a complete run of the new
# design — and no temporary file sits under a final name. The next run cleans up.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_run_kill: FAIL: $*" >&2; exit 1; }
sed 's|<element-size unit="mm">10</element-size>|<element-size unit="mm">2</element-size>|' \
    examples/paper-validation.xml >"$tmp/fine.xml"
"$AEMS" run "$tmp/fine.xml" -o "$tmp/ref" >/dev/null 2>&1 || fail "reference run"
for delay in 0.05 0.2 0.4; do
  rm -rf "$tmp/out"
  "$AEMS" run -o "$tmp/out" >/dev/null 2>&1 || fail "previous run"
  cp -R "$tmp/out" "$tmp/old"
  "$AEMS" run "$tmp/fine.xml" -o "$tmp/out" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  for f in "$tmp"/out/*; do
    n=$(basename "$f")
    if cmp -s "$f" "$tmp/old/$n"; then :;
    elif cmp -s "$f" "$tmp/ref/$n"; then :;
    else fail "after a kill at ${delay}s, $n is neither the previous nor a complete file"; fi
  done
  for f in "$tmp"/old/*; do
    [ -e "$tmp/out/$(basename "$f")" ] || fail "after a kill at ${delay}s, $(basename "$f") vanished"
  done
  rm -rf "$tmp/old"
done
# the next run removes what a killed run left in its hidden staging folder
"$AEMS" run -o "$tmp/out" >/dev/null 2>&1 || fail "run after the kills"
ls -A "$tmp/out" | grep -q '^\.' && fail "hidden leftovers after the next run: $(ls -A "$tmp/out" | grep '^\.')"
# a staging folder of a run that is still alive (here: a sleeping process's PID) is not
# touched; one whose process is gone is removed
sleep 60 &
live=$!
mkdir "$tmp/out/.aems-staging-$live" "$tmp/out/.aems-staging-999999999"
echo partial >"$tmp/out/.aems-staging-$live/aems_crash.k"
echo partial >"$tmp/out/.aems-staging-999999999/aems_crash.k"
"$AEMS" run -o "$tmp/out" >/dev/null 2>&1 || { kill "$live"; fail "run beside a live staging folder"; }
kill "$live" 2>/dev/null
[ -f "$tmp/out/.aems-staging-$live/aems_crash.k" ] || fail "a live run's staging folder was removed"
[ -e "$tmp/out/.aems-staging-999999999" ] && fail "a dead run's staging folder was left"
# F08 (issue 12): a symlink named like a dead run's staging folder is never followed (the
# files of the folder it points to stay), nor is a symlink inside a stale staging folder;
# a dead run's folder holding anything a staging folder never holds (a subfolder) is left
mkdir "$tmp/elsewhere" "$tmp/elsewhere2"
echo precious >"$tmp/elsewhere/thesis.tex"; echo precious >"$tmp/elsewhere2/notes.txt"
ln -s "$tmp/elsewhere" "$tmp/out/.aems-staging-999999998"
mkdir "$tmp/out/.aems-staging-999999997" "$tmp/out/.aems-staging-999999996"
ln -s "$tmp/elsewhere2" "$tmp/out/.aems-staging-999999997/.old"
ln -s "$tmp/elsewhere2/notes.txt" "$tmp/out/.aems-staging-999999997/aems_crash.k"
mkdir "$tmp/out/.aems-staging-999999996/sub"; echo keep >"$tmp/out/.aems-staging-999999996/sub/x"
"$AEMS" run -o "$tmp/out" >/dev/null 2>&1 || fail "run beside a symlinked staging name"
[ "$(cat "$tmp/elsewhere/thesis.tex" 2>/dev/null)" = precious ] ||
  fail "a file outside OUTDIR was deleted through a .aems-staging-PID symlink"
[ "$(cat "$tmp/elsewhere2/notes.txt" 2>/dev/null)" = precious ] ||
  fail "a file outside OUTDIR was deleted through a symlink inside a staging folder"
[ -L "$tmp/out/.aems-staging-999999998" ] || fail "the symlink itself was removed"
[ -e "$tmp/out/.aems-staging-999999997" ] && fail "a stale staging folder holding symlinks was left"
[ -f "$tmp/out/.aems-staging-999999996/sub/x" ] || fail "a folder that is not a staging folder was emptied"
echo "t_run_kill: ok"
