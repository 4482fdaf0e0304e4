"""The unit and meaning of every scenario-section parameter a node declares: one table, by flat
parameter name (uam_sim.params.flat_parameters: `plant.uav.mass`, `clik.kp`, ...).

It is the text of the nodes' ParameterDescriptors (uam_sim.nodes.parameters.declare_section); their
ranges are not here but the dataclasses' own checks (uam_sim.params.allowed_range), and their
defaults the dataclasses'. A unit names what the numbers are in; for text and flags it names
the kind of value ('name', 'true/false'); '1' is dimensionless. A test holds the table to the
dataclasses' fields, both ways.
"""

from __future__ import annotations

# name: (unit, meaning)
SECTION_DOCS: dict[str, tuple[str, str]] = {
    # plant: uam_sim.params.UamParams (docs/model.md, Table 2)
    'plant.model': ('name', 'the plant model, a name of uam_sim.models.registry'),
    'plant.uav.mass': ('kg', 'm_B, the mass of the base'),
    'plant.uav.inertia': ('kg m^2', 'I_B, the inertia of the base about its CoG'),
    'plant.uav.joint_offset': ('m', '(x_o, z_o), joint 1 in the body frame'),
    'plant.arm.masses': ('kg', 'm_i, the mass of each link'),
    'plant.arm.inertias': ('kg m^2', 'I_Gi, the inertia of each link about its CoG'),
    'plant.arm.lengths': ('m', 'l_i, the length of each link'),
    'plant.arm.com_distances': ('m', 'a_i, joint i to the CoG of link i, at most l_i'),
    'plant.gravity': ('m/s^2', 'g, acting along -z'),
    'plant.joint_limits.position': ('rad', '(lower, upper) of each relative joint angle as 2n numbers; '
                                    'empty: no limit'),
    'plant.joint_limits.velocity': ('rad/s', 'the limit of |q_dot_i| of each joint; empty: no limit'),
    'plant.joint_limits.acceleration': ('rad/s^2', 'the limit of |q_ddot_i| of each joint; empty: no limit'),
    'plant.joint_limits.torque': ('N m', 'the limit of |tau_i| of each joint; empty: no limit'),
    'plant.vehicle': ('file', 'a vehicle file (a name of config/plants/ or a path) in place of plant.uav, '
                      'plant.arm and plant.gravity, for plant.model: spatial; empty: none'),
    # initial: uam_sim.models.start.InitialParams (docs/controllers.md)
    'initial.ee_start': ('m', 'the end-effector at t = 0, the start of the path: (x, z), or (x, y, z) in space'),
    'initial.base_pose': ('m, rad', 'the base at t = 0: (x, z, pitch), or (x, y, z, roll, pitch, yaw) in space'),
    'initial.q': ('rad', 'the joint angles at t = 0; empty: solved for initial.ee_start with the CoGs aligned'),
    # wind: uam_sim.params.WindParams (Eqs 29-36, Table 3)
    'wind.enabled': ('true/false', 'whether the gusts act on the base'),
    'wind.model': ('name', 'the wind model, a name of uam_sim.disturbances.registry'),
    'wind.n_sines': ('1', 'n of Eq 30, the sines of the gust sum'),
    'wind.omega_min': ('rad/s', 'the lowest gust frequency of Eq 30'),
    'wind.omega_max': ('rad/s', 'the highest gust frequency of Eq 30, above wind.omega_min'),
    'wind.altitude': ('m', 'z of Eq 33, the altitude of the gust scales'),
    'wind.w20_knots': ('kt', 'the wind speed at 20 ft (Eq 33)'),
    'wind.static_wind': ('m/s', 'w_0 of Eq 29, the steady wind (horizontal, vertical)'),
    'wind.air_factor': ('kg/m^3', 'A of Eq 34, the air density factor of the drag'),
    'wind.cylinder_radius': ('m', 'r, the radius of the cylinder the base is modelled as'),
    'wind.cylinder_height': ('m', 'h, the height of that cylinder'),
    'wind.alpha': ('1', 'the fill factor of the base area (Eq 35)'),
    'wind.beta': ('1', 'the fill factor of the lateral area (Eq 36)'),
    'wind.airspeed_min': ('m/s', 'V_min, the least frozen-turbulence airspeed of wind.model mil_f_8785c'),
    # noise: uam_sim.params.NoiseParams (Table 4)
    'noise.enabled': ('true/false', 'whether the base measurement is noisy'),
    'noise.position': ('m', 'the standard deviation of the measured base position'),
    'noise.velocity': ('m/s', 'the standard deviation of the measured base velocity'),
    'noise.angle': ('rad', 'the standard deviation of the measured base pitch'),
    'noise.angular_rate': ('rad/s', 'the standard deviation of the measured base pitch rate'),
    'noise.gyro_bias_walk': ('rad/s/sqrt(s)', 'the random walk of the measured angular rates\' bias (0: none)'),
    'noise.accel_bias_walk': ('m/s^2/sqrt(s)', 'the random walk of the acceleration bias the measured velocity '
                              'integrates (0: none)'),
    # model_error: uam_sim.params.ModelErrorParams (Table 5)
    'model_error.mode': ('name', "how the controller's model errs: max, sampled or none "
                         '(uam_sim.params.ModelErrorParams.MODES)'),
    'model_error.uav_mass': ('1', "the relative error of the base mass in the controller's model"),
    'model_error.link_mass': ('1', "the relative error of the link masses in the controller's model"),
    'model_error.uav_inertia': ('1', "the relative error of the base inertia in the controller's model"),
    'model_error.link_inertia': ('1', "the relative error of the link inertias in the controller's model"),
    'model_error.inertia_axes': ('rad', "the turn of the base inertia's principal axes in the controller's model "
                                 '(a full 3x3 error; spatial model only); 0: none'),
    # pid: uam_sim.control.pid_hover.PidGains (Eq 2, Table 1)
    'pid.kp_z': ('N/m', 'k_Pz, the proportional gain of the altitude loop'),
    'pid.kd_z': ('N s/m', 'k_Dz, the derivative gain of the altitude loop'),
    'pid.ki_z': ('N/(m s)', 'k_Iz, the integral gain of the altitude loop'),
    'pid.kp_pitch': ('N m/rad', 'k_Pphi, the proportional gain of the pitch loop'),
    'pid.kd_pitch': ('N m s/rad', 'k_Dphi, the derivative gain of the pitch loop'),
    'pid.ki_pitch': ('N m/(rad s)', 'k_Iphi, the integral gain of the pitch loop'),
    'pid.kp_roll': ('N m/rad', 'the proportional gain of the roll loop (the spatial base)'),
    'pid.kd_roll': ('N m s/rad', 'the derivative gain of the roll loop (the spatial base)'),
    'pid.ki_roll': ('N m/(rad s)', 'the integral gain of the roll loop (the spatial base)'),
    'pid.kp_yaw': ('N m/rad', 'the proportional gain of the yaw loop (the spatial base)'),
    'pid.kd_yaw': ('N m s/rad', 'the derivative gain of the yaw loop (the spatial base)'),
    'pid.ki_yaw': ('N m/(rad s)', 'the integral gain of the yaw loop (the spatial base)'),
    'pid.controller': ('name', "the base controller, a name of uam_sim.control.registry (empty: the model's own)"),
    'pid.se3_position': ('N/m', 'k_x, the position gain of the geometric controller (se3)'),
    'pid.se3_velocity': ('N s/m', 'k_v, the velocity gain of the geometric controller (se3)'),
    'pid.se3_attitude': ('N m/rad', 'k_R, the attitude gain of the geometric controller on roll and pitch '
                         '(twice on yaw)'),
    'pid.se3_rate': ('N m s/rad', 'k_Omega, the body-rate gain of the geometric controller (twice on yaw)'),
    'pid.control_x': ('true/false', 'whether an outer loop holds the base x (and y in space) through the tilt '
                      '(not in the paper)'),
    'pid.kp_x': ('rad/m', 'k_Px, the tilt asked per metre of x error'),
    'pid.kd_x': ('rad s/m', 'k_Dx, the tilt asked per m/s of x velocity'),
    'pid.max_tilt': ('rad', 'the largest pitch offset the x loop asks for'),
    # clik: uam_clik.params.ClikParams (docs/controllers.md)
    'clik.algorithm': ('name', 'the CLIK algorithm, a name of uam_clik.params.ALGORITHMS'),
    'clik.kp': ('1/s or 1/s^2', 'K_P = kp I: 1/s at the velocity level, 1/s^2 at the acceleration level'),
    'clik.kd': ('1/s', 'K_D = kd I, the acceleration level only'),
    'clik.gravity_masses': ('name', 'the masses of the known gravity force (Eqs 15, 16), true or model'),
    'clik.base_velocity': ('name', 'the base velocity of the acceleration level: measured, or momentum (Eq 26)'),
    'clik.momentum_gain': ('1/s', 'the pull of the propagated momentum toward Eq 6; 0 is pure propagation'),
    'clik.singular_threshold': ('1', "the arm is singular below this share of (L/2)^2 in its manipulability"),
    'clik.damping': ('1', 'lambda of the damped least squares'),
    'clik.null_space': ('name', 'the secondary task of a redundant arm, a name of uam_clik.kernels.NULL_SPACE'),
    'clik.null_space_gain': ('rad/s per m^2/rad; rad^2/s for joint_limits', 'k of the secondary task q_dot_0 = k grad'),
    'clik.respect_limits': ('true/false', 'whether the commands are kept inside plant.joint_limits'),
    'clik.task_axes': ('names', "the end-effector coordinates tracked, of the model's world axes (empty: all)"),
    # trajectory: uam_clik.trajectory.TrajectoryParams (docs/controllers.md)
    'trajectory.shape': ('name', 'the path, a name of uam_clik.trajectory.SHAPES'),
    'trajectory.t_path': ('s', 'the time the path takes'),
    'trajectory.t_post': ('s', 'the time the end of the path is held after it'),
    'trajectory.profile': ('name', 'the time law along the path, a name of uam_clik.trajectory.PROFILES'),
    'trajectory.diameter': ('m', 'the diameter of a circle, a horizontal circle or a helix'),
    'trajectory.center_angle': ('rad', 'the direction from the start to the centre of a circle (from +x toward +z; '
                                'of a horizontal circle or helix from +x toward +y)'),
    'trajectory.clockwise': ('true/false', 'the sense of travel of a circle, a horizontal circle or a helix'),
    'trajectory.turns': ('1', 'the turns of a helix about its vertical axis'),
    'trajectory.rise': ('m', 'the height a helix climbs over the path (negative: it descends)'),
    'trajectory.width': ('m', 'the extent of a lemniscate along x, from lobe to lobe'),
    'trajectory.length': ('m', 'the length of a line'),
    'trajectory.line_angle': ('rad', 'the direction of travel of a line (0: +x)'),
    'trajectory.waypoints': ('m', 'the waypoints (dx, dz) from the start, flat: dx_1, dz_1, dx_2, dz_2, ...'),
    # impulses: uam_sim.disturbances.impulse.Impulse, one entry per impulse (docs/model.md)
    'impulses.start': ('s', 'the time each impulse starts'),
    'impulses.duration': ('s', 'how long each impulse lasts, at least one step'),
    'impulses.peak': ('N', 'the peak force of each impulse on the end-effector'),
    'impulses.direction': ('rad', 'the direction of each force in its vertical plane (pi: toward -x at heading 0)'),
    'impulses.heading': ('rad', 'the vertical plane of each force about z (0: the x-z plane)'),
    'impulses.profile': ('name', 'the profile of each impulse, a name of uam_sim.disturbances.impulse.PROFILES '
                         '(default triangular)'),
}
