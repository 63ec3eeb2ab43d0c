#!/bin/sh
# t_man.sh — the man page (issue 14 item 8): tools/aems-man.sh makes aems.1 from the binary's
# own --help texts (each printed from its command's option table), so it cannot drift: every
# command of `aems --help` has its section, every option of every `aems COMMAND --help` is in
# the page, groff renders it without a warning, and every --help (and `aems --help`) ends with
# an exit-status line; option errors all read "aems COMMAND: --option: ...". `make install` installs the same page (tests/t_install.sh).
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_man: FAIL: $*"; exit 1; }

sh tools/aems-man.sh "$AEMS" > "$tmp/aems.1" || fail "tools/aems-man.sh failed"
head -n 1 "$tmp/aems.1" | grep -q "^\.TH AEMS 1 \"\" \"aems $("$AEMS" --version | sed 's/^aems //')\"" \
  || fail "title line: $(head -n 1 "$tmp/aems.1")"
LC_ALL=C.UTF-8 groff -k -man -Tutf8 -ww -z "$tmp/aems.1" 2> "$tmp/groff.txt" || fail "groff failed"
[ -s "$tmp/groff.txt" ] && fail "groff warnings: $(head -n 5 "$tmp/groff.txt")"
commands=$("$AEMS" --help | awk '/^  [a-z]/ { print $1 }')
[ "$(echo "$commands" | wc -w)" -ge 10 ] || fail "aems --help lists only: $commands"
"$AEMS" --help | grep -q '^exit status: ' || fail "aems --help has no exit-status line"
n_opts=0
for c in $commands; do
  grep -q "^\.SS \"aems $c\"$" "$tmp/aems.1" || fail "no section for aems $c"
  "$AEMS" "$c" --help > "$tmp/help.txt" || fail "aems $c --help exited non-zero"
  grep -q '^exit status: ' "$tmp/help.txt" || fail "aems $c --help has no 'exit status:' line"
  for o in $(grep -o -- '--[a-z0-9][a-z0-9-]*' "$tmp/help.txt" | sort -u); do
    esc=$(printf '%s' "$o" | sed 's/-/\\\\-/g')
    grep -q -- "$esc" "$tmp/aems.1" || fail "aems $c: option $o is not in the man page"
    n_opts=$((n_opts + 1))
  done
done
# the doe subcommands each end with their own exit-status line too
[ "$("$AEMS" doe --help | grep -c '^exit status: ')" -ge 1 ] || fail "aems doe --help"
# rendered, the page reads as text: the options of one command in order
LC_ALL=C.UTF-8 MANWIDTH=100 man -l "$tmp/aems.1" 2>/dev/null > "$tmp/man.txt" || fail "man -l failed"
grep -q '^       --max-olc-g G$' "$tmp/man.txt" || fail "rendered page lacks the --max-olc-g tag"
grep -q '^EXIT STATUS$' "$tmp/man.txt" || fail "rendered page lacks EXIT STATUS"
# one prefix style for option errors (issue 14 item 8): "aems COMMAND: --option: ..."
for c in "lms --r x" "sweep --max-olc-g x" "design --tolerance x" "export --element-size x" \
         "pulse --dt x" "run --tuning x" "sweep --threads -1" "lms --method rk4"; do
  # shellcheck disable=SC2086
  "$AEMS" $c > /dev/null 2> "$tmp/err.txt"; rc=$?
  cmd=${c%% *}; opt=$(echo "$c" | cut -d' ' -f2)
  [ $rc -eq 2 ] || fail "aems $c: exit $rc"
  grep -q -- "^aems $cmd: $opt: " "$tmp/err.txt" || fail "aems $c said: $(cat "$tmp/err.txt")"
done
echo "t_man: ok ($(echo "$commands" | wc -w) commands, $n_opts option mentions)"
