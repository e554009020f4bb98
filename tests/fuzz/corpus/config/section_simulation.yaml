schema_version: 1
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
