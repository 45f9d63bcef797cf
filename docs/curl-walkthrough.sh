#!/usr/bin/env bash
# The curl walkthrough of the README: submit a scenario to a running `slopesph serve`, watch its
# real progress, download the result and open it with h5py.
#   deploy/run.sh &                      # in another terminal: builds and serves on 127.0.0.1:8080
#   docs/curl-walkthrough.sh [SCENARIO]  # default: examples/seed-600gal-2m.json
# SLOPESPH_URL overrides the address, SLOPESPH_TOKEN adds "Authorization: Bearer ...", PYTHON names
# a python3 with h5py.
set -euo pipefail
url="${SLOPESPH_URL:-http://127.0.0.1:8080}"
scenario="${1:-examples/seed-600gal-2m.json}"
out="${SLOPESPH_OUT:-.}"
auth=()
[ -n "${SLOPESPH_TOKEN:-}" ] && auth=(-H "Authorization: Bearer $SLOPESPH_TOKEN")
field() { "${PYTHON:-python3}" -c "import json, sys; print(json.load(sys.stdin)$1)"; }

# 1. Is the service up (and done recovering interrupted jobs)?
curl -sf "$url/readyz" >/dev/null

# 2. Check the scenario without running it: the cost estimate, or every error with its pointer.
curl -sf "${auth[@]}" -H 'Content-Type: application/json' --data-binary @"$scenario" \
  "$url/validate" | field '["estimate"]'

# 3. Submit it: 201 Created, Location: /jobs/{jobID}, and the job's status document.
job=$(curl -sf "${auth[@]}" -H 'Content-Type: application/json' --data-binary @"$scenario" \
  "$url/jobs" | field '["jobID"]')
echo "job $job"

# 4. Watch it: progress is simulated time over total time, reported by the solver.
while :; do
  status=$(curl -sf "${auth[@]}" "$url/jobs/$job")
  state=$(echo "$status" | field '["status"]')
  echo "$state $(echo "$status" | field '["progress"]')% stage=$(echo "$status" | field '["stage"]')"
  case "$state" in successful) break ;; failed | dismissed) echo "$status"; exit 1 ;; esac
  sleep 1
done

# 5. The results: links to result.h5, result.xdmf (ParaView) and summary.json.
curl -sf "${auth[@]}" "$url/jobs/$job/results"
curl -sf "${auth[@]}" -o "$out/result.h5" "$url/jobs/$job/results/result.h5"
curl -sf "${auth[@]}" -o "$out/summary.json" "$url/jobs/$job/results/summary.json"

# 6. Open the HDF5 file.
"${PYTHON:-python3}" - "$out/result.h5" <<'PY'
import sys
import h5py
with h5py.File(sys.argv[1], "r") as result:
    result.visititems(lambda name, item: print(name, getattr(item, "shape", "")))
PY
