schema_version: 1
imu: {rate_hz: [1, 2], kind: sideways}
gnss:
  rate_hz: -3
  lever_arm_m: {x: 1}
  outages:
    - {start_s: 600, end_s: 500}
    - start_s: nan
	tab_indented: 1
filter: &anchor
  output_interval_s: 1e999
init: *anchor
dds:
  domain_id: 99999999999999999999
  transport: "shm
unknown_section: {a: b}
simulation: {start: {time: "2026-13-45T25:61:00Z"}, duration_s: 0x10}
output: [1, 2, 3
