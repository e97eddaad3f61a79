"""The first moments of a node executable, before rclpy is up: a Ctrl-C (SIGINT) or SIGTERM that arrives
while the node module is still importing rclpy, MediaPipe, numba ... ends the process at once with status
0, quietly (nothing has started that needs winding down). Without it Python's default handler raised
KeyboardInterrupt in the middle of an import: a traceback in the launch log and exit status -2.

Called from each package's nodes/__init__.py, which a console script imports before the node module's
own imports; it acts only when the main program is a console script of that package's nodes, never in a
test or in `neuroface graph --one-process` importing the same modules. No imports beyond the standard library."""
import os       # os, signal and sys only: a stress run caught a SIGINT while this module imported threading
import signal
import sys


def _exit_now(signum, frame):
    os._exit(0)


def exit_quietly_until_started(package):
    script = getattr(sys.modules.get('__main__'), '__file__', None)
    if not script:
        return
    try:
        with open(script, 'rb') as handle:
            head = handle.read(4096)
    except OSError:
        return
    # a console script written by pip / setuptools: `from <package>.nodes.<node> import main`
    if f'from {package}.nodes.'.encode() not in head:
        return
    try:
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, _exit_now)
    except ValueError:   # not the main thread: leave the handlers alone
        pass


READY_FD = 'NEUROFACE_READY_FD'


def report_ready(name):
    """Tell whoever started this process that the node is built: its name and a newline on the pipe whose
    write end $NEUROFACE_READY_FD names (`neuroface graph` holds back the nodes its registry starts after
    another); nothing without it."""
    fd = os.environ.pop(READY_FD, None)
    if fd is None:
        return
    try:
        os.write(int(fd), f'{name}\n'.encode())
        os.close(int(fd))
    except (OSError, ValueError):   # the reader went away: nobody waits for it
        pass


GO_FD = 'NEUROFACE_GO_FD'


class StartSignal:
    """Whether a source may send its first frame. `neuroface graph` starts the source's process with the
    graph's other nodes, so that its imports overlap theirs, and holds its frames back until the nodes that
    must see them are built: it writes to (or closes) the pipe whose read end $NEUROFACE_GO_FD names. Frames
    sent before would only load the machine while the graph is still starting (the extractor reading frames
    no face is made of). Without $NEUROFACE_GO_FD (ros2 launch, ros2 run, a test) `given()` is True at once."""

    def __init__(self):
        fd = os.environ.pop(GO_FD, None)
        self._fd = None
        if fd is not None:
            try:
                self._fd = int(fd)
                os.set_blocking(self._fd, False)
            except (OSError, ValueError):   # not an open descriptor: nobody will signal
                self._fd = None

    def given(self):
        """True once the signal came (or the signaller went away); never blocks."""
        if self._fd is None:
            return True
        try:
            os.read(self._fd, 64)           # b'' when the writer closed its end: also a start
        except BlockingIOError:
            return False
        except OSError:
            pass
        os.close(self._fd)
        self._fd = None
        return True
