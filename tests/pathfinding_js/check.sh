#!/usr/bin/env bash
# PathFinding.js as a foreign check of the planner's costs on every shipped Moving AI map
# (compare.mjs). Exit 77 (skipped) when Node.js or node_modules are missing, a failure with
# BILATERAL_REQUIRE_JS=1 as CI runs it (launch_scripts/run_tests.sh installs them with
# `npm ci --prefix tests/pathfinding_js`).
#   check.sh BILATERAL_PLANNER MOVINGAI_DIR
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
planner="$1" maps="$2"
if ! command -v node >/dev/null || [ ! -d "$here/node_modules/pathfinding" ]; then
  echo "SKIPPED: Node.js or tests/pathfinding_js/node_modules missing (run: npm ci --prefix tests/pathfinding_js)"
  [ "${BILATERAL_REQUIRE_JS:-0}" = 1 ] && { echo "FAILED: BILATERAL_REQUIRE_JS=1 and the npm packages are missing"; exit 1; }
  exit 77
fi
shopt -s nullglob
scens=("$maps"/*.scen)
[ "${#scens[@]}" -gt 0 ] || { echo "no .scen files in $maps"; exit 1; }
timeout 300 node "$here/compare.mjs" "$planner" "${scens[@]}"
