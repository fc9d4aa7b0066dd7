#!/usr/bin/env bash
# The main job on its embedded defaults: install, build, then bow the open A string at the paper's
# reference point (1.5 N, 0.30 m/s, beta = 0.1) for 2 s, write arco-demo.wav and print diagnostics.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh" --target arco
"$root/build/Standalone/arco" simulate --out arco-demo.wav "$@"
