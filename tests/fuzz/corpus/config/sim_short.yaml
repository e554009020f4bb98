# A 5-minute simulated voyage for quick runs (tests, demos, trying a change):
#   shipnav simulate --config configs/sim_short.yaml --out /tmp/voyage
# Everything not set here takes its default (configs/default.yaml, docs/CONFIG.md): the paper's IMU
# (METHOD.md T1 noise, Sim A biases), RTK GNSS at 1 Hz with the antenna 10 m above the IMU, gyrocompass HDT
# at 10 Hz, Tokyo Bay start.
schema_version: 1

simulation:
  seed: 7
  duration_s: 300
  start:
    heading_deg: 160            # out of Tokyo Bay, roughly SSE
    speed_mps: 2                # already under way: no long departure
  voyage:
    max_accel_mps2: 0.1
    max_turn_rate_dps: 2
    legs:
      - {duration_s: 60, speed_mps: 5, heading_change_deg: 0}      # speed up
      - {duration_s: 80, speed_mps: 5, heading_change_deg: 60}     # starboard turn
      - {duration_s: 80, speed_mps: 3, heading_change_deg: 0}      # slow down
      - {duration_s: 80, speed_mps: 3, heading_change_deg: -90}    # port turn

gnss:
  outages:
    - {start_s: 200, end_s: 230}   # a 30 s GNSS gap to coast through
