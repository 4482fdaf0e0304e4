# Issue 25's 3-D paths: the end-effector on a horizontal circle (the x-y plane through its start) on the
# spatial octocopter with the paper's 2-link arm, every disturbance of spatial_fig12_acc. The task is
# the end-effector's (x, y, z), the paper's carried to space. Kinematics, checked before running: the
# arm's joints turn about -y, so its Jacobian's y row is zero at every posture, and the momentum coupling
# of an arm moving in the x-z plane pushes the base in that plane only; the Generalized Jacobian's y row
# is zero too. The 3-link arm does no better (its joints are about -y as well); the hexarotor's 6-DOF
# arm, whose waist turns about z, flies the same path in spatial_hexarotor_horizontal_circle_acc.yaml
# (a vehicle file, named after this claim was written). So y is the base's, and the spatial PID holds the
# base's y at its start: the CLIK tracks x and z and the y error is the path's own y, up to D = 0.15 m.
# The claim is the paper's (Fig 12's 4 mm) carried to the new path, written before running and
# expected to fail by that margin: the benchmark's record of what does not generalize from the plane.
name: spatial_horizontal_circle_acc
description: "3-D path: a horizontal circle (D = 0.15 m, x-y plane) of the end-effector, acceleration-level CLIK, K_P = 100, K_D = 20, the 2-link arm on the spatial octocopter, all disturbances in three axes"
claim:
  text: "Fig 12's claim on a horizontal circle: max error below 4 mm"
  max_error: 0.004                # [m] on the path and in the hold
  note: >-
    Expected to fail before it was run: the planar arm has no y authority (a zero y row of its
    Jacobian and of the Generalized Jacobian), and the base holds its y, so the error reaches the
    circle's y extent, D = 0.15 m, at the far side.
seed: 1
dt: 0.001
plant: {model: spatial}
pid: {control_x: true}            # x and y held at the start
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
initial:
  ee_start: [-0.12941, -0.49902]   # (x, z); y = 0, the arm's plane
trajectory:
  shape: horizontal_circle
  diameter: 0.15
  center_angle: 1.5707963267948966 # the centre toward +y: the circle spans y in [0, D]
  t_path: 7.0
  t_post: 1.0
  profile: quintic
wind: {enabled: true}
noise: {enabled: true}
model_error: {mode: max}
