#!/usr/bin/env bash
# The thesis's door experiment in simulation (the main job): a 5 x 6 m room, a 0.7 m opening,
# r_s in 12 steps between 0.62 and 0.31 m, an attentive simulated operator. Headless, one trial
# by default; every option of run_scenario.sh applies (e.g. --trials 22, --operator absent).
exec "$(dirname "$0")/run_scenario.sh" --environment door "$@"
