// The YAML `init.xy` section (init/xy_config.hpp): the X/Y accelerometer refinement by altitude-drift
// minimisation (METHOD.md section 6, Q12-Q15). Key names = the refiners' parameter names (init::to_params), so
// the same text configures the refiner through the registry.
#include <Eigen/Core>

#include "init/xy_config.hpp"
#include "io/config_keys.hpp"

namespace shipnav::io::schema {

void init_xy_keys(Keys& k) {
  k.enumeration<init::XyMethod>("method",
                                {{"xy_ceres", init::XyMethod::kCeres},
                                 {"xy_grid", init::XyMethod::kGrid},
                                 {"none", init::XyMethod::kNone}},
                                init::XyMethod::kCeres,
                                "xy_ceres: Ceres least squares over the per-epoch altitude residuals; xy_grid: the "
                                "paper's coordinate-descent grid loop; none: keep the strategy's X/Y",
                                SHIPNAV_CFG(init_xy.method));
  k.boolean("joint_z", true,
            "refine accel z together with x and y (recommended: the strategy's z error alone drifts the unaided "
            "altitude by far more than x / y do)",
            SHIPNAV_CFG(init_xy.joint_z));
  k.enumeration<init::XyResidual>(
      "residual",
      {{"innovation", init::XyResidual::kInnovation},
       {"difference", init::XyResidual::kDifference},
       {"increment", init::XyResidual::kIncrement}},
      init::XyResidual::kInnovation,
      "innovation: height innovations of a height-aided re-run; difference: EKF - GNSS antenna height without "
      "height aiding; increment: difference of the height increments over increment_interval_s",
      SHIPNAV_CFG(init_xy.residual));
  k.number("increment_interval_s", kSec, open_closed(0.0, 3600.0), 10.0, "residual increment: span of the increments",
           SHIPNAV_CFG(init_xy.increment_interval_s));
  k.number("skip_initial_s", kSec, closed(0.0, 1e6), 0.0,
           "GNSS epochs this long after the filter's initialisation are not compared",
           SHIPNAV_CFG(init_xy.skip_initial_s));
  k.boolean("vertical_velocity", false,
            "fuse the GNSS vertical velocity in the re-runs (off: it would pin the vertical channel the objective "
            "measures)",
            SHIPNAV_CFG(init_xy.vertical_velocity));
  k.number("rerun_covariance_interval_s", kSec, closed(0.0, 10.0), 0.0,
           "covariance propagation interval of the re-runs; 0: the filter's covariance_interval_ms",
           SHIPNAV_CFG(init_xy.rerun_covariance_interval_s));
  k.vector<3>("lower_mps2", kMps2, closed(-10.0, 0.0), Eigen::Vector3d(-0.3, -0.3, -0.5), true,
              "xy_ceres: lower bounds of the refined accel bias [x, y, z]", SHIPNAV_CFG(init_xy.lower_mps2));
  k.vector<3>("upper_mps2", kMps2, closed(0.0, 10.0), Eigen::Vector3d(0.3, 0.3, 0.5), true,
              "xy_ceres: upper bounds of the refined accel bias [x, y, z]", SHIPNAV_CFG(init_xy.upper_mps2));
  k.enumeration<init::XyLoss>("loss",
                              {{"none", init::XyLoss::kNone},
                               {"huber", init::XyLoss::kHuber},
                               {"cauchy", init::XyLoss::kCauchy}},
                              init::XyLoss::kNone, "xy_ceres: robust loss on the per-epoch residuals",
                              SHIPNAV_CFG(init_xy.loss));
  k.number("loss_scale_m", kMeter, open_closed(0.0, 1e6), 1.0, "xy_ceres: scale of the robust loss",
           SHIPNAV_CFG(init_xy.loss_scale_m));
  k.number("diff_step_mps2", kMps2, open_closed(0.0, 0.01), 1e-4,
           "central-difference step on the accel bias (from the measured EKF noise and curvature)",
           SHIPNAV_CFG(init_xy.diff_step_mps2));
  k.number("diff_step_z_mps2", kMps2, open_closed(0.0, 0.01), 1e-6,
           "central-difference step on accel z (joint_z): z is ~250x more sensitive than x / y",
           SHIPNAV_CFG(init_xy.diff_step_z_mps2));
  k.integer("max_iterations", closed(1, 1000), 30, "xy_ceres: maximum trust-region iterations",
            SHIPNAV_CFG(init_xy.max_iterations));
  k.number("function_tolerance", kNoUnit, open_closed(0.0, 1.0), 1e-10, "xy_ceres: relative cost-decrease tolerance",
           SHIPNAV_CFG(init_xy.function_tolerance));
  k.number("gradient_tolerance", kNoUnit, open_closed(0.0, 1.0), 1e-12, "xy_ceres: projected-gradient tolerance",
           SHIPNAV_CFG(init_xy.gradient_tolerance));
  k.number("parameter_tolerance", kNoUnit, open_closed(0.0, 1.0), 1e-6, "xy_ceres: relative step tolerance",
           SHIPNAV_CFG(init_xy.parameter_tolerance));
  k.boolean("rerun_open_gates", true,
            "the re-runs fuse every GNSS fix and heading without the chi-square gates and never reset, so the "
            "objective is smooth in the candidate (with the gates it has cliffs and false minima); outliers then "
            "reach the residuals (use loss huber)",
            SHIPNAV_CFG(init_xy.rerun_open_gates));
  k.integer("coarse_points", closed(0, 51), 5,
            "xy_ceres: start from the best of the strategy's estimate and an N x N grid over [grid_min_mps2, "
            "grid_max_mps2]^2 (N^2 EKF re-runs; finds the right basin for large biases); 0: the estimate only",
            SHIPNAV_CFG(init_xy.coarse_points));
  k.number("grid_min_mps2", kMps2, closed(-10.0, 10.0), -0.2, "xy_grid (and the xy_ceres coarse stage): lower end of the scanned range",
           SHIPNAV_CFG(init_xy.grid_min_mps2));
  k.number("grid_max_mps2", kMps2, closed(-10.0, 10.0), 0.2, "xy_grid (and the xy_ceres coarse stage): upper end of the scanned range",
           SHIPNAV_CFG(init_xy.grid_max_mps2));
  k.number("grid_step_mps2", kMps2, open_closed(0.0, 10.0), 0.01, "xy_grid: grid step (the paper's 0.01)",
           SHIPNAV_CFG(init_xy.grid_step_mps2));
  k.integer("grid_max_loops", closed(1, 100), 10, "xy_grid: maximum x-then-y loops (and refinement passes)",
            SHIPNAV_CFG(init_xy.grid_max_loops));
  k.number("refine_tolerance_mps2", kMps2, open_closed(0.0, 10.0), 1e-4,
           "xy_grid: golden-section refinement below the grid step down to this interval",
           SHIPNAV_CFG(init_xy.refine_tolerance_mps2));
  k.boolean("parallel", true, "evaluate independent EKF re-runs concurrently", SHIPNAV_CFG(init_xy.parallel));
  k.integer("threads", closed(1, 64), 2, "worker threads when parallel", SHIPNAV_CFG(init_xy.threads));
  k.number("guard_max_sigma_mps2", kMps2, open_closed(0.0, 1e3), 1e-2,
           "observability guard: keep the prior when the 1-sigma of x or y exceeds this",
           SHIPNAV_CFG(init_xy.guard_max_sigma_mps2));
  k.number("guard_max_condition", kNoUnit, closed(1.0, 1e300), 1e8,
           "observability guard: keep the prior when cond(J'J) exceeds this", SHIPNAV_CFG(init_xy.guard_max_condition));
}

}  // namespace shipnav::io::schema
