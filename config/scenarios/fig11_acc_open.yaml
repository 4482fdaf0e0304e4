# Fig 11: acceleration-level CLIK, open loop (K_P = K_D = 0), 2-DOF circle, all disturbances
name: fig11_acc_open
description: "Fig 11: acceleration-level CLIK, open loop (K_P = K_D = 0), 2-DOF circle, all disturbances"
claim:
  text: "fails to track"
  min_error: 0.02                # [m] "the error grows": beyond 20 mm, larger in the hold
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: acceleration, kp: 0.0, kd: 0.0}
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
