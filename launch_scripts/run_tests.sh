#!/usr/bin/env bash
# Sets up (launch_scripts/setup.sh), then runs every test with ctest's summary visible.
# Exits non-zero when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
launch_scripts/setup.sh "$@"
# Foxglove's MCAP/ROS 2 libraries from npm for the recording check (skipped without npm).
# node-ar-drone for the AR.Drone oracle test (tests/ardrone_js); PathFinding.js for the planner's
# foreign cost check (tests/pathfinding_js).
if command -v npm >/dev/null; then
  npm ci --prefix tests/mcap_js --no-audit --no-fund --loglevel=error || echo "run_tests: npm ci failed: the Foxglove check will be skipped" >&2
  npm ci --prefix tests/ardrone_js --no-audit --no-fund --loglevel=error || echo "run_tests: npm ci failed: the node-ar-drone oracle will be skipped" >&2
  npm ci --prefix tests/pathfinding_js --no-audit --no-fund --loglevel=error || echo "run_tests: npm ci failed: the PathFinding.js check will be skipped" >&2
fi
# Tests must never see a user's discovery server or profile overrides (docs/platform_notes.md, Fast DDS traps 5 and 7).
unset ROS_DISCOVERY_SERVER FASTRTPS_DEFAULT_PROFILES_FILE BILATERAL_DDS_PROFILES
rc=0
colcon test --merge-install --executor sequential --event-handlers console_direct+ \
  --return-code-on-test-failure || rc=$?
colcon test-result --verbose --test-result-base build || rc=1
if [ "$rc" -ne 0 ]; then
  echo "run_tests: FAILED" >&2
  exit 1
fi
echo "run_tests: all tests passed"
