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


def check_layout(plots, tables, mass):
    """The FE layout picture and its table (issue 14 item 5): three views of every part, a
    legend entry per part in the part's colour, and the parts' masses adding up to the
    structure of the mass balance; each member's mass is the Members table's (one source)."""
    assert "fe-layout" in plots, "no FE layout picture"
    svg = plots["fe-layout"]
    rows = tables["table-layout"].findall(f"{H}tbody/{H}tr")
    parts = rows[:-1]
    assert [r[0].text for r in parts] == ["1", "2", "3", "4", "5"], [r[0].text for r in parts]
    assert [r[2].text for r in parts] == ["k2p", "k1p", "k2pp", "k1ppp", "bumper (rigid)"]
    groups = [g for g in svg.iter(S + "g") if g.get("class") == "part"]
    for view in ("top", "side", "front"):
        pids = sorted(int(g.get("data-pid")) for g in groups if g.get("data-view") == view)
        assert pids == [1, 2, 3, 4, 5], (view, pids)
    legend = {r.get("data-pid"): r.get("fill") for r in svg.iter(S + "rect") if r.get("class") == "legend"}
    for g in groups:
        ext = [r for r in g.iter(S + "rect") if r.get("class") == "part-extent"][0]
        assert ext.get("fill") == legend[g.get("data-pid")], g.get("data-pid")
    assert len(set(legend.values())) == 5, "one colour per part"
    members = {r[0].text: float(r[14].text) for r in tables["table-members"].findall(f"{H}tbody/{H}tr")}
    total = 0.0
    for r in parts:
        m = float(r[6].text)
        total += m
        if r[2].text in members:  # one instance of each member here (count 1)
            assert r[6].text == "%.3f" % members[r[2].text], (r[2].text, m, members[r[2].text])
    shells = float(mass["shells of region 1"]) + float(mass["shells of region 2"])
    member_sum = sum(float(r[6].text) for r in parts if r[2].text != "bumper (rigid)")
    assert abs(member_sum - shells) < 0.0025, (member_sum, shells)
    assert abs(total - float(mass["structure"])) < 0.003, (total, mass["structure"])
    assert rows[-1][6].text == "10.931 (structure 10.931)", rows[-1][6].text


def check_maps(plots, summary):
    """The raw and CFC 60 peak maps (issue 14 item 7): each a colour bar with 1-2-5 ticks
    inside the range of its cells, the viridis ends at the bar's ends, rule 5's limit on the
    CFC map's bar."""
    for mid in ("map-peak-decel", "map-peak-decel-cfc"):
        svg = plots[mid]
        vals = [float(re.search(r": ([-\d.e+]+)$", c.find(S + "title").text).group(1))
                for c in svg.iter(S + "rect") if c.get("class") == "cell"]
        ticks = [float(t.get("data-value")) for t in svg.iter(S + "text") if t.get("class") == "cbar-label"]
        assert len(ticks) >= 3, (mid, ticks)
        steps = {round(b - a, 9) for a, b in zip(ticks, ticks[1:])}
        assert len(steps) == 1, (mid, ticks)
        step = steps.pop()
        assert re.fullmatch(r"[125]0*(\.0)?|0\.0*[125]", repr(step)), (mid, step)
        assert min(vals) - 1e-9 <= ticks[0] < min(vals) + step, (mid, ticks[0], min(vals))
        assert max(vals) - step < ticks[-1] <= max(vals) + 1e-9, (mid, ticks[-1], max(vals))
        bar = [r for r in svg.iter(S + "rect") if r.get("class") == "cbar"]
        assert bar[0].get("fill") != bar[-1].get("fill"), mid
    lim = [l for l in plots["map-peak-decel-cfc"].iter(S + "line") if l.get("class") == "cbar-limit"]
    assert len(lim) == 1, "rule 5's limit on the CFC 60 map's colour bar"
    assert any(t.text == "rule 5: 30 g" for t in plots["map-peak-decel-cfc"].iter(S + "text"))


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
        if states["mesh"] == "done":
            check_layout(svgs(root), tables, ms)
        md = open(os.path.join(tmp, "v", "report.md"), encoding="utf-8").read()
        if states["mesh"] == "done":
            # the layout in report.md: the parts table and the views in characters
            assert "## FE parts (PID → member → t → mass" in md
            assert "| 2 | k1p | k1p | 1 | 1.50 | 1680 | 1.953 |" in md
            sketch = md[md.index("```text"):]
            assert "top view from above" in sketch and "end view" in sketch
            assert all(c in sketch for c in "12345"), "every PID drawn in the sketch"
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
            for mid in ("map-peak-decel", "map-peak-decel-cfc", "map-crash-mode"):
                assert mid in plots, mid
                cells = [r for r in plots[mid].iter(S + "rect")
                         if r.get("class") in ("cell", "cell nodata")]
                assert len(cells) == 28 * 11, len(cells)
                assert len([c for c in plots[mid].iter(S + "circle") if c.get("class") == "chosen"]) == 1
                # issue 14 item 7: the runner-up (r 1.5, γ 1.2, next to the chosen 1.6) marked
                ru = [c for c in plots[mid].iter(S + "rect") if c.get("class") == "runner-up"]
                assert len(ru) == 1, mid
                check_plot_axes(plots[mid])
            check_maps(plots, summary)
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
