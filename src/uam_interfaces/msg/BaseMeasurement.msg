# Noisy measurement of the base state (sensor node output, Table 4 noise).
std_msgs/Header header
float64[3] base_pose         # x [m], z [m], pitch [rad]
float64[3] base_twist        # vx [m/s], vz [m/s], pitch_rate [rad/s]
