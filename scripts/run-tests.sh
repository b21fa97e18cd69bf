#!/usr/bin/env bash
# Installs the Debian packages (if missing), builds, and runs every test (ctest).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
cd build
ctest --output-on-failure -j "${HEXAGLIDE_JOBS:-2}" --timeout 600
