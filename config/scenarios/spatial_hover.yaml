# The spatial plant (docs/spatial_model.md) hovering while its arm swings the end-effector around the
# paper's circle: the paper's octocopter in space, its 2-link arm in the base's x-z plane, the spatial
# PID holding the base (its position loop on, x and y), wind in three components and noise on the whole
# base state.
name: spatial_hover
description: "Spatial plant: the octocopter hovering under the spatial PID while the arm swings the end-effector around the paper's circle (acceleration-level CLIK), wind and noise"
claim:
  text: "the spatial base hovers and the arm tracks as in the plane: max error below 4 mm, as fig12_acc's bound"
  max_error: 0.004                # [m] on the path and in the hold
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}              # the base held in x and y too: the planar arm cannot reach across the plane
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [-0.12941, -0.49902]   # (x, z) of the end-effector; y = 0, the arm's plane
trajectory:
  shape: circle
  diameter: 0.15
  center_angle: 1.5707963267948966
  t_path: 7.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true}
noise: {enabled: true}
