schema_version: 1
imu:
  rate_hz: 100
  kind: rate
  increment_substeps: 1
  noise:
    gyro_arw_dpsh: [0.38538, 0.35808, 0.011292]
    accel_vrw_mpsph: [0.012378, 0.017748, 0.018078]
    gyro_bias_instability_dph: [19.2024, 17.7192, 0.078876]
    accel_bias_instability_mps2: [2.534e-05, 3.073e-05, 7.848e-05]
    gyro_bias_rw_dphpsh: [0, 0, 0]
    accel_bias_rw_mps2psh: [0, 0, 0]
    bias_correlation_time_s: 300
    gyro_quantization_deg: 0
    accel_quantization_mps: 0
gnss:
  rate_hz: 1
  mode: rtk
  sigma_horizontal_m: 0.02
  sigma_vertical_m: 0.05
  sigma_velocity_mps: 0.02
  lever_arm_m: [0, 0, -10]
  geoid_separation_m: 36.7
  provide_velocity: true
  nominal_satellites: 14
  ppp:
    correlated_sigma_horizontal_m: 0.1
    correlated_sigma_vertical_m: 0.2
    correlation_time_s: 300
    quality: ppp
  outages: []
gyrocompass:
  rate_hz: 10
  sigma_deg: 0.1
  quantization_deg: 0
  latency_ms: 0
  sentence: HDT
  outages: []
speed_log:
  enabled: false
  rate_hz: 1
  sigma_mps: 0.05
  ground_referenced: true
  current_ne_mps: [0, 0]
  outages: []
simulation:
  seed: 1
  duration_s: 1800
  start_time_utc: "2026-01-01T00:00:00Z"
  truth_rate_hz: 10
  start:
    lat_deg: 35.6
    lon_deg: 139.9
    h_m: 0
    heading_deg: 0
    speed_mps: 0
  voyage:
  sea_state:
    components: 3
    period_min_s: 5
    period_max_s: 15
    roll_amplitude_deg: 3
    pitch_amplitude_deg: 1
    yaw_amplitude_deg: 0.5
    heave_amplitude_m: 0.5
  tg:
    earth_rate: true
    transport_rate: true
  injected_bias:
    gyro_dps: [-0.0913, 0.102, 0.003585]
    accel_mps2: [0.039, 0.016, -0.01033]
filter:
  states: 15
  covariance_interval_ms: 50
  output_interval_s: 0.1
  bias_model:
    gyro: random_walk
    accel: random_walk
    scale: constant
    gyro_scale_rw: [1.0e-07, 1.0e-07, 1.0e-07]
    accel_scale_rw: [1.0e-07, 1.0e-07, 1.0e-07]
  initial_sigma:
    position_m: [0.05, 0.05, 0.1]
    velocity_mps: [0.1, 0.1, 0.1]
    attitude_deg: [1, 1, 0.5]
    gyro_bias_dps: [0.2, 0.2, 0.2]
    accel_bias_mps2: [0.05, 0.05, 0.05]
    gyro_scale_ppm: [1000, 1000, 1000]
    accel_scale_ppm: [1000, 1000, 1000]
  alignment:
    roll_pitch: averaged_specific_force
    roll_deg: 0
    pitch_deg: 0
    averaging_window_s: 10
    max_aid_age_s: 1
    velocity_from_fixes_max_dt_s: 2
    leveling_sigma_deg: 1.5
    unknown_velocity_sigma_mps: 2
    differenced_velocity_sigma_mps: 0.5
  gnss:
    enabled: true
    use_height: true
    use_velocity: true
    use_reported_sigma: true
    reported_sigma_scale: 1
    min_sigma_m: 0.005
    sigma_rtk_fixed_m: [0.02, 0.05]
    sigma_rtk_float_m: [0.3, 0.6]
    sigma_ppp_m: [0.1, 0.2]
    sigma_differential_m: [0.7, 1.5]
    sigma_autonomous_m: [2.5, 5]
    sigma_other_m: [2.5, 5]
    sigma_velocity_mps: 0.05
    min_sigma_velocity_mps: 0.005
    gate_probability_position: 0.999
    gate_probability_velocity: 0.999
    reset_enabled: true
    reset_min_rejections: 5
    reset_min_duration_s: 5
    inconsistency_policy: reset
    reset_max_innovation_rate_floor_mps: 0.3
    reset_innovation_rate_sigma_factor: 0
    spoof_hold_s: 60
    reset_sigma_inflation: 3
    reset_velocity_sigma_mps: 0.5
    spoof_min_aided_s: 60
    early_reset_tilt_sigma_deg: 5
  heading:
    enabled: true
    gate_probability: 0.999
    accept_magnetic: false
    stale_after_s: 3
  speed_log:
    lever_arm_m: [0, 0, 0]
    use_water_referenced: false
    sigma_water_mps: 0.5
    use_transverse: false
    gate_probability: 0.999
  hull:
    lateral: false
    vertical: false
    reference_point_m: [0, 0, 0]
    sigma_lateral_mps: 0.5
    sigma_vertical_mps: 0.5
    interval_s: 1
    only_without_gnss: true
    gate_probability: 0.999
  height:
    enabled: true
    gate_probability: 0.999
  sanity:
    max_gyro_dps: 500
    max_accel_mps2: 200
    imu_gap_warn_ms: 100
    imu_gap_fail_s: 10
    max_speed_mps: 51.4
    min_height_m: -1000
    max_height_m: 20000
    late_tolerance_ms: 20
  health:
    gnss_aided_timeout_s: 2
    heading_aided_timeout_s: 2
    gnss_missing_alert_s: 5
    heading_missing_alert_s: 3
    speed_log_missing_alert_s: 10
    pd_check_interval_s: 1
  mechanization:
    earth_rate: true
    transport_rate: true
    coning: true
    sculling: true
init:
  strategy: "butterworth"
  params: {}
  plugin_paths: []
  compare: ""
  window:
    start_s: 0
    length_s: 1800
    min_length_s: 400
    clip_to_data: true
  motion:
    policy: error
    min_mean_speed_mps: 0.5
    min_track_length_m: 300
    min_rate_rms_dps: 0
  attitude_source: ekf_frozen_bias
  levelling:
    window_s: 10
  ekf_pass:
    output_interval_s: 0.1
    freeze_gyro_bias: false
    freeze_accel_bias: true
  tg:
    output_rate_hz: 10
    velocity_source: auto
    earth_rate: true
    transport_rate: true
    edge_trim_s: -1
    gnss_max_gap_s: 5
    heading_max_gap_s: 2
    roll_pitch_max_gap_s: 2
    position_smoothing:
      method: butterworth
      butterworth_order: 4
      cutoff_hz: 1
      savgol_window_s: 2
      savgol_polyorder: 3
    attitude_smoothing:
      method: butterworth
      butterworth_order: 4
      cutoff_hz: 1
      savgol_window_s: 2
      savgol_polyorder: 3
  imu_resampling: match_tg
  time_alignment:
    mode: estimate
    gnss_offset_ms: 0
    heading_offset_ms: 0
    external_attitude_offset_ms: 0
    max_lag_s: 1
    min_correlation: 0.5
    estimate_gnss: true
    estimate_heading: true
  seed:
    prior_gyro_dps: [0, 0, 0]
    prior_accel_mps2: [0, 0, 0]
    prior_gyro_sigma_dps: [0.2, 0.2, 0.2]
    prior_accel_sigma_mps2: [0.05, 0.05, 0.05]
    min_gyro_sigma_dps: 0.005
    min_accel_sigma_mps2: 3.0e-04
  xy:
    method: xy_ceres
    joint_z: true
    residual: innovation
    increment_interval_s: 10
    skip_initial_s: 0
    vertical_velocity: false
    rerun_covariance_interval_s: 0
    lower_mps2: [-0.3, -0.3, -0.5]
    upper_mps2: [0.3, 0.3, 0.5]
    loss: none
    loss_scale_m: 1
    diff_step_mps2: 1.0e-04
    diff_step_z_mps2: 1.0e-06
    max_iterations: 30
    function_tolerance: 1.0e-10
    gradient_tolerance: 1.0e-12
    parameter_tolerance: 1.0e-06
    grid_min_mps2: -0.2
    grid_max_mps2: 0.2
    grid_step_mps2: 0.01
    grid_max_loops: 10
    refine_tolerance_mps2: 1.0e-04
    parallel: true
    threads: 2
    guard_max_sigma_mps2: 0.01
    guard_max_condition: 100000000
input:
  voyage_dir: ""
  imu_csv: ""
  nmea_files: []
  nmea_checksum: required
  truth_csv: ""
  imu:
    layout: simulator
    kind: rate
    time_column: "t_ns"
    time_unit: ns
    dt_column: "dt_ns"
    gyro_x_column: "gyro_x_radps"
    accel_x_column: "accel_x_mps2"
    gyro_y_column: "gyro_y_radps"
    accel_y_column: "accel_y_mps2"
    gyro_z_column: "gyro_z_radps"
    accel_z_column: "accel_z_mps2"
    gyro_unit: rad/s
    accel_unit: m/s^2
    axis_map: xyz
    axis_sign: +++
    mounting_roll_deg: 0
    mounting_pitch_deg: 0
    mounting_yaw_deg: 0
    clock_offset_ms: 0
  udp:
    enabled: false
    bind_address: "127.0.0.1"
    port: 10110
    multicast_group: ""
    idle_timeout_s: 5
    hold_s: 0.2
output:
  directory: "shipnav-out"
  nav_csv: true
  nav_csv_interval_s: 1
  kml: true
  gpx: true
  track_interval_s: 1
  nmea:
    log: true
    log_file: "nav.nmea"
    udp:
      enabled: false
      host: "127.0.0.1"
      port: 10111
      format: plain
      source_id: "IN0001"
    rates:
      gga_hz: 1
      rmc_hz: 1
      vtg_hz: 1
      zda_hz: 1
      hdt_hz: 10
      ths_hz: 10
      rot_hz: 10
      pashr_hz: 10
dds:
  enabled: false
  domain_id: 0
  transport: shm
  interfaces: "127.0.0.1"
  initial_peers: "127.0.0.1"
  discovery_server: "127.0.0.1:11811"
  participant_name: "shipnav"
  map_frame: "map"
  body_frame: "base_link"
  gnss_frame: "gnss"
  shipnav_topics: true
  ros2_topics: true
  queue_depth: 64
  nav_state:
    enabled: true
    name: "shipnav/nav_state"
    max_rate_hz: 0
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  init_report:
    enabled: true
    name: "shipnav/init_report"
    max_rate_hz: 0
    reliability: reliable
    durability: transient_local
    history_depth: 1
    deadline_ms: 0
  health:
    enabled: true
    name: "shipnav/health"
    max_rate_hz: 1
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  navsatfix:
    enabled: true
    name: "rt/shipnav/fix"
    max_rate_hz: 10
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  imu:
    enabled: true
    name: "rt/shipnav/imu"
    max_rate_hz: 0
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  odometry:
    enabled: true
    name: "rt/shipnav/odom"
    max_rate_hz: 0
    reliability: reliable
    durability: volatile
    history_depth: 10
    deadline_ms: 0
  security:
    enabled: false
    identity_ca: ""
    permissions_ca: ""
    identity_cert: ""
    private_key: ""
    governance: ""
    permissions: ""
