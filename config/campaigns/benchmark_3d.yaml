# Issue 25's benchmark, tracking: every spatial task scenario, each judged by its own claim (the frozen
# pass/fail criteria, written in the scenario files before any campaign was run), under every algorithm
# and baseline of uam_clik.algorithms and both base controllers (pid.controller: spatial_pid, the
# paper's PID in space; se3, the geometric controller), over 200 realizations of wind, noise and model error.
# The hexarotor's four (the 6-DOF arm: the 3-D paths with y authority) came after the N = 2 run of
# docs/benchmark_3d.md. spatial_fig08_vel and spatial_fig09_vel_3dof are left out: they are spatial_fig12_acc's and
# spatial_fig13_acc_3dof's tasks with the velocity level, which the grid runs anyway.
# The algorithms x base controllers grid is not listed here: tools/benchmark_3d.py adds it from where
# the names live (uam_clik.params.ALGORITHMS, tools/benchmark_3d.py's BASE_CONTROLLERS checked against
# uam_sim.control.registry), sets the realizations (--realizations, 200 the frozen target), runs it
# (and benchmark_3d_push.yaml) and writes docs/benchmark_3d.md.
name: benchmark_3d
description: "The spatial tasks under every algorithm and both base controllers, each judged by its scenario's frozen claim"
scenarios: [spatial_fig12_acc, spatial_fig13_acc_3dof, spatial_hover, spatial_horizontal_circle_acc,
            spatial_helix_acc, spatial_lemniscate_acc, spatial_wind_light_acc, spatial_wind_moderate_acc,
            spatial_hexarotor_hover, spatial_hexarotor_horizontal_circle_acc, spatial_hexarotor_helix_acc,
            spatial_hexarotor_lemniscate_acc]
seed: 2026
realizations: 200
