# Issue 25's pushes in space: Fig 14's 12 N push on the end-effector, 0.2 s triangular, at the end of
# the paper's x-z circle on the spatial octocopter (2-link arm, acceleration-level CLIK, the spatial PID
# holding x and y), no wind or noise (Fig 14's "the only unknown force is the impulse"), the model
# error drawn per run within Table 5 (so that realizations differ). This file pushes toward +y
# (heading pi/2, direction 0), across the arm's plane; the benchmark (config/campaigns/benchmark_3d_push.yaml)
# sweeps +-x, +-y, +-z through impulses.0.heading and impulses.0.direction.
# Prediction, written before running: in the arm's plane (+-x, +-z) the CLIK's K_P = 100, K_D = 20 loop
# returns the error under 0.1 mm in about 1.2 s as in the plane (docs/results.md, Fig 14); across it
# (+-y) the arm has no authority and the error is the base's y offset, returned by the PID's position
# loop (k_Px = 0.2 rad/m, k_Dx = 0.3 rad s/m: y'' = -g roll, a pole pair near 1.4 rad/s), which needs
# about 4 s or more to get under 0.1 mm. The claim "settles within 2 s" should hold for +-x and +-z
# and fail for +-y.
name: spatial_push_acc
description: "Pushes in space: a 12 N push on the end-effector at the end of the x-z circle, acceleration-level CLIK, K_P = 100, K_D = 20, the 2-link arm on the spatial octocopter, model error sampled"
claim:
  text: "the push is rejected: error under 0.1 mm within 2 s of it"
  settles_within: 2.0             # [s] under 0.1 mm after the push
  settling_slack: 1.0             # no grace: later is later
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [-0.12941, -0.49902]
trajectory:
  shape: circle
  diameter: 0.15
  center_angle: 1.5707963267948966
  t_path: 7.0
  t_post: 5.0                     # long enough to see the slow y recovery
  profile: quintic
wind: {enabled: false}
noise: {enabled: false}
model_error: {mode: sampled}
impulses:
  - {start: 7.0, duration: 0.2, peak: 12.0, direction: 0.0, heading: 1.5707963267948966, profile: triangular}
