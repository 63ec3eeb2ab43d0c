#!/bin/sh
# t_deck_title.sh — a title from the design file never becomes a keyword or comment line in
# a deck (issue 12, X1): "*END", "$ x", " **x", "a--b" are written through fe_safe_text
# (src/fe/export_common.c) into the LS-DYNA *TITLE card, the Abaqus *HEADING, the CalculiX
# decks' comment line, the mesh include's comment and the VTU's XML comment.
set -u
AEMS=${AEMS:-build/aems}
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
fail() { echo "t_deck_title: FAIL: $*" >&2; exit 1; }
check() { # TITLE EXPECTED-CARD-TEXT
  sed "s|<title>Paper validation case (Tables 4 and 5)</title>|<title>$1</title>|" \
    examples/paper-validation.xml >"$d/t.xml"
  rm -rf "$d/out"
  "$AEMS" run "$d/t.xml" -o "$d/out" >/dev/null 2>"$d/e" || fail "title '$1': $(cat "$d/e")"
  k=$d/out/aems_crash.k; inp=$d/out/aems_crash.inp
  [ "$(sed -n '/^\*TITLE$/{n;p;}' "$k")" = "$2" ] || fail "title '$1': LS-DYNA card '$(sed -n '/^\*TITLE$/{n;p;}' "$k")'"
  [ "$(sed -n '/^\*HEADING$/{n;p;}' "$inp")" = "$2" ] || fail "title '$1': Abaqus heading '$(sed -n '/^\*HEADING$/{n;p;}' "$inp")'"
  # the only *END of the LS-DYNA deck is its last line; no keyword line the template lacks
  [ "$(grep -c '^\*END$' "$k")" -eq 1 ] && [ "$(tail -n 1 "$k")" = "*END" ] || fail "title '$1': a stray *END in the .k"
  grep -q '^\*END$' "$inp" "$d/out/aems_crash_mesh.inp" && fail "title '$1': *END in an Abaqus deck"
  for f in "$d"/out/ccx_*.inp; do
    [ "$(head -n 1 "$f")" = "** $2" ] || fail "title '$1': $(basename "$f") line 1 '$(head -n 1 "$f")'"
  done
  head -n 1 "$d/out/aems_crash_mesh.inp" | grep -q "^\*\* aems mesh of '$2'" || fail "title '$1': mesh include comment"
  xmllint --noout "$d/out/aems_model.vtu" 2>"$d/x" || fail "title '$1': the VTU is not well-formed: $(head -2 "$d/x")"
}
check '*END' 'END'
check '**NODE' 'NODE'
check '$ comment' 'comment'
check '  *KEYWORD x' 'KEYWORD x'
check 'crash--test' 'crash-_test'
check '***' 'aems'
# the Markdown report shows a title as text, never as HTML
sed 's|<title>Paper validation case (Tables 4 and 5)</title>|<title>\&lt;script\&gt;x\&lt;/script\&gt; \&amp;amp;</title>|' \
  examples/paper-validation.xml >"$d/h.xml"
rm -rf "$d/out"; "$AEMS" run "$d/h.xml" -o "$d/out" >/dev/null 2>"$d/e" || fail "html title: $(cat "$d/e")"
[ "$(head -n 1 "$d/out/report.md")" = "# aems report: &lt;script&gt;x&lt;/script&gt; &amp;amp;" ] ||
  fail "report.md title: $(head -n 1 "$d/out/report.md")"
echo "t_deck_title: ok"
