#!/usr/bin/env bash
# The main job (make run): synthesise the project's default gains, then fly the default
# separation scenario end to end (simulator, switching controller, MCAP recorder as separate
# ROS 2 processes). Extra arguments go to the scenario executable (see its --help).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
set +u  # colcon's setup scripts read unset variables
# shellcheck disable=SC1091
source ros2_ws/install/setup.bash
set -u
lib="ros2_ws/install"
mkdir -p runs/gains
gains="runs/gains/default.yaml"
echo "fairsep run: synthesising the default design -> $gains"
"$lib/fairsep_control/lib/fairsep_control/synthesize" --design default --out "$gains"
echo "fairsep run: flying the default scenario (separation-nonlinear)"
"$lib/fairsep_bringup/lib/fairsep_bringup/scenario" --gains "$gains" "$@"
