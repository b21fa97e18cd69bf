#!/usr/bin/env bash
# Installs what the tests need (if missing), builds, and runs every test: the contract checks
# (lint, generated types, type check), the GoogleTest suites and examples (ctest), the Python
# package's pytest suite and notebooks, then the browser and contract tests in Debian's Chromium
# (node --test).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
if [ ! -x /usr/bin/chromium ]; then
  echo "run-tests: installing Debian's chromium for the browser tests"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends chromium
fi
# The HTTP contract as design tools read it: Redocly lint (api/redocly.yaml), the generated
# web/js/api-types.d.ts equal to a fresh openapi-typescript run, tsc --checkJs over web/js.
npm run --silent check:contract
(cd build && ctest --output-on-failure -j "${HEXAGLIDE_JOBS:-2}" --timeout 600)
# The Python package: built into a venv with pip (offline), pytest over tests/python and the notebooks.
./scripts/python-tests.sh
# One file at a time: each starts its own server and browser (works with Debian's Node 18 too).
for test_file in tests/e2e/*.test.mjs; do
  node --test "$test_file"
done
