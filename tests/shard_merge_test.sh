#!/usr/bin/env bash
# glff-diff --shard K/N splits the corpus; --merge joins the shard reports into one report with
# every scene exactly once, and the merged exit status is the whole run's.
set -euo pipefail
tool=$1
scenes=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
total=$(find "$scenes" -name '*.scene' | wc -l)
"$tool" --quiet --no-images -j 2 --shard 1/3 --out "$work/s1" "$scenes" >/dev/null
"$tool" --quiet --no-images -j 2 --shard 2/3 --out "$work/s2" "$scenes" >/dev/null
"$tool" --quiet --no-images -j 2 --shard 3/3 --out "$work/s3" "$scenes" >/dev/null
"$tool" --quiet --out "$work/all" --merge "$work/s1/report.json" --merge "$work/s2/report.json" \
  --merge "$work/s3/report.json" >/dev/null
merged=$(grep -c '"scene":' "$work/all/report.json")
unique=$(grep '"scene":' "$work/all/report.json" | sort -u | wc -l)
[ "$merged" -eq "$total" ] && [ "$unique" -eq "$total" ] ||
  { echo "FAIL: $total scenes, merged report has $merged ($unique distinct)"; exit 1; }
echo "3 shards merged: $merged scenes, each once"
