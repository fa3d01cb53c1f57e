#!/usr/bin/env bash
# The main job: the default separation scenario end to end.
set -euo pipefail
echo "fairsep run: the closed-loop scenario (simulator, switching controller, MCAP recorder) is" >&2
echo "not built yet: it is issue 'The closed loop on ROS 2' (depends on LMI synthesis and flight physics)." >&2
exit 3
