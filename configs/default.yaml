# shipnav configuration: every key with its default (configs/default.yaml).
#
# This file is what `shipnav check-config` prints for an empty config, with comments. Every key is optional;
# a missing key takes the default shown here. Units are in the key names (converted to SI once on load);
# per-axis keys take one number (all axes) or [x, y, z] in body FRD (x forward, y starboard, z down).
# The full reference (type, unit, default, range of every key) is docs/CONFIG.md.
#
# Override any key from the command line: --set simulation.seed=7 --set gnss.lever_arm_m=[0.5,0,-12]
schema_version: 1                           # version of this layout; must be 1

# the IMU: rate, output kind, error model (the simulator draws from it, the EKF will take its noise model from it)
imu:
  rate_hz: 100                              # [Hz] output rate of the IMU; range [1, 1000]
  kind: rate                                # rate: angular rate and specific force; increment: delta-theta and delta-v per interval; one of rate, increment
  increment_substeps: 1                     # increment kind: sub-intervals per sample, each integrated with 3-point Gauss-Legendre; range [1, 64]
  # IMU errors; per-axis keys take one number (all axes) or [x, y, z] in body FRD
  noise:
    gyro_arw_dpsh: [0.38538, 0.35808, 0.011292] # [deg/sqrt(h)] gyro white noise as angle random walk (density); default: T1 Random Walk x 60; range [0, 100]
    # gyro_noise_std_dps: [0.04485, 0.03998, 0.001371]  # [deg/s] alternative to gyro_arw_dpsh (set one of the pair): white-noise STD per sample at rate_hz, density = std / sqrt(rate_hz)
    accel_vrw_mpsph: [0.012378, 0.017748, 0.018078] # [m/s/sqrt(h)] accelerometer white noise as velocity random walk (density); default: T1 Random Walk x 60; range [0, 100]
    # accel_noise_std_mps2: [1.92e-3, 2.412e-3, 2.526e-3]  # [m/s^2] alternative to accel_vrw_mpsph (set one of the pair): white-noise STD per sample at rate_hz
    gyro_bias_instability_dph: [19.2024, 17.7192, 0.078876] # [deg/h] steady-state sigma of the Gauss-Markov gyro bias; default: T1 Bias Instability (deg/s x 3600); range [0, 36000]
    accel_bias_instability_mps2: [2.534e-05, 3.073e-05, 7.848e-05] # [m/s^2] steady-state sigma of the Gauss-Markov accelerometer bias; default: T1 Bias Instability; range [0, 10]
    gyro_bias_rw_dphpsh: [0, 0, 0]          # [deg/h/sqrt(h)] gyro bias random walk (rate random walk); 0: off; range [0, 36000]
    accel_bias_rw_mps2psh: [0, 0, 0]        # [m/s^2/sqrt(h)] accelerometer bias random walk; 0: off; range [0, 10]
    bias_correlation_time_s: 300            # [s] correlation time of the Gauss-Markov biases; range (0, 1000000]
    gyro_quantization_deg: 0                # [deg] LSB of the angle increment (rate kind: LSB * rate_hz); 0: off; range [0, 1]
    accel_quantization_mps: 0               # [m/s] LSB of the velocity increment (rate kind: LSB * rate_hz); 0: off; range [0, 1]

# the GNSS receiver: rate, mode, noise, antenna lever arm, outages
gnss:
  rate_hz: 1                                # [Hz] fix rate; range [0.1, 20]
  mode: rtk                                 # rtk: white noise only, quality 4; ppp: adds a correlated error (gnss.ppp); one of rtk, ppp
  sigma_horizontal_m: 0.02                  # [m] north and east position 1-sigma white noise; range [0, 100]
  sigma_vertical_m: 0.05                    # [m] down position 1-sigma white noise; range [0, 100]
  sigma_velocity_mps: 0.02                  # [m/s] per-axis NED velocity 1-sigma white noise; range [0, 10]
  lever_arm_m: [0, 0, -10]                  # [m] IMU -> antenna phase centre, body FRD [x, y, z] (z negative: antenna above the IMU); range [-500, 500]
  geoid_separation_m: 36.7                  # [m] geoid height above the ellipsoid written into GGA (Tokyo Bay ~ 36.7 m); range [-150, 150]
  provide_velocity: true                    # fixes carry a NED velocity
  nominal_satellites: 14                    # satellites in view vary slowly around this (+-2); range [4, 60]
  # PPP mode only: the slowly varying position error and the reported quality
  ppp:
    correlated_sigma_horizontal_m: 0.1      # [m] ppp mode: steady-state sigma of the Gauss-Markov north/east error; range [0, 100]
    correlated_sigma_vertical_m: 0.2        # [m] ppp mode: steady-state sigma of the Gauss-Markov down error; range [0, 100]
    correlation_time_s: 300                 # [s] ppp mode: correlation time of that error; range (0, 1000000]
    quality: ppp                            # ppp mode: reported quality, ppp (9) or differential (2, for GGA-only consumers); one of ppp, differential
  outages: []                               # windows [start_s, end_s) of simulation time without GNSS output
  # e.g. outages: [{start_s: 600, end_s: 660}, {start_s: 1200, end_s: 1500}]   (ordered, disjoint, end_s <= duration_s)

# the gyrocompass: rate, noise, resolution, latency, sentence, outages
gyrocompass:
  rate_hz: 10                               # [Hz] heading output rate; range [0.1, 50]
  sigma_deg: 0.1                            # [deg] heading 1-sigma white noise; range [0, 10]
  quantization_deg: 0                       # [deg] resolution of the output (e.g. 0.1); 0: off; range [0, 10]
  latency_ms: 0                             # [ms] output lags the true heading by this much (the filter compensates up to 1 s); range [0, 1000]
  sentence: HDT                             # NMEA sentence of the heading: HDT or THS; one of HDT, THS
  outages: []                               # windows [start_s, end_s) of simulation time without heading output

# the speed log (off by default)
speed_log:
  enabled: false                            # simulate (and later fuse) a speed log
  rate_hz: 1                                # [Hz] output rate; range [0.1, 50]
  sigma_mps: 0.05                           # [m/s] per-axis 1-sigma white noise; range [0, 10]
  ground_referenced: true                   # true: speed over ground (bottom track); false: through the water
  current_ne_mps: [0, 0]                    # [m/s] water current [north, east], used when not ground_referenced; range [-10, 10]
  outages: []                               # windows [start_s, end_s) of simulation time without speed-log output

# the simulated voyage: seed, duration, start, manoeuvres, sea state, injected biases
simulation:
  seed: 1                                   # seed of every random draw of the simulation
  duration_s: 1800                          # [s] length of the simulated voyage; range (0, 2592000]
  start_time_utc: "2026-01-01T00:00:00Z"    # UTC time of the first sample (ISO-8601, e.g. 2026-01-01T00:00:00Z)
  truth_rate_hz: 10                         # [Hz] rate of the recorded truth trajectory (must divide imu.rate_hz); range [0.1, 1000]
  # where and how the voyage starts
  start:
    lat_deg: 35.6                           # [deg] start latitude (WGS-84); range [-89, 89]
    lon_deg: 139.9                          # [deg] start longitude (WGS-84); range [-180, 180]
    h_m: 0                                  # [m] start ellipsoidal height of the IMU; range [-1000, 10000]
    heading_deg: 0                          # [deg] start heading, clockwise from true north; range [0, 360)
    speed_mps: 0                            # [m/s] start speed (0: departure from rest); range [0, 50]
  # manoeuvre limits and the legs of the voyage
  voyage:
    # Without legs the voyage is default_voyage_profile(duration_s): its legs and the limits and ramps
    # it sizes so that every manoeuvre fits its leg (values below: duration_s = 1800). Uncomment to set
    # them; a limit given here is kept, and with legs given the limits default to the values shown.
    # max_accel_mps2: 0.05                    # [m/s^2] longitudinal acceleration limit; range (0, 2]
    # max_turn_rate_dps: 1                    # [deg/s] turn-rate limit; range (0, 10]
    # accel_ramp_s: 20                        # [s] time over which the acceleration ramps (raised cosine) between 0 and max_accel_mps2; range (0, 600]
    # turn_ramp_s: 10                         # [s] time over which the turn rate ramps (raised cosine) between 0 and max_turn_rate_dps; range (0, 600]
    # legs:                                   # legs in order: each turns by heading_change_deg and changes speed to speed_mps, then holds
    #   - {duration_s: 270, speed_mps: 6, heading_change_deg: 0}
    #   - {duration_s: 360, speed_mps: 6, heading_change_deg: 90}
    #   - {duration_s: 360, speed_mps: 6, heading_change_deg: 45}
    #   - {duration_s: 360, speed_mps: 4.5, heading_change_deg: 0}
    #   - {duration_s: 450, speed_mps: 4.5, heading_change_deg: -120}
  # sea-state motion: sums of sinusoids with periods drawn from the seed
  sea_state:
    components: 3                           # sinusoids per axis (0: calm sea); range [0, 64]
    period_min_s: 5                         # [s] shortest wave period (drawn uniformly); range [0.5, 100]
    period_max_s: 15                        # [s] longest wave period; range [0.5, 100]
    roll_amplitude_deg: 3                   # [deg] roll amplitude (envelope of the sum); range [0, 45]
    pitch_amplitude_deg: 1                  # [deg] pitch amplitude; range [0, 30]
    yaw_amplitude_deg: 0.5                  # [deg] yaw amplitude; range [0, 30]
    heave_amplitude_m: 0.5                  # [m] heave amplitude; range [0, 20]
  # attitude response of the hull to the manoeuvres (heel in turns, running trim); 0: rigid hull
  hull:
    turn_heel_factor: 0                     # heel in turns: roll = -factor * speed * turn rate / g, outward (the steady-turn balance; the factor is (KG - T/2) / GM, about 3 for a small ship: 1.8 deg in a 1 deg/s turn at 6 m/s); 0: rigid hull; range [0, 20]
    speed_trim_deg_per_mps2: 0              # [deg/(m/s)^2] running trim: pitch += k * speed^2, bow up (0.011: 0.4 deg at 6 m/s); 0: none; range [-0.5, 0.5]
  # physics of the ideal IMU (trajectory generator)
  tg:
    earth_rate: true                        # the ideal IMU includes the earth rate (false: paper-parity tests)
    transport_rate: true                    # the ideal IMU includes the transport rate
  # the truth biases of the simulated IMU (per axis, body FRD)
  injected_bias:
    gyro_dps: [-0.0913, 0.102, 0.003585]    # [deg/s] constant gyro bias added to the simulated IMU; default: paper Sim A; range [-10, 10]
    accel_mps2: [0.039, 0.016, -0.01033]    # [m/s^2] constant accelerometer bias added to the simulated IMU; default: paper Sim A; range [-5, 5]

# the navigation filter (error-state EKF): states, bias model, aids, gates, recovery, health; the sensor noise, lever arm and latencies come from the sensor sections
filter:
  states: 15                                # 15: position, velocity, attitude, gyro and accel bias; 21: also gyro and accel scale factors; one of 15, 21
  covariance_interval_ms: 50                # [ms] propagate the covariance once per interval (and before every update); 0: at every IMU sample; range [0, 1000]
  output_interval_s: 0.1                    # [s] period of the navigation output (solutions, CSV, NMEA, DDS); 0: every IMU sample; range [0, 3600]
  # stochastic model of the bias (and scale-factor) states
  bias_model:
    gyro: random_walk                       # random_walk: density sqrt(2/tau) x imu bias instability (+ imu bias random walk); gauss_markov: sigma = bias instability, tau = imu.noise.bias_correlation_time_s; constant: initial sigma only; one of random_walk, gauss_markov, constant
    accel: random_walk                      # as gyro, for the accelerometer bias; one of random_walk, gauss_markov, constant
    scale: constant                         # 21 states only: scale-factor model; one of constant, random_walk
    gyro_scale_rw: [1.0e-07, 1.0e-07, 1.0e-07] # [1/sqrt(s)] 21 states, random_walk: gyro scale-factor random-walk density; range [0, 1]
    accel_scale_rw: [1.0e-07, 1.0e-07, 1.0e-07] # [1/sqrt(s)] 21 states, random_walk: accelerometer scale-factor random-walk density; range [0, 1]
  # 1-sigma of the initial state (before initialization seeds the biases)
  initial_sigma:
    position_m: [0.05, 0.05, 0.1]           # [m] [north, east, down] 1-sigma of the initial position (with the fix's own sigma when larger); range (0, 1000000]
    velocity_mps: [0.1, 0.1, 0.1]           # [m/s] [north, east, down] 1-sigma of the initial velocity; range (0, 100]
    attitude_deg: [1, 1, 0.5]               # [deg] attitude error about [north, east, down] (alignment may widen roll / pitch); range (0, 180]
    gyro_bias_dps: [0.2, 0.2, 0.2]          # [deg/s] gyro bias 1-sigma before initialization (a seed from init replaces it); range (0, 100]
    accel_bias_mps2: [0.05, 0.05, 0.05]     # [m/s^2] accelerometer bias 1-sigma before initialization; range (0, 100]
    gyro_scale_ppm: [1000, 1000, 1000]      # [ppm] 21 states: gyro scale-factor 1-sigma; range (0, 1000000]
    accel_scale_ppm: [1000, 1000, 1000]     # [ppm] 21 states: accelerometer scale-factor 1-sigma; range (0, 1000000]
  # initial attitude and velocity from the data on a moving ship
  alignment:
    roll_pitch: averaged_specific_force     # initial roll / pitch: zero, the values below, or levelling from the mean accelerometer output; one of level, given, averaged_specific_force
    roll_deg: 0                             # [deg] roll_pitch = given; range [-90, 90]
    pitch_deg: 0                            # [deg] roll_pitch = given; range [-90, 90]
    averaging_window_s: 10                  # [s] levelling window (covers a few wave periods); range (0, 600]
    max_aid_age_s: 1                        # [s] the fix and the heading must be this recent at the alignment instant; range (0, 60]
    velocity_from_fixes_max_dt_s: 2         # [s] difference two fixes for the velocity when the fix has none, if they are this close; range (0, 60]
    leveling_sigma_deg: 1.5                 # [deg] roll / pitch 1-sigma of levelling on a moving ship; range (0, 45]
    unknown_velocity_sigma_mps: 2           # [m/s] velocity 1-sigma when no GNSS velocity could be formed; range (0, 100]
    differenced_velocity_sigma_mps: 0.5     # [m/s] velocity 1-sigma when differenced from two fixes; range (0, 100]
  # GNSS position / velocity aiding, gates, recovery and spoofing hold
  gnss:
    enabled: true                           # fuse GNSS position (and velocity)
    use_height: true                        # fuse the vertical component (the X/Y refinement turns it off)
    use_velocity: true                      # fuse the fix's NED velocity when it has one
    use_reported_sigma: true                # take R from the fix's reported sigma (GST) when present
    reported_sigma_scale: 1                 # multiplies reported sigmas; range (0, 100]
    min_sigma_m: 0.005                      # [m] floor on any position sigma; range (0, 100]
    sigma_rtk_fixed_m: [0.02, 0.05]         # [m] [horizontal, vertical] 1-sigma used for RTK fixed (quality 4) fixes that report no sigma (no GST); range (0, 1000]
    sigma_rtk_float_m: [0.3, 0.6]           # [m] [horizontal, vertical] 1-sigma used for RTK float (quality 5) fixes that report no sigma (no GST); range (0, 1000]
    sigma_ppp_m: [0.1, 0.2]                 # [m] [horizontal, vertical] 1-sigma used for PPP fixes that report no sigma (no GST); range (0, 1000]
    sigma_differential_m: [0.7, 1.5]        # [m] [horizontal, vertical] 1-sigma used for differential / SBAS (quality 2) fixes that report no sigma (no GST); range (0, 1000]
    sigma_autonomous_m: [2.5, 5]            # [m] [horizontal, vertical] 1-sigma used for autonomous (quality 1) fixes that report no sigma (no GST); range (0, 1000]
    sigma_other_m: [2.5, 5]                 # [m] [horizontal, vertical] 1-sigma used for other-quality fixes that report no sigma (no GST); range (0, 1000]
    sigma_velocity_mps: 0.05                # [m/s] velocity 1-sigma when the fix reports none; range (0, 100]
    min_sigma_velocity_mps: 0.005           # [m/s] floor on any velocity sigma; range (0, 100]
    gate_probability_position: 0.999        # chi-square gate of the position innovation (dof 2 or 3); range (0.5, 1)
    gate_probability_velocity: 0.999        # chi-square gate of the velocity innovation (dof 3); range (0.5, 1)
    reset_enabled: true                     # act on a streak of rejections while GNSS is healthy (see inconsistency_policy)
    reset_min_rejections: 5                 # consecutive position rejections before a streak counts; range [1, 100000]
    reset_min_duration_s: 5                 # [s] ... spanning at least this long; range (0, 3600]
    inconsistency_policy: reset             # steady inconsistency (jump, drift after an outage): reset to GNSS with inflated covariance, or keep coasting; one of reset, coast
    reset_max_innovation_rate_floor_mps: 0.1 # [m/s] a streak whose innovation changes faster than max(this, factor x its predicted sigma) is a drag (spoofing suspected), never followed (2 x the RTK Doppler velocity sigma); range [0, 100]
    reset_innovation_rate_sigma_factor: 3   # factor x the predicted sigma of the innovation rate (INS velocity sigma and differenced fix noise); 3: false alarm exp(-9) per epoch; range [0, 100]
    spoof_hold_s: 60                        # [s] after a spoofing classification, GNSS is not fused this long; range [0, 86400]
    reset_sigma_inflation: 3                # reset position sigma = inflation x fix sigma; range [1, 1000]
    reset_velocity_sigma_mps: 0.5           # [m/s] velocity sigma after a reset without GNSS velocity; range (0, 100]
    spoof_min_aided_s: 60                   # [s] no spoofing classification before GNSS has been fused this long since initialization (an early inconsistency is the alignment's: reset); range [0, 86400]
    early_reset_tilt_sigma_deg: 5           # [deg] a reset in that early phase raises the roll / pitch sigma to at least this; range (0, 45]
  # gyrocompass heading aiding
  heading:
    enabled: true                           # fuse the gyrocompass heading (sigma and latency from the gyrocompass section)
    gate_probability: 0.999                 # chi-square gate (dof 1); range (0.5, 1)
    accept_magnetic: false                  # fuse magnetic headings too (rejected and counted otherwise)
    stale_after_s: 3                        # [s] an unchanged heading for this long is stuck; 0: off; range [0, 3600]
  # speed log aiding (when speed_log.enabled)
  speed_log:
    lever_arm_m: [0, 0, 0]                  # [m] IMU -> log transducer, body FRD (fused when speed_log.enabled; sigma from speed_log.sigma_mps); range [-500, 500]
    use_water_referenced: false             # fuse through-water samples (rejected and counted otherwise)
    sigma_water_mps: 0.5                    # [m/s] 1-sigma of through-water samples (unknown current); range (0, 100]
    use_transverse: false                   # also fuse the transverse component
    gate_probability: 0.999                 # chi-square gate; range (0.5, 1)
  # zero lateral / vertical hull velocity pseudo-measurements
  hull:
    lateral: false                          # zero lateral hull velocity pseudo-measurement
    vertical: false                         # zero vertical hull velocity pseudo-measurement
    reference_point_m: [0, 0, 0]            # [m] IMU -> hull reference point, body FRD; range [-500, 500]
    sigma_lateral_mps: 0.5                  # [m/s] sway / leeway allowance; range (0, 100]
    sigma_vertical_mps: 0.5                 # [m/s] heave allowance; range (0, 100]
    interval_s: 1                           # [s] one pseudo-measurement per interval; range (0, 3600]
    only_without_gnss: true                 # apply only while GNSS is not being fused
    gate_probability: 0.999                 # chi-square gate; range (0.5, 1)
  # external height aiding
  height:
    enabled: true                           # fuse external height samples (API push)
    gate_probability: 0.999                 # chi-square gate; range (0.5, 1)
  # plausibility limits of the inputs
  sanity:
    max_gyro_dps: 500                       # [deg/s] an IMU rate above this is absurd (rejected); range (0, 100000]
    max_accel_mps2: 200                     # [m/s^2] a specific force above this is absurd; range (0, 100000]
    accel_full_scale_mps2: 156.9064         # [m/s^2] an accelerometer component at 99.5 % of this is clipped: not used, imu_saturated (16 g); 0: off; range [0, 100000]
    gyro_full_scale_dps: 2000               # [deg/s] a gyro component at 99.5 % of this is clipped: not used, imu_saturated; 0: off; range [0, 100000]
    imu_gap_warn_ms: 100                    # [ms] an IMU interval longer than this is a gap; range (0, 1000]
    imu_gap_fail_s: 10                      # [s] longer: IMU failure, the integration restarts; range [1, 1000000]
    max_speed_mps: 51.4                     # [m/s] GNSS / log speeds above this are absurd; range (0, 1000]
    min_height_m: -1000                     # [m] GNSS heights below this are absurd; range [-100000, 0)
    max_height_m: 20000                     # [m] GNSS heights above this are absurd; range (0, 1000000]
    late_tolerance_ms: 20                   # [ms] a measurement older than the filter time by up to this is fused now; older: rejected as late; range [0, 100000]
  # mode timeouts and missing-aid alerts
  health:
    gnss_aided_timeout_s: 2                 # [s] GNSS-aided while a position was fused within this; range (0, 3600]
    heading_aided_timeout_s: 2              # [s] heading-only coasting while a heading was fused within this; range (0, 3600]
    gnss_missing_alert_s: 5                 # [s] alert when no valid fix arrived for this long; range (0, 86400]
    heading_missing_alert_s: 3              # [s] alert when no heading arrived for this long; range (0, 86400]
    speed_log_missing_alert_s: 10           # [s] alert when the speed log (once seen) is silent this long; range (0, 86400]
    pd_check_interval_s: 1                  # [s] full Cholesky check of the covariance; range (0, 3600]
    imu_missing_publish_s: 1                # [s] aiding time ahead of the IMU by more than this: solutions published anyway (extrapolated, imu_missing, invalid); 0: off; range [0, 3600]
  # strapdown mechanization switches
  mechanization:
    earth_rate: true                        # include the Earth rate (attitude, Coriolis)
    transport_rate: true                    # include the transport rate
    coning: true                            # coning compensation of the attitude increment
    sculling: true                          # sculling and rotation compensation of the velocity increment

# the bias initialization: strategy and its parameters, plugins, window, motion check, attitude source, trajectory generator, IMU resampling, time alignment, EKF seed
init:
  strategy: "butterworth"                   # bias strategy (registry name): mean, median, ncc, least_squares, fft, butterworth, none, static, ekf, or one from a plugin library (METHOD.md Q17: butterworth)
  params: {}                                # parameters of the selected strategy, name: value (e.g. {cutoff_hz: 0.1}); unknown names are an error of the strategy
  plugin_paths: []                          # shared libraries with more strategies, loaded with dlopen
  # e.g. plugin_paths: [{path: <string>}]
  compare: ""                               # strategies run by --compare-all, comma-separated; empty: every registered strategy
  window:
    start_s: 0                              # [s] window start after the first IMU sample; range [0, 10000000]
    length_s: 1800                          # [s] window length (METHOD.md Q16: 30 min); must be >= min_length_s; range [60, 1000000]
    min_length_s: 400                       # [s] shortest window accepted, as configured and after clipping to the data (METHOD.md Q16 / P3: 400 s); range [60, 1000000]
    clip_to_data: true                      # shorten a window that reaches past the data (warning) instead of failing
  motion:
    policy: error                           # what a ship that did not move enough does to the initialization; one of error, warn, off
    min_mean_speed_mps: 0.5                 # [m/s] minimum mean speed over ground in the window; range [0, 50]
    min_track_length_m: 300                 # [m] minimum distance travelled in the window; range [0, 10000000]
    min_rate_rms_dps: 0                     # [deg/s] minimum RMS body rate (waves, turns) of the TG trajectory; 0: not checked; range [0, 100]
  attitude_source: ekf_frozen_bias          # roll/pitch of the TG (METHOD.md Q1): EKF pass with biases frozen at the prior, an external stream (PASHR), or accelerometer levelling; one of ekf_frozen_bias, external, levelling
  levelling:
    window_s: 10                            # [s] averaging window of the specific force (attitude_source levelling); range (0, 600]
  ekf_pass:
    output_interval_s: 0.1                  # [s] roll/pitch sample period of the EKF pass (attitude_source ekf_frozen_bias); range (0, 1]
    freeze_gyro_bias: false                 # hold the gyro bias at the prior in the EKF pass (true diverged with ~0.1 deg/s biases)
    freeze_accel_bias: true                 # hold the accel bias at the prior in the EKF pass (accel x/y then become tilt)
  tg:
    output_rate_hz: 10                      # [Hz] common grid of the TG and the difference (METHOD.md Q5); range (0, 1000]
    velocity_source: auto                   # antenna velocity (METHOD.md Q2): Doppler when every fix has one (auto), Doppler only, or the derivative of the smoothed position; one of auto, doppler, differentiate_position
    earth_rate: true                        # the TG includes the earth rate (METHOD.md Q3; false: paper-parity tests)
    transport_rate: true                    # the TG includes the transport rate (METHOD.md Q3)
    edge_trim_s: -1                         # [s] TG output dropped at each end of the window; -1: automatic (4 / cutoff_hz for Butterworth); range [-1, 600]
    gnss_max_gap_s: 5                       # [s] largest gap between used GNSS fixes; range (0, 600]
    heading_max_gap_s: 2                    # [s] largest gap between heading samples; range (0, 600]
    roll_pitch_max_gap_s: 2                 # [s] largest gap between roll/pitch samples; range (0, 600]
    position_smoothing:
      method: butterworth                   # smoother of the GNSS position / velocity channels before differentiation (METHOD.md 4.2): zero-phase Butterworth, Savitzky-Golay, or interpolation only; one of butterworth, savitzky_golay, none
      butterworth_order: 4                  # order of one pass of the zero-phase Butterworth; range [1, 20]
      cutoff_hz: 1                          # [Hz] -3 dB cutoff of one Butterworth pass (< output_rate_hz / 2); range (0, 100]
      savgol_window_s: 2                    # [s] Savitzky-Golay window length; range (0, 600]
      savgol_polyorder: 3                   # Savitzky-Golay polynomial order (>= 2: second derivatives); range [2, 10]
    attitude_smoothing:
      method: butterworth                   # smoother of the heading, roll and pitch channels before differentiation (METHOD.md 4.2): zero-phase Butterworth, Savitzky-Golay, or interpolation only; one of butterworth, savitzky_golay, none
      butterworth_order: 4                  # order of one pass of the zero-phase Butterworth; range [1, 20]
      cutoff_hz: 1                          # [Hz] -3 dB cutoff of one Butterworth pass (< output_rate_hz / 2); range (0, 100]
      savgol_window_s: 2                    # [s] Savitzky-Golay window length; range (0, 600]
      savgol_polyorder: 3                   # Savitzky-Golay polynomial order (>= 2: second derivatives); range [2, 10]
  imu_resampling: match_tg                  # IMU onto the TG grid: the TG's own zero-phase smoother (gyros: attitude, accels: position smoothing), the mean per grid cell, or linear interpolation; one of match_tg, cell_average, interpolate
  time_alignment:
    mode: estimate                          # GNSS / heading lags: estimated by Pearson cross-correlation on top of the given offsets (METHOD.md Q5), or the given offsets only; one of estimate, given
    gnss_offset_ms: 0                       # [ms] added to the GNSS time stamps (a stream stamped 200 ms late: -200); range [-10000, 10000]
    heading_offset_ms: 0                    # [ms] added to the heading time stamps; range [-10000, 10000]
    external_attitude_offset_ms: 0          # [ms] added to the external roll/pitch time stamps; range [-10000, 10000]
    max_lag_s: 1                            # [s] lag search range +-max_lag_s; range (0, 10]
    min_correlation: 0.5                    # a correlation peak below this is not trusted (offset kept, warning); range [0, 1]
    estimate_gnss: true                     # estimate the GNSS lag (vertical acceleration)
    estimate_heading: true                  # estimate the heading lag (yaw rate)
  seed:
    prior_gyro_dps: [0, 0, 0]               # [deg/s] prior gyro bias: the none strategy's result, the EKF pass is frozen at it; range [-10, 10]
    prior_accel_mps2: [0, 0, 0]             # [m/s^2] prior accelerometer bias (kept for accel x/y unless init.xy refines them); range [-5, 5]
    prior_gyro_sigma_dps: [0.2, 0.2, 0.2]   # [deg/s] 1-sigma of the prior gyro bias (seed sigma of unobserved axes); range (0, 10]
    prior_accel_sigma_mps2: [0.05, 0.05, 0.05] # [m/s^2] 1-sigma of the prior accelerometer bias; range (0, 5]
    min_gyro_sigma_dps: 0.005               # [deg/s] floor of the seed sigma of an estimated gyro bias; range (0, 10]
    min_accel_sigma_mps2: 3.0e-04           # [m/s^2] floor of the seed sigma of an estimated accelerometer bias; range (0, 5]
  # X/Y accelerometer refinement by altitude-drift minimisation: method, residual, Ceres, grid, guard
  xy:
    method: xy_ceres                        # xy_ceres: Ceres least squares over the per-epoch altitude residuals; xy_grid: the paper's coordinate-descent grid loop; none: keep the strategy's X/Y; one of xy_ceres, xy_grid, none
    joint_z: true                           # refine accel z together with x and y (recommended: the strategy's z error alone drifts the unaided altitude by far more than x / y do)
    residual: innovation                    # innovation: height innovations of a height-aided re-run; difference: EKF - GNSS antenna height without height aiding; increment: difference of the height increments over increment_interval_s; one of innovation, difference, increment
    increment_interval_s: 10                # [s] residual increment: span of the increments; range (0, 3600]
    skip_initial_s: 0                       # [s] GNSS epochs this long after the filter's initialisation are not compared; range [0, 1000000]
    vertical_velocity: false                # fuse the GNSS vertical velocity in the re-runs (off: it would pin the vertical channel the objective measures)
    rerun_covariance_interval_s: 0          # [s] covariance propagation interval of the re-runs; 0: the filter's covariance_interval_ms; range [0, 10]
    lower_mps2: [-0.3, -0.3, -0.5]          # [m/s^2] xy_ceres: lower bounds of the refined accel bias [x, y, z]; range [-10, 0]
    upper_mps2: [0.3, 0.3, 0.5]             # [m/s^2] xy_ceres: upper bounds of the refined accel bias [x, y, z]; range [0, 10]
    loss: none                              # xy_ceres: robust loss on the per-epoch residuals; one of none, huber, cauchy
    loss_scale_m: 1                         # [m] xy_ceres: scale of the robust loss; range (0, 1000000]
    diff_step_mps2: 1.0e-04                 # [m/s^2] central-difference step on the accel bias (from the measured EKF noise and curvature); range (0, 0.01]
    diff_step_z_mps2: 1.0e-06               # [m/s^2] central-difference step on accel z (joint_z): z is ~250x more sensitive than x / y; range (0, 0.01]
    max_iterations: 30                      # xy_ceres: maximum trust-region iterations; range [1, 1000]
    function_tolerance: 1.0e-10             # xy_ceres: relative cost-decrease tolerance; range (0, 1]
    gradient_tolerance: 1.0e-12             # xy_ceres: projected-gradient tolerance; range (0, 1]
    parameter_tolerance: 1.0e-06            # xy_ceres: relative step tolerance; range (0, 1]
    rerun_open_gates: true                  # the re-runs fuse every GNSS fix and heading without the chi-square gates and never reset, so the objective is smooth in the candidate (with the gates it has cliffs and false minima); outliers then reach the residuals (use loss huber)
    coarse_points: 5                        # xy_ceres: start from the best of the strategy's estimate and an N x N grid over [grid_min_mps2, grid_max_mps2]^2 (N^2 EKF re-runs; finds the right basin for large biases); 0: the estimate only; range [0, 51]
    grid_min_mps2: -0.2                     # [m/s^2] xy_grid (and the xy_ceres coarse stage): lower end of the scanned range; range [-10, 10]
    grid_max_mps2: 0.2                      # [m/s^2] xy_grid (and the xy_ceres coarse stage): upper end of the scanned range; range [-10, 10]
    grid_step_mps2: 0.01                    # [m/s^2] xy_grid: grid step (the paper's 0.01); range (0, 10]
    grid_max_loops: 10                      # xy_grid: maximum x-then-y loops (and refinement passes); range [1, 100]
    refine_tolerance_mps2: 1.0e-04          # [m/s^2] xy_grid: golden-section refinement below the grid step down to this interval; range (0, 10]
    parallel: true                          # evaluate independent EKF re-runs concurrently
    threads: 2                              # worker threads when parallel; range [1, 64]
    guard_max_sigma_mps2: 0.01              # [m/s^2] observability guard: keep the prior when the 1-sigma of x or y exceeds this; range (0, 1000]
    guard_max_condition: 100000000          # observability guard: keep the prior when cond(J'J) exceeds this; range [1, 1.0e+300]

# what `shipnav run` reads: recorded IMU CSV and NMEA files, a truth file, a live UDP port
input:
  voyage_dir: ""                            # directory written by `shipnav simulate` (imu.csv, gnss.nmea, heading.nmea, speedlog.nmea, truth.csv)
  imu_csv: ""                               # IMU CSV file (header row; see input.imu)
  nmea_files: []                            # recorded NMEA 0183 logs, any mix of sentences
  # e.g. nmea_files: [{path: <string>}]
  nmea_checksum: required                   # required (IEC 61162-1); optional: a missing checksum is accepted; ignore_mismatch: debugging only; one of required, optional, ignore_mismatch
  truth_csv: ""                             # truth trajectory (the simulator's truth.csv): adds error columns and a summary
  # the IMU CSV layout: columns, units, axis mapping, mounting, clock offset
  imu:
    layout: simulator                       # simulator: the columns `shipnav simulate` writes (detected); columns: the names below; one of simulator, columns
    kind: rate                              # columns layout: rates or increments; one of rate, increment
    time_column: "t_ns"                     # columns layout: time column
    time_unit: ns                           # columns layout: unit of the time column; one of ns, us, ms, s
    dt_column: "dt_ns"                      # increments: interval column (empty: from consecutive times)
    gyro_x_column: "gyro_x_radps"           # columns layout: gyro x column
    accel_x_column: "accel_x_mps2"          # columns layout: accelerometer x column
    gyro_y_column: "gyro_y_radps"           # columns layout: gyro y column
    accel_y_column: "accel_y_mps2"          # columns layout: accelerometer y column
    gyro_z_column: "gyro_z_radps"           # columns layout: gyro z column
    accel_z_column: "accel_z_mps2"          # columns layout: accelerometer z column
    gyro_unit: rad/s                        # columns layout: gyro unit (rates or increments); one of rad/s, deg/s, rad, deg
    accel_unit: m/s^2                       # columns layout: accelerometer unit; one of m/s^2, g, m/s
    axis_map: xyz                           # case axes x, y, z taken from these columns (e.g. yxz swaps x and y); one of xyz, xzy, yxz, yzx, zxy, zyx
    axis_sign: +++                          # sign of each mapped case axis, e.g. +-- for a case mounted upside down; one of +++, ++-, +-+, +--, -++, -+-, --+, ---
    mounting_roll_deg: 0                    # [deg] IMU case roll relative to the body frame FRD; range [-180, 180]
    mounting_pitch_deg: 0                   # [deg] IMU case pitch relative to FRD; range [-90, 90]
    mounting_yaw_deg: 0                     # [deg] IMU case yaw relative to FRD; range [-180, 180]
    clock_offset_ms: 0                      # [ms] UTC = IMU clock + this offset; range [-1000000000, 1000000000]
  # live NMEA over UDP (plain or IEC 61162-450)
  udp:
    enabled: false                          # also listen for NMEA datagrams (plain or IEC 61162-450); needs `run --realtime`
    bind_address: "127.0.0.1"               # local IPv4 address (0.0.0.0: every interface)
    port: 10110                             # UDP port (10110: the common NMEA-over-UDP port); range [1, 65535]
    multicast_group: ""                     # IPv4 multicast group to join (e.g. 239.192.0.1 for IEC 61162-450); empty: none
    idle_timeout_s: 5                       # [s] the run ends when the files are done and no datagram arrived for this long; range (0, 86400]
    hold_s: 0.2                             # [s] deliver each sample this long after it is due, so that datagrams of the same instant arrive first; range [0, 60]

# files and NMEA output of a run: directory, navigation CSV, KML/GPX tracks, NMEA log and UDP
output:
  directory: "shipnav-out"                  # directory of the run's files (created if missing)
  nav_csv: true                             # write the navigation CSV
  nav_csv_interval_s: 1                     # [s] navigation CSV row spacing; 0 = every solution; range [0, 3600]
  kml: true                                 # write the KML 2.2 track (GNSS outages as separate segments) at the end
  gpx: true                                 # write the GPX 1.1 track (one trkseg per aided / outage stretch) at the end
  track_interval_s: 1                       # [s] KML/GPX track point spacing; 0 = every solution (mode changes are always recorded); range [0, 86400]
  # NMEA 0183 output of the navigation solution
  nmea:
    log: true                               # write the output sentences to output.nmea.log_file (nav.nmea) in the output directory
    log_file: "nav.nmea"                    # NMEA log file name (appended to), relative to the directory
    # NMEA output over UDP
    udp:
      enabled: false                        # send the output sentences over UDP
      host: "127.0.0.1"                     # IPv4 destination address (unicast, multicast or broadcast)
      port: 10111                           # UDP destination port; range [1, 65535]
      format: plain                         # plain NMEA text, or IEC 61162-450 datagrams (UdPbC header + TAG blocks); one of plain, 61162-450
      source_id: "IN0001"                   # IEC 61162-450 source id: 2 letters/digits + 4 digits
    # output rate of each sentence (0: off)
    rates:
      gga_hz: 1                             # [Hz] INGGA rate (quality 6 while not GNSS-aided); 0 = off; range [0, 100]
      rmc_hz: 1                             # [Hz] INRMC rate (mode E while coasting); 0 = off; range [0, 100]
      vtg_hz: 1                             # [Hz] INVTG rate; 0 = off; range [0, 100]
      zda_hz: 1                             # [Hz] INZDA rate; 0 = off; range [0, 100]
      hdt_hz: 10                            # [Hz] INHDT rate; 0 = off; range [0, 100]
      ths_hz: 10                            # [Hz] INTHS rate (mode E while coasting); 0 = off; range [0, 100]
      rot_hz: 10                            # [Hz] INROT rate (deg/min, + = bow to starboard); 0 = off; range [0, 100]
      pashr_hz: 10                          # [Hz] PASHR attitude rate (heading, roll, pitch, sigmas); 0 = off; range [0, 100]

# the Fast DDS sink: domain, transport, topics with rate limits and QoS, ROS 2 topics, security
dds:
  enabled: false                            # publish the navigation state over Fast DDS
  domain_id: 0                              # DDS domain (ROS_DOMAIN_ID of the ROS 2 side); range [0, 232]
  transport: shm                            # shm: this host only; udp: unicast on the allow-listed interfaces; discovery_server: udp with discovery through a Fast DDS discovery server (builtin transports are always off); one of shm, udp, shm_udp, discovery_server
  interfaces: "127.0.0.1"                   # udp transports: comma-separated IPv4 addresses of the interfaces DDS may use (allow-list)
  initial_peers: "127.0.0.1"                # udp transports: comma-separated IPv4 addresses of the hosts to discover (unicast, no multicast)
  discovery_server: "127.0.0.1:11811"       # discovery_server transport: "ipv4:port" of the Fast DDS discovery server with id 0
  participant_name: "shipnav"               # DDS participant name
  map_frame: "map"                          # ROS frame_id of Odometry (local ENU plane at the first valid solution)
  body_frame: "base_link"                   # ROS child_frame_id of Odometry and frame_id of Imu (FLU body)
  gnss_frame: "gnss"                        # ROS frame_id of NavSatFix
  shipnav_topics: true                      # publish shipnav's own NavState, InitReport and Health topics
  ros2_topics: true                         # publish ROS 2 sensor_msgs/NavSatFix, sensor_msgs/Imu and nav_msgs/Odometry (ENU / FLU, rt/ prefix)
  queue_depth: 64                           # samples buffered between the navigation loop and the publisher thread; when full the oldest is dropped and counted (publish never blocks); range [1, 100000]
  nav_state:
    enabled: true                           # publish shipnav_msgs/NavState
    name: "shipnav/nav_state"               # DDS topic name
    max_rate_hz: 0                          # [Hz] rate limit: at most this many samples per second are published; 0: every sample; range [0, 1000]
    reliability: reliable                   # writer reliability; a reliable writer also serves best-effort readers (ROS 2 default: reliable); one of reliable, best_effort
    durability: volatile                    # transient_local: late-joining readers receive the last history_depth samples; one of volatile, transient_local
    history_depth: 10                       # KEEP_LAST depth of the writer; range [1, 10000]
    deadline_ms: 0                          # [ms] offered deadline: the writer promises a sample at least this often; 0: none; range [0, 3600000]
  init_report:
    enabled: true                           # publish shipnav_msgs/InitReport
    name: "shipnav/init_report"             # DDS topic name
    max_rate_hz: 0                          # [Hz] rate limit: at most this many samples per second are published; 0: every sample; range [0, 1000]
    reliability: reliable                   # writer reliability; a reliable writer also serves best-effort readers (ROS 2 default: reliable); one of reliable, best_effort
    durability: transient_local             # transient_local: late-joining readers receive the last history_depth samples; one of volatile, transient_local
    history_depth: 1                        # KEEP_LAST depth of the writer; range [1, 10000]
    deadline_ms: 0                          # [ms] offered deadline: the writer promises a sample at least this often; 0: none; range [0, 3600000]
  health:
    enabled: true                           # publish shipnav_msgs/Health
    name: "shipnav/health"                  # DDS topic name
    max_rate_hz: 1                          # [Hz] rate limit: at most this many samples per second are published; 0: every sample; range [0, 1000]
    reliability: reliable                   # writer reliability; a reliable writer also serves best-effort readers (ROS 2 default: reliable); one of reliable, best_effort
    durability: volatile                    # transient_local: late-joining readers receive the last history_depth samples; one of volatile, transient_local
    history_depth: 10                       # KEEP_LAST depth of the writer; range [1, 10000]
    deadline_ms: 0                          # [ms] offered deadline: the writer promises a sample at least this often; 0: none; range [0, 3600000]
  navsatfix:
    enabled: true                           # publish sensor_msgs/NavSatFix
    name: "rt/shipnav/fix"                  # DDS topic name: "rt/" + the ROS 2 topic without its leading slash
    max_rate_hz: 10                         # [Hz] rate limit: at most this many samples per second are published; 0: every sample; range [0, 1000]
    reliability: reliable                   # writer reliability; a reliable writer also serves best-effort readers (ROS 2 default: reliable); one of reliable, best_effort
    durability: volatile                    # transient_local: late-joining readers receive the last history_depth samples; one of volatile, transient_local
    history_depth: 10                       # KEEP_LAST depth of the writer; range [1, 10000]
    deadline_ms: 0                          # [ms] offered deadline: the writer promises a sample at least this often; 0: none; range [0, 3600000]
  imu:
    enabled: true                           # publish sensor_msgs/Imu
    name: "rt/shipnav/imu"                  # DDS topic name: "rt/" + the ROS 2 topic without its leading slash
    max_rate_hz: 0                          # [Hz] rate limit: at most this many samples per second are published; 0: every sample; range [0, 1000]
    reliability: reliable                   # writer reliability; a reliable writer also serves best-effort readers (ROS 2 default: reliable); one of reliable, best_effort
    durability: volatile                    # transient_local: late-joining readers receive the last history_depth samples; one of volatile, transient_local
    history_depth: 10                       # KEEP_LAST depth of the writer; range [1, 10000]
    deadline_ms: 0                          # [ms] offered deadline: the writer promises a sample at least this often; 0: none; range [0, 3600000]
  odometry:
    enabled: true                           # publish nav_msgs/Odometry
    name: "rt/shipnav/odom"                 # DDS topic name: "rt/" + the ROS 2 topic without its leading slash
    max_rate_hz: 0                          # [Hz] rate limit: at most this many samples per second are published; 0: every sample; range [0, 1000]
    reliability: reliable                   # writer reliability; a reliable writer also serves best-effort readers (ROS 2 default: reliable); one of reliable, best_effort
    durability: volatile                    # transient_local: late-joining readers receive the last history_depth samples; one of volatile, transient_local
    history_depth: 10                       # KEEP_LAST depth of the writer; range [1, 10000]
    deadline_ms: 0                          # [ms] offered deadline: the writer promises a sample at least this often; 0: none; range [0, 3600000]
  security:
    enabled: false                          # DDS Security (PKI-DH authentication, access control, AES-GCM encryption); needs every file below
    identity_ca: ""                         # CA certificate that signed the identities (PEM file)
    permissions_ca: ""                      # CA certificate that signed governance and permissions (PEM file)
    identity_cert: ""                       # this participant's certificate (PEM file)
    private_key: ""                         # this participant's private key (PEM file)
    governance: ""                          # signed governance document (S/MIME .p7s)
    permissions: ""                         # signed permissions document of this identity (S/MIME .p7s)
