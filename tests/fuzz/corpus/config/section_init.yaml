schema_version: 1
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
