"""Quiet by default: the start-up chatter of third-party libraries (MediaPipe's absl and TF Lite lines,
Ray's no-route-out note, protobuf's deprecation warning) stays off the terminal unless NEUROFACE_VERBOSE=1
(`neuroface --verbose`).

MediaPipe's C++ writes to file descriptor 2 before any Python logging exists, and its absl logging
ignores GLOG_minloglevel and TF_CPP_MIN_LOG_LEVEL (measured with 0.10.14: both set, every line still
printed). So the one call that prints them, building a FaceLandmarker, runs with fd 2 sent to a file;
afterwards every line of it goes on to the real stderr except those matching a known start-up message.
Warnings and errors that are not on that list (absl W/E/F lines, Python tracebacks) always get through.
"""
import contextlib
import logging
import os
import re
import sys
import tempfile
import threading
import warnings

VERBOSE_ENV = 'NEUROFACE_VERBOSE'

# What MediaPipe 0.10.14 prints while a FaceLandmarker is built, on a CPU-only machine; nothing else.
START_UP_LINES = [re.compile(pattern) for pattern in (
    r'^WARNING: All log messages before absl::InitializeLog\(\) is called are written to STDERR$',
    r'^I\d{4} [\d:.]+ +\d+ [\w.]+:\d+\] ',            # absl INFO lines (GPU support absent, graph set-up)
    r'^W\d{4} [\d:.]+ +\d+ face_landmarker_graph\.cc:\d+\] Sets FaceBlendshapesGraph acceleration to xnnpack',
    r'^W\d{4} [\d:.]+ +\d+ inference_feedback_manager\.cc:\d+\] Feedback manager requires a model with a '
    r'single signature inference',
    r'^INFO: Created TensorFlow Lite XNNPACK delegate for CPU\.$',
    # Ray's core, starting an embedded Ray on a machine (or network namespace) with no route out; it then
    # uses the address it is given (loopback), so the line says nothing a user must act on
    r'^\[[\d\- :,]+ W \d+ \d+\] network_util\.cc:\d+: Failed to determine local IP via external connectivity',
)]

_lock = threading.RLock()
_filters_installed = False


def verbose():
    return os.environ.get(VERBOSE_ENV, '').strip().lower() in ('1', 'true', 'yes', 'on')


def set_verbose(flag):
    """Verbose in this process and in every process it starts (graph nodes, Ray workers)."""
    if flag:
        os.environ[VERBOSE_ENV] = '1'
    else:
        os.environ.pop(VERBOSE_ENV, None)


def quiet_warnings():
    """Ignore the deprecation warnings mediapipe's Python code triggers in protobuf (once per process)."""
    global _filters_installed
    if _filters_installed or verbose():
        return
    _filters_installed = True
    # mediapipe 0.10.14's packet getters call SymbolDatabase.GetPrototype on every first result
    warnings.filterwarnings('ignore', message=r'SymbolDatabase\.GetPrototype\(\) is deprecated',
                            category=UserWarning)


class _DropMessages(logging.Filter):
    def __init__(self, prefixes):
        super().__init__()
        self.prefixes = tuple(prefixes)

    def filter(self, record):
        return not record.getMessage().startswith(self.prefixes)


def hide_log_messages(logger_name, *prefixes):
    """Drop the records of one library logger that start with `prefixes` (informational start-up notes),
    unless verbose; every other record of that logger still goes through."""
    if not verbose():
        logging.getLogger(logger_name).addFilter(_DropMessages(prefixes))


def is_start_up_line(line):
    return any(pattern.search(line) for pattern in START_UP_LINES)


@contextlib.contextmanager
def native_start_up():
    """Run a block whose C++ code prints start-up lines to fd 2; pass on every other line afterwards."""
    quiet_warnings()
    if verbose():
        yield
        return
    with _lock, tempfile.TemporaryFile() as captured:
        sys.stderr.flush()
        saved = os.dup(2)
        os.dup2(captured.fileno(), 2)
        try:
            yield
        finally:
            try:
                sys.stderr.flush()
            finally:
                os.dup2(saved, 2)
                os.close(saved)
            captured.seek(0)
            kept = [line for line in captured.read().decode('utf-8', 'replace').splitlines(keepends=True)
                    if not is_start_up_line(line)]
            if kept:
                sys.stderr.write(''.join(kept))
                sys.stderr.flush()
