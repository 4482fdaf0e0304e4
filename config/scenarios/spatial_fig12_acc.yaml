# Fig 12 in space (issue 25's first tracking scenario): the paper's x-z circle on the spatial plant,
# the paper's octocopter with its 2-link arm in the base's x-z plane, every disturbance of fig12_acc
# with the wind's and the noise's out-of-plane components, the spatial PID holding x and y.
name: spatial_fig12_acc
description: "Fig 12 in space: acceleration-level CLIK, K_P = 100, K_D = 20, the 2-link arm on the spatial octocopter, all disturbances in three axes"
claim:
  text: "as in the plane: max error below 4 mm; smoother than the velocity level"
  max_error: 0.004                # [m] on the path and in the hold
  compare_with: spatial_fig08_vel # "smoother than velocity level"
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}            # x and y held: the planar arm cannot reach across its plane
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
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
