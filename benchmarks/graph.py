"""Live-graph and offline-transfer benchmark: frames/s and latency (source frame stamp -> rendered
face `face/image`, whose header carries the source frame's stamp) of `neuroface graph` fed a 640x480
30 fps video, in one process and with --processes; frames/s of every stage; frames/s of
`neuroface transfer` on a video. Runs under tools/ros-isolated (re-executes itself there).

face/image is rendered on each new activation (simulator render_on_activation; otherwise at its
frame_rate_hz, 25 of simulation time) with the stamp of the latest activation it applied; distinct
source stamps among the renders say how many input frames reached the face. Latency is receive time in this probe minus the header stamp, both wall clock (use_sim_time false,
video_source stamps with its wall clock). The probe runs in its own process and also costs CPU.
Each graph run also reads the renders of the window back (our extractor) and gives the Pearson r of the
source's AU12 and the render's, frame by frame. `--load N` runs N busy processes (one core each) beside the
graph, from its start: how it behaves on a loaded laptop.
Usage: python benchmarks/graph.py [--json] [--seconds 20] [--transfer-frames 150] [--mode processes] [--load N]
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
from neuroface import stamps  # noqa: E402
WIDTH, HEIGHT, FPS = 640, 480, 30.0


def build_input(path):
    """WolfgangLanger (640x360, 23.98 fps) padded to 640x480 and written frame for frame at 30 fps."""
    import cv2
    from neuroface.assets import asset_path
    capture = cv2.VideoCapture(str(asset_path('WolfgangLanger_Pexels.mp4')))
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*'mp4v'), FPS, (WIDTH, HEIGHT))
    count = 0
    while True:
        ok, bgr = capture.read()
        if not ok:
            break
        h, w = bgr.shape[:2]
        scale = min(WIDTH / w, HEIGHT / h)
        bgr = cv2.resize(bgr, (round(w * scale), round(h * scale)))
        h, w = bgr.shape[:2]
        top, left = (HEIGHT - h) // 2, (WIDTH - w) // 2
        bgr = cv2.copyMakeBorder(bgr, top, HEIGHT - h - top, left, WIDTH - w - left, cv2.BORDER_CONSTANT)
        writer.write(bgr)
        count += 1
    capture.release()
    writer.release()
    return count


class Probe:
    """Counts messages per stage and keeps face/image latencies (thread-safe, own context)."""

    def __init__(self):
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import qos_profile_sensor_data
        from sensor_msgs.msg import Image, JointState
        from neuroface import dds_profile
        dds_profile.use_project_profile()   # the probe and the graph it starts, activated venv or not
        self.context = Context()
        rclpy.init(context=self.context)
        self.node = rclpy.create_node('graph_benchmark_probe', context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.lock = threading.Lock()
        self.measuring = False
        self.counts = {'camera/image_raw': 0, 'face/action_units': 0, 'face/muscle_activations': 0, 'face/image': 0}
        self.latencies = []
        self.stage_latencies = {}   # topic -> receive time - header stamp (the source frame's), s
        self.render_stamps = set()
        self.sim_stamped_renders = 0  # rendered before any activation arrived: header holds sim time
        self.clock = []
        self.first_render = None
        self.first_source_render = None   # first face/image showing a camera frame (stamped with its wall time)
        self.source_au12 = {}   # source stamp -> AU12 of face/action_units (frames with a face), in the window
        self.renders = {}       # source stamp -> face/image, in the window (read back afterwards: AU12 r)
        from rosgraph_msgs.msg import Clock
        self.node.create_subscription(Clock, '/clock', self._on_clock, 10)
        # raw: the probe only counts camera frames, it does not pay for deserializing 640x480 images
        self.node.create_subscription(Image, 'camera/image_raw', self._raw_counter('camera/image_raw'),
                                      qos_profile_sensor_data, raw=True)
        self.node.create_subscription(JointState, 'face/action_units', self._counter('face/action_units'), 50)
        from neuroface_msgs.msg import MuscleActivations
        self.node.create_subscription(MuscleActivations, 'face/muscle_activations',
                                      self._counter('face/muscle_activations'), 50)
        self.node.create_subscription(Image, 'face/image', self._on_render, 10)

    def _raw_counter(self, topic):
        def callback(_):
            with self.lock:
                if self.measuring:
                    self.counts[topic] += 1
        return callback

    def _counter(self, topic):
        def callback(msg):
            received = time.time()
            with self.lock:
                if self.measuring:
                    self.counts[topic] += 1
                    stamp = stamps.to_seconds(msg.header.stamp)
                    self.stage_latencies.setdefault(topic, []).append(received - stamp)
                    if topic == 'face/action_units':
                        values = dict(zip(msg.name, msg.position))
                        if values.get('success', 0.0) > 0.5:
                            self.source_au12[stamps.to_nanoseconds(msg.header.stamp)] = values['AU12']
        return callback

    def _on_render(self, msg):
        received = time.time()
        with self.lock:
            if self.first_render is None:
                self.first_render = time.monotonic()
            if self.first_source_render is None and stamps.to_seconds(msg.header.stamp) >= 1e9:
                self.first_source_render = time.monotonic()
            if self.measuring:
                self.counts['face/image'] += 1
                stamp = stamps.to_seconds(msg.header.stamp)
                if stamp < 1e9:
                    self.sim_stamped_renders += 1
                    return
                self.latencies.append(received - stamp)
                self.render_stamps.add(stamp)
                self.renders[stamps.to_nanoseconds(msg.header.stamp)] = msg

    def _on_clock(self, msg):
        with self.lock:
            if self.measuring:
                self.clock.append((time.monotonic(), stamps.to_seconds(msg.clock)))

    def spin_for(self, seconds, until=None):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=0.02)
            if until is not None and until():
                return True
        return until() if until is not None else True

    def close(self):
        import rclpy
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)


def process_cpu_seconds(root_pid):
    """{name: CPU seconds (user + system)} of `root_pid` and its children, by /proc."""
    ticks = os.sysconf('SC_CLK_TCK')
    found = {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f'/proc/{entry}/stat').read_text()
            cmdline = Path(f'/proc/{entry}/cmdline').read_bytes().split(b'\0')
        except OSError:
            continue
        fields = stat[stat.rindex(')') + 2:].split()
        if int(entry) == root_pid or int(fields[1]) == root_pid:
            program = [Path(part.decode()).name for part in cmdline[:2]]
            name = program[1] if program[0].startswith('python') and len(program) > 1 else program[0]
            found[name] = found.get(name, 0.0) + (int(fields[11]) + int(fields[12])) / ticks
    return found


def au12_following(probe):
    """Pearson r of the source's AU12 and the AU12 re-read from the render of that source frame (our
    extractor, IMAGE mode, the mapping the network's training renders were read with), over the window."""
    import numpy as np
    from face_controller.face_pipeline import label_mapping
    from face_perception.extractor import AUExtractor
    from neuroface.ros_messages import image_to_rgb
    pairs = []
    with AUExtractor(running_mode='image', mapping=label_mapping()) as extractor:
        for key, msg in sorted(probe.renders.items()):
            if key in probe.source_au12:
                result = extractor.extract(image_to_rgb(msg))
                if result.success:
                    pairs.append((probe.source_au12[key], result.aus['AU12']))
    pairs = np.array(pairs).reshape(-1, 2)
    ok = len(pairs) >= 10 and pairs[:, 0].std() > 0 and pairs[:, 1].std() > 0
    return {'au12_r_source_vs_render': round(float(np.corrcoef(pairs.T)[0, 1]), 3) if ok else None,
            'au12_pairs': int(len(pairs))}


def busy_processes(count):
    """`count` processes that spin one core each (a loaded laptop), at the default priority."""
    return [subprocess.Popen([sys.executable, '-c', 'while True: pass'], start_new_session=True)
            for _ in range(count)]


def run_graph(video, processes, seconds, warmup, log_path):
    import numpy as np
    command = [str(Path(sys.executable).parent / 'neuroface'), 'graph', '--source', str(video), '--loop']
    command.append('--processes' if processes else '--one-process')
    log = open(log_path, 'w')
    started = time.monotonic()   # warm start (issue 20): the first face within 5 s of this
    graph = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    probe = Probe()
    try:
        if not probe.spin_for(120, lambda: probe.first_source_render is not None or graph.poll() is not None):
            raise RuntimeError(f'no face rendered from a camera frame within 120 s; see {log_path}')
        if graph.poll() is not None:
            raise RuntimeError(f'neuroface graph exited {graph.returncode}; see {log_path}')
        startup_s = probe.first_render - started
        startup_source_s = probe.first_source_render - started
        probe.spin_for(warmup)
        with probe.lock:
            probe.measuring = True
        window_start = time.monotonic()
        cpu_start = process_cpu_seconds(graph.pid)
        probe.spin_for(seconds)
        with probe.lock:
            probe.measuring = False
        window = time.monotonic() - window_start
        cpu_end = process_cpu_seconds(graph.pid)
        latencies_ms = np.array(probe.latencies) * 1000.0
        result = {
            'mode': 'processes' if processes else 'one process',
            'command': ' '.join(['neuroface'] + command[1:]),
            'startup_to_first_render_s': round(startup_s, 1),                 # any face/image (neutral face)
            'startup_to_first_source_face_s': round(startup_source_s, 1),     # the first showing a camera frame
            'window_s': round(window, 1),
            'frames_per_s': round(probe.counts['face/image'] / window, 2),
            'latency_ms_median': round(float(np.median(latencies_ms)), 1) if len(latencies_ms) else None,
            'latency_ms_p90': round(float(np.percentile(latencies_ms, 90)), 1) if len(latencies_ms) else None,
            'stage_frames_per_s': {topic: round(count / window, 2) for topic, count in probe.counts.items()},
            'stage_latency_ms_median': {topic: round(float(np.median(values)) * 1000.0, 1)
                                        for topic, values in probe.stage_latencies.items()},
            'cpu_cores_used_per_process': {name: round((cpu_end[name] - cpu_start.get(name, 0.0)) / window, 2)
                                           for name in cpu_end},
            'distinct_source_frames_rendered_per_s': round(len(probe.render_stamps) / window, 2),
            'renders_without_source_stamp': probe.sim_stamped_renders,
            'simulator_real_time_factor': (round((probe.clock[-1][1] - probe.clock[0][1]) /
                                                 (probe.clock[-1][0] - probe.clock[0][0]), 3)
                                           if len(probe.clock) > 1 else None),
        }
        if graph.poll() is not None:
            result['error'] = f'neuroface graph exited {graph.returncode} during the window'
        result.update(au12_following(probe))
        return result
    finally:
        probe.close()
        if graph.poll() is None:
            os.killpg(graph.pid, signal.SIGINT)
            try:
                graph.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(graph.pid, signal.SIGKILL)
                graph.wait()
        try:
            os.killpg(graph.pid, signal.SIGKILL)  # nothing may outlive the benchmark
        except ProcessLookupError:
            pass
        log.close()


def run_transfer(video, frames, folder):
    command = [str(Path(sys.executable).parent / 'neuroface'), 'transfer', str(video), '-o', str(folder / 'transfer'),
               '--max-frames', str(frames)]
    start = time.perf_counter()
    completed = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if completed.returncode != 0:
        return {'error': f'exited {completed.returncode}: {completed.stderr[-1500:]}'}
    stages = json.loads(completed.stdout.strip().splitlines()[-1])['seconds']
    return {'command': ' '.join(['neuroface'] + command[1:]).replace(str(folder), '$TMP'), 'frames': frames,
            'wall_s': round(wall, 1), 'frames_per_s_including_startup': round(frames / wall, 2),
            'stage_seconds': stages,
            'frames_per_s_of_stage': {stage: round(frames / value, 1) for stage, value in stages.items()
                                      if stage != 'set_up' and stage != 'write' and value > 0}}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--json', action='store_true', help='print one JSON object only')
    parser.add_argument('--seconds', type=float, default=20.0, help='measuring window per graph run (default 20)')
    parser.add_argument('--warmup', type=float, default=3.0, help='seconds after the first render before measuring')
    parser.add_argument('--transfer-frames', type=int, default=150, help='frames for neuroface transfer (default 150)')
    parser.add_argument('--skip', choices=['graph', 'transfer'], action='append', default=[])
    parser.add_argument('--mode', choices=['both', 'processes', 'one-process'], default='both',
                        help='which graph mode(s) to measure (default both)')
    parser.add_argument('--load', type=int, default=0,
                        help='busy processes (one core each) running beside the graph, start-up included (default 0)')
    args = parser.parse_args()
    if args.load < 0:
        parser.error(f'--load must be 0 or more, got {args.load}')

    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST':
        os.execv(str(REPO / 'tools' / 'ros-isolated'),
                 [str(REPO / 'tools' / 'ros-isolated'), sys.executable, os.path.abspath(__file__)] + sys.argv[1:])

    folder = Path(tempfile.mkdtemp(prefix='neuroface-bench-graph-'))
    try:
        video = folder / 'input_640x480_30fps.mp4'
        frames = build_input(video)
        result = {'input': {'video': 'WolfgangLanger_Pexels.mp4 padded to 640x480, written at 30 fps',
                            'width': WIDTH, 'height': HEIGHT, 'fps': FPS, 'frames': frames, 'loop': True},
                  'cpu_cores': os.cpu_count(),
                  'latency': 'probe receive time (wall) - face/image header stamp (= source frame stamp, wall)'}
        if 'graph' not in args.skip:
            result['graph'] = []
            modes = {'both': (False, True), 'processes': (True,), 'one-process': (False,)}[args.mode]
            for processes in modes:
                log_path = folder / f'graph-{"processes" if processes else "composed"}.log'
                load = busy_processes(args.load)
                try:
                    result['graph'].append(dict(run_graph(video, processes, args.seconds, args.warmup, log_path),
                                                busy_processes=args.load))
                except RuntimeError as error:
                    result['graph'].append({'mode': 'processes' if processes else 'one process', 'error': str(error),
                                            'log_tail': log_path.read_text()[-1500:], 'busy_processes': args.load})
                finally:
                    for busy in load:
                        busy.kill()
                        busy.wait()
        if 'transfer' not in args.skip:
            result['transfer'] = run_transfer(video, args.transfer_frames, folder)
        result['targets'] = {'processes': 'every camera frame: distinct_source_frames_rendered_per_s 30, '
                                          'latency_ms_median <= 66 (issue 20)',
                             'one_process': 'frames_per_s >= 20 (issue 20)', 'transfer_frames_per_s': '>= 15',
                             'with_load_2': 'frames_per_s >= 12, au12_r_source_vs_render >= 0.5 (issue 20)'}
        print(json.dumps(result) if args.json else json.dumps(result, indent=2))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == '__main__':
    main()
