// `shipnav demo` on short voyages: the report's sections, and strategy swapping through the config only. The
// full-length default demo is checked against bounds in tests/app/demo_outage_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/demo.hpp"
#include "app/outage_demo.hpp"
#include "io/config.hpp"

#include <nlohmann/json.hpp>
#include <unistd.h>

namespace shipnav::app {
namespace {

TEST(DemoOutage, TheReportPrintsTheThreeWaysAndTheInitializationTables) {
  DemoOptions opt;
  opt.config = io::load_config_string("", "test", {"init.xy.method=none", "imu.rate_hz=50"});
  opt.outage_s = 600.0;
  std::ostringstream out, err;
  ASSERT_EQ(run_demo(opt, out, err), 0) << out.str() << err.str();
  const std::string s = out.str();
  for (const char* needle :
       {"GNSS outage of 10 min", "initialization   gyrocompass ", "ekf_convergence  gyrocompass + speed log",
        "zero             gyrocompass", "inside 1 NM at the end", "Initialization: strategy butterworth, X/Y refinement none",
        "shipnav initialization report", "Error |b - b_true|"}) {
    EXPECT_NE(s.find(needle), std::string::npos) << needle << "\n" << s;
  }
  EXPECT_EQ(err.str(), "");  // progress off
}

TEST(DemoOutage, SwappingTheStrategyInTheConfigChangesOnlyTheStrategy) {
  // Same voyage, two strategies: the report names the one that ran; the aided part (navigated the same way in
  // every case) and the cases that do not use the initialization are bit-identical; the initialization case
  // starts the outage from the other strategy's biases.
  const auto run = [](const char* strategy) {
    const io::Config cfg = io::load_config_string(
        "", "test", {std::string("init.strategy=") + strategy, "init.xy.method=none", "imu.rate_hz=50",
                     "simulation.duration_s=600", "init.window.length_s=600"});
    OutageDemoSettings s;
    s.outage_s = 300.0;
    return run_outage_demo(cfg, s);
  };
  const OutageDemoResult a = run("median");
  const OutageDemoResult b = run("mean");
  ASSERT_TRUE(a.init && b.init);
  EXPECT_EQ(a.init->strategy, "median");
  EXPECT_EQ(b.init->strategy, "mean");
  ASSERT_EQ(a.cases.size(), b.cases.size());
  for (std::size_t i = 0; i < a.cases.size(); ++i) {
    const OutageCase& ca = a.cases[i];
    const OutageCase& cb = b.cases[i];
    SCOPED_TRACE(std::string(to_string(ca.start)) + (ca.speed_log ? " + log" : ""));
    EXPECT_EQ(ca.aided.horizontal_rms_m, cb.aided.horizontal_rms_m);
    if (ca.start == BiasStart::kInitialization) {
      EXPECT_NE(ca.bias_at_outage, cb.bias_at_outage);
    } else {
      EXPECT_EQ(ca.final_drift_m, cb.final_drift_m);
      EXPECT_EQ(ca.bias_at_outage, cb.bias_at_outage);
    }
  }
}

TEST(DemoOutage, OutDirGetsTheFilesAndThePlotToolTurnsThemIntoAReport) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("shipnav_demo_out_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  DemoOptions opt;
  opt.config = io::load_config_string("", "test",
                                      {"init.xy.method=none", "imu.rate_hz=50", "simulation.duration_s=600",
                                       "init.window.length_s=600"});
  opt.outage_s = 300.0;
  opt.out_dir = dir.string();
  std::ostringstream out, err;
  ASSERT_EQ(run_demo(opt, out, err), 0) << out.str() << err.str();
  for (const char* f : {"demo_tracks.csv", "demo_summary.json", "init_report.json", "init_report.md"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  // 1 Hz tracks of the six cases over 900 s.
  std::ifstream tracks(dir / "demo_tracks.csv");
  std::size_t rows = 0;
  for (std::string line; std::getline(tracks, line);) ++rows;
  EXPECT_GT(rows, 6u * 880u);
  // The plot tool (Debian's python3-matplotlib, installed by scripts/setup.sh).
  const std::string cmd = "/usr/bin/python3 " + std::string(SHIPNAV_SOURCE_DIR) + "/tools/plot_demo.py " +
                          dir.string() + " > " + (dir / "plot.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"track.png", "drift.png", "biases.png", "report.md"}) {
    ASSERT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_GT(fs::file_size(dir / f), 400u) << f;
  }
  std::ifstream md(dir / "report.md");
  std::stringstream md_text;
  md_text << md.rdbuf();
  const std::string report = md_text.str();
  EXPECT_NE(report.find("| initialization | gyrocompass + speed log |"), std::string::npos) << report;
  EXPECT_NE(report.find("![drift](drift.png)"), std::string::npos);
  // A directory that is not a demo's output is a clear error, not a traceback.
  const std::string bad = "/usr/bin/python3 " + std::string(SHIPNAV_SOURCE_DIR) + "/tools/plot_demo.py " +
                          (dir / "nothing").string() + " > /dev/null 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
  fs::remove_all(dir);
}

TEST(DemoOutage, LandscapeRunGivesTheRefinerPathsResidualsAndTheirPlots) {
  // --xy-landscape: the other refiner (xy_grid) beside xy_ceres, the objective on N x N points, the
  // difference series; the plot tool draws the residual histograms and the landscape with both paths.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("shipnav_demo_land_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  DemoOptions opt;
  opt.config = io::load_config_string(
      "", "test",
      {"init.xy.method=xy_ceres", "init.xy.rerun_covariance_interval_s=0.2", "init.xy.grid_min_mps2=-0.02",
       "init.xy.grid_max_mps2=0.08", "init.xy.grid_max_loops=2", "imu.rate_hz=50", "simulation.duration_s=600", "init.window.length_s=600"});
  opt.outage_s = 120.0;
  opt.out_dir = dir.string();
  opt.xy_landscape_points = 3;
  std::ostringstream out, err;
  ASSERT_EQ(run_demo(opt, out, err), 0) << out.str() << err.str();
  EXPECT_NE(out.str().find("xy_grid   (compared)"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("landscape: 3 x 3 points, 9 EKF re-runs"), std::string::npos) << out.str();
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "init_report.json"));
  ASSERT_EQ(j["xy"]["method"], "xy_ceres");
  ASSERT_GE(j["xy"]["path"].size(), 2u);
  ASSERT_EQ(j["xy_compared"].size(), 1u);
  EXPECT_EQ(j["xy_compared"][0]["method"], "xy_grid");
  EXPECT_EQ(j["xy_compared"][0]["path"][1]["axis"], "x");
  EXPECT_EQ(j["xy_landscape"]["cost_m2"].size(), 9u);
  // Every strategy was run for the report (the selected one is used).
  EXPECT_GE(j["strategies"].size(), 6u);
  // The difference series: a header and one row per grid point of the window.
  std::ifstream diff(dir / "init_difference.csv");
  std::string header;
  std::getline(diff, header);
  EXPECT_EQ(header, "t_s,d_gyro_x_radps,d_gyro_y_radps,d_gyro_z_radps,d_accel_x_mps2,d_accel_y_mps2,d_accel_z_mps2");
  std::size_t rows = 0;
  for (std::string line; std::getline(diff, line);) ++rows;
  EXPECT_EQ(rows, j["pipeline"]["grid_points"].get<std::size_t>());

  const std::string cmd = "/usr/bin/python3 " + std::string(SHIPNAV_SOURCE_DIR) + "/tools/plot_demo.py " +
                          dir.string() + " > " + (dir / "plot.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* f : {"residuals.png", "xy_landscape.png"}) {
    ASSERT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_GT(fs::file_size(dir / f), 400u) << f;
  }
  std::ifstream md(dir / "report.md");
  std::stringstream md_text;
  md_text << md.rdbuf();
  EXPECT_NE(md_text.str().find("| xy_grid |"), std::string::npos) << md_text.str();
  EXPECT_NE(md_text.str().find("![xy_landscape](xy_landscape.png)"), std::string::npos);
  fs::remove_all(dir);

  // Without an X/Y refiner there is no landscape to draw: a clear error.
  DemoOptions none = opt;
  none.config = io::load_config_string("", "test", {"init.xy.method=none", "simulation.duration_s=600"});
  EXPECT_THROW(run_demo(none, out, err), std::invalid_argument);
}

}  // namespace
}  // namespace shipnav::app
