#!/usr/bin/env bash
# Environment 2 (two_doors): see config/scenarios/two_doors.yaml. Options as run_scenario.sh.
exec "$(dirname "$0")/run_scenario.sh" --environment two_doors "$@"
