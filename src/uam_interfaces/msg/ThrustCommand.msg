# Base control action of the hover controller (paper Eq 1-2).
std_msgs/Header header
float64 u1                   # thrust [N] along the body z axis (-sin pitch, cos pitch)
float64 u2                   # torque on the base [N m], positive counter-clockwise
