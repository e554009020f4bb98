schema_version: 1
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
