#!/usr/bin/env bash
# Installs the Debian packages (if missing), vendors the page's front-end packages into
# web/vendor/, configures and builds everything into build/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/vendor-web.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "${HEXAGLIDE_JOBS:-2}"
