# Issue 25's 3-D paths: Gerono's lemniscate of the end-effector in the horizontal plane (lobes along x,
# 0.2 m from tip to tip, 0.1 m across in y) on the spatial octocopter with the paper's 2-link arm,
# every disturbance of spatial_fig12_acc, the task the end-effector's (x, y, z). As for
# spatial_horizontal_circle_acc (its comment gives the kinematics): x is the arm's, y nobody's (the base
# holds it), so the error reaches the lemniscate's largest |y|, w/4 = 0.05 m. The claim is Fig 12's,
# written before running and expected to fail by that margin.
name: spatial_lemniscate_acc
description: "3-D path: Gerono's lemniscate (0.2 m along x, horizontal) of the end-effector, acceleration-level CLIK, K_P = 100, K_D = 20, the 2-link arm on the spatial octocopter, all disturbances in three axes"
claim:
  text: "Fig 12's claim on a lemniscate: max error below 4 mm"
  max_error: 0.004                # [m] on the path and in the hold
  note: >-
    Expected to fail before it was run: the planar arm has no y authority and the base holds its
    y, so the error reaches the lemniscate's largest |y|, w/4 = 0.05 m.
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [-0.12941, -0.49902]
trajectory:
  shape: lemniscate
  width: 0.2
  t_path: 8.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true}
noise: {enabled: true}
model_error: {mode: max}
