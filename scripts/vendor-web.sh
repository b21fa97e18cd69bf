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
# Versioned names (the server caches web/vendor/*-<version>.* as immutable): the cartesian bundle
# (heatmaps, lines) that the page loads on its first plot, and the full one for the 3-D path.
# web/js/plots.js names these files; tests/e2e/page-budget.test.mjs checks that they exist.
rm -f web/vendor/plotly*.js
version=$(node -p "require('./node_modules/plotly.js-dist-min/package.json').version")
cp node_modules/plotly.js-dist-min/plotly.min.js "web/vendor/plotly-${version}.min.js"
cartesian=$(node -p "require('./node_modules/plotly.js-cartesian-dist-min/package.json').version")
cp node_modules/plotly.js-cartesian-dist-min/plotly-cartesian.min.js "web/vendor/plotly-cartesian-${cartesian}.min.js"
cp node_modules/plotly.js-dist-min/LICENSE web/vendor/plotly.LICENSE
