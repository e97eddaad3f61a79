"""The project's Fast DDS profile (config/fastdds.xml: a shared-memory segment that holds a 640x480 frame in
one piece) for every process that joins the graph, whether or not the venv was activated. Without it
Fast DDS splits each camera frame over its 512 KB default segment and, best-effort, drops most of them:
`neuroface graph` from a non-activated venv received 12.7 of the camera's 30 frames/s (benchmarks/graph.py)."""
import os

from neuroface.paths import config_file

ENV = 'FASTDDS_DEFAULT_PROFILES_FILE'


def use_project_profile():
    """Point Fast DDS at config/fastdds.xml unless the environment already names a profile file. Call it
    before the process's first DDS participant (rclpy.init); child processes inherit it."""
    if os.environ.get(ENV):
        return
    try:
        os.environ[ENV] = str(config_file('fastdds.xml'))
    except FileNotFoundError:
        pass   # a config folder without the profile: Fast DDS's own defaults
