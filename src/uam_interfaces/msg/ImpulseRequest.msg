# Ask the plant to add an impulsive force on the end-effector (topic /uam/impulse).
# The plant applies it from `start` on; a start already past means "from the next step".
std_msgs/Header header
float64 start                # simulated time [s]
float64 duration             # [s], > 0
float64 peak                 # [N], >= 0
float64 direction            # [rad], in the vertical plane of `heading`, CCW from its horizontal toward +z
                             # (pi pushes toward -x at heading 0)
string profile               # triangular | rectangular | half_sine
float64 heading              # [rad], that plane about z, CCW from +x (0: the x-z plane, the planar model's)
