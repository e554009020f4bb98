schema_version: 1
speed_log:
  enabled: false
  rate_hz: 1
  sigma_mps: 0.05
  ground_referenced: true
  current_ne_mps: [0, 0]
  outages: []
