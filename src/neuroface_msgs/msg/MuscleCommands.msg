# The voluntary controller's command to the reflex controller, per neck muscle (/neck/muscle_commands): the
# strain the reflex should hold, its rate, and the activation to add ahead of any error.
std_msgs/Header header

string[] name
float64[] strain_setpoint           # muscle strain set-point (dimensionless, (l - l0) / l0)
float64[] strain_rate_setpoint      # strain rate set-point, 1/s
float64[] feedforward_activation    # 0-1, added to the reflex's feedback
