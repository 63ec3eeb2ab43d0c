#!/bin/sh
# deck_same.sh A B — are decks A and B the same but for the provenance lines that only
# aems run writes ("$ aems-run: ..." in the LS-DYNA deck, "** aems-run: ..." in the Abaqus
# one: the verdict, issue 16, docs/fe-model.md "Deck header")? With DECK_SAME_DESIGN=any the
# "aems-design:" lines (the design file) are ignored too, for decks of one case written from
# two design sources (the built-in case and its example file). Exit 0 if the same, 1 (with
# the first differences on stdout) if not. A helper of the t_*.sh scripts, not a test.
pat='^(\$|\*\*) aems-run: '
[ "${DECK_SAME_DESIGN:-}" = any ] && pat='^(\$|\*\*) aems-(run|design): '
tmp=$(mktemp -d /tmp/aems-deck-same-XXXXXX)
trap 'rm -rf "$tmp"' EXIT
grep -Ev "$pat" "$1" >"$tmp/a"
grep -Ev "$pat" "$2" >"$tmp/b"
cmp -s "$tmp/a" "$tmp/b" && exit 0
diff "$tmp/a" "$tmp/b" | head -n 6
exit 1
