# The hexarotor with the 6-DOF arm (config/plants/hexarotor_wx250s.yaml: a Tarot T960-class base, the
# WidowX 250 s hanging under it) hovering in MIL-F-8785C turbulence under the SE(3) controller while
# the arm swings the end-effector forward, back and up: the vehicle file in place of plant.uav and
# plant.arm, its joint ranges the servo's position limits (docs/spatial_model.md, "Vehicle files").
# Six joints for three task axes: the CLIK's minimum-norm solution (no null-space task).
name: spatial_hexarotor_hover
description: "Spatial plant: the T960-class hexarotor with a 6-DOF WidowX 250 s arm hovering in light Dryden turbulence (MIL-F-8785C, W20 15 kt) under the SE(3) controller while the end-effector swings 10 cm forward, back past the start and up (acceleration-level CLIK)"
claim:
  text: "the base holds and the arm follows the swing: max error below 20 mm"
  max_error: 0.020                # [m] on the path and in the hold
seed: 1
dt: 0.001
plant: {model: spatial, vehicle: hexarotor_wx250s}
pid: {controller: se3}
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [0.40, -0.50]          # (x, z) of the end-effector; y = 0
trajectory:
  shape: waypoints
  waypoints: [0.1, 0.0, -0.1, 0.0, 0.0, 0.1]   # (dx, dz) from the start [m]: forward, back past it, up
  t_path: 6.0
  t_post: 2.0
  profile: quintic
wind: {enabled: true, model: mil_f_8785c, w20_knots: 15.0}
noise: {enabled: true}
