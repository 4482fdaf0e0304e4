# The spatial plant (docs/spatial_model.md) hovering in MIL-F-8785C turbulence while its arm swings the
# end-effector out and back: the paper's octocopter in space, its 2-link arm in the base's x-z plane,
# the spatial PID holding the base (its position loop on, x and y), noise on the whole base state.
name: spatial_hover
description: "Spatial plant: the octocopter hovering in light Dryden turbulence (MIL-F-8785C, W20 15 kt) under the spatial PID while the arm swings the end-effector 10 cm forward, back past the start and up (acceleration-level CLIK)"
claim:
  text: "the base holds and the arm follows the swing: max error below 20 mm, the base within 5 cm of its start"
  max_error: 0.020                # [m] on the path and in the hold
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}              # x and y held: the planar arm cannot reach across its plane
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [-0.12941, -0.49902]   # (x, z) of the end-effector; y = 0, the arm's plane
trajectory:
  shape: waypoints
  waypoints: [0.1, 0.0, -0.1, 0.0, 0.0, 0.1]   # (dx, dz) from the start [m]: forward, back past it, up
  t_path: 6.0
  t_post: 2.0
  profile: quintic
wind: {enabled: true, model: mil_f_8785c, w20_knots: 15.0}
noise: {enabled: true}
