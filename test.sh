#!/usr/bin/env bash
# Run the whole test suite with ROS 2 traffic confined to loopback (tools/ros-isolated).
# Extra arguments go to pytest, e.g. ./test.sh -k perception
set -euo pipefail
cd "$(dirname "$0")"
[ -x .venv/bin/python ] || { echo "test.sh: .venv missing; run ./setup.sh first" >&2; exit 2; }
source .venv/bin/activate
set +e
tools/ros-isolated python -m pytest tests "$@"
rc=$?
set -e
if [ "$rc" = 5 ]; then echo "test.sh: no tests were collected: failing" >&2; exit 1; fi
exit "$rc"
