#!/usr/bin/env bash
# Records a few contract topics with the recorder, then reads the file with Foxglove's own
# libraries (verify.mjs): indexed reading (chunks + summary) and ros2msg/CDR decoding.
# Exit 77 (skipped) when Node.js or the npm packages are missing, a failure with
# BILATERAL_REQUIRE_JS=1 as CI runs it (launch_scripts/run_tests.sh installs them with `npm ci`
# when npm is available).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
recorder="$1" topic_tool="$2"
if ! command -v node >/dev/null || [ ! -d "$here/node_modules/@mcap/core" ]; then
  echo "SKIPPED: Node.js or tests/mcap_js/node_modules missing (run: npm ci --prefix tests/mcap_js)"
  # CI (BILATERAL_REQUIRE_JS=1, set by .ci/run) must run it: a missing reader is a failure there.
  [ "${BILATERAL_REQUIRE_JS:-0}" = 1 ] && { echo "FAILED: BILATERAL_REQUIRE_JS=1 and the npm packages are missing"; exit 1; }
  exit 77
fi
dir="$(mktemp -d)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; wait "$p" 2>/dev/null; done; rm -rf "$dir"; }
trap cleanup EXIT
"$recorder" --out "$dir/r.mcap" --topics /uav/target,/uav/state,/operator/gesture > "$dir/rec.log" 2>&1 &
rec=$!
pids+=("$rec")
# Its readers exist once it logs "recording" (bounded); the publishers then wait for their match.
for _ in $(seq 1 100); do grep -q "recording " "$dir/rec.log" 2>/dev/null && break; sleep 0.05; done
"$topic_tool" pub /uav/target '{header: {frame_id: map}, point: {x: 4.25, y: -1.5}}' --wait-match 5 --keep-alive 1 >/dev/null 2>&1
"$topic_tool" pub /operator/gesture '{gesture: 4, event_number: 9, source: fox}' --count 50 --rate 100 --wait-match 5 --keep-alive 1 >/dev/null 2>&1
kill -TERM "$rec"; wait "$rec"; pids=()
out="$(node "$here/verify.mjs" "$dir/r.mcap")" || { echo "verify.mjs failed"; exit 1; }
echo "$out"
echo "$out" | grep -q '"profile":"ros2"' || { echo "wrong profile"; exit 1; }
echo "$out" | grep -q '"/operator/gesture":50' || { echo "expected 50 gestures"; exit 1; }
echo "$out" | grep -q '"/uav/target":1' || { echo "expected 1 target"; exit 1; }
echo "$out" | grep -q '"target_x":4.25' || { echo "target not decoded"; exit 1; }
echo "foxglove_check: OK"
