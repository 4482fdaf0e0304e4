# Fig 13: acceleration-level CLIK, K_P = 100, K_D = 20, 3-DOF circle, all disturbances
name: fig13_acc_3dof
description: "Fig 13: acceleration-level CLIK, K_P = 100, K_D = 20, 3-DOF circle, all disturbances"
claim:
  text: "error slightly larger, still acceptable"
  max_error: 0.004                # [m] "still acceptable"
  larger_than: fig12_acc          # "slightly larger"
  note: >-
    With the minimum-norm solution and the start posture of docs/controllers.md the redundant arm
    tracks as well as or better than the 2-DOF one; the paper's 3-DOF start posture is not given.
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
plant:
  arm:
    masses: [0.3, 0.3, 0.3]
    inertias: [0.0016, 0.0016, 0.0016]
    lengths: [0.25, 0.25, 0.25]
    com_distances: [0.125, 0.125, 0.125]
initial:
  ee_start: [-0.12941, -0.49902]   # aligned 2-DOF posture, link 1 at -75 deg (docs/controllers.md)
trajectory:
  shape: circle
  diameter: 0.15
  center_angle: 1.5707963267948966   # centre above the start
  t_path: 7.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true}
noise: {enabled: true}
model_error: {mode: max}
