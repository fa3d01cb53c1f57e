# Source me (bash): the built workspace plus its executables on PATH, as `ros2 run` would find
# them on a machine with a ROS 2 distribution:  source tools/env.sh && scenario --help
_fairsep_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
set +u
# shellcheck disable=SC1091
source "$_fairsep_root/ros2_ws/install/setup.bash"
export PATH="$_fairsep_root/.venv/bin:$PATH"
for _fairsep_pkg in fairsep_sim fairsep_control fairsep_analysis fairsep_bringup fairsep_montecarlo; do
  PATH="$_fairsep_root/ros2_ws/install/$_fairsep_pkg/lib/$_fairsep_pkg:$PATH"
done
unset _fairsep_pkg
unset _fairsep_root
