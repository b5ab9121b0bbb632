#!/usr/bin/env bash
# Environment 3 (unreachable): see config/scenarios/unreachable.yaml. Options as run_scenario.sh.
exec "$(dirname "$0")/run_scenario.sh" --environment unreachable "$@"
