#!/bin/sh
# t_output_set.sh — a run's and an export's files commit as a set (issue 12, F09 F10 F18):
# a commit that cannot complete leaves every previous file byte for byte and creates no
# file, with a message that says so; a failed run or export creates no output folder; a
# final name that is a symlink is replaced itself (its target untouched).
set -u
AEMS=${AEMS:-build/aems}
d=$(mktemp -d) || exit 1
trap 'chmod -R u+w "$d" 2>/dev/null; rm -rf "$d"' EXIT
fail() { echo "t_output_set: FAIL: $*" >&2; exit 1; }
# same(A, B): folder A holds exactly B's entries (hidden ones too, with their types) and
# its regular files are byte for byte B's
listing() { (cd "$1" && find . -printf '%y %p\n' | sort && find . -type f -exec md5sum {} + | sort); }
same() { [ "$(listing "$1")" = "$(listing "$2")" ]; }

# F09: summary.json is a folder: refused before anything moved, nothing changed
"$AEMS" run -o "$d/out" >/dev/null || fail "previous run"
rm "$d/out/summary.json"; mkdir "$d/out/summary.json"; echo x >"$d/out/summary.json/keep"
cp -a "$d/out" "$d/before"
"$AEMS" run examples/paper-preliminary.xml -o "$d/out" >/dev/null 2>"$d/e"; rc=$?
[ $rc -eq 2 ] || fail "F09: exit $rc, want 2"
want="aems run: $d/out/summary.json: cannot replace: it is a folder, not a file (nothing in $d/out was changed)"
[ "$(cat "$d/e")" = "$want" ] || fail "F09: want '$want', got '$(cat "$d/e")'"
same "$d/out" "$d/before" || fail "F09: the folder changed: $(listing "$d/out" | head -3)"

# the same for a FIFO under a final name (a run's, then an export's)
rm -rf "$d/out/summary.json" "$d/before" "$d/out/report.md"; mkfifo "$d/out/report.md"; cp -a "$d/out" "$d/before"
timeout 30 "$AEMS" run -o "$d/out" >/dev/null 2>"$d/e"; rc=$?
[ $rc -eq 2 ] || fail "FIFO final name: exit $rc"
grep -q "report.md: cannot replace: it is a FIFO" "$d/e" || fail "FIFO final name: $(cat "$d/e")"
same "$d/out" "$d/before" || fail "FIFO final name: the folder changed"
[ -p "$d/out/report.md" ] || fail "the FIFO was replaced"
rm -rf "$d/out" "$d/before"

# F10: `aems export --format all` with an Abaqus template error: no file changes
"$AEMS" export --format all -o "$d/exp" >/dev/null || fail "previous export"
cp -R templates "$d/tpl"; printf '** {{no_such_card}}\n' >>"$d/tpl/abaqus/main.inp"
cp -a "$d/exp" "$d/before"
"$AEMS" export --format all -o "$d/exp" --element-size 0.02 --templates "$d/tpl" \
  >"$d/o" 2>"$d/e"; rc=$?
[ $rc -eq 2 ] || fail "F10: exit $rc, want 2"
grep -q "no_such_card" "$d/e" || fail "F10: message: $(cat "$d/e")"
[ -s "$d/o" ] && fail "F10: a failed export printed 'wrote': $(cat "$d/o")"
same "$d/exp" "$d/before" || fail "F10: files changed: $(listing "$d/exp" | head -3)"
# the export's set commit also refuses a folder under a final name (a VTU file here)
rm "$d/exp/aems_model.vtu"; mkdir "$d/exp/aems_model.vtu"; rm -rf "$d/before"; cp -a "$d/exp" "$d/before"
"$AEMS" export --format all -o "$d/exp" --element-size 0.02 >/dev/null 2>"$d/e"
[ $? -ne 0 ] || fail "export over a folder named aems_model.vtu succeeded"
grep -q "aems_model.vtu: cannot replace: it is a folder" "$d/e" || fail "export: $(cat "$d/e")"
same "$d/exp" "$d/before" || fail "export over a folder: files changed"

# F18: a failed export or run creates no output folder (nor the missing parents)
"$AEMS" export --format all -o "$d/new/exp" --templates /nonexistent >/dev/null 2>&1
[ $? -eq 2 ] || fail "F18: export with missing templates: want exit 2"
[ -e "$d/new" ] && fail "F18: a failed export created $(ls -d "$d/new"*)"
(trap '' XFSZ; ulimit -f 64 && exec "$AEMS" run -o "$d/new/run") >/dev/null 2>"$d/e"
[ $? -eq 2 ] || fail "F18: run beyond a file-size limit: want exit 2"
grep -q "^aems run: $d/new/run/aems_crash.k: write failed: File too large" "$d/e" ||
  fail "F18: the write error names the final path: $(cat "$d/e")"
[ -e "$d/new" ] && fail "F18: a failed run created $(ls -d "$d/new"*)"
ls -A "$d" | grep -q '^\.aems-staging' && fail "F18: a staging folder was left beside OUTDIR"
# a successful run into a missing folder creates it (and its parents), with no staging left
"$AEMS" run -o "$d/new/run" >/dev/null || fail "run into a new nested folder"
[ -f "$d/new/run/summary.json" ] || fail "run into a new nested folder: no summary.json"
ls -A "$d/new" "$d/new/run" | grep -q '^\.' && fail "hidden leftovers after a run into a new folder"

# a final name that is a symlink: the link is replaced by the new file, its target untouched
echo precious >"$d/target.md"; rm "$d/new/run/report.md"; ln -s "$d/target.md" "$d/new/run/report.md"
"$AEMS" run -o "$d/new/run" >/dev/null || fail "run over a symlinked report.md"
[ "$(cat "$d/target.md")" = precious ] || fail "the symlink's target was written"
[ -f "$d/new/run/report.md" ] && [ ! -L "$d/new/run/report.md" ] || fail "report.md is not a file"
echo "t_output_set: ok"
