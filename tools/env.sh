# Source me (bash): the built workspace plus its executables on PATH, as `ros2 run` would find
# them on a machine with a ROS 2 distribution:  source tools/env.sh && scenario --help
_fairsep_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
set +u
# shellcheck disable=SC1091
source "$_fairsep_root/ros2_ws/install/setup.bash"
export PATH="$_fairsep_root/.venv/bin:$_fairsep_root/ros2_ws/install/fairsep_sim/lib/fairsep_sim:$_fairsep_root/ros2_ws/install/fairsep_control/lib/fairsep_control:$PATH"
unset _fairsep_root
