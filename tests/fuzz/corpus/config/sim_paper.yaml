# The paper's simulation "Sim A" (METHOD.md section 8, tables T7/T8): 30 minutes of a moving ship with the
# biases injected that the real-data mean estimates gave, and the IMU noise of table T1.
#   shipnav simulate --config configs/sim_paper.yaml --out /tmp/sim_a
# Sim B differs only in the gyro and AccZ truths (the real-data medians):
#   --set simulation.injected_bias.gyro_dps=[-0.09413,0.0998,0.004397]
#   --set simulation.injected_bias.accel_mps2=[0.039,0.016,-0.00956]
# Every value here equals the default; the file spells the scenario out so that it stays fixed if a default
# changes. See docs/CONFIG.md ("IMU noise units") for how T1 maps onto the noise keys.
schema_version: 1

imu:
  rate_hz: 100
  kind: rate
  noise:
    # T1 "Random Walk" read as white-noise density: deg/sqrt(s) x 60 = deg/sqrt(h); m/s/sqrt(s) x 60 = m/s/sqrt(h)
    gyro_arw_dpsh: [0.38538, 0.35808, 0.011292]        # 6.423e-3, 5.968e-3, 1.882e-4 deg/sqrt(s)
    accel_vrw_mpsph: [0.012378, 0.017748, 0.018078]    # 2.063e-4, 2.958e-4, 3.013e-4 m/s/sqrt(s)
    # T1 "Bias Instability" read as the Gauss-Markov sigma (deg/s x 3600 = deg/h), correlation time 300 s
    gyro_bias_instability_dph: [19.2024, 17.7192, 0.078876]   # 5.334e-3, 4.922e-3, 2.191e-5 deg/s
    accel_bias_instability_mps2: [2.534e-5, 3.073e-5, 7.848e-5]
    bias_correlation_time_s: 300
    gyro_bias_rw_dphpsh: 0
    accel_bias_rw_mps2psh: 0

gnss:
  mode: rtk
  rate_hz: 1
  sigma_horizontal_m: 0.02
  sigma_vertical_m: 0.05
  lever_arm_m: [0, 0, -10]

gyrocompass:
  rate_hz: 10
  sigma_deg: 0.1
  sentence: HDT

simulation:
  seed: 1
  duration_s: 1800              # P2: 30 min of data for the X/Y altitude estimate
  start_time_utc: 2026-01-01T00:00:00Z
  start: {lat_deg: 35.6, lon_deg: 139.9, heading_deg: 0}
  # no legs: the default voyage profile (departure, cruise, two turns, a speed change, a reverse turn)
  tg: {earth_rate: true, transport_rate: true}   # METHOD.md Q3: include both
  injected_bias:
    gyro_dps: [-0.0913, 0.102, 0.003585]     # T7 truth = T2 mean row
    accel_mps2: [0.039, 0.016, -0.01033]     # T8 truth; X/Y are the paper's fixed test values
