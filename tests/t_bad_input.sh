#!/bin/sh
# t_bad_input.sh — the bad-input corpus (tests/bad-input/README.md): every NAME.xml is run as
# `aems run NAME.xml -o OUT` where OUT holds a previous run's files, and must give
#   - the exit status of NAME.case's `exit=` (default 2, unusable input), never a crash,
#     a sanitizer report or a hang (60 s);
#   - exactly the standard error of NAME.expected (@IN@, @OUT@ and @TMP@ stand for the
#     input path, the output folder and the scratch folder), with exactly one
#     "FILE:LINE: error:" line, or for an output fault one line naming the output path;
#   - OUT byte for byte as before: no file created, changed or removed, no temporary left.
# A staging folder .aems-staging-PID in a message is compared as .aems-staging-@PID@.
# NAME.case (optional, one key=value a line) sets up what a file cannot hold:
#   input=huge       a 100 MB design file generated in the scratch folder (never committed)
#   input=fifo       NAME.xml with @TMP@ replaced, and @TMP@/secret.fifo a FIFO: a loader
#                    that opened the external entity would block there (caught by the timeout)
#   input=missing    a path that does not exist;  input=directory  a folder
#   input=named-fifo the design file itself is a FIFO no process writes (opening it
#                    without O_NONBLOCK blocks: caught by the timeout)
#   out=readonly     OUT on a read-only tmpfs (root) or a mode-0555 folder (not root)
#   out=full         OUT on a tmpfs just large enough for the previous run (a full disk);
#                    without mount rights, a file-size limit makes the writes fail instead
#   out=notdir       OUT is a regular file
#   setup=tpl-typo   @TMP@/tpl: a copy of templates/ whose lsdyna/main.k ends in a line
#                    "$ {{no_such_card}}" (an unknown placeholder)
#   cmd=ARGS         run `aems ARGS -o OUT` (@TMP@ replaced) instead of `aems run NAME.xml`
#   exit=N           the expected exit status
#   timeout=S        seconds before the case counts as hung (default 60)
#   xfail=WHY        a known defect of another stage, reported as XFAIL (not a failure)
#                    until it is fixed; then the case passes, prints XPASS and fails the
#                    script so that the line is removed
# Every run has a 1 GB file-size limit and (outside the sanitizer build) a 4 GiB address-space
# limit, so a run that would write or allocate without bound fails instead of filling the
# shared machine's disk or memory.
# A new case: BLESS=1 sh tests/t_bad_input.sh writes the missing NAME.expected from what
# aems printed; read it (does it name the file, line, element and a number to act on?)
# before committing it.
set -u
AEMS=${AEMS:-build/aems}
case "$AEMS" in /*) ;; *) AEMS=$(pwd)/$AEMS ;; esac
dir=tests/bad-input
tmp=$(mktemp -d)
mounts=""
cleanup() {
  for m in $mounts; do umount "$m" 2>/dev/null; done
  chmod -R u+w "$tmp" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0; ran=0

# The previous run whose files every case must leave alone.
prev=$tmp/prev
if ! "$AEMS" run -o "$prev" >"$tmp/prev.log" 2>&1; then
  echo "t_bad_input: the default run failed, cannot set up the output folder:"; cat "$tmp/prev.log"
  exit 1
fi

# snapshot DIR: every entry (hidden ones too) with its type, size and checksum.
snapshot() {
  (cd "$1" && find . -print | LC_ALL=C sort | while IFS= read -r f; do
     if [ -f "$f" ]; then echo "f $f $(cksum < "$f")"; else echo "d $f"; fi
   done)
}
snapshot "$prev" >"$tmp/prev.snap"

can_mount=0
mkdir -p "$tmp/probe"
if mount -t tmpfs -o size=16k tmpfs "$tmp/probe" 2>/dev/null; then
  umount "$tmp/probe"; can_mount=1
fi

# A 4 GiB address-space limit (not under ASan, which reserves terabytes of it), so that a
# run that allocates without bound fails instead of taking the shared machine's memory.
vmem=4194304
[ "${AEMS_SANITIZE:-0}" = 1 ] && vmem=""

key() { sed -n "s/^$1=//p" "$2" 2>/dev/null | head -n 1; }

for xml in "$dir"/*.xml; do
  name=$(basename "$xml" .xml)
  exp=$dir/$name.expected
  case_file=$dir/$name.case
  if [ ! -f "$exp" ] && [ "${BLESS:-0}" != 1 ]; then
    echo "FAIL $name: no $exp"; fail=1; continue
  fi
  ran=$((ran + 1))
  want_rc=$(key exit "$case_file"); want_rc=${want_rc:-2}
  secs=$(key timeout "$case_file"); secs=${secs:-60}
  xfail=$(key xfail "$case_file")
  input=$(key input "$case_file"); outmode=$(key out "$case_file")
  setup=$(key setup "$case_file"); cmd=$(key cmd "$case_file")
  work=$tmp/case-$name
  mkdir -p "$work"
  in=$xml
  case "$input" in
    huge)
      in=$work/huge.xml
      { printf '<?xml version="1.0"?>\n<aems-design version="1">\n<!--'
        head -c 104857600 /dev/zero | tr '\0' 'x'
        printf -- '-->\n</aems-design>\n'; } >"$in" ;;
    fifo)
      in=$work/$name.xml
      mkfifo "$work/secret.fifo"
      sed "s|@TMP@|$work|g" "$xml" >"$in" ;;
    missing) in=$work/no-such-design.xml ;;
    directory) in=$work/a-folder.xml; mkdir -p "$in" ;;
    named-fifo) in=$work/design.xml; mkfifo "$in" ;;
  esac
  if [ "$setup" = tpl-typo ]; then
    cp -R templates "$work/tpl" && printf '$ {{no_such_card}}\n' >>"$work/tpl/lsdyna/main.k"
  fi
  # the command: aems run NAME.xml, or the case's own (word-split on purpose)
  if [ -n "$cmd" ]; then
    set -- $(printf '%s\n' "$cmd" | sed "s|@TMP@|$work|g")
  else
    set -- run "$in"
  fi
  out=$work/out
  limit=2097152   # 512-byte blocks: 1 GB
  case "$outmode" in
    readonly)
      if [ "$can_mount" = 1 ]; then
        kb=$(du -sk "$prev" | cut -f1)
        mkdir -p "$out" && mount -t tmpfs -o size=$((kb + 1024))k tmpfs "$out" && mounts="$out $mounts"
        cp -a "$prev/." "$out/" && mount -o remount,ro "$out"
      else
        cp -a "$prev" "$out" && chmod 0555 "$out"
      fi ;;
    full)
      if [ "$can_mount" = 1 ]; then
        kb=$(du -sk "$prev" | cut -f1)
        mkdir -p "$out" && mount -t tmpfs -o size=$((kb + 8))k tmpfs "$out" && mounts="$out $mounts"
        cp -a "$prev/." "$out/"
      else
        cp -a "$prev" "$out"; limit=8   # 4 KiB: every output write fails
      fi ;;
    notdir) printf 'previous\n' >"$out" ;;
    *) cp -a "$prev" "$out" ;;
  esac
  if [ -d "$out" ]; then snapshot "$out" >"$work/before.snap"; else cksum <"$out" >"$work/before.snap"; fi

  (trap '' XFSZ; ulimit -f "$limit"; [ -n "$vmem" ] && ulimit -v "$vmem"
   exec timeout -s KILL "$secs" "$AEMS" "$@" -o "$out") \
    >"$work/stdout" 2>"$work/stderr"
  rc=$?
  # the pipeline's staging folder .aems-staging-PID: the PID differs from run to run
  sed 's/\.aems-staging-[0-9][0-9]*/.aems-staging-@PID@/g' "$work/stderr" >"$work/stderr.n" &&
    mv "$work/stderr.n" "$work/stderr"

  if [ ! -f "$exp" ]; then   # BLESS=1: record what it printed, for review before commit
    sed -e "s|$out|@OUT@|g" -e "s|$in|@IN@|g" -e "s|$work|@TMP@|g" "$work/stderr" >"$exp"
    echo "new  $exp (review it)"
  fi
  sed -e "s|@IN@|$in|g" -e "s|@OUT@|$out|g" -e "s|@TMP@|$work|g" "$exp" >"$work/expected"
  problems=""
  [ "$rc" -eq 137 ] && problems="$problems; hung or killed (timeout ${secs} s)"
  [ "$rc" -gt 128 ] && [ "$rc" -ne 137 ] && problems="$problems; killed by signal $((rc - 128))"
  [ "$rc" -ne "$want_rc" ] && problems="$problems; exit $rc, want $want_rc"
  if ! cmp -s "$work/stderr" "$work/expected"; then
    problems="$problems; stderr differs from $exp"
  fi
  n_err=$(grep -c ':[0-9][0-9]*: error: ' "$work/stderr")
  if [ -n "$outmode" ] || [ "$input" = missing ] || [ "$input" = directory ] || [ "$input" = named-fifo ]; then
    # an output or file-system fault: one line, naming the path
    [ "$(wc -l <"$work/stderr")" -eq 1 ] || problems="$problems; want one line of stderr"
    case "$input" in missing|directory|named-fifo) p=$in ;; *) p=$out ;; esac
    grep -qF "$p" "$work/stderr" || problems="$problems; the message does not name $p"
  else
    [ "$n_err" -eq 1 ] || problems="$problems; $n_err FILE:LINE: error: lines, want 1"
  fi
  [ -s "$work/stdout" ] && problems="$problems; wrote to stdout"
  if [ -d "$out" ]; then snapshot "$out" >"$work/after.snap"; else cksum <"$out" >"$work/after.snap"; fi
  if ! cmp -s "$work/before.snap" "$work/after.snap"; then
    problems="$problems; the output folder changed: $(diff "$work/before.snap" "$work/after.snap" | grep '^[<>]' | head -n 3 | tr '\n' ' ')"
  fi
  if [ -n "$problems" ] && [ -n "$xfail" ]; then
    echo "XFAIL $name: $xfail${problems}"
  elif [ -n "$xfail" ]; then
    fail=1
    echo "XPASS $name: fixed; remove the xfail line of $case_file"
  elif [ -n "$problems" ]; then
    fail=1
    echo "FAIL $name${problems}"
    echo "  --- expected"; sed 's/^/  /' "$work/expected"
    echo "  --- got"; sed 's/^/  /' "$work/stderr" | head -n 20
  else
    echo "ok   $name (exit $rc)"
  fi
  case "$outmode" in readonly|full) [ "$can_mount" = 1 ] && umount "$out" ;; esac
  [ "$input" = huge ] && rm -f "$in"
  rm -rf "$work" 2>/dev/null || { chmod -R u+w "$work"; rm -rf "$work"; }
done

# An .expected without its .xml is a case that silently stopped running.
for exp in "$dir"/*.expected; do
  [ -f "${exp%.expected}.xml" ] || { echo "FAIL $(basename "$exp"): no .xml beside it"; fail=1; }
done
echo "t_bad_input: $ran cases"
[ "$ran" -ge 40 ] || { echo "t_bad_input: fewer than 40 cases"; fail=1; }
exit $fail
