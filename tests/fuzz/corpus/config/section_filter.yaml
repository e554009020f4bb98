schema_version: 1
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
