#!/usr/bin/env bash
# The HTML report in headless Chromium, where Chromium is installed (Debian's chromium package):
# the page loads, has one row per scene with three images each, and sorts by a column.
# Exit 77 (skipped) without Chromium.
set -euo pipefail
diff_tool=$1
scenes=$2
browser=$(command -v chromium || command -v chromium-browser || true)
[ -n "$browser" ] || { echo "chromium not installed: skipped"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$diff_tool" --quiet -j 2 --out "$work/report" --only lecture/01-lambert.scene --only raster/depth-less.scene \
  --only primitives/all-modes-flat.scene "$scenes" >/dev/null
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$work/profile" --virtual-time-budget=3000)
dom=$("$browser" "${flags[@]}" --dump-dom "file://$work/report/report.html#sort=0" 2>/dev/null)
rows=$(grep -o '<tr class="pass">' <<<"$dom" | wc -l)
imgs=$(grep -o '<img src="images/' <<<"$dom" | wc -l)
[ "$rows" -eq 3 ] || { echo "FAIL: expected 3 rows, got $rows"; exit 1; }
[ "$imgs" -eq 9 ] || { echo "FAIL: expected 9 images, got $imgs"; exit 1; }
# Sorted by scene name, largest first: raster/ before primitives/ before lecture/.
order=$(grep -o '<b>[a-z]*/[^<]*</b>' <<<"$dom" | sed 's/<[^>]*>//g' | tr '\n' ' ')
[ "$order" = "raster/depth-less.scene primitives/all-modes-flat.scene lecture/01-lambert.scene " ] ||
  { echo "FAIL: not sorted: $order"; exit 1; }
echo "report.html: 3 rows, 9 images, sorts by column in headless Chromium"
