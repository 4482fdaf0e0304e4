# A hexarotor of the Tarot T960 class carrying a 6-DOF arm of the WidowX 250 s class under it
# (docs/spatial_model.md, "Reference vehicles"): the kind the paper's authors fly in their ROS 2
# packages. uam_sim.models.spatial.vehicle.load_vehicle reads it.
#
# Base. Mass: 5.0 kg all up without the arm's moving links (airframe, motors, 6S 10,000 mAh
# battery, autopilot and the arm's fixed base plate of 0.54 kg): a published T960 Hexa-X build with
# T-Motor MN5009 400 kV motors and 16-17" propellers weighs about 5 kg (ArduPilot forum, "T960 Hexa
# engine #4 (C) failure", 2025). Inertia: estimated, not measured, from a layout of point masses and
# a box: six motors with propellers (0.2 kg each) at the 0.48 m arm radius, the arm's base plate
# 0.14 m below the CoG, the remaining 4.26 kg a 0.3 x 0.3 x 0.15 m box:
#   I_xx = I_yy = 6 (0.2) (0.48^2 / 2) + 0.54 (0.14^2) + 4.26 (0.3^2 + 0.15^2) / 12 = 0.189 kg m^2
#   I_zz        = 6 (0.2) (0.48^2)     + 4.26 (0.3^2 + 0.3^2) / 12                 = 0.340 kg m^2
mass: 5.0
inertia:
  - [0.189, 0.0, 0.0]
  - [0.0, 0.189, 0.0]
  - [0.0, 0.0, 0.340]
gravity: 9.81
actuation: wrench
# Rotors: the T960's 960 mm wheelbase (radius 0.48 m), Hexa-X (30 deg + k 60 deg from +x), spins
# alternating; f_max 30 N (an MN5009 with a 17" propeller on 6S gives about 3 kgf at full throttle,
# T-Motor's data), k_f for that thrust near 6000 rpm, k_m / k_f = 0.02 m (a 17" propeller's class).
rotors:
  - {position: [0.41569219381653055, 0.24, 0.0], axis: [0.0, 0.0, 1.0], spin: 1, thrust_coefficient: 8.0e-5, drag_coefficient: 1.6e-6, f_max: 30.0, time_constant: 0.0}    # 30 deg
  - {position: [0.0, 0.48, 0.0], axis: [0.0, 0.0, 1.0], spin: -1, thrust_coefficient: 8.0e-5, drag_coefficient: 1.6e-6, f_max: 30.0, time_constant: 0.0}                   # 90 deg
  - {position: [-0.41569219381653055, 0.24, 0.0], axis: [0.0, 0.0, 1.0], spin: 1, thrust_coefficient: 8.0e-5, drag_coefficient: 1.6e-6, f_max: 30.0, time_constant: 0.0}   # 150 deg
  - {position: [-0.41569219381653055, -0.24, 0.0], axis: [0.0, 0.0, 1.0], spin: -1, thrust_coefficient: 8.0e-5, drag_coefficient: 1.6e-6, f_max: 30.0, time_constant: 0.0}  # 210 deg
  - {position: [0.0, -0.48, 0.0], axis: [0.0, 0.0, 1.0], spin: 1, thrust_coefficient: 8.0e-5, drag_coefficient: 1.6e-6, f_max: 30.0, time_constant: 0.0}                   # 270 deg
  - {position: [0.41569219381653055, -0.24, 0.0], axis: [0.0, 0.0, 1.0], spin: -1, thrust_coefficient: 8.0e-5, drag_coefficient: 1.6e-6, f_max: 30.0, time_constant: 0.0}   # 330 deg
# Arm: the WidowX 250 s (Trossen Robotics) as the MuJoCo Menagerie describes it
# (google-deepmind/mujoco_menagerie, trossen_wx250s/wx250s.xml, BSD-3-Clause): each joint at its
# body's position in its parent, its axis, its link's mass, CoG and inertia (the Menagerie's
# principal moments turned by its quaternion into the link frame: I = R diag(I_1, I_2, I_3) R^T),
# its range. The arm's base plate is fixed to the vehicle (its mass in the base's, above); the two
# fingers (16 g each, prismatic) are left out, the gripper held open. Mounted 0.12 m below the base
# CoG, upside down (turned by pi about x), so it hangs below the vehicle with its x forward.
arm:
  mount_xyz: [0.0, 0.0, -0.12]
  mount_rpy: [3.141592653589793, 0.0, 0.0]
  ee: [0.108, 0.0, 0.0]        # between the fingertips: the fingers' base 0.066 m out plus their 0.042 m contact point
  joints:
    - name: waist
      xyz: [0.0, 0.0, 0.072]
      axis: [0.0, 0.0, 1.0]
      mass: 0.480879
      cog: [2.23482e-05, 4.14609e-05, 0.0066287]
      inertia: [[0.000379, 2.20179e-09, -3.56042e-07], [2.20179e-09, 0.0005557, 1.22453e-06], [-3.56042e-07, 1.22453e-06, 0.0005889]]
      lower: -3.14158
      upper: 3.14158
    - name: shoulder
      xyz: [0.0, 0.0, 0.03865]
      axis: [0.0, 1.0, 0.0]
      mass: 0.430811
      cog: [0.0171605, 2.725e-07, 0.191323]
      inertia: [[0.003463, 0.0, 0.0], [0.0, 0.003587, 0.000427199], [0.0, 0.000427199, 0.0004566]]
      lower: -1.88496
      upper: 1.98968
    - name: elbow
      xyz: [0.04975, 0.0, 0.25]
      axis: [0.0, 1.0, 0.0]
      mass: 0.234589
      cog: [0.107963, 0.000115876, 0.0]
      inertia: [[3.971e-05, 2.3528e-06, 0.0], [2.3528e-06, 0.0008878, 0.0], [0.0, 0.0, 0.000888]]
      lower: -2.14675
      upper: 1.6057
    - name: forearm_roll
      xyz: [0.175, 0.0, 0.0]
      axis: [1.0, 0.0, 0.0]
      mass: 0.220991
      cog: [0.0374395, 0.00522252, 0.0]
      inertia: [[6.369e-05, -2.29201e-05, 0.0], [-2.29201e-05, 0.0001677, 0.0], [0.0, 0.0, 0.0001834]]
      lower: -3.14158
      upper: 3.14158
    - name: wrist_angle
      xyz: [0.075, 0.0, 0.0]
      axis: [0.0, 1.0, 0.0]
      mass: 0.084957
      cog: [0.04236, -1.0663e-05, 0.010577]
      inertia: [[3.082e-05, 1.90997e-08, 2.29874e-09], [1.90997e-08, 2.822e-05, 2.54807e-06], [2.29874e-09, 2.54807e-06, 3.152e-05]]
      lower: -1.74533
      upper: 2.14675
    - name: wrist_rotate
      xyz: [0.065, 0.0, 0.0]
      axis: [1.0, 0.0, 0.0]
      mass: 0.110084
      cog: [0.0325296, 4.2061e-07, 0.0090959]
      inertia: [[0.003034, -1.11812e-09, 5.64287e-06], [-1.11812e-09, 0.00307552, -9.54946e-07], [5.64287e-06, -9.54946e-07, 0.00307285]]
      lower: -3.14158
      upper: 3.14158
