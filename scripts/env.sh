# Sourced by every mrobot script: puts Debian's python3 first on PATH (a pyenv or venv
# python3 lacks catkin_pkg/rospy) and sets the workspace paths. Safe to source twice.
MROBOT_WS="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export MROBOT_WS
case ":$PATH:" in
  /usr/bin:*) ;;
  *) export PATH="/usr/bin:/bin:$PATH" ;;
esac
unset PYTHONHOME PYTHONPATH VIRTUAL_ENV PYENV_VERSION
export PYTHON_EXECUTABLE=/usr/bin/python3
export ROS_HOME="${ROS_HOME:-$MROBOT_WS/build/ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
mrobot_source_devel() {
  # sources the workspace's devel space (after a build); a caller that already sourced a
  # devel space (ROS_PACKAGE_PATH set) and has none here keeps its own
  if [ -f "$MROBOT_WS/devel/setup.bash" ]; then
    # shellcheck disable=SC1091
    set +u; source "$MROBOT_WS/devel/setup.bash"; set -u
  elif [ -z "${ROS_PACKAGE_PATH:-}" ]; then
    echo "mrobot: $MROBOT_WS/devel/setup.bash is missing: run scripts/build.sh first" >&2
    return 1
  fi
}
