#!/bin/sh
# t_report_chromium.sh — render report.html in headless Chromium (Debian `chromium`) to a
# PNG and check the PNG: the expected size and not blank (tests/png_check.py decodes it);
# then the FE layout picture and the two peak maps alone, their pixels checked region by
# region (tests/report_figures.py).
# Skipped (77) when chromium is not installed.
set -u
AEMS=${AEMS:-build/aems}
command -v chromium >/dev/null 2>&1 || { echo "t_report_chromium: chromium not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$AEMS" run -o "$tmp/out" >/dev/null 2>&1
rc=$?
[ $rc -le 1 ] || { echo "t_report_chromium: aems run exited $rc"; exit 1; }
profile=$(mktemp -d)
timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --hide-scrollbars --window-size=1200,2400 \
  --screenshot="$tmp/report.png" "file://$(cd "$tmp/out" && pwd)/report.html" \
  >"$tmp/chromium.log" 2>&1
rc=$?
rm -rf "$profile"
[ -s "$tmp/report.png" ] || { echo "t_report_chromium: no PNG (exit $rc)"; tail -5 "$tmp/chromium.log"; exit 1; }
/usr/bin/python3 tests/png_check.py "$tmp/report.png" 1200 2400 || exit 1
[ -n "${AEMS_KEEP_PNG:-}" ] && cp "$tmp/report.png" "$AEMS_KEEP_PNG"

# the new figures (issue 14 items 5, 7), each drawn alone by Chromium at its own size with
# the report's style sheet, and their pixels checked: the FE layout's three views drawn and
# every part colour of its legend seen; the raw and CFC 60 sweep maps' cells drawn and their
# colour bars going from viridis' violet to its yellow with every tick label inked
shot() { # shot REPORT SVGID W H: $tmp/SVGID.png
  /usr/bin/python3 tests/report_figures.py extract "$1" "$2" "$tmp/$2.svg" || exit 1
  profile=$(mktemp -d)
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --hide-scrollbars --window-size="$3,$4" \
    --screenshot="$tmp/$2.png" "file://$tmp/$2.svg" >"$tmp/chromium.log" 2>&1
  rm -rf "$profile"
  [ -s "$tmp/$2.png" ] || { echo "t_report_chromium: no PNG of $2"; tail -5 "$tmp/chromium.log"; exit 1; }
}
h=$(sed -n 's/.*<svg[^>]*id="fe-layout"[^>]*height="\([0-9]*\)".*/\1/p' "$tmp/out/report.html")
[ -n "$h" ] || { echo "t_report_chromium: no svg#fe-layout in report.html"; exit 1; }
shot "$tmp/out/report.html" fe-layout 1040 "$h"
/usr/bin/python3 tests/report_figures.py check-layout "$tmp/out/report.html" "$tmp/fe-layout.png" || exit 1
"$AEMS" run examples/paper-preliminary.xml -o "$tmp/pre" >/dev/null 2>&1
[ $? -le 1 ] || { echo "t_report_chromium: aems run of the preliminary study failed"; exit 1; }
for m in map-peak-decel map-peak-decel-cfc; do
  shot "$tmp/pre/report.html" $m 640 360
  /usr/bin/python3 tests/report_figures.py check-map "$tmp/pre/report.html" $m "$tmp/$m.png" || exit 1
done
[ -n "${AEMS_KEEP_PNG:-}" ] && cp "$tmp"/fe-layout.png "$tmp"/map-peak-decel*.png "$(dirname "$AEMS_KEEP_PNG")"
echo "t_report_chromium: ok"
