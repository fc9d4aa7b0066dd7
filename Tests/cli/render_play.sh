#!/usr/bin/env bash
# End-to-end checks of `arco render` and `arco play`: outputs, validators, refusals that leave
# nothing behind, and `arco play` on ALSA's null device (no sound card needed).
set -u
arco=${ARCO:?set ARCO to the arco binary}
ctl_null=${ARCO_CTL_NULL:?set ARCO_CTL_NULL to the test ALSA control plugin}
scores=${ARCO_SCORES:?set ARCO_SCORES to Resources/scores}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_error "<text the message must contain>" args...: non-zero exit, the value named.
expect_error() {
  local want=$1; shift
  local out
  if out=$("$arco" "$@" 2>&1); then
    fail "'arco $*' exited 0"; return
  fi
  [[ $out == *"$want"* ]] && pass || fail "'arco $*' said '$out', expected it to mention '$want'"
}

for cmd in render play; do
  "$arco" "$cmd" --help | grep -q -- "--json" && pass || fail "arco $cmd --help lacks --json"
done

# The demo phrase, with every output.
if out=$("$arco" render --score "$scores/demo-phrase.json" -o demo.wav --stems stems --meters m.csv --png p.png --json 2>&1); then
  for f in demo.wav stems/G.wav stems/D.wav stems/A.wav stems/E.wav m.csv p.png; do
    [[ -s $f ]] && pass || fail "render wrote no $f"
  done
  [[ $out == *'"duration_s"'* && $out == *'"mean_eta"'* && $out == *'"helmholtz_share"'* && $out == *'"mean_cpp_np"'* && $out == *'"peak"'* ]] \
    && pass || fail "render --json lacks fields: $out"
  head -n 1 m.csv | grep -q "^time_s,string,note,eta,regime,frog_force_N,bow_speed_m_per_s,stroke_position,direction,slip_frequency_Hz,cpp_Np$" \
    && pass || fail "meters header: $(head -n 1 m.csv)"
  [[ $(wc -l < m.csv) -gt 100 ]] && pass || fail "meters has $(wc -l < m.csv) lines"
else
  fail "render of the demo phrase failed: $out"
fi
# Text summary and the "wrote" lines.
if out=$("$arco" render --score "$scores/demo-phrase.json" -o text.wav --quiet 2>&1); then
  [[ $out == *"wrote    text.wav (24-bit PCM, 48000 Hz"* && $out == *"mean eta"* ]] && pass || fail "render summary: $out"
  # CPP is in nepers (docs/cepstral-peak-prominence.md), as the editor says (issue 21, item 17).
  grep -Eq '^mean CPP [0-9.]+ Np' <<< "$out" && pass || fail "render summary's CPP unit: $out"
else
  fail "render (text summary) failed: $out"
fi

# CLI11 validators name the value.
expect_error "1000" render --score "$scores/demo-phrase.json" -o x.wav --sample-rate 1000
expect_error "8" render --score "$scores/demo-phrase.json" -o x.wav --bit-depth 8
expect_error "0" render --score "$scores/demo-phrase.json" -o x.wav --block-size 0
expect_error "99" render --score "$scores/demo-phrase.json" -o x.wav --tail 99
expect_error "H" render --score "$scores/demo-phrase.json" -o x.wav --string H
expect_error "0.5" render --score "$scores/demo-phrase.json" -o x.wav --beta 0.5
expect_error "--midi or --score" render -o x.wav
expect_error "excludes" render --midi a.mid --score b.json -o x.wav
expect_error "no-such-preset" render --score "$scores/demo-phrase.json" -o x.wav --preset no-such-preset
expect_error "missing.mid" render --midi missing.mid -o x.wav
printf 'MThd\0\0\0\6\0\1\0\2\1\xe0MTrk\0\0\0\x20\0' > trunc.mid
expect_error "trunc.mid" render --midi trunc.mid -o x.wav
: > empty.mid
expect_error "empty" render --midi empty.mid -o x.wav
printf '{"format": "arco-score", "version": 1, "notes": [{"time": 0, "duration": 1, "note": "A4", "loud": true}]}' > bad.json
expect_error "notes[0].loud" render --score bad.json -o x.wav
expect_error "no/such/dir" render --score "$scores/demo-phrase.json" -o no/such/dir/x.wav
expect_error "no/such" render --score "$scores/demo-phrase.json" -o x.wav --png no/such/p.png
expect_error "X" play --note X9
# NaN and infinities for every floating option: CLI::Range lets NaN through (issue 21, item 5).
expect_error "must be a finite number, got 'nan'" render --score "$scores/demo-phrase.json" -o x.wav --tail nan
expect_error "must be a finite number, got 'NaN'" render --score "$scores/demo-phrase.json" -o x.wav --beta NaN
expect_error "inf" render --score "$scores/demo-phrase.json" -o x.wav --tail inf
expect_error "must be a finite number, got 'nan'" play --note A4 --seconds nan
expect_error "must be a finite number, got '-nan'" play --note A4 --velocity -nan
expect_error "must be a finite number, got 'nan'" simulate --seconds nan --out x.wav
# An output that names the input is refused, the input kept (item 1); other spellings too.
cp "$scores/demo-phrase.json" in.json
mkdir -p sub
printf 'MThd\0\0\0\6\0\0\0\1\1\xe0MTrk\0\0\0\4\0\xff\x2f\0' > in.mid  # an empty type-0 file
printf '{"format": "arco-preset", "version": 1, "name": "p", "parameters": {}}' > p.json
cp in.mid keep.mid
for spelling in in.mid ./in.mid sub/../in.mid "$work/in.mid"; do
  expect_error "which is the --midi input" render --midi in.mid -o "$spelling"
  expect_error "which is the --midi input" render --midi in.mid -o x.wav --meters "$spelling"
  expect_error "which is the --midi input" render --midi in.mid -o x.wav --png "$spelling"
done
expect_error "which is the --score input" render --score in.json -o sub/../in.json
expect_error "which is the --preset input" render --score in.json -o x.wav --preset ./p.json --png p.json
cmp -s in.mid keep.mid && cmp -s in.json "$scores/demo-phrase.json" && pass || fail "a refused render changed its input"
expect_error "nothing to play" play --api alsa
# None of the refused commands left anything.
[[ ! -e x.wav ]] && pass || fail "a refused render left x.wav"
# An existing output survives a refused render.
echo "keep" > keep.wav
expect_error "bad.json" render --score bad.json -o keep.wav
[[ $(cat keep.wav) == keep ]] && pass || fail "a refused render changed keep.wav"
leftovers=$(ls -A | grep -c '\.tmp' || true)
[[ $leftovers -eq 0 ]] && pass || fail "temporary files left behind: $(ls -A)"

# arco play on a machine with no sound card at all: one line naming the problem, none of the
# libraries' own noise (issue 21, item 18). An empty ALSA configuration has no default device.
mkdir -p nocard
: > nocard/asound.conf
if out=$(ALSA_CONFIG_PATH="$work/nocard/asound.conf" PULSE_SERVER=unix:/nonexistent HOME="$work/nocard" timeout 60 "$arco" play --api alsa --note A4 --seconds 1 2>&1 >/dev/null); then
  fail "play with no sound card exited 0: $out"
else
  lines=$(grep -c . <<< "$out")
  [[ $lines -eq 1 && $out == "arco: error: no audio output device"* ]] && pass || fail "play with no sound card said ($lines lines): $out"
fi
if out=$(ALSA_CONFIG_PATH="$work/nocard/asound.conf" PULSE_SERVER=unix:/nonexistent HOME="$work/nocard" timeout 60 "$arco" play --note A4 --seconds 1 2>&1 >/dev/null); then
  fail "play (default API) with no sound card exited 0: $out"
else
  [[ $(grep -c . <<< "$out") -eq 1 && $out != *"ALSA lib"* && $out != *"RtApi"* ]] && pass || fail "play (default API) with no sound card said: $out"
fi

# arco play with no sound card: ALSA's null PCM, and a control device that opens (the plugin).
mkdir -p home
cat > home/.asoundrc <<CONF
pcm.!default { type null }
ctl_type.arco_null { lib "$ctl_null" }
ctl.!default { type arco_null }
CONF
if out=$(HOME="$work/home" timeout 60 "$arco" play --api alsa --list-devices 2>/dev/null); then
  [[ $out == *"default"* ]] && pass || fail "play --list-devices shows no default device: $out"
else
  fail "play --list-devices failed: $out"
fi
if out=$(HOME="$work/home" timeout 60 "$arco" play --api alsa --note A4 --seconds 2 --buffer-size 256 --json --quiet 2>&1); then
  json=$(grep '^{' <<< "$out")
  python3 - "$json" <<'PY' && pass || fail "play summary: $out"
import json, sys
s = json.loads(sys.argv[1])
assert s["callbacks"] > 10, s
assert s["frames"] >= 2.0 * s["sample_rate_hz"], s   # the note's 2 s at least were played
assert s["underruns"] == 0, s
assert s["non_finite_samples"] == 0, s
assert s["peak"] > 1e-4, s                           # it made sound
assert s["completed"] is True, s
PY
else
  fail "play on the null device failed: $out"
fi
if out=$(HOME="$work/home" timeout 60 "$arco" play --api alsa --score "$scores/demo-phrase.json" --json --quiet 2>&1); then
  [[ $out == *'"underruns":0'* && $out == *'"non_finite_samples":0'* ]] && pass || fail "play --score: $out"
else
  fail "play --score on the null device failed: $out"
fi

echo "render_play: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
