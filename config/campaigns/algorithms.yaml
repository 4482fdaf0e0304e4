# Every algorithm and baseline on the paper's circle (Fig 8 setting: wind, noise, model error at its
# maximum) and its 12 N impulse (Fig 10 setting), on the same realizations (docs/controllers.md).
# The gains are the scenario's: K_P = 100 (and K_D = 20 for the acceleration level).
name: algorithms
description: "The paper's algorithms, the fixed-base baseline and the frozen arm, on the circle and the impulse"
scenarios: [fig08_vel, fig10_vel_impulse]
seed: 2026
realizations: 20
grid:
  clik.algorithm: [velocity, acceleration, fixed_base, frozen]
