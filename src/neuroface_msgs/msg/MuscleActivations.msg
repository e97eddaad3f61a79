# Activations of named muscles (and the jaw's rotation, slide and twist), each 0-1: what the expression
# controller asks of the face on face/muscle_activations. header.stamp is the source frame's.
std_msgs/Header header

string[] name
float64[] activation    # 0 (at rest) to 1 (fully active), one per name
