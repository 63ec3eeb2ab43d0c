#!/bin/sh
# t_version.sh — one version (issue 14 items 6, 8): `aems --version` and `aems version` print
# include/aems/version.h's AEMS_VERSION_STRING, and so do summary.json, report.html and
# report.md of a run.
set -u
AEMS=${AEMS:-build/aems}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "t_version: FAIL: $*"; exit 1; }
v=$(sed -n 's/^#define AEMS_VERSION_STRING "\(.*\)"/\1/p' include/aems/version.h)
[ -n "$v" ] || fail "no AEMS_VERSION_STRING"
[ "$("$AEMS" --version)" = "aems $v" ] || fail "--version: $("$AEMS" --version)"
[ "$("$AEMS" version)" = "aems $v" ] || fail "version: $("$AEMS" version)"
"$AEMS" run -o "$tmp/o" >/dev/null || fail "aems run"
grep -q "\"aems_version\":[[:space:]]*\"$v\"" "$tmp/o/summary.json" || fail "summary.json"
grep -q "Written by aems $v from" "$tmp/o/report.html" || fail "report.html footer"
grep -q "(aems $v)" "$tmp/o/report.md" || fail "report.md"
echo "t_version: ok ($v)"
