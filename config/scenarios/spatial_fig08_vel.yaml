# Fig 8 in space (issue 25's first tracking scenario): the paper's x-z circle on the spatial plant
# with the velocity-level CLIK and the spatial Generalized Jacobian, every disturbance of fig08_vel
# with the wind's and the noise's out-of-plane components, the spatial PID holding x and y.
name: spatial_fig08_vel
description: "Fig 8 in space: velocity-level CLIK, K_P = 100, the 2-link arm on the spatial octocopter, all disturbances in three axes"
claim:
  text: "as in the plane: error norm below 5 mm most of the time"
  min_fraction_under: 0.9         # over 90 % of the path under 5 mm
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}            # x and y held: the planar arm cannot reach across its plane
clik: {algorithm: velocity, kp: 100.0}
initial:
  ee_start: [-0.12941, -0.49902]   # (x, z); y = 0, the arm's plane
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
