#!/usr/bin/env bash
# Installs what is missing, builds SlopeSPH with warnings as errors, and runs every ctest layer
# (unit, verification, regression, service). Extra arguments go to ctest, e.g. `-L unit`.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/deploy/install-deps.sh"

build="${SLOPESPH_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSLOPESPH_WERROR=ON >/dev/null
cmake --build "$build" -j "$(nproc)"
cd "$build"
ctest --output-on-failure -j "$(nproc)" "$@"
