#!/usr/bin/env bash
# Trains the shipped controllers, Resources/controllers/<S>-<gru|mlp>.json: for each string and
# architecture, seeds 1-5 on the string's shipped seconds map, keeping the seed with the best board
# score (mean % of steps in Helmholtz over the four starts). Deterministic for a given build.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh" --target arco
mkdir -p "$root/Resources/controllers"
for arch in gru mlp; do
  for s in G D A E; do
    "$root/build/Standalone/arco" train --string "$s" --arch "$arch" --seed 1 --candidates 5 \
      --out "$root/Resources/controllers/$s-$arch.json" 2>&1 | grep -v "^dataset [GDAE]: [0-9]*/"
  done
done
