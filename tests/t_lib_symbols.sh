#!/bin/sh
# t_lib_symbols.sh — libaems.a exports only aems_-prefixed symbols (issue 11 item 1, "Done
# when"): every global symbol `nm -g --defined-only` lists must start with aems_. Skipped
# (exit 77) when nm is not installed.
BUILD=${BUILD:-build}
command -v nm >/dev/null 2>&1 || { echo "t_lib_symbols: nm not found: skipped"; exit 77; }
lib="$BUILD/libaems.a"
[ -f "$lib" ] || { echo "t_lib_symbols: $lib missing (make all)"; exit 1; }
nm -g --defined-only "$lib" >"${TMPDIR:-/tmp}/aems-nm.$$" || { echo "t_lib_symbols: nm failed"; exit 1; }
n=$(awk 'NF >= 3 { print $3 }' "${TMPDIR:-/tmp}/aems-nm.$$" | grep -c '^aems_')
bad=$(awk 'NF >= 3 { print $3 }' "${TMPDIR:-/tmp}/aems-nm.$$" | grep -v '^aems_')
rm -f "${TMPDIR:-/tmp}/aems-nm.$$"
[ "$n" -gt 100 ] || { echo "t_lib_symbols: only $n aems_ symbols: is $lib the library?"; exit 1; }
if [ -n "$bad" ]; then
  echo "t_lib_symbols: libaems.a exports symbols without the aems_ prefix:"
  echo "$bad"
  exit 1
fi
echo "t_lib_symbols: ok ($n global symbols, all aems_)"
