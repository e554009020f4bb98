schema_version: 1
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
