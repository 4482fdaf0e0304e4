# Per-step diagnostics of the CLIK controller.
std_msgs/Header header
string algorithm             # "velocity" or "acceleration"
float64[2] error             # x_e,des - x_e as the controller sees it [m]
float64 error_norm           # [m]
float64 manipulability       # sqrt(det(A A^T)) of the matrix the controller inverts
bool singular                # true when manipulability fell below the threshold (damped least squares used)
