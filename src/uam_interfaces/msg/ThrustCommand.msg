# Base control action of the hover controller (paper Eq 1-2), in the model's actuation
# coordinates, named in the run info (uam/run_info: model.dimensions.actuation).
std_msgs/Header header
float64[] actuation          # planar: u1, thrust [N] along the body z axis (-sin pitch, cos pitch);
                             # u2, torque on the base [N m], positive counter-clockwise
