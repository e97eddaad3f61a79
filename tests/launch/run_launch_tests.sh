#!/usr/bin/env bash
# Run launch_testing tests in tests/launch with ROS 2's launch_test under tools/ros-isolated, with the
# launch tooling that ../shared/ros2/install-launch.sh .venv installs (./test.sh runs the same tests
# through launch_testing's pytest plugin).
# Usage: tests/launch/run_launch_tests.sh [TEST_FILE] [launch_test args...]
set -euo pipefail
cd "$(dirname "$0")/../.."
source .venv/bin/activate
[ -f .venv/bin/ros2-launch-env.sh ] || { echo "run_launch_tests.sh: run ../shared/ros2/install-launch.sh .venv first" >&2; exit 2; }
source .venv/bin/ros2-launch-env.sh
file="${1:-tests/launch/test_graph_launch.py}"
[ "$#" -gt 0 ] && shift
exec tools/ros-isolated launch_test "$file" "$@"
