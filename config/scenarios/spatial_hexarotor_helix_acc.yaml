# Issue 25's 3-D path helix on the hexarotor with the 6-DOF WidowX 250 s (config/plants/
# hexarotor_wx250s.yaml) under the SE(3) controller, every disturbance in three axes: the task the
# octocopter's planar arm cannot do (spatial_helix_acc.yaml: no y authority). Kinematics, checked
# before running: the waist turns about the base's z and the shoulder, elbow and wrist pitch, so the
# arm's Jacobian spans x, y and z; six joints for three task rows (the minimum-norm solution). The claim
# is Fig 12's 4 mm carried to the path, written before running.
name: spatial_hexarotor_helix_acc
description: "3-D path: a helix (D = 0.15 m, 2 turns, 0.1 m rise) of the end-effector, acceleration-level CLIK, K_P = 100, K_D = 20, the hexarotor with the 6-DOF arm under the SE(3) controller, all disturbances in three axes"
claim:
  text: "Fig 12's claim on the path in space: max error below 4 mm"
  max_error: 0.004                # [m] on the path and in the hold
seed: 1
dt: 0.001
plant: {model: spatial, vehicle: hexarotor_wx250s}
pid: {controller: se3}
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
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
