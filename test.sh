#!/usr/bin/env bash
# Run the whole test suite with ROS 2 traffic confined to loopback (tools/ros-isolated).
# Extra arguments go to pytest, e.g. ./test.sh -k perception. tests/launch run where ROS 2 launch is
# installed (see README); NEUROFACE_REQUIRE_LAUNCH=1 makes them fail instead of skipping without it (CI).
set -euo pipefail
cd "$(dirname "$0")"
[ -x .venv/bin/python ] || { echo "test.sh: .venv missing; run ./setup.sh first" >&2; exit 2; }
source .venv/bin/activate
# ROS 2 launch tooling (../shared/ros2/install-launch.sh or a ROS 2 distribution): tests/launch run with
# launch_testing where it is importable, and skip with their reason where it is not
[ -f .venv/bin/ros2-launch-env.sh ] && source .venv/bin/ros2-launch-env.sh
set +e
tools/ros-isolated python -m pytest tests "$@"
rc=$?
set -e
if [ "$rc" = 5 ]; then echo "test.sh: no tests were collected: failing" >&2; exit 1; fi
exit "$rc"
