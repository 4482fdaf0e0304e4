# External disturbances acting on the plant during the stamped step, in the model's world axes
# (planar: x, z).
std_msgs/Header header
float64[] wind_velocity      # wx, wz [m/s]
float64[] wind_force         # on the base CoG, x, z [N]
float64[] ee_force           # on the end-effector, x, z [N]
