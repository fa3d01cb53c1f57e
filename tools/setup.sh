#!/usr/bin/env bash
# fairsep setup: venv with CPython 3.11, pinned ROS 2 Kilted wheels and Python deps, CMake
# path fix-ups, colcon build of ros2_ws, its byte-code and numba kernels compiled. Idempotent:
# every stage is skipped when its inputs are unchanged (stamps in .venv/.fairsep-* and
# ros2_ws/install), and a half-finished stage is redone on the next run.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
venv="${FAIRSEP_VENV:-$root/.venv}"
supported="3.11"

die() {
  printf 'fairsep setup: %s\n' "$*" >&2
  exit 1
}
say() { printf 'fairsep setup: %s\n' "$*"; }

hash_of() { cat "$@" | sha256sum | cut -d' ' -f1; }

# --- 1. tools the build needs -------------------------------------------------------------
need_tool() {
  command -v "$1" >/dev/null 2>&1 || die "'$1' not found: $2"
}
need_tool cmake "install CMake >= 3.16 (Debian: apt-get install cmake)"
need_tool make "install make (Debian: apt-get install build-essential)"
if ! command -v cc >/dev/null 2>&1 && ! command -v gcc >/dev/null 2>&1; then
  die "no C compiler (cc/gcc) found: install one (Debian: apt-get install build-essential)"
fi
command -v c++ >/dev/null 2>&1 || command -v g++ >/dev/null 2>&1 ||
  die "no C++ compiler (c++/g++) found: install one (Debian: apt-get install build-essential)"

# --- 2. interpreter ------------------------------------------------------------------------
python="${FAIRSEP_PYTHON:-}"
if [ -z "$python" ]; then
  for candidate in python3.11 python3; do
    if command -v "$candidate" >/dev/null 2>&1; then
      python="$(command -v "$candidate")"
      break
    fi
  done
fi
[ -n "$python" ] || die "no Python interpreter found; fairsep supports CPython $supported (the ROS 2 Kilted wheels are built for it)"
version="$("$python" -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null || echo unknown)"
impl="$("$python" -c 'import platform; print(platform.python_implementation())' 2>/dev/null || echo unknown)"
if [ "$version" != "$supported" ] || [ "$impl" != "CPython" ]; then
  die "$python is $impl $version; supported: CPython $supported only (the ROS 2 Kilted wheels are cp311). Install python3.11 or set FAIRSEP_PYTHON=/path/to/python3.11"
fi
"$python" -c 'import venv, ensurepip' 2>/dev/null ||
  die "$python lacks the venv/ensurepip modules (Debian: apt-get install python3.11-venv)"
"$python" -c 'import sysconfig, os, sys; sys.exit(0 if os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h")) else 1)' ||
  die "Python headers (Python.h) missing for $python (Debian: apt-get install python3.11-dev)"

# --- 3. venv -------------------------------------------------------------------------------
if [ -x "$venv/bin/python" ] && ! "$venv/bin/python" -c 'import sys' >/dev/null 2>&1; then
  say "removing broken venv"
  rm -rf "$venv"
fi
if [ ! -x "$venv/bin/python" ]; then
  say "creating .venv with $python"
  rm -rf "$venv"
  "$python" -m venv "$venv"
  rm -f "$venv"/.fairsep-*
fi
vpy="$venv/bin/python"

# --- 4. pinned packages --------------------------------------------------------------------
deps_hash="$(hash_of requirements.in requirements.lock)"
if [ "$(cat "$venv/.fairsep-deps" 2>/dev/null)" != "$deps_hash" ]; then
  say "installing pinned dependencies (requirements.in + requirements.lock)"
  rm -f "$venv/.fairsep-deps" "$venv/.fairsep-fixups" "$venv/.fairsep-build" ros2_ws/install/.fairsep-build
  log="$venv/pip-install.log"
  if ! "$vpy" -m pip install --disable-pip-version-check -r requirements.in -c requirements.lock >"$log" 2>&1; then
    # Tell an unreachable registry apart from a real install failure: can one small pinned
    # wheel be downloaded at all?
    probe="$(grep -m1 '^ros-wheels-bootstrapper==' requirements.lock || echo ros-wheels-bootstrapper)"
    if ! "$vpy" -m pip download --disable-pip-version-check --no-deps -q -d "$venv/.registry-probe" "$probe" >>"$log" 2>&1; then
      die "pip could not reach the package registry or find a pinned package (log: $log). Check network access to PyPI / PIP_INDEX_URL, then rerun 'make setup'"
    fi
    tail -n 20 "$log" >&2
    die "pip install failed (full log: $log); rerun 'make setup' after fixing the cause"
  fi
  echo "$deps_hash" >"$venv/.fairsep-deps"
fi

# --- 5. CMake path fix-ups -----------------------------------------------------------------
# The wheels' exported CMake files name the wheel builder's Python; point them at ours.
if [ "$(cat "$venv/.fairsep-fixups" 2>/dev/null)" != "$deps_hash" ]; then
  say "rewriting wheel CMake paths to this interpreter"
  py_include="$("$vpy" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')"
  site="$("$vpy" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
  { grep -rlZ --include='*.cmake' '/opt/python/cp311-cp311' "$venv/share" 2>/dev/null || true; } |
    xargs -0 -r sed -i \
      -e "s#/opt/python/cp311-cp311/include/python3.11#${py_include}#g" \
      -e "s#/opt/python/cp311-cp311/lib/python3.11/site-packages#${site}#g"
  echo "$deps_hash" >"$venv/.fairsep-fixups"
fi

# --- 6. colcon build -----------------------------------------------------------------------
src_hash="$( (echo "$deps_hash"; cd ros2_ws && find src -type f -not -name '*.pyc' -not -path '*/__pycache__/*' | LC_ALL=C sort | xargs sha256sum) | sha256sum | cut -d' ' -f1)"
# The build's stamp lives in the install tree it describes (not in the venv, which worktrees
# of one clone may share).
build_stamp=ros2_ws/install/.fairsep-build
if [ "$(cat "$build_stamp" 2>/dev/null)" != "$src_hash" ] || [ ! -f ros2_ws/install/setup.bash ]; then
  say "colcon build (ros2_ws)"
  rm -f "$build_stamp"
  (
    # shellcheck disable=SC1091
    . "$venv/bin/activate"
    export AMENT_PREFIX_PATH="$VIRTUAL_ENV" CMAKE_PREFIX_PATH="$VIRTUAL_ENV"
    cd ros2_ws
    colcon --log-base log build --event-handlers console_cohesion- summary+ \
      --cmake-args -DPython3_EXECUTABLE="$VIRTUAL_ENV/bin/python" -DBUILD_TESTING=OFF >build.log 2>&1 ||
      { tail -n 40 build.log >&2; die "colcon build failed (log: ros2_ws/build.log)"; }
    kinds="$(colcon list 2>/dev/null)"
    for pkg in fairsep_msgs:ros.ament_cmake fairsep_common:ros.ament_python fairsep_sim:ros.ament_python \
      fairsep_control:ros.ament_python fairsep_analysis:ros.ament_python fairsep_bringup:ros.ament_python \
      fairsep_montecarlo:ros.ament_python; do
      name="${pkg%%:*}" kind="${pkg#*:}"
      [ -d "src/$name" ] || continue
      printf '%s\n' "$kinds" | grep -qE "^$name[[:space:]]+src/$name[[:space:]]+\($kind\)" ||
        die "colcon does not see $name as $kind (package.xml rejected by catkin_pkg?): $(printf '%s\n' "$kinds" | grep "^$name" || true)"
    done
  )
  echo "$src_hash" >"$build_stamp"
fi

# --- 7. byte-code of the workspace ---------------------------------------------------------
# colcon's setuptools install writes no .pyc when PYTHONDONTWRITEBYTECODE is set (this sandbox
# sets it), and then every process (node, analyze, test) compiles each fairsep module again at
# import: about 60 ms per process. compileall writes them explicitly; unchanged files are skipped.
bytecode_stamp=ros2_ws/install/.fairsep-bytecode
if [ "$(cat "$bytecode_stamp" 2>/dev/null)" != "$src_hash" ]; then
  rm -f "$bytecode_stamp"
  "$venv/bin/python" -m compileall -q -j 0 ros2_ws/install >/dev/null ||
    die "byte-compiling ros2_ws/install failed (python -m compileall)"
  echo "$src_hash" >"$bytecode_stamp"
fi

# --- 8. numba kernels ----------------------------------------------------------------------
# The compiled plant and the batch kernel are cached on disk by numba; compiled here once per
# build instead of by the first flight after it (tools/warm_kernels.py).
kernel_stamp=ros2_ws/install/.fairsep-kernels
if [ "$(cat "$kernel_stamp" 2>/dev/null)" != "$src_hash" ]; then
  say "compiling the numba kernels (once per build, about a minute)"
  rm -f "$kernel_stamp"
  (
    set +u  # colcon's setup scripts read unset variables
    # shellcheck disable=SC1091
    . ros2_ws/install/setup.bash
    set -u
    "$venv/bin/python" tools/warm_kernels.py
  ) || die "compiling the numba kernels failed (tools/warm_kernels.py)"
  echo "$src_hash" >"$kernel_stamp"
fi
say "ready (venv: .venv, workspace: ros2_ws/install)"
