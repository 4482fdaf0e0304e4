# The disturbance-rejection envelope: for each algorithm, the impulse peak at which the run
# fails (arm singular or base diverged), by bisection per realization, in 8 directions. As in
# the paper's impulse runs (Sec 5), the impulse is the only unknown force (no wind, no noise);
# the realizations draw the model error within Table 5's ranges. The line is run in 2 s and
# the impulse comes at its end, so one run is 8 s.
name: impulse_envelope
description: "Impulse peak at which each algorithm fails, against the direction of the push; model error sampled within Table 5"
scenarios: [fig10_vel_impulse, fig14_acc_impulse]
seed: 2026
realizations: 12
points:
  - {trajectory.t_path: 2.0, trajectory.t_post: 6.0, impulses.0.start: 2.0, model_error.mode: sampled}
grid:
  impulses.0.direction: [0.0, 0.7853981633974483, 1.5707963267948966, 2.356194490309662,
                         3.141592653589793, -2.356194490309662, -1.5707963267948966, -0.7853981633974483]
bisect: {key: impulses.0.peak, low: 0.0, high: 64.0, tolerance: 0.5}
compare:
  - [fig10_vel_impulse, fig14_acc_impulse]
