#!/bin/sh
# t_input_files.sh — every file aems reads goes through aems_file_read (src/util/file_read.c):
# a FIFO (which nobody writes), /dev/zero or a folder given as the design file, the layout,
# a template or the verify manifest is refused at once with one line naming the path and
# what it is, exit 2; nothing is created (issue 12, F07 F15).
set -u
AEMS=${AEMS:-build/aems}
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
fail() { echo "t_input_files: FAIL: $*" >&2; exit 1; }
# expect WANT-STDERR-LINE CMD...: exit 2 within 20 s, exactly that one line on stderr
expect() {
  want=$1; shift
  timeout 20 "$AEMS" "$@" >/dev/null 2>"$d/e"; rc=$?
  [ $rc -ne 124 ] || fail "blocked: aems $*"
  [ $rc -eq 2 ] || fail "exit $rc, want 2: aems $* ($(cat "$d/e"))"
  [ "$(cat "$d/e")" = "$want" ] || fail "aems $*: want '$want', got '$(cat "$d/e")'"
}
mkfifo "$d/fifo.xml"
ln -s /dev/zero "$d/zero.xml"
mkdir "$d/dir.xml"
expect "$d/fifo.xml: error: not a regular file (a FIFO)" run "$d/fifo.xml" -o "$d/out"
expect "$d/zero.xml: error: not a regular file (a device)" run "$d/zero.xml" -o "$d/out"
expect "$d/dir.xml: error: not a regular file (a folder)" design "$d/dir.xml"
expect "$d/fifo.xml: error: not a regular file (a FIFO)" export "$d/fifo.xml" --format vtu -o "$d/out"
expect "$d/fifo.xml: error: not a regular file (a FIFO)" export --format vtu -o "$d/out" --layout "$d/fifo.xml"
expect "$d/zero.xml: error: not a regular file (a device)" export --format vtu -o "$d/out" --layout "$d/zero.xml"
# a template that is a FIFO or /dev/zero
mkdir -p "$d/tpl/lsdyna" "$d/tplz/lsdyna"
mkfifo "$d/tpl/lsdyna/main.k"; ln -s /dev/zero "$d/tplz/lsdyna/main.k"
expect "$d/tpl/lsdyna/main.k: error: template not a regular file (a FIFO)" export --format lsdyna -o "$d/out" --templates "$d/tpl"
expect "$d/tplz/lsdyna/main.k: error: template not a regular file (a device)" export --format lsdyna -o "$d/out" --templates "$d/tplz"
# the verify manifest: a FIFO, /dev/zero (read for ever before), a file over 1 MiB
mkdir "$d/vf" "$d/vz" "$d/vb"
mkfifo "$d/vf/ccx_verify.json"; ln -s /dev/zero "$d/vz/ccx_verify.json"
head -c 1048577 /dev/zero | tr '\0' ' ' >"$d/vb/ccx_verify.json"
expect "aems verify: $d/vf/ccx_verify.json: not a regular file (a FIFO)" verify "$d/vf"
expect "aems verify: $d/vz/ccx_verify.json: not a regular file (a device)" verify "$d/vz"
expect "aems verify: $d/vb/ccx_verify.json: larger than 1048576 bytes (1048577)" verify "$d/vb"
[ -e "$d/out" ] && fail "a refused input created the output folder"
echo "t_input_files: ok"
