#!/usr/bin/env bash
# End-to-end checks of the arco command line: outputs, exit codes, messages, and no partial files.
set -u
arco=${ARCO:?set ARCO to the arco binary}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0

pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_error "<text the message must contain>" args...: non-zero exit, message names the value.
expect_error() {
  local want=$1; shift
  local out
  if out=$("$arco" "$@" 2>&1); then
    fail "'arco $*' exited 0"; return
  fi
  if [[ $out != *"$want"* ]]; then
    fail "'arco $*' said '$out', expected it to mention '$want'"; return
  fi
  pass
}

# The default job writes a WAV and reports Helmholtz motion at the reference point.
if out=$("$arco" simulate --seconds 2 --out demo.wav 2>&1); then
  [[ -s demo.wav ]] && pass || fail "simulate wrote no demo.wav"
  [[ $out == *"regime"*"helmholtz"* ]] && pass || fail "simulate did not report helmholtz: $out"
else
  fail "simulate failed: $out"
fi

# JSON and CSV outputs.
if out=$("$arco" simulate --seconds 0.3 --window 0.1 --out j.wav --csv t.csv --json 2>&1); then
  [[ $out == *'"stick_fraction"'* && $out == *'"regime"'* ]] && pass || fail "simulate --json lacks fields: $out"
  head -n 1 t.csv | grep -q "v_rel" && pass || fail "trace.csv has no v_rel column"
  lines=$(wc -l < t.csv)
  [[ $lines -eq 14401 ]] && pass || fail "trace.csv has $lines lines, expected 14401 (0.3 s at 48 kHz + header)"
else
  fail "simulate --json failed: $out"
fi

# Frog force and a stopped note are accepted.
"$arco" simulate --seconds 0.2 --window 0.05 --frog-force 2 --note C5 --out n.wav >/dev/null 2>&1 && pass \
  || fail "simulate --frog-force 2 --note C5 failed"

# Bad arguments: non-zero exit, the value named, no file left behind.
expect_error "'X'" simulate --string X --out bad1.wav
expect_error "-1" simulate --force -1 --out bad2.wav
expect_error "0.7" simulate --beta 0.7 --out bad3.wav
expect_error "0" simulate --beta 0 --out bad4.wav
expect_error "no/such/dir" simulate --seconds 0.1 --out no/such/dir/x.wav
expect_error "G4" simulate --note G4 --out bad5.wav
for f in bad1.wav bad2.wav bad3.wav bad4.wav bad5.wav; do
  [[ -e $f ]] && fail "$f was left behind" || pass
done
leftovers=$(ls -A | grep -c '\.tmp' || true)
[[ $leftovers -eq 0 ]] && pass || fail "temporary files left behind: $(ls -A)"

# A map: the file, its figure, and the lookup reading it in an episode.
if out=$("$arco" map --string E --window seconds --out m.csv --quiet 2>&1); then
  [[ -s m.csv && -s m.png ]] && pass || fail "map wrote no m.csv/m.png"
  head -n 1 m.csv | grep -q "arco playability map" && pass || fail "m.csv has no header"
  if out=$("$arco" episode --string E --controller lookup --map m.csv --start band --json --csv steps.csv --png ep.png 2>&1); then
    [[ $out == *'"helmholtz_percent"'* && $out == *'"completed"'* && $out == *'"final_s"'* ]] && pass \
      || fail "episode --json lacks fields: $out"
    [[ -s steps.csv && -s ep.png ]] && pass || fail "episode wrote no steps.csv/ep.png"
  else
    fail "episode failed: $out"
  fi
  # The map belongs to E: the A string must refuse it.
  expect_error "E string" episode --string A --controller lookup --map m.csv
else
  fail "map failed: $out"
fi
head -c 300 m.csv > truncated.csv 2>/dev/null
expect_error "truncated.csv" episode --string E --controller lookup --map truncated.csv
expect_error "'wobble'" episode --controller wobble
expect_error "'tepid'" episode --start tepid
expect_error "'hourly'" map --window hourly --out x.csv
[[ -e x.csv ]] && fail "x.csv was left behind" || pass
printf '{"format": "arco-controller", "version": 99}' > bad.json
expect_error "bad.json" episode --controller bad.json
expect_error "'lstm'" train --arch lstm --out never.json
[[ -e never.json ]] && fail "never.json was left behind" || pass

# Every command has --help.
for c in "simulate" "map" "episode" "train" "reproduce" "reproduce validation" "reproduce map" "reproduce baselines" \
         "reproduce ladder" "reproduce results" "reproduce board" "reproduce cost" "bench"; do
  # shellcheck disable=SC2086
  "$arco" $c --help >/dev/null 2>&1 && pass || fail "arco $c --help failed"
done

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
