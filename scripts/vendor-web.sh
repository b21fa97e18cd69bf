#!/usr/bin/env bash
# Installs the page's front-end packages from the npm registry (versions pinned in
# package-lock.json) and copies the plotting library into web/vendor/, so the page works offline.
# Installs Debian's nodejs and npm first if node is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "vendor-web: installing nodejs and npm (Debian packages)"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
mkdir -p web/vendor
cp node_modules/plotly.js-dist-min/plotly.min.js web/vendor/plotly.min.js
cp node_modules/plotly.js-dist-min/LICENSE web/vendor/plotly.LICENSE
