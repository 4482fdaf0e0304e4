# A handful of short runs: what CI runs to check the campaign machinery end to end.
name: smoke
description: "Two algorithms on the same four realizations, with wind and noise, 1 s of the Fig 8/12 circle"
scenarios: [fig08_vel, fig12_acc]
seed: 7
realizations: 4
points:
  - {trajectory.t_path: 0.8, trajectory.t_post: 0.2}
compare:
  - [fig08_vel, fig12_acc]
