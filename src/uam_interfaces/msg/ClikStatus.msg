# Per-step diagnostics of the CLIK controller.
std_msgs/Header header
string algorithm             # clik.algorithm: velocity, acceleration, fixed_base, frozen
float64[] error              # x_e,des - x_e as the controller sees it [m]
float64 error_norm           # [m]
float64 manipulability       # sqrt(det(A A^T)) of the matrix A the controller inverts
float64 arm_manipulability   # sqrt(det(J J^T)) of the arm's own Jacobian [m^2]: the singularity measure
bool singular                # arm_manipulability below clik.singular_threshold (damped least squares used)
uint8[] saturation           # per joint, the joint limits that shaped the command (bits as UamState.saturation)
