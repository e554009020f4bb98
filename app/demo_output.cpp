#include "app/demo_output.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/difference_writer.hpp"
#include "io/init_report_writer.hpp"

namespace shipnav::app {

namespace {

std::string write_file(const std::filesystem::path& path, const std::string& text) {
  io::AtomicFileWriter w(path.string());
  w.write(text);
  w.commit();
  return path.string();
}

nlohmann::json vec6(const init::Vector6d& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }

}  // namespace

std::vector<std::string> write_demo_outputs(const OutageDemoResult& r, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw io::IoError("create directory", dir, ec.value());
  std::vector<std::string> paths;

  std::string csv = "case,bias_start,speed_log,t_s,lat_deg,lon_deg,truth_lat_deg,truth_lon_deg,error_h_m,sigma_h_m\n";
  for (std::size_t k = 0; k < r.cases.size(); ++k) {
    const OutageCase& c = r.cases[k];
    for (const TrackPoint& p : c.track) {
      csv += fmt::format("{},{},{},{:.2f},{:.9f},{:.9f},{:.9f},{:.9f},{:.4f},{:.4f}\n", k, to_string(c.start),
                         c.speed_log ? 1 : 0, p.t_s, p.lat_deg, p.lon_deg, p.truth_lat_deg, p.truth_lon_deg, p.error_h_m,
                         p.sigma_h_m);
    }
  }
  paths.push_back(write_file(fs::path(dir) / "demo_tracks.csv", csv));

  nlohmann::json j;
  j["format"] = "shipnav-demo-summary";
  j["version"] = 1;
  j["seed"] = r.seed;
  j["aided_s"] = r.aided_s;
  j["outage_s"] = r.outage_s;
  j["outage_start_s"] = r.outage_s > 0.0 ? nlohmann::json(r.aided_s) : nlohmann::json(nullptr);
  j["checkpoints_s"] = r.checkpoints_s;
  j["nautical_mile_m"] = kNauticalMileM;
  j["truth_bias_si"] = vec6(r.truth.bias);
  j["truth_source"] = r.truth.source;
  if (r.init) {
    j["strategy"] = r.init->strategy;
    j["xy_method"] = r.init->xy_method;
    j["init_bias_si"] = vec6(r.init->final_estimate.bias);
  }
  nlohmann::json cases = nlohmann::json::array();
  for (const OutageCase& c : r.cases) {
    nlohmann::json e;
    e["bias_start"] = to_string(c.start);
    e["speed_log"] = c.speed_log;
    e["initialized"] = c.initialized;
    e["drift_m"] = c.drift_m;
    e["final_drift_m"] = c.final_drift_m;
    e["max_drift_m"] = c.max_drift_m;
    e["final_sigma_h_m"] = c.final_sigma_h_m;
    e["inside_1nm"] = c.inside_1nm();
    e["bias_at_outage_si"] = vec6(c.bias_at_outage);
    e["bias_error_at_outage_si"] = vec6(c.bias_error_at_outage);
    e["aided_horizontal_rms_m"] = c.aided.horizontal_rms_m;
    cases.push_back(e);
  }
  j["cases"] = cases;
  paths.push_back(write_file(fs::path(dir) / "demo_summary.json", j.dump(2) + "\n"));

  if (r.init) {
    const io::InitReportFiles f = io::write_init_report(init::make_init_report(*r.init, r.truth), dir);
    paths.insert(paths.end(), f.paths.begin(), f.paths.end());
    if (r.init->pipeline) {
      const fs::path p = fs::path(dir) / "init_difference.csv";
      io::write_difference_csv(r.init->pipeline->series, p.string());
      paths.push_back(p.string());
    }
  }
  return paths;
}

}  // namespace shipnav::app
