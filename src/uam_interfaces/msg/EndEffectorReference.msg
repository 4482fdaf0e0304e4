# Desired end-effector motion at the stamped time, in the model's task coordinates (planar: x, z).
std_msgs/Header header
float64[] position           # x, z [m]
float64[] velocity           # [m/s]
float64[] acceleration       # [m/s^2]
