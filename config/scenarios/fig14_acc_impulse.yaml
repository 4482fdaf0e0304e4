# Fig 14: acceleration-level CLIK, K_P = 100, K_D = 20, 12 N impulse after a horizontal line
name: fig14_acc_impulse
description: "Fig 14: acceleration-level CLIK, K_P = 100, K_D = 20, 12 N impulse after a horizontal line"
claim:
  text: "error below 0.1 mm 0.3 s after the impulse"
  settles_within: 0.3             # [s] under 0.1 mm after the impulse
  settling_slack: 1.2             # up to 20 % later still counts
  note: >-
    The acceleration level measures the base velocity, so it recovers; its K_P = 100, K_D = 20
    closed loop (a double pole at 10 rad/s) decays like (1 + 10 t) e^(-10 t), which from a peak of
    centimetres needs about a second to reach 0.1 mm, not 0.3 s.
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: acceleration, kp: 100.0, kd: 20.0}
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
