# Ground truth of the plant, published once per simulation step.
# Arrays are in the coordinates of the run's plant model, named in the run info (uam/run_info:
# model.dimensions); the planar model's are given here. Frames and angle signs: docs/model.md
# (x-z plane, z up, angles CCW from +x toward +z).
std_msgs/Header header
uint64 step                  # simulation step index k; header.stamp = k * dt
float64[] base_pose          # x [m], z [m], pitch [rad] of the base CoG
float64[] base_twist         # vx [m/s], vz [m/s], pitch_rate [rad/s]
float64[] q                  # relative joint angles [rad]
float64[] dq                 # joint rates [rad/s]
float64[] ddq                # joint accelerations applied over the step [rad/s^2]
float64[] tau                # joint torques from the inverse dynamics [N m]
float64[] ee_position        # end-effector x, z [m]
float64[] ee_velocity        # end-effector vx, vz [m/s]
float64[] cog_position       # whole-system CoG x, z [m]
float64[] momentum           # px, pz [kg m/s], angular momentum about the base CoG [kg m^2/s]
uint8[] saturation           # per joint, the servo's limits that shaped ddq: 1 position, 2 velocity,
                             # 4 acceleration, 8 torque (bits; uam_sim.model.servo); 0 without limits
