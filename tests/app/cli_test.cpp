// End-to-end tests of the `shipnav` command line through run_cli (same code path as main()).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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
  fs::path p = fs::temp_directory_path() / ("shipnav_cli_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

constexpr const char* kShortSim =
    "simulation:\n  duration_s: 60\n  seed: 3\nimu:\n  rate_hz: 50\n";

TEST(Cli, NoSubcommandIsUsageError) { EXPECT_EQ(run({}).rc, shipnav::app::kExitUsage); }

TEST(Cli, UnknownSubcommandIsUsageError) { EXPECT_EQ(run({"fly"}).rc, shipnav::app::kExitUsage); }

TEST(Cli, UnknownOptionIsUsageError) { EXPECT_EQ(run({"demo", "--bogus"}).rc, shipnav::app::kExitUsage); }

TEST(Cli, HelpExitsZeroAndListsSubcommands) {
  const CliResult r = run({"--help"});
  EXPECT_EQ(r.rc, shipnav::app::kExitOk);
  for (const char* sub : {"demo", "simulate", "check-config"}) EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST(Cli, CheckConfigPrintsResolvedValues) {
  const fs::path dir = temp_dir("check");
  const std::string cfg = write_file(dir / "c.yaml", kShortSim);
  const CliResult r = run({"check-config", cfg});
  ASSERT_EQ(r.rc, shipnav::app::kExitOk) << r.err;
  EXPECT_NE(r.out.find("duration_s: 60"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rate_hz: 50"), std::string::npos) << r.out;
  // defaults are echoed too (every key, human units)
  EXPECT_NE(r.out.find("gyro_arw_dpsh"), std::string::npos) << r.out;
}

TEST(Cli, CheckConfigUnknownKeyNamesThePathAndExitsTwo) {
  const fs::path dir = temp_dir("badkey");
  const std::string cfg = write_file(dir / "c.yaml", "simulation:\n  voyge: {}\n");
  const CliResult r = run({"check-config", cfg});
  EXPECT_EQ(r.rc, shipnav::app::kExitUsage);
  EXPECT_NE(r.err.find("simulation.voyge"), std::string::npos) << r.err;
}

TEST(Cli, CheckConfigOutOfRangeNamesThePath) {
  const fs::path dir = temp_dir("range");
  const std::string cfg = write_file(dir / "c.yaml", "gnss:\n  rate_hz: 0\n");
  const CliResult r = run({"check-config", cfg});
  EXPECT_EQ(r.rc, shipnav::app::kExitUsage);
  EXPECT_NE(r.err.find("gnss.rate_hz"), std::string::npos) << r.err;
}

TEST(Cli, CheckConfigMissingFileExitsTwo) {
  const CliResult r = run({"check-config", "/nonexistent/shipnav.yaml"});
  EXPECT_EQ(r.rc, shipnav::app::kExitUsage);
  EXPECT_FALSE(r.err.empty());
}

TEST(Cli, SetOverrideIsAppliedAndValidated) {
  const fs::path dir = temp_dir("set");
  const std::string cfg = write_file(dir / "c.yaml", kShortSim);
  const CliResult ok = run({"check-config", cfg, "--set", "simulation.seed=42"});
  ASSERT_EQ(ok.rc, shipnav::app::kExitOk) << ok.err;
  EXPECT_NE(ok.out.find("seed: 42"), std::string::npos);
  const CliResult bad = run({"check-config", cfg, "--set", "gnss.rate_hz=-1"});
  EXPECT_EQ(bad.rc, shipnav::app::kExitUsage);
  EXPECT_NE(bad.err.find("gnss.rate_hz"), std::string::npos) << bad.err;
}

TEST(Cli, SimulateWritesTheVoyageFiles) {
  const fs::path dir = temp_dir("simulate");
  const std::string cfg = write_file(dir / "c.yaml", kShortSim);
  const fs::path out = dir / "voyage";
  const CliResult r = run({"simulate", "--config", cfg, "--out", out.string()});
  ASSERT_EQ(r.rc, shipnav::app::kExitOk) << r.err;
  for (const char* f : {"imu.csv", "gnss.nmea", "heading.nmea", "truth.csv", "injected.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_GT(fs::file_size(out / f), 0u) << f;
  }
  // 60 s at 50 Hz: 3001 IMU rows + 1 header
  std::ifstream imu(out / "imu.csv");
  std::string line;
  std::size_t rows = 0;
  while (std::getline(imu, line)) ++rows;
  EXPECT_EQ(rows, 3002u);
}

TEST(Cli, SimulateRequiresOut) { EXPECT_EQ(run({"simulate"}).rc, shipnav::app::kExitUsage); }

TEST(Cli, SimulateIntoUnwritablePathIsRuntimeFailure) {
  const fs::path dir = temp_dir("unwritable");
  const std::string cfg = write_file(dir / "c.yaml", kShortSim);
  const std::string blocker = write_file(dir / "file", "x");
  const CliResult r = run({"simulate", "--config", cfg, "--out", blocker + "/sub"});
  EXPECT_EQ(r.rc, shipnav::app::kExitRuntime) << r.err;
  EXPECT_FALSE(r.err.empty());
}

TEST(Cli, DemoRunsWithDurationAndSeed) {
  // The default 1 Hz GNSS on the default voyage squeezed into 120 s: the hard start-up case of
  // tests/app/startup_test.cpp (it used to classify its own start-up as spoofing and coast away).
  // No outage (--outage-s 0) and an aided part shorter than the initialization window needs: the demo says it
  // skips the initialization and navigates.
  const CliResult r =
      run({"demo", "--duration-s", "120", "--outage-s", "0", "--seed", "5", "--set", "imu.rate_hz=50"});
  ASSERT_EQ(r.rc, shipnav::app::kExitOk) << r.err;
  EXPECT_NE(r.out.find("seed 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("duration       120 s"), std::string::npos) << r.out;
  // The EKF part: aligned, scored against the truth, biases reported.
  EXPECT_NE(r.out.find("final mode gnss_aided"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("horizontal position"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Initialization: skipped"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Biases the filter had at the end"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");  // no progress bar when stderr is not a terminal
}

TEST(Cli, DemoOutageWithAnAidedPartTooShortToInitializeIsAUsageErrorNamingTheKey) {
  const CliResult r = run({"demo", "--duration-s", "120", "--outage-s", "600", "--set", "imu.rate_hz=50"});
  EXPECT_EQ(r.rc, shipnav::app::kExitUsage);
  EXPECT_NE(r.err.find("init.window.min_length_s"), std::string::npos) << r.err;
}

TEST(Cli, DemoRejectsZeroRuns) { EXPECT_EQ(run({"demo", "--runs", "0"}).rc, shipnav::app::kExitUsage); }

TEST(Cli, DemoRejectsNonPositiveDuration) {
  EXPECT_EQ(run({"demo", "--duration-s", "-5"}).rc, shipnav::app::kExitUsage);
}

}  // namespace
