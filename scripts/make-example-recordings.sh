#!/usr/bin/env bash
# Regenerates examples/recordings/ with `hexaglide synth` and fixed seeds: one recording per
# missing-physics effect (the file names do not say which) and one with nothing hidden, each of a
# prototype with ISO 2768-f geometric errors and 5 µm measurement noise. The truth files go to
# examples/recordings/truth/, apart from the recordings.
# Usage: scripts/make-example-recordings.sh   (HEXAGLIDE=path/to/hexaglide to use another binary)
set -euo pipefail
cd "$(dirname "$0")/.."
HEXAGLIDE="${HEXAGLIDE:-build/hexaglide}"
out=examples/recordings
mkdir -p "$out/truth"

synth() {
  local name=$1 seed=$2
  shift 2
  "$HEXAGLIDE" synth --seed "$seed" --stops 600 --out "$out/$name.csv" --truth "$out/truth/$name.truth.json" "$@"
}

synth recording-a 101 --effect lead_periodic --legs 2,5 --size 0.008
synth recording-b 102
synth recording-c 103 --effect backlash --legs 3 --size 0.02
synth recording-d 104 --effect compliance --legs 1,6 --size 0.0004
synth recording-e 105 --effect thermal_growth --legs 4 --size 0.004
synth recording-f 106 --effect lead_scale --legs 2 --size 0.0005
