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
