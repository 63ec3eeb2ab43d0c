"""report_figures.py — the report's new figures as Chromium draws them (issue 14 items 5, 7),
for tests/t_report_chromium.sh.

  report_figures.py extract REPORT.html ID OUT.svg
      one <svg> of the report as a standalone file, with the report's own style sheet, so
      that Chromium draws it at (0, 0) at its own size (1 px = 1 user unit).
  report_figures.py check-layout REPORT.html PNG
      the FE layout picture (svg#fe-layout): each of its three views (the frames of its
      <g class="axes">) has drawn content (>= 5 % of the frame's pixels are not white), and
      every part's legend colour is seen in the picture (a pixel within 24 per channel).
  report_figures.py check-map REPORT.html ID PNG
      a continuous sweep map: its cells are drawn (>= 10 colours in the cell area, no blank
      row), the colour bar runs from viridis' dark violet (#440154) at the bottom to its
      yellow (#fde725) at the top, and each tick label of the bar is drawn (ink beside it).
Exit 1 with a message on failure."""
import sys
import xml.etree.ElementTree as ET

from png_check import decode

S = "{http://www.w3.org/2000/svg}"
H = "{http://www.w3.org/1999/xhtml}"


def find_svg(report, sid):
    root = ET.parse(report).getroot()
    style = "".join(s.text or "" for s in root.iter(H + "style"))
    for svg in root.iter(S + "svg"):
        if svg.get("id") == sid:
            return svg, style
    sys.exit(f"report_figures: no svg#{sid} in {report}")


def extract(report, sid, out):
    ET.register_namespace("", S[1:-1])
    svg, style = find_svg(report, sid)
    vb = svg.get("viewBox").split()  # drawn at the size of its drawing (the page may scale it)
    svg.set("width", vb[2])
    svg.set("height", vb[3])
    st = ET.Element(S + "style")
    st.text = style + "\nsvg { margin: 0; }\n"  # at (0, 0): no page margin around it
    svg.insert(0, st)
    open(out, "wb").write(ET.tostring(svg))


class Image:
    def __init__(self, path):
        self.w, self.h, self.bpp, self.rows = decode(path)

    def px(self, x, y):
        r = self.rows[int(y)]
        i = int(x) * self.bpp
        return tuple(r[i:i + 3])

    def region(self, x0, y0, x1, y1):
        x0, y0 = max(0, int(x0)), max(0, int(y0))
        x1, y1 = min(self.w, int(x1)), min(self.h, int(y1))
        return [self.px(x, y) for y in range(y0, y1) for x in range(x0, x1)]


def hex_rgb(h):
    return tuple(int(h[i:i + 2], 16) for i in (1, 3, 5))


def near(a, b, tol):
    return all(abs(p - q) <= tol for p, q in zip(a, b))


def fail(msg):
    sys.exit(f"report_figures: FAIL: {msg}")


def check_layout(report, png):
    svg, _ = find_svg(report, "fe-layout")
    img = Image(png)
    frames = []
    for g in svg.iter(S + "g"):
        if g.get("class") == "axes":
            r = g.find(S + "rect")
            frames.append(tuple(float(r.get(k)) for k in ("x", "y", "width", "height")))
    if len(frames) != 3:
        fail(f"{len(frames)} view frames, want 3")
    for (x, y, w, h) in frames:
        px = img.region(x + 2, y + 2, x + w - 2, y + h - 2)
        ink = sum(p != (255, 255, 255) for p in px) / max(1, len(px))
        if ink < 0.05:
            fail(f"view at ({x}, {y}) {w}x{h} px is blank ({100 * ink:.1f} % drawn)")
    allpx = img.region(0, 0, img.w, img.h)
    seen = set(allpx)
    legends = [r for r in svg.iter(S + "rect") if r.get("class") == "legend"]
    if not legends:
        fail("no legend")
    for r in legends:
        c = hex_rgb(r.get("fill"))
        if not any(near(p, c, 24) for p in seen):
            fail(f"part {r.get('data-pid')}'s colour {r.get('fill')} is not drawn")
    print(f"report_figures: layout: 3 views drawn, {len(legends)} part colours seen")


def check_map(report, sid, png):
    svg, _ = find_svg(report, sid)
    img = Image(png)
    cells = [r for r in svg.iter(S + "rect") if (r.get("class") or "").startswith("cell")]
    x0 = min(float(r.get("x")) for r in cells)
    y0 = min(float(r.get("y")) for r in cells)
    x1 = max(float(r.get("x")) + float(r.get("width")) for r in cells)
    y1 = max(float(r.get("y")) + float(r.get("height")) for r in cells)
    area = img.region(x0 + 1, y0 + 1, x1 - 1, y1 - 1)
    if len(set(area)) < 10:
        fail(f"{sid}: the cells show {len(set(area))} colours")
    for y in range(int(y0) + 2, int(y1) - 2, 4):
        if all(p == (255, 255, 255) for p in img.region(x0 + 1, y, x1 - 1, y + 1)):
            fail(f"{sid}: row {y} of the cells is blank")
    bar = [r for r in svg.iter(S + "rect") if r.get("class") == "cbar"]
    if len(bar) < 8:
        fail(f"{sid}: {len(bar)} colour-bar segments")
    bx = float(bar[0].get("x")) + 7
    top = min(float(r.get("y")) for r in bar) + 2
    bottom = max(float(r.get("y")) + float(r.get("height")) for r in bar) - 2
    if not near(img.px(bx, top), hex_rgb("#fde725"), 20):
        fail(f"{sid}: the bar's top is {img.px(bx, top)}, want viridis' yellow")
    if not near(img.px(bx, bottom), hex_rgb("#440154"), 20):
        fail(f"{sid}: the bar's bottom is {img.px(bx, bottom)}, want viridis' violet")
    labels = [t for t in svg.iter(S + "text") if t.get("class") == "cbar-label"]
    if len(labels) < 2:
        fail(f"{sid}: {len(labels)} tick labels on the colour bar")
    for t in labels:
        x, y = float(t.get("x")), float(t.get("y"))
        ink = [p for p in img.region(x, y - 10, x + 7 * len(t.text), y + 2) if sum(p) < 384]
        if not ink:
            fail(f"{sid}: tick label {t.text} not drawn at ({x}, {y})")
    print(f"report_figures: {sid}: {len(set(area))} colours, bar violet to yellow, "
          f"{len(labels)} tick labels drawn")


def main():
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "extract" and len(sys.argv) == 5:
        extract(*sys.argv[2:])
    elif cmd == "check-layout" and len(sys.argv) == 4:
        check_layout(*sys.argv[2:])
    elif cmd == "check-map" and len(sys.argv) == 5:
        check_map(*sys.argv[2:])
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()
