#!/bin/sh
# t_install.sh — `make install PREFIX=… DESTDIR=…` installs the binary, headers, library and
# aems.pc; a small program compiled with `pkg-config --cflags --libs aems` links and gives the
# Table 4 tuning; the installed binary runs from another folder (embedded schema/templates).
set -eu
BUILD=${BUILD:-build}
[ "$BUILD" = build ] || { echo "t_install: only for the plain build"; exit 77; }
top=$(pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
make -s --no-print-directory install PREFIX=/opt/aems DESTDIR="$tmp/root" >/dev/null
inst="$tmp/root/opt/aems"
for f in bin/aems lib/libaems.a include/aems/lms.h include/aems/column.h lib/pkgconfig/aems.pc \
         share/man/man1/aems.1; do
  [ -f "$inst/$f" ] || { echo "t_install: $f not installed"; exit 1; }
done
# The man page is the one tools/aems-man.sh makes from this binary (tests/t_man.sh checks it)
sh tools/aems-man.sh "$BUILD/aems" | cmp -s - "$inst/share/man/man1/aems.1" \
  || { echo "t_install: the installed aems.1 is not tools/aems-man.sh's"; exit 1; }
grep -q '^\.SS "aems verify"$' "$inst/share/man/man1/aems.1" || { echo "t_install: aems.1 lacks verify"; exit 1; }
# The .pc file names the PREFIX; point pkg-config at the DESTDIR copy.
sed "s|^prefix=.*|prefix=$inst|" "$inst/lib/pkgconfig/aems.pc" > "$tmp/aems.pc"
cat > "$tmp/prog.c" <<'C'
#include <stdio.h>
#include <aems/lms.h>
#include <aems/pipeline.h> /* aems_lms_case_validation: the built-in case */
int main(void)
{
    aems_lms_case c;
    aems_lms_tuning t;
    aems_lms_case_validation(&c);
    if (aems_lms_tune(&c, &t, NULL) != AEMS_OK)
        return 1;
    printf("%.0f\n", t.spring[0].fp_N);
    return 0;
}
C
cc -o "$tmp/prog" "$tmp/prog.c" $(PKG_CONFIG_PATH="$tmp" pkg-config --cflags --libs aems)
out=$("$tmp/prog")
[ "$out" = 200740 ] || { echo "t_install: program printed '$out', want 200740"; exit 1; }
# The installed binary needs nothing beside it.
cd "$tmp" && "$inst/bin/aems" lms --json > lms.json
grep -q '"crash_mode":[[:space:]]*"CM1"' lms.json || { echo "t_install: installed aems lms failed"; exit 1; }
cd "$top"
echo "t_install: ok"
