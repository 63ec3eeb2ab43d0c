#!/bin/sh
# t_output_special.sh — an output path that is not a regular file (issue 12, X2): a
# character device, a FIFO or /dev/stdout is written directly and stays what it was; a
# symlink to a file keeps being a symlink and its target gets the content; a symlink to
# nothing, a folder and a block device are refused. The /dev cases run in a private mount
# namespace on a throwaway /dev (the old code renamed a regular file over /dev/null there),
# the others on nodes made in a scratch folder.
set -u
AEMS=${AEMS:-build/aems}
case "$AEMS" in /*) ;; *) AEMS="$PWD/$AEMS" ;; esac
d=$(mktemp -d) || exit 1
trap 'rm -rf "$d"' EXIT
fail() { echo "t_output_special: FAIL: $*" >&2; exit 1; }
head1="t_s,x1_m,x2_m"

# a FIFO with a reader: the CSV arrives through it, the FIFO stays a FIFO. The reader opens
# the FIFO (non-blocking, so it does not wait for a writer) and only then says it is ready;
# aems starts after that, so a loaded machine cannot start aems before a reader exists
# (a `cat pipe &` may not have reached its open yet: "a FIFO that no process reads").
mkfifo "$d/pipe"
/usr/bin/python3 -c '
import os, select, sys
fd = os.open(sys.argv[1], os.O_RDONLY | os.O_NONBLOCK)
open(sys.argv[2], "w").close()
out = open(sys.argv[3], "wb")
p = select.poll()
p.register(fd, select.POLLIN)
# Linux reports no POLLHUP before a first writer: poll waits for aems; after it closed,
# POLLHUP with nothing left to read is the end (also when it wrote nothing)
for _ in range(600):
    ev = p.poll(1000)
    hup = any(e & select.POLLHUP for _, e in ev)
    try:
        b = os.read(fd, 65536)
    except BlockingIOError:
        continue
    if b:
        out.write(b)
    elif hup:
        break
' "$d/pipe" "$d/ready" "$d/got" & reader=$!
i=0
while [ ! -e "$d/ready" ] && [ $i -lt 600 ]; do sleep 0.1; i=$((i + 1)); done
[ -e "$d/ready" ] || fail "the FIFO reader did not start"
timeout 30 "$AEMS" lms --csv "$d/pipe" >/dev/null 2>"$d/e" || fail "lms --csv FIFO: $(cat "$d/e")"
wait $reader
[ -p "$d/pipe" ] || fail "the FIFO was replaced"
head -c 13 "$d/got" | grep -q "^$head1" || fail "the CSV did not come through the FIFO"
[ "$(wc -l <"$d/got")" -gt 1000 ] || fail "the CSV through the FIFO is short"
# a FIFO nobody reads: refused at once, not a hang
timeout 20 "$AEMS" lms --csv "$d/pipe" >/dev/null 2>"$d/e"; rc=$?
[ $rc -ne 124 ] || fail "lms --csv on a FIFO without reader blocked"
[ $rc -ne 0 ] || fail "lms --csv on a FIFO without reader succeeded"
grep -q "$d/pipe: cannot write: a FIFO that no process reads" "$d/e" || fail "no-reader: $(cat "$d/e")"
[ -p "$d/pipe" ] || fail "the FIFO was replaced (no reader)"
timeout 20 "$AEMS" sweep --csv "$d/pipe" --r 1.6 --gamma 1.2 >/dev/null 2>&1
[ $? -ne 124 ] || fail "sweep --csv on a FIFO without reader blocked"

# /dev/stdout through a pipe: the CSV reaches the pipe
"$AEMS" lms --csv /dev/stdout 2>"$d/e" | grep -c "^[0-9]" >"$d/n" || fail "lms --csv /dev/stdout: $(cat "$d/e")"
[ "$(cat "$d/n")" -gt 1000 ] || fail "lms --csv /dev/stdout gave $(cat "$d/n") data lines"

# a symlink to a regular file: the link stays, its target holds the new CSV
echo old >"$d/real.csv"; ln -s real.csv "$d/link.csv"
"$AEMS" lms --csv "$d/link.csv" >/dev/null 2>"$d/e" || fail "lms --csv symlink: $(cat "$d/e")"
[ -L "$d/link.csv" ] || fail "the symlink was replaced by a file"
head -c 13 "$d/real.csv" | grep -q "^$head1" || fail "the symlink's target does not hold the CSV"
ls -A "$d" | grep -q '\.tmp' && fail "a temporary was left: $(ls -A "$d")"
# a symlink to nothing and a folder: refused, nothing created
ln -s "$d/nowhere.csv" "$d/dangling.csv"
"$AEMS" lms --csv "$d/dangling.csv" >/dev/null 2>"$d/e" && fail "a dangling symlink was written"
grep -q "dangling.csv: cannot write: a symlink to nothing" "$d/e" || fail "dangling: $(cat "$d/e")"
[ -L "$d/dangling.csv" ] && [ ! -e "$d/nowhere.csv" ] || fail "the dangling symlink changed"
mkdir "$d/dir.csv"
"$AEMS" sweep --csv "$d/dir.csv" --r 1.6 --gamma 1.2 >/dev/null 2>"$d/e" && fail "a folder was written"
grep -q "dir.csv: cannot write: Is a directory" "$d/e" || fail "folder: $(cat "$d/e")"

# device nodes made here (root; a nodev mount refuses writing them: then only the type is
# checked), and the real /dev in a private mount namespace
if mknod "$d/null" c 1 3 2>/dev/null; then
  "$AEMS" lms --csv "$d/null" >/dev/null 2>&1
  [ -c "$d/null" ] || fail "a character device was replaced by $(ls -l "$d/null")"
  mknod "$d/blk" b 7 200 2>/dev/null && {
    "$AEMS" lms --csv "$d/blk" >/dev/null 2>"$d/e" && fail "a block device was written"
    grep -q "blk: cannot write: a block device" "$d/e" || fail "block device: $(cat "$d/e")"
    [ -b "$d/blk" ] || fail "the block device node was replaced"
  }
fi
if unshare -m true 2>/dev/null; then
  unshare -m sh -c "mount -t tmpfs tmpfs /dev && ln -s /proc/self/fd/1 /dev/stdout &&
    mknod -m 666 /dev/null c 1 3 &&
    '$AEMS' lms --csv /dev/stdout >'$d/ns-stdout' 2>'$d/ns-e1';
    '$AEMS' sweep --csv /dev/null --r 1.6 --gamma 1.2 >/dev/null 2>'$d/ns-e2';
    ls -la /dev >'$d/ns-dev';
    [ -L /dev/stdout ] && [ -c /dev/null ] && [ \$(ls -A /dev | wc -l) -eq 2 ]" ||
    fail "in a private /dev: /dev/stdout or /dev/null replaced, or files left: $(cat "$d/ns-dev")"
  grep -q "^$head1" "$d/ns-stdout" || fail "--csv /dev/stdout (a file) did not get the CSV"
fi
echo "t_output_special: ok"
