# Issue 25's benchmark, the push envelope over directions in space: per realization, the peak of the
# push on the end-effector at which the run fails (arm singular or base diverged), by bisection, toward
# 14 directions over the sphere: the six axes (+-x, +-y, +-z) and the eight diagonals (+-1, +-1, +-1)/sqrt 3.
# impulses.0.heading is the direction's azimuth about z, impulses.0.direction its elevation from the
# horizontal (atan(1 / sqrt 2) = 0.6155 rad for a diagonal). spatial_push_acc's vehicle, path and model
# error, as benchmark_3d_push.yaml; as in the planar impulse_envelope.yaml the circle is run in 2 s and the
# push comes at its end, here with 3 s after it to fail in (a run of 5 s): the grid's single values, which
# apply at every point.
# The algorithms x base controllers grid is tools/benchmark_3d.py's, as for the other specs.
name: benchmark_3d_envelope
description: "The push peak at which the run fails, toward 14 directions over the sphere, every algorithm, both base controllers"
scenarios: [spatial_push_acc]
seed: 2026
realizations: 200
points:
  - {impulses.0.heading: 0.0, impulses.0.direction: 0.0}                                   # +x
  - {impulses.0.heading: 3.141592653589793, impulses.0.direction: 0.0}                     # -x
  - {impulses.0.heading: 1.5707963267948966, impulses.0.direction: 0.0}                    # +y
  - {impulses.0.heading: -1.5707963267948966, impulses.0.direction: 0.0}                   # -y
  - {impulses.0.heading: 0.0, impulses.0.direction: 1.5707963267948966}                    # +z
  - {impulses.0.heading: 0.0, impulses.0.direction: -1.5707963267948966}                   # -z
  - {impulses.0.heading: 0.7853981633974483, impulses.0.direction: 0.6154797086703873}     # (+1, +1, +1)
  - {impulses.0.heading: 2.356194490309662, impulses.0.direction: 0.6154797086703873}      # (-1, +1, +1)
  - {impulses.0.heading: -2.356194490309662, impulses.0.direction: 0.6154797086703873}     # (-1, -1, +1)
  - {impulses.0.heading: -0.7853981633974483, impulses.0.direction: 0.6154797086703873}    # (+1, -1, +1)
  - {impulses.0.heading: 0.7853981633974483, impulses.0.direction: -0.6154797086703873}    # (+1, +1, -1)
  - {impulses.0.heading: 2.356194490309662, impulses.0.direction: -0.6154797086703873}     # (-1, +1, -1)
  - {impulses.0.heading: -2.356194490309662, impulses.0.direction: -0.6154797086703873}    # (-1, -1, -1)
  - {impulses.0.heading: -0.7853981633974483, impulses.0.direction: -0.6154797086703873}   # (+1, -1, -1)
grid:
  trajectory.t_path: [2.0]
  trajectory.t_post: [3.0]
  impulses.0.start: [2.0]
bisect: {key: impulses.0.peak, low: 0.0, high: 64.0, tolerance: 1.0}
