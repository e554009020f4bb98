#include "init/xy_config.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

namespace shipnav::init {

const char* to_string(XyMethod m) {
  switch (m) {
    case XyMethod::kNone: return "none";
    case XyMethod::kCeres: return "xy_ceres";
    case XyMethod::kGrid: return "xy_grid";
  }
  return "?";
}

const char* to_string(XyResidual r) {
  switch (r) {
    case XyResidual::kDifference: return "difference";
    case XyResidual::kInnovation: return "innovation";
    case XyResidual::kIncrement: return "increment";
  }
  return "?";
}

const char* to_string(XyLoss l) {
  switch (l) {
    case XyLoss::kNone: return "none";
    case XyLoss::kHuber: return "huber";
    case XyLoss::kCauchy: return "cauchy";
  }
  return "?";
}

namespace {

std::string bad(const std::string& field, const std::string& what) { return "init.xy." + field + " " + what; }

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string XyRefineConfig::validate() const {
  if (!(std::isfinite(increment_interval_s) && increment_interval_s > 0.0 && increment_interval_s <= 3600.0)) {
    return bad("increment_interval_s", "must be in (0, 3600] s");
  }
  if (!(std::isfinite(rerun_covariance_interval_s) && rerun_covariance_interval_s >= 0.0 &&
        rerun_covariance_interval_s <= 10.0)) {
    return bad("rerun_covariance_interval_s", "must be in [0, 10] s");
  }
  if (!(std::isfinite(skip_initial_s) && skip_initial_s >= 0.0)) return bad("skip_initial_s", "must be >= 0 s");
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(lower_mps2[i]) || !std::isfinite(upper_mps2[i]) || !(lower_mps2[i] < upper_mps2[i])) {
      return bad("lower_mps2", "must be finite and below init.xy.upper_mps2 on every axis");
    }
    if (lower_mps2[i] > 0.0 || upper_mps2[i] < 0.0) {
      return bad("lower_mps2", "and init.xy.upper_mps2 must bracket 0 on every axis");
    }
  }
  if (!positive(loss_scale_m)) return bad("loss_scale_m", "must be > 0 m");
  if (!(positive(diff_step_mps2) && diff_step_mps2 <= 0.01)) return bad("diff_step_mps2", "must be in (0, 0.01] m/s^2");
  if (!(positive(diff_step_z_mps2) && diff_step_z_mps2 <= 0.01)) {
    return bad("diff_step_z_mps2", "must be in (0, 0.01] m/s^2");
  }
  if (max_iterations < 1 || max_iterations > 1000) return bad("max_iterations", "must be in [1, 1000]");
  if (!positive(function_tolerance)) return bad("function_tolerance", "must be > 0");
  if (!positive(gradient_tolerance)) return bad("gradient_tolerance", "must be > 0");
  if (!positive(parameter_tolerance)) return bad("parameter_tolerance", "must be > 0");
  if (!std::isfinite(grid_min_mps2) || !std::isfinite(grid_max_mps2) || !(grid_min_mps2 < grid_max_mps2)) {
    return bad("grid_min_mps2", "must be finite and below init.xy.grid_max_mps2");
  }
  if (!positive(grid_step_mps2) || grid_step_mps2 > grid_max_mps2 - grid_min_mps2) {
    return bad("grid_step_mps2", "must be > 0 and not larger than the grid range");
  }
  if ((grid_max_mps2 - grid_min_mps2) / grid_step_mps2 > 10000.0) {
    return bad("grid_step_mps2", "gives more than 10000 grid points");
  }
  if (grid_max_loops < 1 || grid_max_loops > 100) return bad("grid_max_loops", "must be in [1, 100]");
  if (coarse_points != 0 && (coarse_points < 2 || coarse_points > 51)) {
    return bad("coarse_points", "must be 0 (off) or in [2, 51]");
  }
  if (!(positive(refine_tolerance_mps2) && refine_tolerance_mps2 <= grid_step_mps2)) {
    return bad("refine_tolerance_mps2", "must be > 0 and <= init.xy.grid_step_mps2");
  }
  if (threads < 1 || threads > 64) return bad("threads", "must be in [1, 64]");
  if (!positive(guard_max_sigma_mps2)) return bad("guard_max_sigma_mps2", "must be > 0 m/s^2");
  if (!(std::isfinite(guard_max_condition) && guard_max_condition >= 1.0)) {
    return bad("guard_max_condition", "must be >= 1");
  }
  return {};
}

const std::vector<std::string>& xy_param_keys() {
  static const std::vector<std::string> keys{
      "method",           "joint_z",           "residual",           "increment_interval_s", "skip_initial_s", "vertical_velocity",
      "rerun_covariance_interval_s", "lower_mps2",       "upper_mps2",        "loss",               "loss_scale_m",         "diff_step_mps2", "diff_step_z_mps2",
      "max_iterations",   "function_tolerance", "gradient_tolerance", "parameter_tolerance",  "coarse_points", "rerun_open_gates", "grid_min_mps2",
      "grid_max_mps2",    "grid_step_mps2",    "grid_max_loops",     "refine_tolerance_mps2", "parallel",
      "threads",          "guard_max_sigma_mps2", "guard_max_condition"};
  return keys;
}

StrategyParams to_params(const XyRefineConfig& c, const std::string& prefix) {
  auto vec = [](const Eigen::Vector3d& v) { return fmt(v.x()) + "," + fmt(v.y()) + "," + fmt(v.z()); };
  std::map<std::string, std::string> m{
      {"method", to_string(c.method)},
      {"joint_z", c.joint_z ? "true" : "false"},
      {"residual", to_string(c.residual)},
      {"increment_interval_s", fmt(c.increment_interval_s)},
      {"skip_initial_s", fmt(c.skip_initial_s)},
      {"vertical_velocity", c.vertical_velocity ? "true" : "false"},
      {"rerun_covariance_interval_s", fmt(c.rerun_covariance_interval_s)},
      {"lower_mps2", vec(c.lower_mps2)},
      {"upper_mps2", vec(c.upper_mps2)},
      {"loss", to_string(c.loss)},
      {"loss_scale_m", fmt(c.loss_scale_m)},
      {"diff_step_mps2", fmt(c.diff_step_mps2)},
      {"diff_step_z_mps2", fmt(c.diff_step_z_mps2)},
      {"max_iterations", std::to_string(c.max_iterations)},
      {"function_tolerance", fmt(c.function_tolerance)},
      {"gradient_tolerance", fmt(c.gradient_tolerance)},
      {"parameter_tolerance", fmt(c.parameter_tolerance)},
      {"coarse_points", std::to_string(c.coarse_points)},
      {"rerun_open_gates", c.rerun_open_gates ? "true" : "false"},
      {"grid_min_mps2", fmt(c.grid_min_mps2)},
      {"grid_max_mps2", fmt(c.grid_max_mps2)},
      {"grid_step_mps2", fmt(c.grid_step_mps2)},
      {"grid_max_loops", std::to_string(c.grid_max_loops)},
      {"refine_tolerance_mps2", fmt(c.refine_tolerance_mps2)},
      {"parallel", c.parallel ? "true" : "false"},
      {"threads", std::to_string(c.threads)},
      {"guard_max_sigma_mps2", fmt(c.guard_max_sigma_mps2)},
      {"guard_max_condition", fmt(c.guard_max_condition)},
  };
  return StrategyParams(std::move(m), prefix);
}

namespace {

Eigen::Vector3d parse_vec(const StrategyParams& p, const std::string& key, const Eigen::Vector3d& def) {
  if (!p.has(key)) return def;
  std::string s = p.text(key, "");
  for (char& ch : s) {
    if (ch == ',' || ch == '[' || ch == ']') ch = ' ';
  }
  std::istringstream in(s);
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!(in >> v[i]) || !std::isfinite(v[i])) {
      throw std::invalid_argument(p.prefix() + "." + key + " must be three numbers \"x,y,z\" (got \"" +
                                  p.text(key, "") + "\")");
    }
  }
  std::string rest;
  if (in >> rest) {
    throw std::invalid_argument(p.prefix() + "." + key + " must be three numbers \"x,y,z\" (got \"" +
                                p.text(key, "") + "\")");
  }
  return v;
}

}  // namespace

XyRefineConfig xy_config_from_params(const StrategyParams& p, const XyRefineConfig& d) {
  XyRefineConfig c = d;
  const std::string m = p.choice("method", to_string(d.method), {"none", "xy_ceres", "xy_grid"});
  c.method = m == "none" ? XyMethod::kNone : m == "xy_grid" ? XyMethod::kGrid : XyMethod::kCeres;
  c.joint_z = p.boolean("joint_z", d.joint_z);
  const std::string r = p.choice("residual", to_string(d.residual), {"difference", "innovation", "increment"});
  c.residual = r == "innovation" ? XyResidual::kInnovation
               : r == "increment" ? XyResidual::kIncrement
                                  : XyResidual::kDifference;
  c.increment_interval_s = p.number("increment_interval_s", d.increment_interval_s, 1e-3, 3600.0);
  c.skip_initial_s = p.number("skip_initial_s", d.skip_initial_s, 0.0, 1e7);
  c.vertical_velocity = p.boolean("vertical_velocity", d.vertical_velocity);
  c.rerun_covariance_interval_s =
      p.number("rerun_covariance_interval_s", d.rerun_covariance_interval_s, 0.0, 10.0);
  c.lower_mps2 = parse_vec(p, "lower_mps2", d.lower_mps2);
  c.upper_mps2 = parse_vec(p, "upper_mps2", d.upper_mps2);
  const std::string l = p.choice("loss", to_string(d.loss), {"none", "huber", "cauchy"});
  c.loss = l == "huber" ? XyLoss::kHuber : l == "cauchy" ? XyLoss::kCauchy : XyLoss::kNone;
  c.loss_scale_m = p.number("loss_scale_m", d.loss_scale_m, 1e-9, 1e9);
  c.diff_step_mps2 = p.number("diff_step_mps2", d.diff_step_mps2, 1e-12, 0.01);
  c.diff_step_z_mps2 = p.number("diff_step_z_mps2", d.diff_step_z_mps2, 1e-12, 0.01);
  c.max_iterations = static_cast<int>(p.integer("max_iterations", d.max_iterations, 1, 1000));
  c.function_tolerance = p.number("function_tolerance", d.function_tolerance, 1e-30, 1.0);
  c.gradient_tolerance = p.number("gradient_tolerance", d.gradient_tolerance, 1e-30, 1.0);
  c.parameter_tolerance = p.number("parameter_tolerance", d.parameter_tolerance, 1e-30, 1.0);
  c.coarse_points = static_cast<int>(p.integer("coarse_points", d.coarse_points, 0, 51));
  c.rerun_open_gates = p.boolean("rerun_open_gates", d.rerun_open_gates);
  c.grid_min_mps2 = p.number("grid_min_mps2", d.grid_min_mps2, -10.0, 10.0);
  c.grid_max_mps2 = p.number("grid_max_mps2", d.grid_max_mps2, -10.0, 10.0);
  c.grid_step_mps2 = p.number("grid_step_mps2", d.grid_step_mps2, 1e-9, 10.0);
  c.grid_max_loops = static_cast<int>(p.integer("grid_max_loops", d.grid_max_loops, 1, 100));
  c.refine_tolerance_mps2 = p.number("refine_tolerance_mps2", d.refine_tolerance_mps2, 1e-12, 10.0);
  c.parallel = p.boolean("parallel", d.parallel);
  c.threads = static_cast<int>(p.integer("threads", d.threads, 1, 64));
  c.guard_max_sigma_mps2 = p.number("guard_max_sigma_mps2", d.guard_max_sigma_mps2, 1e-12, 1e3);
  c.guard_max_condition = p.number("guard_max_condition", d.guard_max_condition, 1.0, 1e300);
  if (const std::string err = c.validate(); !err.empty()) {
    // validate() names the YAML path; restate it with this prefix when it differs.
    throw std::invalid_argument(p.prefix() == "init.xy" ? err : p.prefix() + ": " + err);
  }
  return c;
}

}  // namespace shipnav::init
