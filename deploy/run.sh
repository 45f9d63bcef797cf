#!/usr/bin/env bash
# Starts the job service: installs what is missing, builds Release into build-release/, and serves
# on loopback with ./data (SQLite job store + result files). Extra arguments go to `slopesph serve`,
# e.g. deploy/run.sh --workers 2 --token-file tokens.txt
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
"$root/deploy/install-deps.sh"
cmake -S "$root" -B "$root/build-release" -DCMAKE_BUILD_TYPE=Release -DSLOPESPH_BUILD_TESTS=OFF >/dev/null
cmake --build "$root/build-release" -j "$(nproc)" --target slopesph
exec "$root/build-release/server/slopesph" serve --listen 127.0.0.1:8080 --data ./data "$@"
