#!/usr/bin/env bash
# node-ar-drone (npm ar-drone 0.3.3) as the oracle of the AR.Drone side: it flies ardrone_emulator
# (fly.mjs), and judges the driver's AT commands and navdata readings (compare.mjs against
# ardrone_oracle_vectors). Exit 77 (skipped) when Node.js or node_modules are missing, a failure
# with BILATERAL_REQUIRE_JS=1 as CI runs it (launch_scripts/run_tests.sh installs them with
# `npm ci --prefix tests/ardrone_js`).
#   oracle.sh ARDRONE_EMULATOR ARDRONE_ORACLE_VECTORS
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
emulator="$1" vectors="$2"
if ! command -v node >/dev/null || [ ! -d "$here/node_modules/ar-drone" ]; then
  echo "SKIPPED: Node.js or tests/ardrone_js/node_modules missing (run: npm ci --prefix tests/ardrone_js)"
  # CI (BILATERAL_REQUIRE_JS=1, set by .ci/run) must run it: a missing reader is a failure there.
  [ "${BILATERAL_REQUIRE_JS:-0}" = 1 ] && { echo "FAILED: BILATERAL_REQUIRE_JS=1 and the npm packages are missing"; exit 1; }
  exit 77
fi
dir="$(mktemp -d)"
emu=""
cleanup() { [ -n "$emu" ] && kill -TERM "$emu" 2>/dev/null && wait "$emu" 2>/dev/null; rm -rf "$dir"; }
trap cleanup EXIT
# Ports of this test's own: two free UDP ports from the kernel, checked by binding the emulator.
base=$(( 42000 + ($$ % 5000) * 2 ))
"$emulator" --no-room --at-port "$base" --navdata-port "$((base + 1))" > "$dir/emu.log" 2>&1 &
emu=$!
for _ in $(seq 50); do grep -q "AT on" "$dir/emu.log" && break; sleep 0.1; done
kill -0 "$emu" 2>/dev/null || { echo "ardrone_emulator did not start:"; cat "$dir/emu.log"; exit 1; }
rc=0
fly="$(timeout 90 node "$here/fly.mjs" "$base" "$((base + 1))")" || rc=1
echo "fly: $fly"
[ "$rc" = 0 ] || { echo "node-ar-drone could not fly the emulator"; cat "$dir/emu.log"; }
"$vectors" > "$dir/vectors.json" || { echo "ardrone_oracle_vectors failed"; exit 1; }
cmp="$(node "$here/compare.mjs" < "$dir/vectors.json")" || rc=1
echo "compare: $cmp"
[ "$rc" = 0 ] && echo "ardrone oracle: OK"
exit "$rc"
