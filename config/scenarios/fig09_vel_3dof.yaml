# Fig 9: velocity-level CLIK, K_P = 100, 3-DOF circle (pseudo-inverse), all disturbances
name: fig09_vel_3dof
description: "Fig 9: velocity-level CLIK, K_P = 100, 3-DOF circle (pseudo-inverse), all disturbances"
claim:
  text: "tracks with similar accuracy"
  min_fraction_under: 0.9         # as fig08_vel
  compare_with: fig08_vel
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: velocity, kp: 100.0}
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
