#!/bin/sh
# t_export_cli.sh — `aems export`: bad options exit 2 with a message; the decks are written,
# identical on a rerun; a failed export (unknown placeholder in --templates) leaves the
# previous deck untouched; a failed write (file-size limit) names the file and the reason.
set -u
AEMS=${AEMS:-build/aems}
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
fail() { echo "t_export_cli: $*"; exit 1; }

"$AEMS" export --format lsdyna >/dev/null 2>"$d/e"; [ $? -eq 2 ] || fail "no -o: want exit 2"
"$AEMS" export --format nastran -o "$d/x" 2>"$d/e"; [ $? -eq 2 ] || fail "bad format: exit 2"
grep -q "nastran" "$d/e" || fail "bad format: message must name it"
"$AEMS" export --format vtu -o "$d/x" --units furlong 2>"$d/e"; [ $? -eq 2 ] || fail "units"
"$AEMS" export --format vtu -o "$d/x" --element-size abc 2>"$d/e"; [ $? -eq 2 ] || fail "size"
"$AEMS" export --format vtu -o "$d/x" --thickness k9=1e-3 2>"$d/e"; [ $? -eq 2 ] || fail "k9"
grep -q "k9" "$d/e" || fail "--thickness: message must name the member"
"$AEMS" export --format vtu -o "$d/x" --thickness k1p=1.5 2>"$d/e"; [ $? -eq 2 ] || fail "mm"
"$AEMS" export --format vtu -o "$d/x" --layout "$d/none.xml" 2>"$d/e"; [ $? -eq 2 ] || fail "layout"
# a layout whose bytes are not its declared encoding: libxml2's own messages ("encoding
# error : ...", "I/O error : encoder error") are not printed, one FILE:LINE: error: line is
printf '<?xml version="1.0" encoding="EUC-JP"?>\n<aems-layout name="x" version="1">\n<tube name="\274\155\377\377"/>\n</aems-layout>\n' >"$d/enc.xml"
"$AEMS" export --format vtu -o "$d/x" --layout "$d/enc.xml" 2>"$d/e"; [ $? -eq 2 ] || fail "encoding"
want="$d/enc.xml:1: error: not well-formed XML: input conversion failed due to input error, bytes 0xBC 0x6D 0xFF 0xFF"
[ "$(cat "$d/e")" = "$want" ] || fail "encoding: want '$want', got '$(cat "$d/e")'"

for run in a b; do
  "$AEMS" export --format lsdyna -o "$d/$run" --element-size 0.02 --thickness k1p=1.6e-3 \
    >"$d/out" || fail "export $run failed"
  "$AEMS" export --format abaqus -o "$d/$run" --element-size 0.02 --thickness k1p=1.6e-3 \
    >/dev/null || fail "abaqus $run failed"
  "$AEMS" export --format vtu -o "$d/$run" --element-size 0.02 --thickness k1p=1.6e-3 \
    >/dev/null || fail "vtu $run failed"
done
for f in aems_crash.k aems_crash.inp aems_crash_mesh.inp aems_model.vtu; do
  cmp -s "$d/a/$f" "$d/b/$f" || fail "$f differs between two runs"
done
grep -q "m1 820 + m2 205" "$d/out" || fail "the mass balance line is missing"
grep -q "^k1p (member k1p, region 1, t 1.6 mm)" "$d/a/aems_crash.k" || fail "--thickness ignored"

# an analyst's template with a typo: exit 2, message with file:line, old deck untouched
mkdir -p "$d/tpl/lsdyna"
sed 's/{{t_end}}/{{t_ned}}/' templates/lsdyna/main.k > "$d/tpl/lsdyna/main.k"
cp "$d/a/aems_crash.k" "$d/keep.k"
"$AEMS" export --format lsdyna -o "$d/a" --element-size 0.02 --thickness k1p=1.6e-3 \
  --templates "$d/tpl" 2>"$d/e"; [ $? -eq 2 ] || fail "template typo: want exit 2"
grep -qx "$d/tpl/lsdyna/main.k:13: error: unknown placeholder {{t_ned}}" "$d/e" || fail "message: $(cat "$d/e")"
cmp -s "$d/a/aems_crash.k" "$d/keep.k" || fail "a failed export changed the old deck"
ls -a "$d/a" | grep -q tmp && fail "a temporary file was left behind"

# a write that fails (a file-size limit stands for a full disk): one line naming the file
# being written and the system's reason, nothing left in the folder
for case in lsdyna:aems_crash.k abaqus:aems_crash_mesh.inp vtu:aems_model.vtu \
            calculix:ccx_axial_k1p.inp; do
  fmt=${case%%:*}; file=${case#*:}
  (trap '' XFSZ; ulimit -f 64 && exec "$AEMS" export --format "$fmt" -o "$d/lim-$fmt" \
     --element-size 0.01) >/dev/null 2>"$d/e" && fail "$fmt: a write beyond the limit succeeded"
  want="aems export: $d/lim-$fmt/$file: write failed: File too large"
  [ "$(cat "$d/e")" = "$want" ] || fail "$fmt: want '$want', got '$(cat "$d/e")'"
  [ -e "$d/lim-$fmt" ] && fail "$fmt: the failed export created its folder: $(ls -A "$d/lim-$fmt")"
  ls -A "$d" | grep -q "^\.aems-staging" && fail "$fmt: a staging folder was left"
done
exit 0
