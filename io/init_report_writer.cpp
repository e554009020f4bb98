#include "io/init_report_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {

namespace {

using init::AxisStats;
using init::InitReport;
using init::kAxes;
using init::StrategyReport;
using Json = nlohmann::ordered_json;

/// Human unit factor: rad/s -> deg/s for gyro axes, 1 for accelerometers.
double human(std::size_t axis) { return axis < 3 ? rot::kRadToDeg : 1.0; }
const char* human_unit(std::size_t axis) { return axis < 3 ? "deg/s" : "m/s^2"; }
const char* kAxisTitles[kAxes] = {"GyroX", "GyroY", "GyroZ", "AccX", "AccY", "AccZ"};

std::string cell(double v) { return fmt::format("{:>12.4e}", v); }

/// A quantity of one strategy's axis, in human units.
using Field = double (*)(const AxisStats&, std::size_t axis);

double f_bias(const AxisStats& s, std::size_t a) { return s.bias * human(a); }
double f_mean(const AxisStats& s, std::size_t a) { return s.residual_mean * human(a); }
double f_median(const AxisStats& s, std::size_t a) { return s.residual_median * human(a); }
double f_rms(const AxisStats& s, std::size_t a) { return s.residual_rms * human(a); }
double f_cu(const AxisStats& s, std::size_t) { return s.corr_uncentered; }
double f_cp(const AxisStats& s, std::size_t) { return s.corr_pearson; }
double f_err(const AxisStats& s, std::size_t a) { return s.error * human(a); }

struct Table {
  const char* title;
  Field field;
  bool needs_residuals;
  bool unitless;
};

const Table kTables[] = {
    {"Estimated bias", f_bias, false, false},
    {"Residual mean (d - b)", f_mean, true, false},
    {"Residual median (median(d) - b)", f_median, true, false},
    {"Residual RMS", f_rms, true, false},
    {"Correlation, uncentered: sum(x'y)/sqrt(sum x'^2 sum y^2), x' = x - b", f_cu, true, true},
    {"Correlation, Pearson (independent of b)", f_cp, true, true},
};

std::string header_units(bool unitless) {
  std::string h = fmt::format("{:<16}", "strategy");
  for (std::size_t a = 0; a < kAxes; ++a) {
    h += fmt::format("{:>12}", unitless ? std::string(kAxisTitles[a])
                                        : std::string(kAxisTitles[a]) + "[" + (a < 3 ? "d/s" : "m/s2") + "]");
  }
  return h;
}

std::string strategy_label(const StrategyReport& s) { return s.name + (s.selected ? " *" : ""); }

void text_table(std::ostringstream& o, const InitReport& r, const Table& t) {
  o << t.title << (t.unitless ? "" : "  [gyro deg/s, accel m/s^2]") << "\n";
  o << header_units(t.unitless) << "\n";
  for (const StrategyReport& s : r.strategies) {
    o << fmt::format("{:<16}", strategy_label(s));
    if (!s.ok) {
      o << "  failed: " << s.error << "\n";
      continue;
    }
    for (std::size_t a = 0; a < kAxes; ++a) {
      if (t.needs_residuals && !s.axes[a].has_residuals) {
        o << fmt::format("{:>12}", "-");
      } else {
        o << cell(t.field(s.axes[a], a));
      }
    }
    o << "\n";
  }
  o << "\n";
}

std::string lag_text(const init::LagEstimate& l) {
  if (!l.attempted) return fmt::format("{}: not estimated, offset {:.4f} s", l.stream, l.applied_offset_s);
  return fmt::format("{}: lag {:+.4f} s, peak correlation {:.3f} (zero lag {:.3f}){}{}, applied offset {:+.4f} s",
                     l.stream, l.lag_s, l.peak_correlation, l.zero_lag_correlation, l.trusted ? "" : ", NOT trusted",
                     l.at_boundary ? " (at the search boundary)" : "", l.applied_offset_s);
}

Json vec6(const init::Vector6d& v) {
  Json j = Json::array();
  for (int i = 0; i < 6; ++i) j.push_back(v[i]);
  return j;
}

Json xy_json(const init::XyRefinement& x) {
  Json j;
  j["accel_bias_mps2"] = {x.accel_bias_mps2.x(), x.accel_bias_mps2.y(), x.accel_bias_mps2.z()};
  j["refined_z"] = x.refined_z;
  j["observable"] = x.observable;
  j["iterations"] = x.iterations;
  j["objective_evaluations"] = x.objective_evaluations;
  j["initial_cost"] = x.initial_cost;
  j["final_cost"] = x.final_cost;
  j["termination"] = x.termination;
  j["message"] = x.message;
  Json path = Json::array();
  for (const init::XyRefinement::PathPoint& p : x.path) {
    path.push_back({{"loop", p.loop}, {"axis", std::string(1, p.axis)},
                    {"accel_bias_mps2", {p.accel_bias_mps2.x(), p.accel_bias_mps2.y(), p.accel_bias_mps2.z()}},
                    {"cost_m2", p.cost}});
  }
  j["path"] = path;
  return j;
}

/// One line per X/Y refiner (the selected one first): result, EKF re-runs, cost.
void xy_text(std::ostream& o, const std::string& name, const init::XyRefinement& x, bool selected) {
  o << fmt::format("  {:<10}{:>10} x {:+.5f}  y {:+.5f}  z {:+.6f} m/s^2  {:>4} re-runs  cost {:.6g} -> {:.6g} m^2{}\n",
                   name, selected ? "(used)" : "(compared)", x.accel_bias_mps2.x(), x.accel_bias_mps2.y(),
                   x.accel_bias_mps2.z(), x.objective_evaluations, x.initial_cost, x.final_cost,
                   x.observable ? "" : "  [guard: prior kept]");
}

Json axis_json(const AxisStats& s, std::size_t a) {
  Json j;
  j["axis"] = init::axis_name(a);
  j["unit_si"] = init::axis_si_unit(a);
  j["unit_human"] = human_unit(a);
  j["observable"] = s.observable;
  j["bias_si"] = s.bias;
  j["bias_human"] = s.bias * human(a);
  j["sigma_si"] = s.sigma;
  if (s.has_residuals) {
    j["residual_mean_si"] = s.residual_mean;
    j["residual_median_si"] = s.residual_median;
    j["residual_rms_si"] = s.residual_rms;
    j["residual_mean_human"] = s.residual_mean * human(a);
    j["residual_median_human"] = s.residual_median * human(a);
    j["residual_rms_human"] = s.residual_rms * human(a);
    j["correlation_uncentered"] = s.corr_uncentered;
    j["correlation_pearson"] = s.corr_pearson;
  }
  if (s.has_truth) {
    j["truth_si"] = s.truth;
    j["error_si"] = s.error;
    j["error_human"] = s.error * human(a);
  }
  return j;
}

}  // namespace

std::string render_init_text(const InitReport& r) {
  std::ostringstream o;
  o << "shipnav initialization report\n=============================\n";
  o << fmt::format("selected strategy: {} (marked *)\n", r.selected);
  o << fmt::format("window: {:.1f} s", r.window_length_s);
  if (r.has_pipeline) {
    o << fmt::format(", TG grid {} points at {:g} Hz, attitude source {}", r.grid_points, r.grid_rate_hz,
                     r.attitude_source);
  }
  o << "\nunits: gyro deg/s, accel m/s^2 in every table (no rad/s)\n\n";
  for (const Table& t : kTables) {
    if (t.needs_residuals && !r.has_pipeline) continue;
    text_table(o, r, t);
  }
  if (r.truth) {
    o << "Truth (" << r.truth->source << ")  [gyro deg/s, accel m/s^2]\n" << fmt::format("{:<16}", "truth");
    for (std::size_t a = 0; a < kAxes; ++a) o << cell(r.truth->bias[static_cast<Eigen::Index>(a)] * human(a));
    o << "\n\n";
    text_table(o, r, Table{"Error |b - b_true|", f_err, false, false});
  }
  o << "Final estimate (after X/Y refinement" << (r.xy_method.empty() ? ": none configured" : ": " + r.xy_method)
    << ") and EKF seed\n";
  o << fmt::format("{:<10}{:>14}{:>14}{:>12}{:>8}\n", "axis", "bias", "seed sigma", "unit", "used");
  for (std::size_t a = 0; a < kAxes; ++a) {
    const double seed_bias = a < 3 ? r.seed.gyro_bias_radps[static_cast<Eigen::Index>(a)]
                                   : r.seed.accel_bias_mps2[static_cast<Eigen::Index>(a - 3)];
    o << fmt::format("{:<10}{:>14.5e}{:>14.5e}{:>12}{:>8}\n", init::axis_name(a), seed_bias * human(a),
                     std::sqrt(r.seed.covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a))) * human(a),
                     human_unit(a), r.final_axes[a].observable ? "yes" : "prior");
  }
  for (std::size_t a = 3; a < 5; ++a) {
    o << fmt::format("{} {:+.5f} m/s^2 is an equivalent tilt of {:+.3f} deg (METHOD.md Q18)\n", init::axis_name(a),
                     r.final_axes[a].bias, init::equivalent_tilt_rad(r.final_axes[a].bias) * rot::kRadToDeg);
  }
  o << "\n";
  if (r.has_pipeline) {
    const init::MotionReport& m = r.motion;
    o << fmt::format("Motion: mean speed {:.2f} m/s, track {:.0f} m, heading change {:.1f} deg, body-rate RMS {:.3f} "
                     "deg/s ({})\n",
                     m.mean_speed_mps, m.track_length_m, m.heading_change_rad * rot::kRadToDeg,
                     m.rate_rms_radps * rot::kRadToDeg, m.passed ? "passed" : "FAILED");
    o << fmt::format("{:<10}{:>14}{:>14}{:>10}{:>8}\n", "axis", "motion rms", "noise rms", "motion %", "unit");
    for (std::size_t a = 0; a < kAxes; ++a) {
      o << fmt::format("{:<10}{:>14.4e}{:>14.4e}{:>10.1f}{:>8}\n", init::axis_name(a), m.axes[a].motion_rms * human(a),
                       m.axes[a].noise_rms * human(a), 100.0 * m.axes[a].motion_fraction, human_unit(a));
    }
    o << "Time alignment: " << lag_text(r.gnss_lag) << "; " << lag_text(r.heading_lag) << "\n\n";
  }
  if (r.xy) {
    o << "X/Y refiners (altitude objective, METHOD.md section 6):\n";
    xy_text(o, r.xy_method, *r.xy, true);
    for (const auto& [name, x] : r.xy_compared) xy_text(o, name, x, false);
    if (r.xy_landscape) {
      o << fmt::format("  landscape: {} x {} points, {} EKF re-runs\n", r.xy_landscape->x_mps2.size(),
                       r.xy_landscape->y_mps2.size(), r.xy_landscape->evaluations);
    }
    o << "\n";
  }
  if (!r.warnings.empty()) {
    o << "Warnings:\n";
    for (const auto& w : r.warnings) o << "  - " << w << "\n";
    o << "\n";
  }
  o << "Timings:\n";
  for (const auto& t : r.timings) o << fmt::format("  {:<44}{:>10.3f} s\n", t.stage, t.seconds);
  return o.str();
}

std::string render_init_markdown(const InitReport& r) {
  std::ostringstream o;
  o << "# Initialization report\n\n";
  o << "Selected strategy: **" << r.selected << "**. Window " << fmt::format("{:.1f}", r.window_length_s)
    << " s. Units: gyro **deg/s**, accelerometer **m/s^2** in every table.\n\n";
  auto md_table = [&o, &r](const Table& t) {
    o << "## " << t.title << "\n\n| strategy |";
    for (std::size_t a = 0; a < kAxes; ++a) {
      o << " " << kAxisTitles[a] << (t.unitless ? "" : std::string(" [") + human_unit(a) + "]") << " |";
    }
    o << "\n|---|";
    for (std::size_t a = 0; a < kAxes; ++a) o << "---:|";
    o << "\n";
    for (const StrategyReport& s : r.strategies) {
      o << "| " << (s.selected ? "**" + s.name + "**" : s.name) << " |";
      if (!s.ok) {
        o << " failed: " << s.error << " |" << std::string(kAxes - 1, '|') << "\n";
        continue;
      }
      for (std::size_t a = 0; a < kAxes; ++a) {
        if (t.needs_residuals && !s.axes[a].has_residuals) {
          o << " - |";
        } else {
          o << fmt::format(" {:.4e}{} |", t.field(s.axes[a], a), s.axes[a].observable ? "" : " (n/o)");
        }
      }
      o << "\n";
    }
    o << "\n";
  };
  for (const Table& t : kTables) {
    if (t.needs_residuals && !r.has_pipeline) continue;
    md_table(t);
  }
  if (r.truth) {
    o << "Truth: " << r.truth->source << ".\n\n";
    md_table(Table{"Error |b - b_true|", f_err, false, false});
  }
  o << "(n/o): not observable by this strategy (accel x/y from the TG difference, METHOD.md section 3).\n\n";
  if (!r.warnings.empty()) {
    o << "## Warnings\n\n";
    for (const auto& w : r.warnings) o << "- " << w << "\n";
    o << "\n";
  }
  o << "## Timings\n\n| stage | s |\n|---|---:|\n";
  for (const auto& t : r.timings) o << "| " << t.stage << " | " << fmt::format("{:.3f}", t.seconds) << " |\n";
  return o.str();
}

std::string render_init_json(const InitReport& r) {
  Json j;
  j["format"] = "shipnav-init-report";
  j["format_version"] = 1;
  j["selected"] = r.selected;
  j["window"] = Json{{"start_s_since_1970", r.window_start_s}, {"length_s", r.window_length_s}};
  Json strategies = Json::array();
  for (const StrategyReport& s : r.strategies) {
    Json js;
    js["name"] = s.name;
    js["selected"] = s.selected;
    js["ok"] = s.ok;
    if (!s.ok) {
      js["error"] = s.error;
    } else {
      Json axes = Json::array();
      for (std::size_t a = 0; a < kAxes; ++a) axes.push_back(axis_json(s.axes[a], a));
      js["axes"] = axes;
      js["warnings"] = s.warnings;
      Json diag = Json::object();
      for (const auto& [k, v] : s.diagnostics) diag[k] = v;
      js["diagnostics"] = diag;
    }
    strategies.push_back(js);
  }
  j["strategies"] = strategies;
  if (r.truth) {
    j["truth"] = Json{{"source", r.truth->source}, {"bias_si", vec6(r.truth->bias)}};
    if (r.truth->constant) j["truth"]["constant_bias_si"] = vec6(*r.truth->constant);
  }
  Json fin = Json::array();
  for (std::size_t a = 0; a < kAxes; ++a) fin.push_back(axis_json(r.final_axes[a], a));
  j["final"] = fin;
  Json seed;
  seed["gyro_bias_radps"] = {r.seed.gyro_bias_radps.x(), r.seed.gyro_bias_radps.y(), r.seed.gyro_bias_radps.z()};
  seed["accel_bias_mps2"] = {r.seed.accel_bias_mps2.x(), r.seed.accel_bias_mps2.y(), r.seed.accel_bias_mps2.z()};
  Json sig = Json::array();
  for (int i = 0; i < 6; ++i) sig.push_back(std::sqrt(r.seed.covariance(i, i)));
  seed["sigma_si"] = sig;
  j["seed"] = seed;
  if (!r.xy_method.empty()) {
    Json xy;
    xy["method"] = r.xy_method;
    if (r.xy) xy.update(xy_json(*r.xy));
    j["xy"] = xy;
  }
  if (!r.xy_compared.empty()) {
    Json c = Json::array();
    for (const auto& [name, x] : r.xy_compared) {
      Json e = xy_json(x);
      e["method"] = name;
      c.push_back(e);
    }
    j["xy_compared"] = c;
  }
  if (r.xy_landscape) {
    const init::XyLandscape& l = *r.xy_landscape;
    j["xy_landscape"] = {{"x_mps2", l.x_mps2}, {"y_mps2", l.y_mps2}, {"z_mps2", l.z_mps2},
                         {"cost_m2", l.cost_m2}, {"evaluations", l.evaluations}};
  }
  if (r.has_pipeline) {
    Json p;
    p["grid_points"] = r.grid_points;
    p["grid_rate_hz"] = r.grid_rate_hz;
    p["attitude_source"] = r.attitude_source;
    auto lag = [](const init::LagEstimate& l) {
      return Json{{"stream", l.stream},          {"attempted", l.attempted},
                  {"trusted", l.trusted},        {"at_boundary", l.at_boundary},
                  {"lag_s", l.lag_s},            {"peak_correlation", l.peak_correlation},
                  {"zero_lag_correlation", l.zero_lag_correlation}, {"applied_offset_s", l.applied_offset_s}};
    };
    p["gnss_lag"] = lag(r.gnss_lag);
    p["heading_lag"] = lag(r.heading_lag);
    const init::MotionReport& m = r.motion;
    Json mj{{"passed", m.passed},
            {"failures", m.failures},
            {"duration_s", m.duration_s},
            {"mean_speed_mps", m.mean_speed_mps},
            {"track_length_m", m.track_length_m},
            {"heading_change_deg", m.heading_change_rad * rot::kRadToDeg},
            {"rate_rms_dps", m.rate_rms_radps * rot::kRadToDeg}};
    Json ax = Json::array();
    for (std::size_t a = 0; a < kAxes; ++a) {
      ax.push_back(Json{{"axis", init::axis_name(a)},
                        {"motion_rms_si", m.axes[a].motion_rms},
                        {"noise_rms_si", m.axes[a].noise_rms},
                        {"motion_fraction", m.axes[a].motion_fraction}});
    }
    mj["axes"] = ax;
    p["motion"] = mj;
    j["pipeline"] = p;
  }
  j["warnings"] = r.warnings;
  Json t = Json::array();
  for (const auto& s : r.timings) t.push_back(Json{{"stage", s.stage}, {"seconds", s.seconds}});
  j["timings"] = t;
  return j.dump(2) + "\n";
}

InitReportFiles write_init_report(const InitReport& report, const std::string& dir) {
  ensure_directory(dir);
  InitReportFiles files;
  const std::filesystem::path d(dir);
  const std::pair<const char*, std::string> outputs[] = {{"init_report.txt", render_init_text(report)},
                                                         {"init_report.md", render_init_markdown(report)},
                                                         {"init_report.json", render_init_json(report)}};
  for (const auto& [name, text] : outputs) {
    const std::string path = (d / name).string();
    write_file_atomic(path, text);
    files.paths.push_back(path);
  }
  return files;
}

namespace {

/// The JSON document in `path`; std::invalid_argument starting with `where` when it cannot be read or parsed.
Json read_json_file(const std::string& path, const std::string& where) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(where + "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return Json::parse(text.str());
  } catch (const std::exception& e) {
    throw std::invalid_argument(where + "not JSON: " + e.what());
  }
}

}  // namespace

init::TruthBiases read_truth_file(const std::string& path) {
  const Json j = read_json_file(path, "--truth " + path + ": ");
  auto vec3 = [&path](const Json& v, const char* what) {
    if (!v.is_array() || v.size() != 3) throw std::invalid_argument("--truth " + path + ": " + what + " must be 3 numbers");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      if (!v[static_cast<std::size_t>(i)].is_number()) {
        throw std::invalid_argument("--truth " + path + ": " + what + " must be 3 numbers");
      }
      out[i] = v[static_cast<std::size_t>(i)].get<double>();
    }
    return out;
  };
  init::TruthBiases t;
  try {
    const bool injected = j.is_object() && j.contains("format") && j["format"] == Json("shipnav-injected-errors");
    if (injected) {
      const Json& imu = j.at("imu");
      const Json& real = imu.at("realised_bias_mean");
      t.bias << vec3(real.at("gyro_radps"), "imu.realised_bias_mean.gyro_radps"),
          vec3(real.at("accel_mps2"), "imu.realised_bias_mean.accel_mps2");
      const Json& si = imu.at("errors_si");
      init::Vector6d c;
      c << vec3(si.at("gyro_bias_radps"), "imu.errors_si.gyro_bias_radps"),
          vec3(si.at("accel_bias_mps2"), "imu.errors_si.accel_bias_mps2");
      t.constant = c;
      t.source = path + " (realised mean bias of the simulated IMU)";
      return t;
    }
    if (j.is_object() && j.contains("gyro_bias_dps") && j.contains("accel_bias_mps2")) {
      t.bias << vec3(j.at("gyro_bias_dps"), "gyro_bias_dps") * rot::kDegToRad,
          vec3(j.at("accel_bias_mps2"), "accel_bias_mps2");
      t.source = path;
      return t;
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("--truth " + path + ": " + e.what());
  }
  throw std::invalid_argument("--truth " + path +
                              ": expected the simulator's injected.json or {\"gyro_bias_dps\": [..], "
                              "\"accel_bias_mps2\": [..]}");
}

}  // namespace shipnav::io

namespace shipnav::io {

filters::BiasSeed read_bias_seed_file(const std::string& path) {
  const std::string where = "--bias-seed " + path + ": ";
  const Json j = read_json_file(path, where);
  if (!j.is_object() || !j.contains("format") || j["format"] != Json("shipnav-init-report")) {
    throw std::invalid_argument(where + "not a shipnav init report (format \"shipnav-init-report\", written by "
                                        "`shipnav init --out DIR` as DIR/init_report.json)");
  }
  if (!j.contains("format_version") || j["format_version"] != Json(1)) {
    throw std::invalid_argument(where + "format_version must be 1");
  }
  if (!j.contains("seed") || !j["seed"].is_object()) throw std::invalid_argument(where + "has no \"seed\" object");
  const Json& seed = j["seed"];
  auto numbers = [&](const char* key, std::size_t n) {
    if (!seed.contains(key) || !seed[key].is_array() || seed[key].size() != n) {
      throw std::invalid_argument(where + "seed." + key + " must be " + std::to_string(n) + " numbers");
    }
    std::vector<double> v;
    for (const Json& x : seed[key]) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) {
        throw std::invalid_argument(where + "seed." + key + " must be " + std::to_string(n) + " finite numbers");
      }
      v.push_back(x.get<double>());
    }
    return v;
  };
  const std::vector<double> g = numbers("gyro_bias_radps", 3);
  const std::vector<double> a = numbers("accel_bias_mps2", 3);
  const std::vector<double> s = numbers("sigma_si", 6);
  filters::BiasSeed out;
  out.gyro_bias_radps = Eigen::Vector3d(g[0], g[1], g[2]);
  out.accel_bias_mps2 = Eigen::Vector3d(a[0], a[1], a[2]);
  out.covariance.setZero();
  for (int i = 0; i < 6; ++i) {
    if (!(s[static_cast<std::size_t>(i)] > 0.0)) {
      throw std::invalid_argument(where + "seed.sigma_si[" + std::to_string(i) + "] must be > 0");
    }
    out.covariance(i, i) = s[static_cast<std::size_t>(i)] * s[static_cast<std::size_t>(i)];
  }
  return out;
}

}  // namespace shipnav::io
