# External disturbances acting on the plant during the stamped step.
std_msgs/Header header
float64[2] wind_velocity     # wx, wz [m/s]
float64[2] wind_force        # on the base CoG, x, z [N]
float64[2] ee_force          # on the end-effector, x, z [N]
