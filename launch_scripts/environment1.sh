#!/usr/bin/env bash
# Environment 1 (corridor): see config/scenarios/corridor.yaml. Options as run_scenario.sh.
exec "$(dirname "$0")/run_scenario.sh" --environment corridor "$@"
