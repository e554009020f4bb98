# The calibration zig-zag of the X/Y accuracy tests (tests/init/xy_refine_test.cpp, issue 5): 30 minutes of
# +-40 deg course changes every 100 s with the engine ordered 7 <-> 3 m/s (up to 0.1 m/s^2), by a small ship
# that heels outward in turns ((KG - T/2) / GM = 3: 1.8 deg in a 1 deg/s turn at 6 m/s) and trims 0.4 deg bow
# up at 6 m/s; the paper's IMU (table T1, as configs/sim_paper.yaml), RTK GNSS at 5 Hz, a 10 Hz gyrocompass.
# On this voyage xy_ceres recovers the horizontal accel biases to about 2e-3 (x) and 6e-4 (y) m/s^2 RMS; on
# the default voyage (two turns, one speed change) x is not better than 1.5e-2 (README, "X/Y accelerometer
# biases"). The longitudinal accelerations make x visible, the turns and the heel y.
#   shipnav init --config configs/xy_calibration.yaml
#   shipnav simulate --config configs/xy_calibration.yaml --out /tmp/calibration
schema_version: 1

imu:
  rate_hz: 100
  kind: rate
  noise:
    gyro_arw_dpsh: [0.38538, 0.35808, 0.011292]
    accel_vrw_mpsph: [0.012378, 0.017748, 0.018078]
    gyro_bias_instability_dph: [19.2024, 17.7192, 0.078876]
    accel_bias_instability_mps2: [2.534e-5, 3.073e-5, 7.848e-5]
    bias_correlation_time_s: 300

gnss:
  mode: rtk
  rate_hz: 5
  sigma_horizontal_m: 0.02
  sigma_vertical_m: 0.05

gyrocompass:
  rate_hz: 10
  sigma_deg: 0.1

simulation:
  seed: 1
  duration_s: 1800
  start: {lat_deg: 35.6, lon_deg: 139.9, heading_deg: 0, speed_mps: 0}
  voyage:
    max_accel_mps2: 0.1
    legs:
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
      - {duration_s: 100, speed_mps: 7, heading_change_deg: 40}
      - {duration_s: 100, speed_mps: 3, heading_change_deg: -40}
  hull:
    turn_heel_factor: 3
    speed_trim_deg_per_mps2: 0.010886254  # 1.9e-4 rad/(m/s)^2
  injected_bias:
    gyro_dps: [-0.0913, 0.102, 0.003585]
    accel_mps2: [0.039, 0.016, -0.01033]
