#!/bin/sh
# t_error_names.sh — issue 12 F20: a newline or ESC in the design file's name is escaped in
# FILE:LINE: error: (one line, no raw control byte on the terminal), exit 2.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_error_names: FAIL: $*"; exit 1; }
nl=$(printf 'bad\nname.xml'); esc=$(printf 'x\033[31mred.xml')
for name in "$nl" "$esc"; do
  sed 's|<m1 unit="kg">820</m1>|<m1 unit="kg">-0</m1>|' examples/paper-validation.xml > "$tmp/$name"
  "$AEMS" run "$tmp/$name" -o "$tmp/out" > /dev/null 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] || fail "exit $rc for $(printf %s "$name" | od -c | head -1)"
  [ "$(wc -l < "$tmp/err")" -eq 1 ] || fail "not one line: $(cat -A "$tmp/err")"
  if tr -d '\n' < "$tmp/err" | LC_ALL=C grep -q "$(printf '[\001-\037\177]')"; then
    fail "raw control byte: $(cat -A "$tmp/err")"
  fi
  grep -q ':9: error: element .m1.: -0 kg must be > 0$' "$tmp/err" || fail "said: $(cat -A "$tmp/err")"
done
echo "t_error_names: ok"
