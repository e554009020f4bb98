// `shipnav init` end to end through run_cli: tables on stdout, report files, config errors with exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/cli.hpp"

namespace {

namespace fs = std::filesystem;

struct CliResult {
  int rc;
  std::string out;
  std::string err;
};

CliResult run(std::vector<std::string> args) {
  args.insert(args.begin(), "shipnav");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int rc = shipnav::app::run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {rc, out.str(), err.str()};
}

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shipnav_init_cmd_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

// A short voyage (7 min, 50 Hz IMU) with a 400 s window keeps the run well under a second.
constexpr const char* kInitSim =
    "simulation:\n  duration_s: 420\n  seed: 5\nimu:\n  rate_hz: 50\ninit:\n  window:\n    length_s: 400\n";

TEST(InitCommand, PrintsThePaperTablesAndWritesTheReports) {
  const fs::path dir = temp_dir("ok");
  const std::string cfg = write_file(dir / "c.yaml", kInitSim);
  const CliResult r = run({"init", "--config", cfg, "--compare-all", "--out", (dir / "out").string()});
  ASSERT_EQ(r.rc, shipnav::app::kExitOk) << r.out << r.err;
  for (const char* s : {"Estimated bias", "Residual mean", "Residual median", "Residual RMS", "uncentered", "Pearson",
                        "Error |b - b_true|", "butterworth *", "median", "accel x/y are not observable"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("rad/s]"), std::string::npos) << "tables are in deg/s, never rad/s";
  for (const char* f : {"init_report.txt", "init_report.md", "init_report.json"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  }
  std::ifstream in(dir / "out" / "init_report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("format"), "shipnav-init-report");
  EXPECT_EQ(j.at("selected"), "butterworth");
  EXPECT_GE(j.at("strategies").size(), 6u);
  EXPECT_TRUE(j.at("truth").contains("bias_si"));
  fs::remove_all(dir);
}

TEST(InitCommand, UnknownStrategyIsAUsageErrorListingTheRegisteredNames) {
  const fs::path dir = temp_dir("unknown");
  const std::string cfg = write_file(dir / "c.yaml", kInitSim);
  const CliResult r = run({"init", "--config", cfg, "--set", "init.strategy=butterwurst"});
  EXPECT_EQ(r.rc, shipnav::app::kExitUsage);
  const std::string all = r.out + r.err;
  EXPECT_NE(all.find("butterwurst"), std::string::npos) << all;
  EXPECT_NE(all.find("registered"), std::string::npos) << all;
  EXPECT_NE(all.find("median"), std::string::npos) << all;
  fs::remove_all(dir);
}

TEST(InitCommand, WindowBelowTheMinimumIsAUsageErrorNamingTheKey) {
  const fs::path dir = temp_dir("short");
  const std::string cfg = write_file(dir / "c.yaml", kInitSim);
  const CliResult r = run({"init", "--config", cfg, "--set", "init.window.length_s=100"});
  EXPECT_EQ(r.rc, shipnav::app::kExitUsage);
  EXPECT_NE((r.out + r.err).find("init.window.length_s"), std::string::npos) << r.out << r.err;
  fs::remove_all(dir);
}

TEST(InitCommand, TruthFileGivesTheErrorTable) {
  const fs::path dir = temp_dir("truth");
  const std::string cfg = write_file(dir / "c.yaml", kInitSim);
  const std::string truth =
      write_file(dir / "t.json", R"({"gyro_bias_dps": [-0.0913, 0.102, 0.003585], "accel_bias_mps2": [0.039, 0.016, -0.01033]})");
  // The X/Y refinement (xy_ceres, run by the test above) is left out: the truth file is what is tested here, and
  // the refinement's EKF re-runs were 73 s of this test under ASan (the file is read after the initialization).
  const CliResult r = run({"init", "--config", cfg, "--truth", truth, "--set", "init.xy.method=none"});
  ASSERT_EQ(r.rc, shipnav::app::kExitOk) << r.out << r.err;
  EXPECT_NE(r.out.find(truth), std::string::npos);
  const CliResult bad =
      run({"init", "--config", cfg, "--truth", (dir / "missing.json").string(), "--set", "init.xy.method=none"});
  EXPECT_EQ(bad.rc, shipnav::app::kExitUsage);
  fs::remove_all(dir);
}

/// The columns of the first data row of a CSV file, by header name.
std::map<std::string, std::string> first_row(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::map<std::string, std::string> out;
  std::istringstream hs(header), rs(row);
  for (std::string h, v; std::getline(hs, h, ',') && std::getline(rs, v, ',');) out[h] = v;
  return out;
}

TEST(InitCommand, ItsReportSeedsTheBiasesOfARun) {
  // shipnav init --out D, then shipnav run --bias-seed D/init_report.json on the same voyage's files: the filter
  // starts from the report's biases and sigmas (first nav.csv row), not from zero.
  const fs::path dir = temp_dir("seed");
  const std::string cfg = write_file(dir / "c.yaml", kInitSim);
  // Without the X/Y refinement (run by PrintsThePaperTablesAndWritesTheReports): the gyro seed is what is checked.
  ASSERT_EQ(run({"init", "--config", cfg, "--out", (dir / "init").string(), "--set", "init.xy.method=none"}).rc,
            shipnav::app::kExitOk);
  ASSERT_EQ(run({"simulate", "--config", cfg, "--out", (dir / "voyage").string()}).rc, shipnav::app::kExitOk);
  std::ifstream rep(dir / "init" / "init_report.json");
  const nlohmann::json seed = nlohmann::json::parse(rep).at("seed");
  const CliResult r = run({"run", "--config", cfg, "--voyage", (dir / "voyage").string(), "--out",
                           (dir / "nav").string(), "--bias-seed", (dir / "init" / "init_report.json").string()});
  ASSERT_EQ(r.rc, shipnav::app::kExitOk) << r.out << r.err;
  const auto row = first_row(dir / "nav" / "nav.csv");
  constexpr double kR2D = 57.29577951308232;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const double g = seed.at("gyro_bias_radps")[static_cast<std::size_t>(i)].get<double>() * kR2D;
    const double sg = seed.at("sigma_si")[static_cast<std::size_t>(i)].get<double>() * kR2D;
    // One output period (0.1 s) of filtering after the seed: the bias has moved by far less than its sigma.
    EXPECT_NEAR(std::stod(row.at(std::string("gyro_bias_") + axes[i] + "_dps")), g, 0.1 * sg) << axes[i];
    EXPECT_NEAR(std::stod(row.at(std::string("sigma_gyro_bias_") + axes[i] + "_dps")), sg, 0.1 * sg) << axes[i];
  }
  EXPECT_GT(std::fabs(seed.at("gyro_bias_radps")[0].get<double>()), 1e-3);  // the paper's -0.0913 deg/s: not zero
  // Not a report: a usage error naming the file.
  const CliResult bad = run({"run", "--config", cfg, "--voyage", (dir / "voyage").string(), "--out",
                             (dir / "nav2").string(), "--bias-seed", cfg});
  EXPECT_EQ(bad.rc, shipnav::app::kExitUsage);
  EXPECT_NE(bad.err.find(cfg), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

}  // namespace
