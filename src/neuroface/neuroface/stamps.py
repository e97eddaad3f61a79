"""Time stamps (builtin_interfaces/Time: sec + nanosec) to and from seconds and nanoseconds, written once.
Works on rclpy's and rosbags' Time alike (anything with `sec` and `nanosec`); imports no ROS package
unless asked to build an rclpy Time."""
NS_PER_S = 1_000_000_000


def to_nanoseconds(stamp):
    return stamp.sec * NS_PER_S + stamp.nanosec


def to_seconds(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def to_milliseconds(stamp):
    return to_nanoseconds(stamp) / 1e6


def seconds_to_nanoseconds(seconds):
    # whole nanoseconds first: rounding the fraction alone turns 2.9999999999 s into 2.0 s
    return int(round(seconds * 1e9))


def from_nanoseconds(nanoseconds, time_type=None):
    """A Time of `time_type` (default builtin_interfaces.msg.Time; rosbags' type store Time works too)."""
    if time_type is None:
        from builtin_interfaces.msg import Time as time_type
    sec, nanosec = divmod(int(nanoseconds), NS_PER_S)
    return time_type(sec=sec, nanosec=nanosec)


def from_seconds(seconds, time_type=None):
    return from_nanoseconds(seconds_to_nanoseconds(seconds), time_type)
