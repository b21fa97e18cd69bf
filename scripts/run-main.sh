#!/usr/bin/env bash
# The main job: build, reproduce the paper's Tables 3-6 beside the published values (dz measured
# as the authors' notebook did, against each pose's first sample), then start the design service
# (REST API and page, paper prototype preset) and print its URL. Ctrl-C stops it.
# Environment: HEXAGLIDE_HOST (default 127.0.0.1), HEXAGLIDE_PORT (default 8080),
# HEXAGLIDE_DATA_DIR (default ./hexaglide-data), HEXAGLIDE_NO_SERVE=1 to stop after the tables.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./build/hexaglide study --preset paper-prototype --source all --z-reference first_sample
[ "${HEXAGLIDE_NO_SERVE:-0}" = 1 ] && exit 0
echo
exec ./build/hexaglide serve --host "${HEXAGLIDE_HOST:-127.0.0.1}" --port "${HEXAGLIDE_PORT:-8080}" \
  --data-dir "${HEXAGLIDE_DATA_DIR:-hexaglide-data}"
