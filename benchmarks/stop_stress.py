"""Clean-stop stress: start `ros2 launch launch/video.launch.py` and `neuroface graph` over and over and
send each one SIGINT (to its own pid, as DESIGN 8 says to stop launch) at a random moment, during
start-up too; report how many of their processes (the launcher and every node it started) exited within
5 s of the SIGINT, and how many were escalated to SIGTERM / SIGKILL (by launch, by `neuroface graph`, or by
this script after 30 s). Runs under tools/ros-isolated (re-executes itself there). Prints one JSON object.

    python benchmarks/stop_stress.py --runs 50 [--targets launch graph] [--max-delay 12] [--seed 0]

Processes are found by walking /proc from the launcher's pid every 50 ms, so a node that is started
and stops between two walks is missed; logs of runs with a slow or escalated stop are kept in --keep-logs.
"""
import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CLEAN_S = 5.0          # what the issue asks: every process gone within 5 s of SIGINT
GIVE_UP_S = 30.0       # then this script SIGKILLs what is left (counted as escalated)


def children_of(pids):
    """Every descendant of `pids` now alive (by /proc ppid), pids included, as {pid: command name}."""
    parent_of, names = {}, {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            stat = Path(f'/proc/{entry}/stat').read_text()
            cmdline = Path(f'/proc/{entry}/cmdline').read_bytes().split(b'\0')
        except OSError:
            continue
        fields = stat[stat.rindex(')') + 2:].split()
        if fields[0] == 'Z':
            continue
        parent_of[int(entry)] = int(fields[1])
        parts = [Path(p.decode(errors='replace')).name for p in cmdline[:3] if p]
        # python scripts: the script's name; `ros2 launch`: 'ros2'
        names[int(entry)] = next((p for p in parts[1:] if not p.startswith('-')), parts[0]) \
            if parts and parts[0].startswith('python') else (parts[0] if parts else '?')
    found = {p for p in pids if p in parent_of}
    grew = True
    while grew:
        grew = False
        for pid, parent in parent_of.items():
            if parent in found and pid not in found:
                found.add(pid)
                grew = True
    return {pid: names[pid] for pid in found}


def alive(pid):
    try:
        state = Path(f'/proc/{pid}/stat').read_text()
    except OSError:
        return False
    return state[state.rindex(')') + 2] != 'Z'


def command_for(target, video):
    bin_dir = Path(sys.executable).parent
    if target == 'launch':
        return [str(bin_dir / 'ros2'), 'launch', str(REPO / 'launch' / 'video.launch.py'), f'video:={video}',
                'loop:=true']
    return [str(bin_dir / 'neuroface'), 'graph', '--source', str(video), '--loop']


def one_run(target, video, delay, log_path):
    log = open(log_path, 'w')
    started = time.monotonic()
    leader = subprocess.Popen(command_for(target, video), stdout=log, stderr=subprocess.STDOUT,
                              start_new_session=True)
    seen = {}                      # pid -> name, every process of the run ever seen
    while time.monotonic() - started < delay and leader.poll() is None:
        seen.update(children_of([leader.pid] + list(seen)))
        time.sleep(0.05)
    seen.update(children_of([leader.pid] + list(seen)))
    early_exit = leader.poll()
    interrupted = time.monotonic()
    if early_exit is None:
        os.kill(leader.pid, signal.SIGINT)
    exit_s = {}
    killed_by_script = []
    while True:
        now = time.monotonic() - interrupted
        seen.update(children_of([leader.pid] + [p for p in seen if p not in exit_s]))
        for pid in seen:
            if pid not in exit_s and (not alive(pid) if pid != leader.pid else leader.poll() is not None):
                exit_s[pid] = now
        if len(exit_s) == len(seen):
            break
        if now > GIVE_UP_S:
            for pid in seen:
                if pid not in exit_s:
                    killed_by_script.append(seen[pid])
                    try:
                        os.kill(pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
            leader.wait()
            time.sleep(0.5)
            for pid in seen:
                exit_s.setdefault(pid, GIVE_UP_S)
            break
        time.sleep(0.02)
    leader.wait()
    log.close()
    text = log_path.read_text(errors='replace')
    # launch: "process[x] failed to terminate '5.0' seconds after receiving 'SIGINT', escalating to 'SIGTERM'";
    # neuroface graph (which stops its nodes with SIGTERM): "graph: <node> did not exit within 10 s of SIGTERM: SIGKILL"
    sigterm = text.count("escalating to 'SIGTERM'")
    sigkill = (text.count("escalating to 'SIGKILL'") + text.count('of SIGTERM: SIGKILL') + text.count('of SIGINT: SIGKILL')
               + len(killed_by_script))
    return {
        'target': target, 'sigint_after_s': round(delay, 2), 'exited_before_sigint': early_exit is not None,
        'leader_returncode': leader.returncode,
        'processes': len(seen), 'exited_within_5s': sum(1 for t in exit_s.values() if t <= CLEAN_S),
        'slowest_exit_s': round(max(exit_s.values()), 2) if exit_s else None,
        'slowest_process': seen[max(exit_s, key=exit_s.get)] if exit_s else None,
        'escalated_sigterm': sigterm, 'escalated_sigkill': sigkill, 'killed_by_this_script': killed_by_script,
        'tracebacks': text.count('Traceback'), 'log': str(log_path)}


def summarize(runs):
    out = {}
    for target in sorted({r['target'] for r in runs}):
        rs = [r for r in runs if r['target'] == target]
        out[target] = {
            'runs': len(rs), 'processes': sum(r['processes'] for r in rs),
            'exited_within_5s': sum(r['exited_within_5s'] for r in rs),
            'runs_all_exited_within_5s': sum(r['exited_within_5s'] == r['processes'] for r in rs),
            'escalated_sigterm': sum(r['escalated_sigterm'] for r in rs),
            'escalated_sigkill': sum(r['escalated_sigkill'] for r in rs),
            'runs_with_traceback': sum(r['tracebacks'] > 0 for r in rs),
            'runs_with_nonzero_exit': sum(r['leader_returncode'] not in (0,) for r in rs),
            'slowest_exit_s': max(r['slowest_exit_s'] or 0 for r in rs),
            'median_slowest_exit_s': sorted(r['slowest_exit_s'] or 0 for r in rs)[len(rs) // 2],
        }
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--runs', type=int, default=50, help='starts and stops per target (default 50)')
    parser.add_argument('--targets', nargs='+', choices=['launch', 'graph'], default=['launch', 'graph'])
    parser.add_argument('--min-delay', type=float, default=0.2, help='earliest SIGINT after the start (s)')
    parser.add_argument('--max-delay', type=float, default=12.0,
                        help='latest SIGINT after the start (s; start-up takes about 5-10 s on 2 cores)')
    parser.add_argument('--seed', type=int, default=0)
    parser.add_argument('--video', default=None, help='input video (default: single_face.mp4, looped)')
    parser.add_argument('--keep-logs', default=str(REPO / 'out' / 'stop_stress'),
                        help='folder for the logs of runs that did not stop cleanly (default out/stop_stress)')
    parser.add_argument('--runs-detail', action='store_true', help='also print every run')
    args = parser.parse_args()

    if os.environ.get('ROS_AUTOMATIC_DISCOVERY_RANGE') != 'LOCALHOST':
        os.execv(str(REPO / 'tools' / 'ros-isolated'),
                 [str(REPO / 'tools' / 'ros-isolated'), sys.executable, os.path.abspath(__file__)] + sys.argv[1:])
    if args.targets.count('launch') and not (Path(sys.executable).parent / 'ros2').exists():
        sys.exit('stop_stress: no ros2 in the venv (../shared/ros2/install-launch.sh .venv), or --targets graph')
    from neuroface.assets import asset_path
    video = args.video or str(asset_path('single_face.mp4'))
    rng = random.Random(args.seed)
    folder = Path(tempfile.mkdtemp(prefix='neuroface-stop-stress-'))
    keep = Path(args.keep_logs)
    runs = []
    try:
        for i in range(args.runs):
            for target in args.targets:
                delay = rng.uniform(args.min_delay, args.max_delay)
                result = one_run(target, video, delay, folder / f'{target}-{i:03d}.log')
                runs.append(result)
                clean = (result['exited_within_5s'] == result['processes'] and not result['escalated_sigterm']
                         and not result['escalated_sigkill'] and not result['tracebacks']
                         and result['leader_returncode'] == 0)
                if not clean:
                    keep.mkdir(parents=True, exist_ok=True)
                    shutil.copy(result['log'], keep / Path(result['log']).name)
                    result['log'] = str(keep / Path(result['log']).name)
                print(f"[stop_stress] {target} {i + 1}/{args.runs}: SIGINT at {result['sigint_after_s']} s, "
                      f"{result['exited_within_5s']}/{result['processes']} exited within 5 s (slowest "
                      f"{result['slowest_process']} {result['slowest_exit_s']} s), rc {result['leader_returncode']}"
                      + ('' if clean else ' NOT CLEAN'), file=sys.stderr, flush=True)
        report = {'command': 'python benchmarks/stop_stress.py ' + ' '.join(sys.argv[1:]), 'video': video,
                  'sigint_window_s': [args.min_delay, args.max_delay], 'seed': args.seed,
                  'summary': summarize(runs),
                  'not_clean': [r for r in runs if r['exited_within_5s'] != r['processes'] or r['escalated_sigterm']
                                or r['escalated_sigkill'] or r['tracebacks'] or r['leader_returncode'] != 0]}
        if args.runs_detail:
            report['runs'] = runs
        print(json.dumps(report))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == '__main__':
    main()
