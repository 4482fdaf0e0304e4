# Issue 25's 3-D paths: a helix of the end-effector (two turns of the horizontal circle while z climbs
# 0.1 m) on the spatial octocopter with the paper's 2-link arm, every disturbance of spatial_fig12_acc,
# the task the end-effector's (x, y, z). As for spatial_horizontal_circle_acc (its comment gives the
# kinematics): the arm's plane is x-z and the base holds y, so the x and z of the helix are the arm's,
# its y is nobody's, and the error reaches the helix's y extent D = 0.15 m. The claim is Fig 12's,
# written before running and expected to fail by that margin.
name: spatial_helix_acc
description: "3-D path: a helix (D = 0.15 m, 2 turns, 0.1 m rise) of the end-effector, acceleration-level CLIK, K_P = 100, K_D = 20, the 2-link arm on the spatial octocopter, all disturbances in three axes"
claim:
  text: "Fig 12's claim on a helix: max error below 4 mm"
  max_error: 0.004                # [m] on the path and in the hold
  note: >-
    Expected to fail before it was run: the planar arm has no y authority and the base holds its
    y, so the error reaches the helix's y extent, D = 0.15 m.
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [-0.12941, -0.49902]
trajectory:
  shape: helix
  diameter: 0.15
  center_angle: 1.5707963267948966
  turns: 2.0
  rise: 0.1                        # [m]: the arm reaches it (the start's 0.5 m reach has room upward)
  t_path: 8.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true}
noise: {enabled: true}
model_error: {mode: max}
