#!/usr/bin/env bash
# Run the launch_testing tests in tests/launch with ROS 2's launch_test (installed from the ros2/launch
# and ros2/launch_ros sources, docs/launch_check.md) under tools/ros-isolated. Not run in CI.
# Usage: tests/launch/run_launch_tests.sh [TEST_FILE] [launch_test args...]
#        (env EXTRA_PREFIX: where composition_interfaces is installed, default /work/ros2build/install)
set -euo pipefail
cd "$(dirname "$0")/../.."
EXTRA_PREFIX="${EXTRA_PREFIX:-/work/ros2build/install}"
source .venv/bin/activate
export AMENT_PREFIX_PATH="$EXTRA_PREFIX:${AMENT_PREFIX_PATH:-$PWD/.venv}"
export PYTHONPATH="$EXTRA_PREFIX/lib/python3.11/site-packages${PYTHONPATH:+:$PYTHONPATH}"
export LD_LIBRARY_PATH="$EXTRA_PREFIX/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
file="${1:-tests/launch/test_graph_launch.py}"
[ "$#" -gt 0 ] && shift
exec tools/ros-isolated launch_test "$file" "$@"
