# The plant and its disturbances: the paper's Tables 2-5 (docs/model.md).
# Every key is optional; an unknown key is an error.
plant:
  gravity: 9.81              # [m/s^2]
  uav:
    mass: 4.2                # m_B [kg]
    inertia: 0.4097          # I_B [kg m^2]
    joint_offset: [0.0, -0.1]  # (x_o, z_o) of joint 1 in the body frame [m]
  arm:                       # one entry per link; the 3-DOF arm adds an identical link
    masses: [0.3, 0.3]       # [kg]
    inertias: [0.0016, 0.0016]  # about the link CoG [kg m^2]
    lengths: [0.25, 0.25]    # [m]
    com_distances: [0.125, 0.125]  # joint i to the CoG of link i [m]
  joint_limits:              # none by default (docs/model.md, "Joint limits"); per joint, or one for all:
    position: []             # [[lower, upper], ...] [rad], e.g. [[-3.1416, 0.0], [-2.97, 2.97]]
    velocity: []             # [rad/s], e.g. 5.55 (DYNAMIXEL XM540-W150 at 12 V)
    acceleration: []         # [rad/s^2], e.g. 100
    torque: []               # [N m], e.g. 7.3
wind:                        # Dryden sum of sines, Eqs 29-36, Table 3
  enabled: true
  n_sines: 40
  omega_min: 0.1             # [rad/s]
  omega_max: 1.5             # [rad/s]
  altitude: 3.0              # [m]
  w20_knots: 15.0
  static_wind: [0.0, 0.0]    # w_0 (horizontal, vertical) [m/s]; the paper drops it
  air_factor: 0.61           # A [kg/m^3]
  cylinder_radius: 0.454     # [m]
  cylinder_height: 0.175     # [m]
  alpha: 0.2736
  beta: 0.2768
noise:                       # Table 4, standard deviations
  enabled: true
  position: 0.005            # [m]
  velocity: 0.005            # [m/s]
  angle: 0.001               # [rad]
  angular_rate: 0.005        # [rad/s]
model_error:                 # Table 5: the controller's inertial parameters
  mode: max                  # max | sampled | none
  uav_mass: 0.15
  link_mass: 0.02
  uav_inertia: 0.15
  link_inertia: 0.05
