#!/usr/bin/env bash
# End-to-end checks of `arco render --loudness/--true-peak` (EBU R128 through libebur128) and of
# `arco render --compare` (render tests against a reference WAV, docs/render-tests.md).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh"
# json_value SUBSCRIPT < json: the value at a Python subscript of the JSON, e.g. ["compare"]["first_difference"].
json_value() { python3 -c "import json, sys; v = json.load(sys.stdin); print(v$1)"; }

cat > phrase.json <<'JSON'
{"format": "arco-score", "version": 1,
 "notes": [{"time": 0.0, "duration": 0.8, "note": "D5", "velocity": 0.6},
           {"time": 0.8, "duration": 0.8, "note": "A4", "velocity": 0.8}]}
JSON
sed 's/"velocity": 0.8/"velocity": 0.75/' phrase.json > changed.json

# The summary always reports loudness and true peak.
out=$("$arco" render --score phrase.json -o plain.wav --quiet 2>&1)
[[ $out == *"LUFS integrated, true peak"*"dBTP"* ]] && pass || fail "render summary lacks loudness: $out"
"$arco" render --help | grep -q -- "--loudness" && pass || fail "render --help lacks --loudness"

# Normalising to -23 LUFS lands there (measured again on the output), below the ceiling.
json=$("$arco" render --score phrase.json -o quiet.wav --loudness -23 --json --quiet)
lufs=$(json_value '["loudness_lufs"]' <<<"$json")
python3 -c "import sys; sys.exit(abs($lufs + 23) > 0.05)" && pass || fail "--loudness -23 gave $lufs LUFS"
# Normalising far up: the -1 dBTP ceiling holds, and the summary says it set the gain.
json=$("$arco" render --score phrase.json -o loud.wav --bit-depth 32f --loudness -5 --true-peak -1 --json --quiet)
tp=$(json_value '["true_peak_dbtp"]' <<<"$json")
limited=$(json_value '["limited_by_true_peak"]' <<<"$json")
lufs=$(json_value '["loudness_lufs"]' <<<"$json")
python3 -c "import sys; sys.exit(not ($tp <= -0.999 and $lufs < -5.5))" && [[ $limited == True ]] && pass \
  || fail "--loudness -5 --true-peak -1: true peak $tp dBTP, $lufs LUFS, limited $limited"
# A lower ceiling lowers it further.
json=$("$arco" render --score phrase.json -o loud3.wav --loudness -5 --true-peak -3 --json --quiet)
tp=$(json_value '["true_peak_dbtp"]' <<<"$json")
python3 -c "import sys; sys.exit(not (-3.01 <= $tp <= -2.999))" && pass || fail "--true-peak -3 gave $tp dBTP"
out=$("$arco" render --score phrase.json -o x.wav --loudness 3 2>&1) && fail "--loudness 3 accepted" \
  || { [[ $out == *"--loudness"* ]] && pass || fail "--loudness 3: $out"; }

# --compare: the same render is identical (exit 0) ... A reference set keeps a fixed tail (--tail):
# the default tail ends with the ring-down, so a changed phrase would also change the length.
"$arco" render --score phrase.json -o ref.wav --tail 1.5 --quiet >/dev/null
out=$("$arco" render --score phrase.json -o new.wav --tail 1.5 --compare ref.wav --quiet 2>&1) && status=0 || status=$?
[[ $status == 0 && $out == *"every sample is identical"* && $out == *"max difference -inf dBFS"* ]] && pass \
  || fail "compare with itself: exit $status: $out"
# ... a changed score differs (exit 1), naming the first differing sample ...
out=$("$arco" render --score changed.json -o new.wav --tail 1.5 --compare ref.wav --quiet 2>&1) && status=0 || status=$?
[[ $status == 1 && $out == *"DIFFERENT"* && $out == *"first difference at sample"* ]] && pass \
  || fail "compare with a changed phrase: exit $status: $out"
json=$("$arco" render --score changed.json -o new.wav --tail 1.5 --compare ref.wav --json --quiet) && fail "json compare exited 0" || pass
first=$(json_value '["compare"]["first_difference"]' <<<"$json")
(( first >= 38400 )) && pass || fail "the change starts at 0.8 s (sample 38400), first difference at $first"
# ... and the tolerance decides: 16-bit against a 24-bit reference differs by about -96 dBFS.
"$arco" render --score phrase.json -o new16.wav --bit-depth 16 --tail 1.5 --compare ref.wav --quiet >/dev/null && fail "16 vs 24 bit within -100 dB" || pass
"$arco" render --score phrase.json -o new16.wav --bit-depth 16 --tail 1.5 --compare ref.wav --tolerance-db -80 --quiet >/dev/null \
  && pass || fail "16 vs 24 bit beyond -80 dB"

# References that cannot be compared are refused before rendering, naming what differs.
"$arco" render --score phrase.json -o ref44.wav --sample-rate 44100 --quiet >/dev/null
expect_refusal() {
  local want=$1; shift
  local out
  rm -f refused.wav
  if out=$("$arco" render --score phrase.json -o refused.wav --quiet "$@" 2>&1); then
    fail "'$*' was accepted"; return
  fi
  [[ $out == *"$want"* && ! -e refused.wav ]] && pass || fail "'$*' said '$out', expected '$want' and no output"
}
expect_refusal "sample rate 44100 Hz, the render's is 48000 Hz" --compare ref44.wav
expect_refusal "length" --compare ref.wav --tail 0.5
python3 - <<'PY'
import wave
with wave.open("stereo.wav", "wb") as w:
    w.setnchannels(2); w.setsampwidth(2); w.setframerate(48000); w.writeframes(b"\0\0\0\0" * 48000)
PY
expect_refusal "2 channels, the render has 1" --compare stereo.wav
expect_refusal "no such file" --compare missing.wav
echo "not a wav" > text.wav
expect_refusal "not a sound file" --compare text.wav

# The reference is an input: no output may name it, and it is left as it was (issue 21).
cp ref.wav ref-before.wav
for option in -o --meters --png; do
  if [[ $option == -o ]]; then args=(-o ref.wav); else args=(-o other.wav "$option" ref.wav); fi
  out=$("$arco" render --score phrase.json "${args[@]}" --compare ref.wav --quiet 2>&1) && fail "$option names the reference: accepted" \
    || { [[ $out == *"--compare"* ]] && cmp -s ref.wav ref-before.wav && pass || fail "$option names the reference: $out"; }
done

# --loudness streams in two passes through 32-bit float temporaries: none is left behind, the stems
# are scaled with the mix (they still sum to it), and the result is the one-pass render scaled.
mkdir -p two && cd two
json=$("$arco" render --score ../phrase.json -o mix.wav --stems stems --bit-depth 32f --loudness -23 --json --quiet)
leftovers=$(ls -A . stems | grep -c tmp || true)
(( leftovers == 0 )) && pass || fail "--loudness left temporaries: $(ls -A . stems)"
python3 - <<'PY' && pass || fail "--loudness stems do not sum to the mix"
import array, struct, sys
def read(path):  # the samples of a mono 32-bit float WAV
    data = open(path, "rb").read()
    at = 12
    while data[at:at + 4] != b"data":
        at += 8 + struct.unpack("<I", data[at + 4:at + 8])[0]
    size = struct.unpack("<I", data[at + 4:at + 8])[0]
    return array.array("f", data[at + 8:at + 8 + size])
mix = read("mix.wav")
stems = [read(f"stems/{s}.wav") for s in "GDAE"]
worst = max(abs(m - sum(s[i] for s in stems)) for i, m in enumerate(mix))
sys.exit(not (len(mix) > 48000 and max(map(abs, mix)) > 0.01 and worst < 1e-5))
PY
cd ..

finish loudness_compare
