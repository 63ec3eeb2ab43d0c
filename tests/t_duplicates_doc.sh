#!/bin/sh
# t_duplicates_doc.sh — issue 11's "duplicates on src/ lists no pair of six or more lines
# that is not a documented exception": the pairs that `duplicates --repo src` finds must be
# exactly the lines of docs/architecture.md "Duplicates: documented exceptions" (a new pair
# is new duplication: remove it, or document it there with its reason; a listed pair that is
# gone is removed from the list). Skipped (exit 77) where the duplicates command is not
# installed (it is a tool of the development machine, not a Debian package) or cannot read
# the whole tree in its time.
command -v duplicates >/dev/null 2>&1 || { echo "t_duplicates_doc: duplicates not found: skipped"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/aems-dups-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
duplicates --repo src --most 200 --seconds 120 >"$tmp/out" 2>&1
if grep -q '^incomplete:' "$tmp/out"; then
  echo "t_duplicates_doc: duplicates did not finish: skipped"; grep '^incomplete:' "$tmp/out"; exit 77
fi
grep -q 'pairs of places\|no duplicates' "$tmp/out" || { cat "$tmp/out"; echo "t_duplicates_doc: FAIL: no summary line"; exit 1; }
sed -n 's/^D[0-9]* \([^:]*\):[^ ]* ~ \([^:]*\):.*/\1 ~ \2/p' "$tmp/out" | LC_ALL=C sort >"$tmp/found"
sed -n 's/^- `\([^`]*\)` ~ `\([^`]*\)`:.*/\1 ~ \2/p' docs/architecture.md | LC_ALL=C sort >"$tmp/listed"
[ -s "$tmp/listed" ] || { echo "t_duplicates_doc: FAIL: no exception lines in docs/architecture.md"; exit 1; }
if ! cmp -s "$tmp/found" "$tmp/listed"; then
  echo "t_duplicates_doc: FAIL: duplicates on src/ and the documented exceptions differ"
  echo "(< found by duplicates, not documented; > documented, no longer found):"
  diff "$tmp/found" "$tmp/listed" | grep '^[<>]'
  exit 1
fi
echo "t_duplicates_doc: ok ($(wc -l <"$tmp/found") pairs, each a documented exception)"
