# Fig 9 in space (issue 25): the paper's x-z circle with the 3-link arm on the spatial plant. The arm's
# three joints turn about -y, so it moves the end-effector in its x-z plane only: the CLIK tracks x and z
# (clik.task_axes; with (x, y, z) its Jacobian's y row is zero and every posture is singular), and the
# spatial PID's position loop holds the base's y.
name: spatial_fig09_vel_3dof
description: "Fig 9 in space: velocity-level CLIK, K_P = 100, the 3-link arm on the spatial octocopter, its task the arm's plane (x, z), all disturbances in three axes"
claim:
  text: "as in the plane: error norm below 5 mm most of the time"
  min_fraction_under: 0.9         # over 90 % of the path under 5 mm
seed: 1
dt: 0.001
plant:
  model: spatial
  arm:
    masses: [0.3, 0.3, 0.3]
    inertias: [0.0016, 0.0016, 0.0016]
    lengths: [0.25, 0.25, 0.25]
    com_distances: [0.125, 0.125, 0.125]
pid: {control_x: true}
clik: {algorithm: velocity, kp: 100.0, task_axes: [x, z]}
initial:
  ee_start: [-0.12941, -0.49902]
trajectory:
  shape: circle
  diameter: 0.15
  center_angle: 1.5707963267948966
  t_path: 7.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true}
noise: {enabled: true}
model_error: {mode: max}
