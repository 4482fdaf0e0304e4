# Issue 25's benchmark, pushes: Fig 14's 12 N push at the end of the x-z circle toward +-x, +-y, +-z
# (impulses.0.heading: the push's vertical plane about z; impulses.0.direction: in that plane, from its
# horizontal toward +z), judged by spatial_push_acc's frozen claim (under 0.1 mm within 2 s), under every
# algorithm and both base controllers, the model error drawn per realization.
# The algorithms x base controllers grid is not listed here: tools/benchmark_3d.py adds it from where
# the names live (uam_clik.params.ALGORITHMS, tools/benchmark_3d.py's BASE_CONTROLLERS checked against
# uam_sim.control.registry), sets the realizations (--realizations, 200 the frozen target), runs it
# with benchmark_3d.yaml and writes docs/benchmark_3d.md.
name: benchmark_3d_push
description: "A 12 N push toward +-x, +-y, +-z at the end of the x-z circle, every algorithm, both base controllers"
scenarios: [spatial_push_acc]
seed: 2026
realizations: 200
points:
  - {impulses.0.heading: 0.0, impulses.0.direction: 0.0}                                   # +x
  - {impulses.0.heading: 0.0, impulses.0.direction: 3.141592653589793}                     # -x
  - {impulses.0.heading: 1.5707963267948966, impulses.0.direction: 0.0}                    # +y
  - {impulses.0.heading: 1.5707963267948966, impulses.0.direction: 3.141592653589793}      # -y
  - {impulses.0.heading: 0.0, impulses.0.direction: 1.5707963267948966}                    # +z
  - {impulses.0.heading: 0.0, impulses.0.direction: -1.5707963267948966}                   # -z
