rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data:
    run_info: "scenario:\n  name: fig14_acc_impulse\n  description: 'Fig 14: acceleration-level
      CLIK, K_P = 100, K_D = 20, 12 N impulse\n    after a horizontal line'\n  claim:\n\
      \    text: error below 0.1 mm 0.3 s after the impulse\n    note: The acceleration
      level measures the base velocity, so it recovers; its K_P\n      = 100, K_D
      = 20 closed loop (a double pole at 10 rad/s) decays like (1 + 10\n      t) e^(-10
      t), which from a peak of centimetres needs about a second to reach\n      0.1
      mm, not 0.3 s.\n    max_error: null\n    min_fraction_under: null\n    min_error:
      null\n    settles_within: 0.3\n    settling_slack: 1.2\n    larger_than: null\n\
      \    compare_with: null\n  seed: 1\n  dt: 0.001\n  plant:\n    model: planar\n\
      \    uav:\n      mass: 4.2\n      inertia: 0.4097\n      joint_offset:\n   \
      \   - 0.0\n      - -0.1\n    arm:\n      masses:\n      - 0.3\n      - 0.3\n\
      \      inertias:\n      - 0.0016\n      - 0.0016\n      lengths:\n      - 0.25\n\
      \      - 0.25\n      com_distances:\n      - 0.125\n      - 0.125\n    gravity:
      9.81\n    joint_limits:\n      position: []\n      velocity: []\n      acceleration:
      []\n      torque: []\n  wind:\n    enabled: true\n    n_sines: 40\n    omega_min:
      0.1\n    omega_max: 1.5\n    altitude: 3.0\n    w20_knots: 15.0\n    static_wind:\n\
      \    - 0.0\n    - 0.0\n    air_factor: 0.61\n    cylinder_radius: 0.454\n  \
      \  cylinder_height: 0.175\n    alpha: 0.2736\n    beta: 0.2768\n  noise:\n \
      \   enabled: false\n    position: 0.005\n    velocity: 0.005\n    angle: 0.001\n\
      \    angular_rate: 0.005\n  model_error:\n    mode: max\n    uav_mass: 0.15\n\
      \    link_mass: 0.02\n    uav_inertia: 0.15\n    link_inertia: 0.05\n  impulses:\n\
      \  - start: 0.03\n    duration: 0.01\n    peak: 3.0\n    direction: 3.0\n  \
      \  profile: triangular\n  initial:\n    ee_start:\n    - -0.12941\n    - -0.49902\n\
      \    base_pose:\n    - 0.0\n    - 0.0\n    - 0.0\n    q: []\n  pid:\n    kp_z:
      37.0\n    kd_z: 18.0\n    ki_z: 8.0\n    kp_pitch: 40.0\n    kd_pitch: 3.0\n\
      \    ki_pitch: 35.0\n    control_x: false\n    kp_x: 0.2\n    kd_x: 0.3\n  \
      \  max_tilt: 0.3\n  clik:\n    algorithm: acceleration\n    kp: 100.0\n    kd:
      20.0\n    gravity_masses: 'true'\n    base_velocity: measured\n    momentum_gain:
      0.0\n    singular_threshold: 0.05\n    damping: 0.01\n    null_space: none\n\
      \    null_space_gain: 100.0\n    respect_limits: true\n  trajectory:\n    shape:
      line\n    t_path: 0.04\n    t_post: 0.02\n    profile: quintic\n    diameter:
      0.15\n    center_angle: 1.5707963267948966\n    clockwise: false\n    length:
      0.1\n    line_angle: 0.0\ngit_revision: 3e18a15f5168ed9adf552e37dc76beb53de5e544\n\
      node_parameters:\n  recorder:\n    use_sim_time: false\n    dt: 0.001\n    bag_path:
      /tmp/fixture/v1_fig14\n    steps: 60\n    live_port: 0\n  sensor:\n    use_sim_time:
      false\n    dt: 0.001\n    noise_seed: 1454127163\n    noise.enabled: false\n\
      \    noise.position: 0.005\n    noise.velocity: 0.005\n    noise.angle: 0.001\n\
      \    noise.angular_rate: 0.005\n  pid_hover:\n    use_sim_time: false\n    dt:
      0.001\n    plant.model: planar\n    plant.uav.mass: 4.2\n    plant.uav.inertia:
      0.4097\n    plant.uav.joint_offset:\n    - 0.0\n    - -0.1\n    plant.arm.masses:\n\
      \    - 0.3\n    - 0.3\n    plant.arm.inertias:\n    - 0.0016\n    - 0.0016\n\
      \    plant.arm.lengths:\n    - 0.25\n    - 0.25\n    plant.arm.com_distances:\n\
      \    - 0.125\n    - 0.125\n    plant.gravity: 9.81\n    plant.joint_limits.position:
      []\n    plant.joint_limits.velocity: []\n    plant.joint_limits.acceleration:
      []\n    plant.joint_limits.torque: []\n    initial.ee_start:\n    - -0.12941\n\
      \    - -0.49902\n    initial.base_pose:\n    - 0.0\n    - 0.0\n    - 0.0\n \
      \   initial.q:\n    - -1.3089875925099697\n    - -1.1508501928158852\n    pid.kp_z:
      37.0\n    pid.kd_z: 18.0\n    pid.ki_z: 8.0\n    pid.kp_pitch: 40.0\n    pid.kd_pitch:
      3.0\n    pid.ki_pitch: 35.0\n    pid.control_x: false\n    pid.kp_x: 0.2\n \
      \   pid.kd_x: 0.3\n    pid.max_tilt: 0.3\n  clik:\n    use_sim_time: false\n\
      \    dt: 0.001\n    model_error_seed: 2749604155\n    plant.model: planar\n\
      \    plant.uav.mass: 4.2\n    plant.uav.inertia: 0.4097\n    plant.uav.joint_offset:\n\
      \    - 0.0\n    - -0.1\n    plant.arm.masses:\n    - 0.3\n    - 0.3\n    plant.arm.inertias:\n\
      \    - 0.0016\n    - 0.0016\n    plant.arm.lengths:\n    - 0.25\n    - 0.25\n\
      \    plant.arm.com_distances:\n    - 0.125\n    - 0.125\n    plant.gravity:
      9.81\n    plant.joint_limits.position: []\n    plant.joint_limits.velocity:
      []\n    plant.joint_limits.acceleration: []\n    plant.joint_limits.torque:
      []\n    initial.ee_start:\n    - -0.12941\n    - -0.49902\n    initial.base_pose:\n\
      \    - 0.0\n    - 0.0\n    - 0.0\n    initial.q:\n    - -1.3089875925099697\n\
      \    - -1.1508501928158852\n    model_error.mode: max\n    model_error.uav_mass:
      0.15\n    model_error.link_mass: 0.02\n    model_error.uav_inertia: 0.15\n \
      \   model_error.link_inertia: 0.05\n    clik.algorithm: acceleration\n    clik.kp:
      100.0\n    clik.kd: 20.0\n    clik.gravity_masses: 'true'\n    clik.base_velocity:
      measured\n    clik.momentum_gain: 0.0\n    clik.singular_threshold: 0.05\n \
      \   clik.damping: 0.01\n    clik.null_space: none\n    clik.null_space_gain:
      100.0\n    clik.respect_limits: true\n    trajectory.shape: line\n    trajectory.t_path:
      0.04\n    trajectory.t_post: 0.02\n    trajectory.profile: quintic\n    trajectory.diameter:
      0.15\n    trajectory.center_angle: 1.5707963267948966\n    trajectory.clockwise:
      false\n    trajectory.length: 0.1\n    trajectory.line_angle: 0.0\n  plant:\n\
      \    use_sim_time: false\n    dt: 0.001\n    steps: 60\n    wind_seed: 1641411168\n\
      \    command_timeout_s: 10.0\n    impulses.start:\n    - 0.03\n    impulses.duration:\n\
      \    - 0.01\n    impulses.peak:\n    - 3.0\n    impulses.direction:\n    - 3.0\n\
      \    impulses.profile:\n    - triangular\n    plant.model: planar\n    plant.uav.mass:
      4.2\n    plant.uav.inertia: 0.4097\n    plant.uav.joint_offset:\n    - 0.0\n\
      \    - -0.1\n    plant.arm.masses:\n    - 0.3\n    - 0.3\n    plant.arm.inertias:\n\
      \    - 0.0016\n    - 0.0016\n    plant.arm.lengths:\n    - 0.25\n    - 0.25\n\
      \    plant.arm.com_distances:\n    - 0.125\n    - 0.125\n    plant.gravity:
      9.81\n    plant.joint_limits.position: []\n    plant.joint_limits.velocity:
      []\n    plant.joint_limits.acceleration: []\n    plant.joint_limits.torque:
      []\n    initial.ee_start:\n    - -0.12941\n    - -0.49902\n    initial.base_pose:\n\
      \    - 0.0\n    - 0.0\n    - 0.0\n    initial.q:\n    - -1.3089875925099697\n\
      \    - -1.1508501928158852\n    wind.enabled: true\n    wind.n_sines: 40\n \
      \   wind.omega_min: 0.1\n    wind.omega_max: 1.5\n    wind.altitude: 3.0\n \
      \   wind.w20_knots: 15.0\n    wind.static_wind:\n    - 0.0\n    - 0.0\n    wind.air_factor:
      0.61\n    wind.cylinder_radius: 0.454\n    wind.cylinder_height: 0.175\n   \
      \ wind.alpha: 0.2736\n    wind.beta: 0.2768\n"
  duration:
    nanoseconds: 60000000
  files:
  - duration:
      nanoseconds: 60000000
    message_count: 490
    path: fixed_size_messages.mcap
    starting_time:
      nanoseconds_since_epoch: 0
  message_count: 490
  relative_file_paths:
  - fixed_size_messages.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 0
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 61
    topic_metadata:
      name: /clock
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: rosgraph_msgs/msg/Clock
      type_description_hash: 
        RIHS01_692f7a66e93a3c83e71765d033b60349ba68023a8c689a79e48078bcb5c58564
  - message_count: 61
    topic_metadata:
      name: /uam/state
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/UamState
      type_description_hash: 
        RIHS01_25bf25d2e2e2a8c44865d8cd98218fca17a17f82a545705be374094c30b79b57
  - message_count: 61
    topic_metadata:
      name: /uam/disturbance
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/Disturbance
      type_description_hash: 
        RIHS01_f8f008b05d35ca90425460968064782b6914863e7174c1f0d1971114fd6896ba
  - message_count: 61
    topic_metadata:
      name: /uam/measured
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/BaseMeasurement
      type_description_hash: 
        RIHS01_b70bf140745e82180c0bd7d2b29b66b32a3b6c0b46007c9fcb40e2b45bcb386f
  - message_count: 61
    topic_metadata:
      name: /uam/thrust
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/ThrustCommand
      type_description_hash: 
        RIHS01_de6f842e85815bd819c094835c506a4d6d98329a7493927a6cd25a7c63c2e5d0
  - message_count: 61
    topic_metadata:
      name: /uam/joint_command
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/JointCommand
      type_description_hash: 
        RIHS01_ef2bb7172e793684c0296bdb8d4811f348b14683b2f77f3127804d01d97f1be8
  - message_count: 61
    topic_metadata:
      name: /uam/ee_reference
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/EndEffectorReference
      type_description_hash: 
        RIHS01_36f5e4089908ae8a300b08412930f6efd8b64f810f6f0ee90d0e3ece63fec6fe
  - message_count: 61
    topic_metadata:
      name: /uam/clik_status
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/ClikStatus
      type_description_hash: 
        RIHS01_ceb6c54cd5c2d3ceba04ccdffbf04b3a94de1dc0e439c367f2df7f0c11a28e15
  - message_count: 0
    topic_metadata:
      name: /uam/impulse
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/ImpulseRequest
      type_description_hash: 
        RIHS01_a8c020777d98121d2b83ca7d994e3ed82665a49b6d7868faf6dc960b591af4f4
  - message_count: 0
    topic_metadata:
      name: /uam/impulse_applied
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/ImpulseRequest
      type_description_hash: 
        RIHS01_a8c020777d98121d2b83ca7d994e3ed82665a49b6d7868faf6dc960b591af4f4
  - message_count: 1
    topic_metadata:
      name: /uam/run_end
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: uam_interfaces/msg/RunEnd
      type_description_hash: 
        RIHS01_1560a7d86fdeb98fb189436438710d86683c1867cbd908c10b46a77013ded3d6
  - message_count: 1
    topic_metadata:
      name: /uam/run_info
      offered_qos_profiles:
      - avoid_ros_namespace_conventions: false
        deadline:
          nsec: 4294967295
          sec: 2147483647
        depth: 1000
        durability: transient_local
        history: keep_last
        lifespan:
          nsec: 4294967295
          sec: 2147483647
        liveliness: automatic
        liveliness_lease_duration:
          nsec: 4294967295
          sec: 2147483647
        reliability: reliable
      serialization_format: cdr
      type: std_msgs/msg/String
      type_description_hash: 
        RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18
  version: 9
