# The distribution of the failure threshold of the paper's push (-x, Sec 5) over realizations of the
# wind, the noise and the model error (docs/campaigns.md, "Studies"): per realization and algorithm,
# the smallest impulse peak at which the run fails, by bisection, the searches of a task side by side
# in the batched engine. The line in 2 s and the push at its end, as in impulse_envelope.yaml, but
# with every disturbance on. 1,000 realizations, as the question asks (docs/campaigns.md: about 30 min on 2 cores).
name: push_threshold
description: "Failure threshold of the -x push per realization (wind, noise, model error sampled), both algorithms"
scenarios: [fig10_vel_impulse, fig14_acc_impulse]
seed: 2029
realizations: 1000
points:
  - {trajectory.t_path: 2.0, trajectory.t_post: 6.0, impulses.0.start: 2.0, impulses.0.direction: 3.141592653589793,
     model_error.mode: sampled, wind.enabled: true, noise.enabled: true}
bisect: {key: impulses.0.peak, low: 0.0, high: 64.0, tolerance: 0.5}
compare:
  - [fig10_vel_impulse, fig14_acc_impulse]
