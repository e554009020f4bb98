--- !!map
? imu
: ? rate_hz
  : 100
...
