"""Quiet by default: third-party start-up lines (MediaPipe's absl and TF Lite, protobuf's deprecation
warning) stay off stderr on a normal run, `--verbose` shows them, and nothing else is ever dropped."""
import os
import subprocess
import sys

from neuroface import quiet

START_UP_MARKERS = ('absl::InitializeLog', 'XNNPACK', 'inference_feedback_manager', 'GetPrototype', 'task_runner.cc')


def test_native_start_up_drops_only_known_start_up_lines(capfd, monkeypatch):
    monkeypatch.delenv(quiet.VERBOSE_ENV, raising=False)
    with quiet.native_start_up():
        os.write(2, b'WARNING: All log messages before absl::InitializeLog() is called are written to STDERR\n')
        os.write(2, b'I0000 00:00:1797622067.877814   22719 task_runner.cc:85] GPU suport is not available\n')
        os.write(2, b'INFO: Created TensorFlow Lite XNNPACK delegate for CPU.\n')
        os.write(2, b'[2026-12-21 07:09:37,581 W 8319 8319] network_util.cc:330: Failed to determine local IP via '
                    b'external connectivity to: 8.8.8.8:53, falling back to hostname resolution\n')
        os.write(2, b'[2026-12-21 07:09:37,581 E 8319 8319] gcs_client.cc:12: a real Ray error\n')
        os.write(2, b'E0000 00:00:1797622067.878588   22719 model.cc:1] a real error\n')
        os.write(2, b'W0000 00:00:1797622067.878588   22719 other.cc:2] a warning not on the list\n')
        print('Traceback (most recent call last): python output', file=sys.stderr)
    err = capfd.readouterr().err
    assert 'absl::InitializeLog' not in err and 'task_runner' not in err and 'XNNPACK' not in err
    assert 'network_util' not in err and 'a real Ray error' in err
    assert 'a real error' in err and 'a warning not on the list' in err and 'Traceback' in err


def test_native_start_up_passes_output_on_when_the_block_raises(capfd, monkeypatch):
    monkeypatch.delenv(quiet.VERBOSE_ENV, raising=False)
    try:
        with quiet.native_start_up():
            os.write(2, b'F0000 00:00:1.0 1 graph.cc:3] Check failed: model\n')
            raise RuntimeError('creation failed')
    except RuntimeError:
        pass
    assert 'Check failed: model' in capfd.readouterr().err


def test_verbose_passes_everything(capfd, monkeypatch):
    monkeypatch.setenv(quiet.VERBOSE_ENV, '1')
    with quiet.native_start_up():
        os.write(2, b'INFO: Created TensorFlow Lite XNNPACK delegate for CPU.\n')
    assert 'XNNPACK' in capfd.readouterr().err


def _extract(tmp_path, asset, *options):
    env = {k: v for k, v in os.environ.items() if k != quiet.VERBOSE_ENV}
    command = [os.path.join(os.path.dirname(sys.executable), 'neuroface'), *options, 'extract',
               str(asset('happy.jpg')), '-o', str(tmp_path / 'aus.csv')]
    return subprocess.run(command, capture_output=True, text=True, env=env, timeout=120)


def test_a_normal_run_prints_no_start_up_lines_and_verbose_shows_them(tmp_path, asset):
    quiet_run = _extract(tmp_path, asset)
    assert quiet_run.returncode == 0, quiet_run.stderr
    assert not [m for m in START_UP_MARKERS if m in quiet_run.stderr], quiet_run.stderr
    verbose_run = _extract(tmp_path, asset, '--verbose')
    assert verbose_run.returncode == 0, verbose_run.stderr
    assert 'XNNPACK' in verbose_run.stderr and 'GetPrototype' in verbose_run.stderr, verbose_run.stderr
