# Noisy measurement of the base state (sensor node output, Table 4 noise), in the model's
# coordinates (UamState.msg); the planar model's are given here.
std_msgs/Header header
float64[] base_pose          # x [m], z [m], pitch [rad]
float64[] base_twist         # vx [m/s], vz [m/s], pitch_rate [rad/s]
