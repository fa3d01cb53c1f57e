#!/usr/bin/env bash
# The main job (make run): synthesise the project's default gains, then fly the default
# separation scenario end to end (simulator and switching controller composed in one `flight`
# process, the MCAP recorder in another: the faster layout, docs/ros.md "Layouts"). Extra
# arguments go to the scenario executable (see its --help); `--layout processes` runs simulator
# and controller as two processes.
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
"$lib/fairsep_bringup/lib/fairsep_bringup/scenario" --gains "$gains" --layout composed "$@"
