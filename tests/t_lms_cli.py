#!/usr/bin/python3
"""t_lms_cli.py - `aems lms`: the JSON interface (keys, units, null times), the CSV history,
the summary and the exit codes on bad input (issue #2 item 4)."""
import csv
import math
import json
import os
import subprocess
import sys
import tempfile

AEMS = os.environ.get("AEMS", "build/aems")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    p = subprocess.run([AEMS, "lms", *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


T2 = ["--lc1", "0.25", "--lc2", "0.25", "--t-end", "0.1"]

# defaults: the validation case (Table 4, e 0.5, t_end 0.2 s)
rc, out, err = run("--json")
check(rc == 0, "default --json exits 0 (%d: %s)" % (rc, err))
j = json.loads(out)
tun, met, sol = j["tuning"], j["metrics"], j["solver"]
for k in ["fs1_N", "fp1_N", "k1_N_per_m", "fs2_N", "fp2_N", "k2_N_per_m", "fp2_over_fp1",
          "e1_J", "e2_J"]:
    check(k in tun, "tuning.%s present" % k)
for k in ["x1_max_m", "d1_max_m", "d2_max_m", "peak_decel_g", "t_yield1_s", "t_full2_s",
          "ke_end_J", "absorbed1_J", "absorbed2_J", "impact_loss_J", "energy_balance_rel",
          "crash_mode"]:
    check(k in met, "metrics.%s present" % k)
for k in ["steps", "rhs_evals", "events"]:
    check(k in sol and sol[k] > 0, "solver.%s > 0" % k)
check(abs(tun["fp1_N"] - 200740) < 0.5, "Table 4 Fp1 = 200.740 kN (%r)" % tun["fp1_N"])
check(abs(tun["fp2_over_fp1"] - 0.742989) < 5e-7, "Fp2/Fp1 = 0.742989")
check(abs(tun["k2_N_per_m"] - 9.943e6) < 0.5e3, "k2 = 9.943 MN/m")
check(j["case"]["t_end_s"] == 0.2 and j["case"]["e"] == 0.5, "defaults e 0.5, t_end 0.2 s")
check(met["crash_mode"] == "CM1", "validation case is CM1")
check(met["t_full1_s"] is None, "k1 never fully crushed: t_full1_s is null")
check(met["energy_balance_rel"] <= 1e-8, "energy balance <= 1e-8")
check(abs(met["d2_max_m"] - 0.75) < 1e-9, "k2 fully crushed (0.75 m)")
check(len(j["events"]) == sol["events"], "events array matches solver.events")

# spec reference row (Table 2, e 0.5, gamma 1.2, r 1.6) and the crash-mode change
rc, out, _ = run("--json", "--r", "1.6", "--gamma", "1.2", *T2)
m = json.loads(out)["metrics"]
check(abs(m["x1_max_m"] - 0.3692526) < 1e-6, "x1_max 0.3692526 m (%r)" % m["x1_max_m"])
check(abs(m["peak_decel_g"] - 34.93645) < 1e-4, "peak 34.93645 g")
check(abs(m["t_full2_s"] * 1e3 - 33.520525) < 1e-6, "t_full2 33.520525 ms")
rc, out, _ = run("--json", "--r", "1.77", "--gamma", "1", *T2)
check(json.loads(out)["metrics"]["crash_mode"] == "CM2", "r 1.77 gamma 1 is CM2")
rc, out, _ = run("--json", "--r", "1.76", "--gamma", "1", *T2)
check(json.loads(out)["metrics"]["crash_mode"] == "CM1", "r 1.76 gamma 1 is CM1")
rc, out, _ = run("--json", "--r", "1.6", "--gamma", "1.2", "--e", "0", *T2)
check(abs(json.loads(out)["metrics"]["x1_max_m"] - 0.3686178) < 1e-6, "e 0 row x1_max")

# summary
rc, out, _ = run()
check(rc == 0 and "crash mode: CM1" in out and "peak payload deceleration" in out
      and "events:" in out, "readable summary")

# CSV history, atomically written
with tempfile.TemporaryDirectory() as d:
    path = os.path.join(d, "h.csv")
    rc, _, err = run("--csv", path, *T2)
    check(rc == 0, "--csv exits 0 (%s)" % err)
    with open(path) as f:
        rows = list(csv.reader(f))
    # the columns of lms_history.csv (one writer since issue 11, aems_lms_history_write_csv)
    check(rows[0] == ["t_s", "x1_m", "x2_m", "v1_m_per_s", "v2_m_per_s", "a1_m_per_s2",
                      "a2_m_per_s2", "decel1_g", "d1_m", "d2_m", "f1_N", "f2_N", "ke_J",
                      "work1_J", "work2_J", "stored1_J", "stored2_J", "mode1", "mode2",
                      "event", "decel1_cfc60_g"], "CSV header with units")
    check(len(rows) > 1001, "CSV has >= 1001 samples at 1e-4 s (%d)" % len(rows))
    check(float(rows[1][0]) == 0.0 and abs(float(rows[-1][0]) - 0.1) < 1e-12, "CSV spans 0..t_end")
    check(rows[1][3] == "10", "v1(0) = V0")
    check(any(r[19] == "1" for r in rows[1:]), "CSV marks event rows")
    check(not [n for n in os.listdir(d) if n != "h.csv"], "no temporary file left")
    # decel1_cfc60_g: SAE J211-1 CFC 60 (2-pole Butterworth, forward then backward, each
    # pass starting in steady state at its first value) of decel1_g on the 10 kHz rows,
    # computed here independently of aems's filter
    grid = [r for r in rows[1:] if r[19] == "0" and abs(float(r[0]) / 1e-4 - round(float(r[0]) / 1e-4)) < 1e-6]
    check(len(grid) == 1001, "10 kHz rows: %d" % len(grid))
    x = [float(r[7]) for r in grid]
    T = 1e-4
    wd = 2 * math.pi * 60 * 2.0775
    wa = math.sin(wd * T / 2) / math.cos(wd * T / 2)
    den = 1 + math.sqrt(2) * wa + wa * wa
    a0 = wa * wa / den
    b1 = -2 * (wa * wa - 1) / den
    b2 = (-1 + math.sqrt(2) * wa - wa * wa) / den

    def cfc_pass(v):
        y = [v[0], v[0]]
        xs = [v[0], v[0]] + v
        for i in range(2, len(xs)):
            y.append(a0 * xs[i] + 2 * a0 * xs[i - 1] + a0 * xs[i - 2] + b1 * y[-1] + b2 * y[-2])
        return y[2:]

    want = cfc_pass(cfc_pass(x)[::-1])[::-1]
    got = [float(r[20]) for r in grid]
    err_g = max(abs(a - b) for a, b in zip(got, want))
    check(err_g < 1e-6, "decel1_cfc60_g is CFC 60 of decel1_g: max difference %.3g g" % err_g)
    check(all(r[20] != "" for r in rows[1:]), "decel1_cfc60_g on every row")
    check(max(got) < max(x), "CFC 60 peak %.4f g below the raw %.4f g" % (max(got), max(x)))
    # one history writer: `aems lms --csv` of the built-in case is aems run's lms_history.csv
    run_dir = os.path.join(d, "run")
    subprocess.run([AEMS, "run", "-o", run_dir], capture_output=True)
    rc, _, err = run("--csv", os.path.join(d, "builtin.csv"))
    with open(os.path.join(d, "builtin.csv"), "rb") as f, \
            open(os.path.join(run_dir, "lms_history.csv"), "rb") as g:
        check(rc == 0 and f.read() == g.read(), "aems lms --csv = lms_history.csv of aems run")
    # the column's peak is the run's CFC 60 peak (summary.json, one filter)
    with open(os.path.join(d, "builtin.csv")) as f:
        peak = max(float(r["decel1_cfc60_g"]) for r in csv.DictReader(f))
    want = json.load(open(os.path.join(run_dir, "summary.json")))["metrics"]["peak_decel_cfc_g"]
    check(abs(peak - want) < 1e-8 * want, "CSV CFC 60 peak %.10g = summary.json %.10g" % (peak, want))
    # an unwritable CSV path: exit 2, nothing written
    rc, _, err = run("--csv", os.path.join(d, "no", "such", "dir.csv"), *T2)
    check(rc == 2 and "cannot write" in err, "unwritable --csv: exit 2 (%d, %s)" % (rc, err))

# --method taylor: the same case with aems's own integrator, the same metrics to 1e-7 m
rc, out, err = run("--json", *T2)
adams = json.loads(out)
rc, out, err = run("--json", "--method", "taylor", *T2)
check(rc == 0, "--method taylor exits 0 (%s)" % err)
tay = json.loads(out)
check(tay["solver"]["method"] == "Taylor" and adams["solver"]["method"] == "Adams", "solver.method names the integrator")
check(abs(tay["metrics"]["x1_max_m"] - adams["metrics"]["x1_max_m"]) < 1e-7, "Taylor x1_max = CVODE's to 1e-7 m")
check(tay["metrics"]["crash_mode"] == adams["metrics"]["crash_mode"] == "CM1", "same crash mode")
check(tay["solver"]["steps"] < adams["solver"]["steps"] / 4, "Taylor takes far fewer steps")
check(tay["metrics"]["energy_balance_rel"] < 1e-12, "Taylor closes the energy balance to rounding")

# bad input: message and exit 2
for args, needle in [(["--e", "2"], "e = 2"), (["--r", "abc"], "--r"), (["--m1", "-5"], "m1"),
                     (["--lc2", "0"], "lc2"), (["--bogus"], "unknown option"),
                     (["--gamma"], "missing value"), (["--t-end", "nan"], "--t-end"),
                     (["--method", "rk4"], "'rk4' is not a method: adams, bdf or taylor")]:
    rc, out, err = run(*args)
    check(rc == 2 and needle in err, "%s -> exit 2 naming '%s' (got %d: %s)" % (args, needle, rc, err.strip()))
    check(out == "", "%s prints nothing on stdout" % args)

sys.exit(1 if failures else 0)
