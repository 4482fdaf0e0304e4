# Joint motion commanded by the CLIK node for the step stamped in the header.
std_msgs/Header header
float64[] q                  # [rad]
float64[] dq                 # [rad/s]
float64[] ddq                # [rad/s^2]
