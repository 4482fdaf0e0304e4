# Fig 10: velocity-level CLIK, K_P = 100, 12 N impulse after a horizontal line
name: fig10_vel_impulse
description: "Fig 10: velocity-level CLIK, K_P = 100, 12 N impulse after a horizontal line"
claim: "error settles under 0.1 mm about 7 s after the impulse"
seed: 1            # the same wind and noise realization in every paper scenario (Sec 5)
dt: 0.001
clik: {algorithm: velocity, kp: 100.0}
trajectory:
  shape: line
  start: [-0.12941, -0.49902]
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
