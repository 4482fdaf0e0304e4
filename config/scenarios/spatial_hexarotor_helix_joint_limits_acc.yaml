# spatial_hexarotor_helix_acc with the joint-limit task in the arm's null space (clik.null_space:
# joint_limits, docs/controllers.md "Null-space task"): without it the minimum-norm solution drives the
# wrist_angle joint to the end of its range at t = 6.8 s, where the CLIK clamps it and the error grows to
# 5.26 mm (the claim missed); the three joints left over after the position task pull every joint toward
# the middle of its range instead. The claim is that scenario's, unchanged; unlike it, this file was
# written after a probe run of the override (1.05 mm), so it is a regression check, not a prediction.
name: spatial_hexarotor_helix_joint_limits_acc
description: "3-D path: a helix (D = 0.15 m, 2 turns, 0.1 m rise) of the end-effector, acceleration-level CLIK, K_P = 100, K_D = 20, the joint-limit task in the null space, the hexarotor with the 6-DOF arm under the SE(3) controller, all disturbances in three axes"
claim:
  text: "Fig 12's claim on the path in space: max error below 4 mm"
  max_error: 0.004                # [m] on the path and in the hold
seed: 1
dt: 0.001
plant: {model: spatial, vehicle: hexarotor_wx250s}
pid: {controller: se3}
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0, null_space: joint_limits}
initial:
  ee_start: [0.40, -0.50]          # (x, z); y = 0
trajectory:
  shape: helix
  diameter: 0.15
  center_angle: 1.5707963267948966
  turns: 2.0
  rise: 0.1                        # [m]
  t_path: 7.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true}
noise: {enabled: true}
model_error: {mode: max}
