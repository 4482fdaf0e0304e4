# What the base position loop (pid.control_x, not in the paper) buys: the impulse peak at which
# each algorithm fails, with and without it, pushed toward -x (the paper's direction) and +x.
# As in impulse_envelope.yaml: no wind or noise, model error sampled, the impulse at the end of
# a 2 s line, 8 s runs.
name: base_control
description: "Impulse peak at which each algorithm fails, with and without the base position loop"
scenarios: [fig10_vel_impulse, fig14_acc_impulse]
seed: 2026
realizations: 6
points:
  - {trajectory.t_path: 2.0, trajectory.t_post: 6.0, impulses.0.start: 2.0, model_error.mode: sampled}
grid:
  pid.control_x: [false, true]
  impulses.0.direction: [3.141592653589793, 0.0]
bisect: {key: impulses.0.peak, low: 0.0, high: 128.0, tolerance: 0.5}
compare:
  - [fig10_vel_impulse, fig14_acc_impulse]
