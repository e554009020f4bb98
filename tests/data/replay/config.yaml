# The committed replay-regression voyage (tests/app/replay_regression_test.cpp): written by
#   shipnav simulate --config tests/data/replay/config.yaml --out tests/data/replay
# (truth.csv and summary.txt removed to stay under 1 MB). The initialization window is short so that the
# golden output covers the initialization and the re-seed too.
simulation:
  duration_s: 120
  seed: 31
imu:
  rate_hz: 40
init:
  strategy: median  # butterworth's start-up trim needs a window longer than this short voyage
  window:
    length_s: 90
    min_length_s: 60
  xy:
    method: none
