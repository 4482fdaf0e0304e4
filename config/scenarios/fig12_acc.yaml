# Fig 12: acceleration-level CLIK, K_P = 100, K_D = 20, 2-DOF circle, all disturbances
name: fig12_acc
description: "Fig 12: acceleration-level CLIK, K_P = 100, K_D = 20, 2-DOF circle, all disturbances"
claim:
  text: "max error always below 4 mm; smoother than velocity level"
  max_error: 0.004                # [m] on the path and in the hold
  compare_with: fig08_vel         # "smoother than velocity level"
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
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
