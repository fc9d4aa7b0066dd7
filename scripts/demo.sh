#!/usr/bin/env bash
# The main job: install, build, then render the demo phrase (Resources/scores/demo-phrase.json: a
# few bars on the D and A strings with a legato change, a held note whose bow reverses, vibrato and
# a crescendo) to arco-demo.wav, and print its summary. Extra arguments go to `arco render`
# (e.g. --png phrase.png, --json).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh" --target arco
"$root/build/Standalone/arco" render --score "$root/Resources/scores/demo-phrase.json" -o arco-demo.wav "$@"
