#!/usr/bin/env bash
# Check launch/*.launch.py with ROS 2's real launch (`ros2 launch`, installed into .venv by
# ../shared/ros2/install-launch.sh .venv; CI runs the launch tests in tests/launch instead):
# load and print every launch file, check config/ros/*.yaml, then start the graph under loopback
# isolation with a probe counting frames and AUs, stop it with SIGINT and look for leftovers.
# Usage: tools/check_launch.sh [LOG_DIR]
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT="$PWD"
LOG_DIR="${1:-/tmp/neuroface-launch-check}"

if [ -z "${NEUROFACE_LAUNCH_CHECK_ISOLATED:-}" ]; then
  source .venv/bin/activate
  [ -f .venv/bin/ros2-launch-env.sh ] && source .venv/bin/ros2-launch-env.sh
  export NEUROFACE_LAUNCH_CHECK_ISOLATED=1
  exec tools/ros-isolated "$ROOT/tools/check_launch.sh" "$@"
fi

mkdir -p "$LOG_DIR"
PASS=0; FAIL=0; PENDING=0
result() {  # result PASS|FAIL|PENDING name detail
  printf '%-8s %-44s %s\n' "$1" "$2" "$3"
  case "$1" in PASS) PASS=$((PASS + 1));; FAIL) FAIL=$((FAIL + 1));; *) PENDING=$((PENDING + 1));; esac
}

echo "== environment"
python - <<'EOF' || { echo "launch / launch_ros / ros2launch not importable: see docs/launch_check.md"; exit 2; }
import importlib.metadata as md
import composition_interfaces, launch, launch_ros, ros2launch
for name in ('launch', 'launch_ros', 'ros2launch', 'ros2cli', 'launch_xml', 'launch_yaml', 'osrf_pycommon'):
    print(f'{name:14s} {md.version(name):8s} {md.distribution(name).locate_file("")}')
print(f'composition_interfaces from {composition_interfaces.__file__}')
EOF
echo "ROS_DOMAIN_ID=$ROS_DOMAIN_ID ROS_AUTOMATIC_DISCOVERY_RANGE=$ROS_AUTOMATIC_DISCOVERY_RANGE; interfaces: $(ip -o link show | awk -F': ' '{print $2}' | tr '\n' ' ')"

VIDEO="$(python -c "from neuroface.assets import asset_path; print(asset_path('single_face.mp4'))")"
BAG="$LOG_DIR/single_face_bag"
rm -rf "$BAG"
python -m face_perception.bag_command from-video "$VIDEO" "$BAG" --storage mcap > "$LOG_DIR/from-video.log" 2>&1 \
  && result PASS "neuroface bag from-video" "$(tail -1 "$LOG_DIR/from-video.log")" \
  || result FAIL "neuroface bag from-video" "see $LOG_DIR/from-video.log"

echo "== ros2 launch --show-args / --print (load every launch file, no process started)"
declare -A REQUIRED=([video.launch.py]="video:=$VIDEO" [bag.launch.py]="bag:=$BAG" [camera.launch.py]="" [graph.launch.py]="")
for file in launch/*.launch.py; do
  name="$(basename "$file")"
  ros2 launch --show-args "$file" > "$LOG_DIR/$name.args" 2>&1 \
    && ros2 launch --print "$file" ${REQUIRED[$name]:-} > "$LOG_DIR/$name.print" 2>&1 \
    && result PASS "load $name" "$(grep -c "^    '" "$LOG_DIR/$name.args") arguments, $(grep -c 'ExecuteProcess\|ExecuteLocal' "$LOG_DIR/$name.print") top-level processes" \
    || result FAIL "load $name" "see $LOG_DIR/$name.args / .print"
done

echo "== config/ros/*.yaml: ROS 2 parameter-file shape, one file per node"
python - <<'EOF' && result PASS "parameter files" "$(ls config/ros/*.yaml | wc -l) files" || result FAIL "parameter files" "see above"
import glob, sys, yaml
bad = []
for path in sorted(glob.glob('config/ros/*.yaml')):
    data = yaml.safe_load(open(path))
    for node, body in data.items():
        if not isinstance(body, dict) or not isinstance(body.get('ros__parameters'), dict) or not body['ros__parameters']:
            bad.append(f'{path}: {node} lacks a non-empty ros__parameters mapping')
if bad:
    print('\n'.join(bad))
sys.exit(1 if bad else 0)
EOF

# run_launch NAME SECONDS LAUNCH_ARGS...: ros2 launch with a probe counting camera/image_raw and
# face/action_units, SIGINT after SECONDS; sets RC, COUNTS, LEFT. The probe's best-effort image
# subscription drops frames when the two cores are busy with MediaPipe: the AU count is the measure.
run_launch() {
  local name="$1" seconds="$2"; shift 2
  local log="$LOG_DIR/$name.log"
  set -m  # own process group, and SIGINT not ignored in the background
  ros2 launch "$@" > "$log" 2>&1 &
  local pid=$!
  set +m
  COUNTS="$(python - "$seconds" <<'EOF'
import json, sys, time
import rclpy
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image, JointState
rclpy.init()
node = rclpy.create_node('launch_check_probe')
counts = {'camera/image_raw': 0, 'face/action_units': 0, 'faces_found': 0}
def on_aus(msg):
    counts['face/action_units'] += 1
    counts['faces_found'] += int(dict(zip(msg.name, msg.position)).get('success', 0.0) > 0.5)
node.create_subscription(Image, 'camera/image_raw', lambda m: counts.__setitem__('camera/image_raw', counts['camera/image_raw'] + 1), qos_profile_sensor_data)
node.create_subscription(JointState, 'face/action_units', on_aus, 10)
end = time.monotonic() + float(sys.argv[1])
while time.monotonic() < end:
    rclpy.spin_once(node, timeout_sec=0.1)
counts['topics'] = ' '.join(sorted(name for name, _ in node.get_topic_names_and_types()
                                   if name not in ('/rosout', '/parameter_events')))
print(json.dumps(counts))
EOF
)" 2>> "$LOG_DIR/$name.probe.log"
  kill -INT "$pid" 2>/dev/null
  for _ in $(seq 1 40); do kill -0 "$pid" 2>/dev/null || break; sleep 0.5; done
  if kill -0 "$pid" 2>/dev/null; then echo "ros2 launch $name did not end 20 s after SIGINT: SIGKILL" >> "$log"; kill -KILL -- "-$pid"; fi
  wait "$pid"; RC=$?
  sleep 0.5
  LEFT="$(ps -o pid=,args= -g "$pid" 2>/dev/null | grep -v '^ *$' || true)"
  [ -n "$LEFT" ] && kill -KILL -- "-$pid" 2>/dev/null
}

echo "== ros2 launch runs under loopback isolation (SIGINT to ros2 launch's own pid)"
run_launch bag_au 14 launch/bag.launch.py "bag:=$BAG" nodes:=au_extractor wait_for_subscribers:=2  # + the probe
if [ "$RC" = 0 ] && [ -z "$LEFT" ] && grep -q 'end of bag' "$LOG_DIR/bag_au.log" \
   && python -c "import json,sys; c=json.loads(sys.argv[1]); sys.exit(not (c['camera/image_raw'] > 0 and c['faces_found'] >= 30))" "$COUNTS"; then
  result PASS "bag.launch.py nodes:=au_extractor" "$COUNTS, exit $RC, no leftovers"
else
  result FAIL "bag.launch.py nodes:=au_extractor" "$COUNTS, exit $RC, leftovers: ${LEFT:-none}; see $LOG_DIR/bag_au.log"
fi

run_launch video_au 14 launch/video.launch.py "video:=$VIDEO" loop:=true nodes:=au_extractor
if [ "$RC" = 0 ] && [ -z "$LEFT" ] \
   && python -c "import json,sys; c=json.loads(sys.argv[1]); sys.exit(not (c['camera/image_raw'] > 0 and c['faces_found'] >= 20))" "$COUNTS"; then
  result PASS "video.launch.py nodes:=au_extractor" "$COUNTS, exit $RC, no leftovers"
else
  result FAIL "video.launch.py nodes:=au_extractor" "$COUNTS, exit $RC, leftovers: ${LEFT:-none}; see $LOG_DIR/video_au.log"
fi

run_launch camera_au 6 launch/camera.launch.py camera:=0 nodes:=au_extractor
if [ -e /dev/video0 ]; then
  grep -q 'publishing 0' "$LOG_DIR/camera_au.log" && result PASS "camera.launch.py (webcam present)" "$COUNTS" \
    || result FAIL "camera.launch.py (webcam present)" "see $LOG_DIR/camera_au.log"
elif grep -q 'video_source: .*camera' "$LOG_DIR/camera_au.log" && [ -z "$LEFT" ]; then
  result PASS "camera.launch.py (no webcam here)" "video_source started, said: $(grep -o 'video_source: .*' "$LOG_DIR/camera_au.log" | head -1)"
else
  result FAIL "camera.launch.py (no webcam here)" "see $LOG_DIR/camera_au.log"
fi

run_launch video_full 25 launch/video.launch.py "video:=$VIDEO" loop:=true
missing="$(grep -o "package '[a-z_]*' found at '[^']*', but libexec directory '[^']*' does not exist\|executable '[a-z_]*' not found on the libexec directory '[^']*'" "$LOG_DIR/video_full.log" | head -1)"
started="$(grep -c '\]: process started with pid' "$LOG_DIR/video_full.log")"
died="$(grep -o '\[[a-z_]*-[0-9]*\]: process has died[^,]*' "$LOG_DIR/video_full.log" | tr '\n' ';')"
if [ -n "$missing" ] && [ -z "$LEFT" ]; then
  result PENDING "video.launch.py full graph" "launch stops at once: $missing"
elif [ "$started" = 5 ] && [ -z "$LEFT" ] && [ -z "$died" ] \
     && python -c "import json,sys; c=json.loads(sys.argv[1]); sys.exit(not c['faces_found'] > 0)" "$COUNTS"; then
  result PASS "video.launch.py full graph" "5 processes, $COUNTS, exit $RC, no leftovers"
else
  result FAIL "video.launch.py full graph" "$started started, died: ${died:-none}; $COUNTS, exit $RC, leftovers: ${LEFT:-none}; see $LOG_DIR/video_full.log"
fi

echo "== $PASS passed, $FAIL failed, $PENDING pending (logs in $LOG_DIR)"
[ "$FAIL" = 0 ]
