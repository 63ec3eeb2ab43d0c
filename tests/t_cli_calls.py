#!/usr/bin/python3
"""t_cli_calls.py — src/cli/ only parses options, calls the pipeline's steps and prints
(issue 11 item 3, docs/architecture.md "The command line"). Every call of an aems_ function
in src/cli/*.c must be one of:
  * a function declared in include/aems/pipeline.h (the steps, the design-to-stage mappings,
    the built-in case as each stage's input, result init/free, stage names), or in
    include/aems/doe.h (the design-of-experiments driver: it sits above the pipeline and
    runs aems_pipeline_compute/write per point, it is no stage);
  * the command line's own aems_cli_* functions;
  * a helper that prints, serialises, names or parses a struct, or initialises, frees or
    looks into one: aems_*_json, aems_*_print*, aems_*_write_*, aems_*_describe,
    aems_*_name, aems_*_parse, aems_*_init, aems_*_free, aems_*_default,
    aems_*_preliminary, aems_*_find*, aems_*_count, aems_error_*, aems_atomic_* and
    aems_outset_* (the atomic output file and file set of src/util/), aems_version.
Anything else (aems_lms_simulate, aems_sweep_run, aems_column_design, aems_mesh_build,
aems_export_lsdyna, aems_verify_dir, aems_design_load_file, ...) is a stage called past the
pipeline and fails this test, naming file and line."""
import glob
import re
import sys

HELPER = re.compile(r"aems_version$|aems_(cli|error|atomic|outset)_\w+$|aems_\w+_(json|print\w*|write_\w+|describe|name|"
                    r"parse|init|free|default|preliminary|find\w*|count)$")
CALL = re.compile(r"\b(aems_[a-z0-9_]+)\s*\(")


def strip(text):
    """C text without comments and string literals (newlines kept for line numbers)."""
    out = re.sub(r"/\*.*?\*/", lambda m: "\n" * m.group(0).count("\n"), text, flags=re.S)
    out = re.sub(r"//[^\n]*", "", out)
    return re.sub(r'"(\\.|[^"\\\n])*"', '""', out)


def pipeline_api():
    names = set()
    for h in ("include/aems/pipeline.h", "include/aems/doe.h"):
        try:
            text = strip(open(h).read())
        except FileNotFoundError:
            continue
        names |= set(re.findall(r"\b(aems_[a-z0-9_]+)\s*\(", text))
    return names


def violations(path, text, allowed):
    bad = []
    for n, line in enumerate(strip(text).split("\n"), 1):
        for name in CALL.findall(line):
            if name not in allowed and not HELPER.match(name):
                bad.append("%s:%d: %s" % (path, n, name))
    return bad


allowed = pipeline_api()
if "aems_pipeline_compute" not in allowed or "aems_pipeline_lms" not in allowed:
    print("t_cli_calls: include/aems/pipeline.h does not declare the steps")
    sys.exit(1)
# the checker itself: a stage call is caught, a step and a printer are not
probe = "x = aems_lms_simulate(&c, &o, &r, &e); aems_pipeline_lms(&c); aems_lms_metrics_json(m);"
if [v.split(": ")[1] for v in violations("probe", probe, allowed)] != ["aems_lms_simulate"]:
    print("t_cli_calls: the checker does not flag a stage call")
    sys.exit(1)
files = sorted(glob.glob("src/cli/*.c"))
if not files:
    print("t_cli_calls: no src/cli/*.c")
    sys.exit(1)
bad = []
for f in files:
    bad += violations(f, open(f).read(), allowed)
if bad:
    print("t_cli_calls: src/cli/ calls stage functions past the pipeline's steps:")
    print("\n".join(bad))
    sys.exit(1)
print("t_cli_calls: ok (%d files, %d pipeline functions)" % (len(files), len(allowed)))
