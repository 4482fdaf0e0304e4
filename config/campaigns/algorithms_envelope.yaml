# The impulse peak at which each algorithm and baseline fails, pushed toward -x as in the paper,
# with and without the base position loop (docs/controllers.md). Settings of impulse_envelope.yaml.
name: algorithms_envelope
description: "Impulse peak toward -x at which each algorithm fails, with and without the base position loop"
scenarios: [fig10_vel_impulse]
seed: 2026
realizations: 4
points:
  - {trajectory.t_path: 2.0, trajectory.t_post: 6.0, impulses.0.start: 2.0, model_error.mode: sampled}
grid:
  clik.algorithm: [velocity, acceleration, fixed_base, frozen]
  pid.control_x: [false, true]
bisect: {key: impulses.0.peak, low: 0.0, high: 128.0, tolerance: 0.5}
