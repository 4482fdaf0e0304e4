# Desired end-effector motion at the stamped time.
std_msgs/Header header
float64[2] position          # x, z [m]
float64[2] velocity          # [m/s]
float64[2] acceleration      # [m/s^2]
