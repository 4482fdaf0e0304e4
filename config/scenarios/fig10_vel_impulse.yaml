# Fig 10: velocity-level CLIK, K_P = 100, 12 N impulse after a horizontal line
name: fig10_vel_impulse
description: "Fig 10: velocity-level CLIK, K_P = 100, 12 N impulse after a horizontal line"
claim:
  text: "error settles under 0.1 mm about 7 s after the impulse"
  settles_within: 7.0             # [s] under 0.1 mm after the impulse
  settling_slack: 1.2             # up to 20 % later still counts
  note: >-
    Eq 14 propagates known forces only, so the impulse stays in the controller's momentum error for
    good and the P term holds a standing error J_b H_b^-1 dh / K_P; the claim does not follow from
    the equations as printed. With the proposed correction `clik.momentum_gain=5` (not in the
    paper) it settles within about a second.
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: velocity, kp: 100.0}
initial:
  ee_start: [-0.12941, -0.49902]
trajectory:
  shape: line
  length: 0.1
  line_angle: 0.0                # horizontal, toward +x
  t_path: 7.0
  t_post: 10.0                   # long enough to see the settling the paper reports
  profile: quintic
wind: {enabled: false}           # "the only unknown force is the impulse" (Sec 5)
noise: {enabled: false}
model_error: {mode: max}
impulses:
  - {start: 7.0, duration: 0.2, peak: 12.0, direction: 3.141592653589793, profile: triangular}
