#!/usr/bin/env bash
# Regenerates the shipped playability maps, Resources/maps/<S>-<window>.csv and their figures, for
# all four strings in both window conventions. Deterministic: the same build gives the same files.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh" --target arco
mkdir -p "$root/Resources/maps"
for window in seconds periods; do
  for s in G D A E; do
    "$root/build/Standalone/arco" map --string "$s" --window "$window" --quiet \
      --out "$root/Resources/maps/$s-$window.csv" --png "$root/Resources/maps/$s-$window.png"
  done
done
