#!/bin/sh
# aems-man.sh AEMS — write the man page aems.1 (roff, man macros) on stdout from the built
# binary's own help: `aems --help` lists the commands, `aems COMMAND --help` prints each
# command's synopsis and options from its option table (src/cli/cli.h), so the page cannot
# drift from what the binary parses. `make install` runs it; tests/t_man.sh checks that every
# command and every option of every --help is in the page and that man renders it cleanly.
set -eu
AEMS=${1:?usage: aems-man.sh AEMS}
version=$("$AEMS" --version | sed 's/^aems //')
commands=$("$AEMS" --help | awk '/^  [a-z]/ { print $1 }')

# roff-escape one help text; option lines become tagged paragraphs
to_roff() {
  awk '
  function esc(s) {
    gsub(/\\/, "\\e", s)
    gsub(/-/, "\\-", s)
    if (s ~ /^[.'"'"']/) s = "\\&" s
    return s
  }
  BEGIN { mode = "" }
  /^usage: / {
    if (mode == "usage") print ".fi"
    print ".PP"; print ".nf"; print esc(substr($0, 8)); mode = "usage"; next
  }
  mode == "usage" && /^          / { sub(/^ +/, "    "); print esc($0); next }
  mode == "usage" { print ".fi"; mode = "" }
  /^  +-/ {
    line = $0; sub(/^ +/, "", line)
    split(line, parts, /  +/)
    tag = parts[1]; text = substr(line, length(tag) + 1); sub(/^ +/, "", text)
    print ".TP"; print ".B " esc(tag); print esc(text); mode = "opt"; next
  }
  mode == "opt" && /^       +/ { line = $0; sub(/^ +/, "", line); print esc(line); next }
  /^$/ { print ".PP"; mode = ""; next }
  {
    # plain text is filled; a heading (ends with ":") and the exit-status line stand alone
    line = $0; sub(/^ +/, "", line)
    if (mode == "opt") print ".PP"
    alone = line ~ /:$/ || line ~ /^[Ee]xit( status)?:/
    if (alone && mode == "text") print ".br"
    print esc(line)
    if (alone) print ".br"
    mode = alone ? "" : "text"
  }
  END { if (mode == "usage") print ".fi" }
  '
}

cat <<EOF
.TH AEMS 1 "" "aems $version" "User Commands"
.SH NAME
aems \\- absorbable energy monitoring scheme: preliminary crashworthiness design of vehicle front structures
.SH SYNOPSIS
.B aems
.I COMMAND
[\\fIOPTIONS\\fR] [\\fIDESIGN.xml\\fR]
.br
.B aems \\-\\-version
| \\fBaems version\\fR
.br
.B aems \\-\\-help
| \\fBaems\\fR \\fICOMMAND\\fR \\fB\\-\\-help\\fR
.SH DESCRIPTION
aems answers the early questions of a vehicle front structure's crash design with a
two-degree-of-freedom lumped-mass-spring (LMS) model, sizes the energy-absorbing
thin-walled columns from its peak forces, checks critical-load matching and writes shell
FE decks (LS-DYNA, Abaqus/CalculiX, VTK). A design file (XML, schema built in) gives every
input with its unit; without one each command uses the built-in case, the paper's
validation case. Every error in a design file is reported as
\\fIFILE\\fR:\\fILINE\\fR: error: \\fIMESSAGE\\fR; an option error as
\\fBaems\\fR \\fICOMMAND\\fR: \\fI\\-\\-option\\fR: \\fIMESSAGE\\fR.
.SH COMMANDS
EOF
for c in $commands; do
  desc=$("$AEMS" --help | awk -v c="$c" '$1 == c { $1 = ""; sub(/^ +/, ""); print }')
  printf '.SS "aems %s"\n' "$c"
  printf '%s\n' "$desc" | to_roff
  "$AEMS" "$c" --help | to_roff
done
cat <<'EOF'
.SH EXIT STATUS
.TP
.B 0
success (for \fBrun\fR and \fBdesign\fR: the design's verdict passed)
.TP
.B 1
the design verdict failed (matching outside its tolerance, a slender member), no feasible
sweep point, a failed check of \fBverify\fR or a failed \fBdoe\fR task
.TP
.B 2
unusable input: a bad option or design file (nothing written, existing output untouched)
.TP
.B 3
an internal error, a solver failure or a missing solver
.PP
Each command's own line is at the end of its \fB\-\-help\fR, above.
.SH FILES
.TP
.I OUTDIR/summary.json
every input and headline number of \fBaems run\fR, with units; its "files" list is the
manifest of the run (a later run into OUTDIR removes the listed files it does not write)
.SH SEE ALSO
.BR ccx (1),
the documentation in the source tree: README.md, docs/design-file.md, docs/lms-model.md,
docs/sweep.md, docs/column-design.md, docs/pulse.md, docs/calculix-verification.md.
EOF
