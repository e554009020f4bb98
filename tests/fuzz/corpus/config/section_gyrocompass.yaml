schema_version: 1
gyrocompass:
  rate_hz: 10
  sigma_deg: 0.1
  quantization_deg: 0
  latency_ms: 0
  sentence: HDT
  outages: []
