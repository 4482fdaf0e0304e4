# The paper's octocopter with its 2-link arm in the base's x-z plane (docs/spatial_model.md,
# "Reference vehicle"): uam_sim.models.spatial.params.load_vehicle reads it; it equals
# SpatialParams.from_planar(UamParams()), the planar plant's defaults as a spatial vehicle.
mass: 4.2                      # m_B [kg] (paper Table 2)
inertia:                       # about the base CoG, base axes [kg m^2]
  - [0.4097, 0.0, 0.0]         # I_xx: the paper's I_B (Table 2), the octocopter being symmetric
  - [0.0, 0.4097, 0.0]         # I_yy: the paper's I_B, the planar model's axis
  - [0.0, 0.0, 0.8194]         # I_zz = I_xx + I_yy (perpendicular axes: the mass in the rotor plane)
gravity: 9.81                  # [m/s^2]
actuation: wrench              # (thrust, tau_x, tau_y, tau_z) allocated to the rotors; or: rotors
rotors:                        # on a circle of the paper's cylinder radius 0.454 m (Table 3) in the CoG's plane,
                               # X configuration (22.5 deg + k 45 deg from +x), spins alternating,
                               # k_f, k_m of a 12-13 inch propeller class (k_m / k_f = 0.016 m), f_max 15 N each
  - {position: [0.41944130776012417, 0.17373827829375077, 0.0], axis: [0.0, 0.0, 1.0], spin: 1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 22.5 deg
  - {position: [0.1737382782937508, 0.41944130776012417, 0.0], axis: [0.0, 0.0, 1.0], spin: -1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 67.5 deg
  - {position: [-0.17373827829375074, 0.41944130776012417, 0.0], axis: [0.0, 0.0, 1.0], spin: 1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 112.5 deg
  - {position: [-0.41944130776012417, 0.17373827829375083, 0.0], axis: [0.0, 0.0, 1.0], spin: -1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 157.5 deg
  - {position: [-0.4194413077601242, -0.17373827829375071, 0.0], axis: [0.0, 0.0, 1.0], spin: 1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 202.5 deg
  - {position: [-0.17373827829375063, -0.4194413077601242, 0.0], axis: [0.0, 0.0, 1.0], spin: -1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 247.5 deg
  - {position: [0.17373827829375088, -0.4194413077601241, 0.0], axis: [0.0, 0.0, 1.0], spin: 1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 292.5 deg
  - {position: [0.4194413077601242, -0.17373827829375066, 0.0], axis: [0.0, 0.0, 1.0], spin: -1, thrust_coefficient: 1.0e-5, drag_coefficient: 1.6e-7, f_max: 15.0, time_constant: 0.0}   # 337.5 deg
arm:                           # the paper's arm (Table 2): joints about -y (positive from +x toward +z, the
                               # planar angle), link i along its frame's +x, length 0.25 m, CoG at 0.125 m
  mount_xyz: [0.0, 0.0, 0.0]
  mount_rpy: [0.0, 0.0, 0.0]
  ee: [0.25, 0.0, 0.0]         # the tip of link 2
  joints:
    - name: joint_1
      kind: revolute
      xyz: [0.0, 0.0, -0.1]    # (x_o, 0, z_o), the paper's joint offset
      rpy: [0.0, 0.0, 0.0]
      axis: [0.0, -1.0, 0.0]
      mass: 0.3                # m_1 [kg]
      cog: [0.125, 0.0, 0.0]   # a_1 [m]
      inertia:                 # I_G1 = 0.0016 about y and z (a rod's equal moments), a 1 cm tube's m r^2 / 2 about x
        - [1.5e-5, 0.0, 0.0]
        - [0.0, 0.0016, 0.0]
        - [0.0, 0.0, 0.0016]
    - name: joint_2
      kind: revolute
      xyz: [0.25, 0.0, 0.0]    # the tip of link 1
      rpy: [0.0, 0.0, 0.0]
      axis: [0.0, -1.0, 0.0]
      mass: 0.3
      cog: [0.125, 0.0, 0.0]
      inertia:
        - [1.5e-5, 0.0, 0.0]
        - [0.0, 0.0016, 0.0]
        - [0.0, 0.0, 0.0016]
