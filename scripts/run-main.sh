#!/usr/bin/env bash
# The main job: reproduce the paper's Tables 3-6 (all four tolerance sources, 169 poses x 100
# samples each) and print them beside the published values. dz is measured as the authors'
# notebook did (against each pose's first sample); run with --z-reference nominal for the
# correct reference. Extra arguments are passed to `hexaglide study`.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
exec ./build/hexaglide study --preset paper-prototype --source all --z-reference first_sample "$@"
