"""t_report_html.py — report.html parses as XML (xml.etree), is self-contained (no script,
no external reference), holds the tables and, for every stage in the build, its plots with
the right number of series; a stage not in the build is marked missing, never plotted.
Runs `aems run` on the built-in validation case and on examples/paper-preliminary.xml."""
import json
import re
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

AEMS = os.environ.get("AEMS", "build/aems")
H = "{http://www.w3.org/1999/xhtml}"
S = "{http://www.w3.org/2000/svg}"


def run(args, out):
    p = subprocess.run([AEMS, "run", *args, "-o", out], capture_output=True, text=True)
    if p.returncode not in (0, 1):
        sys.exit(f"aems run {args} exited {p.returncode}: {p.stderr}")
    summary = json.load(open(os.path.join(out, "summary.json")))
    states = {s["stage"]: s["state"] for s in summary["stages"]}
    root = ET.parse(os.path.join(out, "report.html")).getroot()
    return summary, states, root


def svgs(root):
    return {s.get("id"): s for s in root.iter(S + "svg")}


def check_common(root, states):
    assert root.tag == H + "html", root.tag
    assert not list(root.iter(H + "script")), "the report must not need scripts"
    for el in root.iter():
        for a in ("src", "href"):
            v = el.get(a)
            assert v is None or not v.startswith(("http:", "https:", "//")), (el.tag, v)
    tables = {t.get("id"): t for t in root.iter(H + "table")}
    for t in ("table-stages", "table-inputs", "table-members", "table-matching", "table-mass"):
        assert t in tables, f"{t} missing"
    rows = tables["table-stages"].findall(f"{H}tbody/{H}tr")
    assert len(rows) == 8, len(rows)
    return tables


def check_stage_notes(tables, summary):
    """Every stage row holds its whole note (issue 14 item 3: "2043 samples, 42" lost "events")."""
    rows = tables["table-stages"].findall(f"{H}tbody/{H}tr")
    notes = {s["stage"]: s.get("note", "") for s in summary["stages"]}
    for r in rows:
        assert (r[2].text or "") == notes[r[0].text], (r[0].text, r[2].text, notes[r[0].text])


def check_missing(root, states):
    missing = [p for p in root.iter(H + "p") if p.get("class") == "missing"]
    for stage, state in states.items():
        if state == "missing":
            assert any(f"Stage '{stage}' missing" in (p.text or "") for p in missing), stage


def check_legends(root):
    """No legend box hides a curve point or a limit line, and each is wide enough for its
    longest label at 7 px a character (issue 14 item 4)."""
    for svg in root.iter(S + "svg"):
        if svg.get("class") != "plot":
            continue
        box = [r for r in svg.iter(S + "rect") if r.get("class") == "legend-box"][0]
        x, y, w, h = (float(box.get(k)) for k in ("x", "y", "width", "height"))
        labels = [p.get("data-series") for p in svg.iter(S + "path") if p.get("class") == "series"]
        assert w >= 7 * max(len(l) for l in labels) + 30, (svg.get("id"), w, labels)
        for p in svg.iter(S + "path"):
            if p.get("class") != "series":
                continue
            for a, b in re.findall(r"([-\d.]+) ([-\d.]+)", p.get("d")):
                assert not (x <= float(a) <= x + w and y <= float(b) <= y + h), \
                    (svg.get("id"), p.get("data-series"), a, b)
        for l in svg.iter(S + "line"):
            if l.get("class") == "limit":
                assert not (y <= float(l.get("y1")) <= y + h), (svg.get("id"), "limit line")


def series_count(svg):
    return len([p for p in svg.iter(S + "path") if p.get("class") == "series"])


def check_plot_axes(svg):
    labels = [t.text for t in svg.iter(S + "text") if t.get("class") == "axis-label"]
    assert len(labels) == 2 and all("(" in x and ")" in x for x in labels), labels


def main():
    with tempfile.TemporaryDirectory() as tmp:
        summary, states, root = run([], os.path.join(tmp, "v"))
        tables = check_common(root, states)
        check_missing(root, states)
        check_stage_notes(tables, summary)
        st = {r[0].text: r for r in tables["table-stages"].findall(f"{H}tbody/{H}tr")}
        assert st["matching"][1].text == "done" and st["matching"].get("class") == "ok"
        plots = svgs(root)
        want = {"plot-displacement": 2, "plot-velocity": 2, "plot-decel": 2, "plot-crush": 2,
                "plot-energy": 6, "plot-forces": 2, "plot-fd-k1": 3, "plot-fd-k2": 3}
        if states["simulate"] == "done":
            for pid, n in want.items():
                assert pid in plots, f"{pid} missing"
                assert series_count(plots[pid]) == n, (pid, series_count(plots[pid]))
                check_plot_axes(plots[pid])
            check_legends(root)
            # the energy plot closes the balance: the total meets 1/2 m V0^2 (its limit line)
            e_limit = [t.text for t in plots["plot-energy"].iter(S + "text")]
            assert "½ m V0² = 51.25 kJ" in e_limit, e_limit
            limits = [l for l in plots["plot-decel"].iter(S + "line") if l.get("class") == "limit"]
            assert len(limits) == 1, "the 30 g line"
            assert any(t.text == "30 g" for t in plots["plot-decel"].iter(S + "text"))
        else:
            assert not any(p in plots for p in want), "plots drawn without a simulation"
        # members and verdict: the paper's Table 5 design
        rows = tables["table-members"].findall(f"{H}tbody/{H}tr")
        assert [r[0].text for r in rows] == ["k1p", "k1ppp", "k2p", "k2pp"]
        mt = {r[0].text: r[1].text for r in tables["table-matching"].findall(f"{H}tbody/{H}tr")}
        assert mt["matching verdict"] == "PASS", mt
        # issue 14 item 6: the region totals against F̄p (Table 5 members carry 116 % / 115 %)
        assert mt["Σ n P̄cr region 1 (gauges) / F̄p1"] == "233.091 / 200.740 = 116.1", mt
        assert mt["Σ n P̄cr region 2 (gauges) / F̄p2"] == "172.157 / 149.147 = 115.4", mt
        head = [h.text for h in tables["table-members"].iter(H + "th")]
        assert head[-1] == "mass (kg)", head
        assert rows[0][14].text == "1.953", rows[0][14].text  # k1p: 7850 kg/m3 x 720 mm2 x 350 mm
        inp = {}
        for r in tables["table-inputs"].findall(f"{H}tbody/{H}tr"):
            inp.setdefault(r[0].text, []).append((r[1].text, r[2].text))
        assert ("36", "km/h") in inp["impact speed V0"], inp["impact speed V0"]
        for name, want in (("ultimate strength Su", ("300", "MPa")), ("Poisson ratio ν", ("0.3", "—")),
                           ("strain-hardening factor η", ("1", "—")), ("wall gap", ("1", "mm")),
                           ("lock speed v_lock", ("1e-05", "m/s")),
                           ("relative tolerance rtol", ("1e-10", "—")),
                           ("sheet gauge", ("step 0.05, rounding nearest", "mm"))):
            assert inp.get(name) == [want], (name, inp.get(name))
        assert mt["F̄p2/F̄p1 (LMS)"] == "0.74299", mt
        if states["mesh"] == "done":
            ms = {r[0].text: r[1].text for r in tables["table-mass"].findall(f"{H}tbody/{H}tr")}
            assert ms["FE total"] == "1025.000", ms
        md = open(os.path.join(tmp, "v", "report.md"), encoding="utf-8").read()
        for t in ("## Members (eqs. 16–23)", "## Critical-load matching (eq. 24)",
                  "## FE mass balance (paper Table 3)", "| k1ppp |", "| matching verdict | PASS |"):
            assert t in md, t

        # the preliminary study: sweep maps with the chosen point, or the sweep marked missing
        summary, states, root = run(["examples/paper-preliminary.xml"], os.path.join(tmp, "p"))
        check_missing(root, states)
        check_stage_notes(check_common(root, states), summary)
        sweep_note = [s["note"] for s in summary["stages"] if s["stage"] == "sweep"][0]
        assert "308" in sweep_note, sweep_note
        plots = svgs(root)
        if states["simulate"] == "done":
            check_legends(root)  # x1 ran behind the legend at 75-100 ms here
        if states["sweep"] == "done":
            for mid in ("map-peak-decel", "map-crash-mode"):
                assert mid in plots, mid
                cells = [r for r in plots[mid].iter(S + "rect") if r.get("class") == "cell"]
                assert len(cells) == 28 * 11, len(cells)
                assert len([c for c in plots[mid].iter(S + "circle") if c.get("class") == "chosen"]) == 1
                check_plot_axes(plots[mid])
        else:
            assert states["sweep"] == "missing", states
            assert "map-peak-decel" not in plots
        # a matching outside its tolerance: the stage ran, but its row is a failed verdict
        xml = open("examples/paper-validation.xml", encoding="utf-8").read()
        tight = xml.replace('<matching-tolerance unit="%">1</matching-tolerance>',
                            '<matching-tolerance unit="%">0.1</matching-tolerance>')
        assert tight != xml
        path = os.path.join(tmp, "tight.xml")
        open(path, "w", encoding="utf-8").write(tight)
        summary, states, root = run([path], os.path.join(tmp, "t"))
        tables = check_common(root, states)
        st = {r[0].text: r for r in tables["table-stages"].findall(f"{H}tbody/{H}tr")}
        assert st["matching"][1].text == "done: FAIL", st["matching"][1].text
        assert st["matching"].get("class") == "bad", st["matching"].get("class")
    print("t_report_html: ok")


main()
