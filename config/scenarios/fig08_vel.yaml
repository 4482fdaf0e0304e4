# Fig 8: velocity-level CLIK, K_P = 100, 2-DOF circle, all disturbances
name: fig08_vel
description: "Fig 8: velocity-level CLIK, K_P = 100, 2-DOF circle, all disturbances"
claim:
  text: "error norm below 5 mm most of the time; noise makes it oscillate"
  min_fraction_under: 0.9         # "most of the time": over 90 % of the path under 5 mm
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: velocity, kp: 100.0}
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
