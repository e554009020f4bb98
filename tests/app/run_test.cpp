// `shipnav run`: recorded files -> the same solution as the in-memory path; outputs; bad input; stop.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/cli.hpp"
#include "app/run.hpp"
#include "filters/replay.hpp"
#include "io/config.hpp"
#include "io/imu_csv_reader.hpp"
#include "io/nmea_stream.hpp"
#include "io/voyage_writer.hpp"
#include "nav/simulator.hpp"

extern char** environ;

namespace shipnav::app {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shipnav_run_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// A 4-minute voyage (enough for alignment, convergence of the attitude and a turn) at 50 Hz: small files.
io::Config short_config(const fs::path& voyage, const fs::path& out) {
  return io::load_config_string("", "test",
                                {"simulation.duration_s=240", "simulation.seed=11", "imu.rate_hz=50", "gnss.rate_hz=5",
                                 "input.voyage_dir=" + voyage.string(), "output.directory=" + out.string()});
}

std::vector<std::string> read_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

struct Fixture {
  fs::path dir;
  io::Config cfg;
  SimulatedVoyage voyage;
};

Fixture make_voyage(const std::string& name) {
  Fixture f;
  f.dir = temp_dir(name);
  f.cfg = short_config(f.dir / "voyage", f.dir / "out");
  f.voyage = simulate_voyage(f.cfg.simulation);
  io::write_voyage(f.voyage, (f.dir / "voyage").string());
  return f;
}

TEST(Run, FilesGiveTheSameSolutionAsTheInMemoryPath) {
  const Fixture f = make_voyage("same");
  std::vector<filters::NavSolution> from_files;
  RunOptions opt;
  opt.config = f.cfg;
  opt.on_solution = [&](const filters::NavSolution& s) { from_files.push_back(s); };
  const RunSummary s = run_navigation(opt);
  ASSERT_TRUE(s.initialized) << s.alignment_status;
  EXPECT_TRUE(s.problems.empty());

  // In memory, from the decoded files: bit-identical (same samples, same merge order, same filter).
  const io::ImuCsvResult imu = io::read_imu_csv_file((f.dir / "voyage/imu.csv").string());
  const io::NmeaDecodeResult gnss = io::decode_nmea_file((f.dir / "voyage/gnss.nmea").string());
  const io::NmeaDecodeResult hdg = io::decode_nmea_file((f.dir / "voyage/heading.nmea").string());
  filters::ReplayInputs in;
  in.imu = imu.samples;
  in.gnss = gnss.samples.gnss;
  in.heading = hdg.samples.heading;
  filters::ReplayOptions ro;
  static_cast<filters::NavigatorOptions&>(ro) = navigator_options(f.cfg);
  const filters::ReplayResult mem = filters::run_replay(f.cfg.filter.ekf, in, ro);
  ASSERT_EQ(mem.solutions.size(), from_files.size());
  for (std::size_t i = 0; i < from_files.size(); ++i) {
    ASSERT_EQ(from_files[i].t_ns, mem.solutions[i].t_ns) << i;
    ASSERT_EQ(from_files[i].state.kin.pos.lat_rad, mem.solutions[i].state.kin.pos.lat_rad) << i;
    ASSERT_EQ(from_files[i].state.kin.v_n, mem.solutions[i].state.kin.v_n) << i;
    ASSERT_EQ(from_files[i].state.gyro_bias_b, mem.solutions[i].state.gyro_bias_b) << i;
  }

  // In memory from the simulator's own samples (before NMEA formatting): the same solution within the
  // resolution of the sentences (GGA position 1e-6 arc-minute = 2 mm; velocity 0.01 kn; heading 0.01 deg),
  // which the filter smooths; 2 cm / 5 mm/s / 0.01 deg bound it with margin.
  filters::ReplayInputs raw;
  raw.imu = f.voyage.imu;
  raw.gnss = f.voyage.gnss;
  raw.heading = f.voyage.heading;
  const filters::ReplayResult ref = filters::run_replay(f.cfg.filter.ekf, raw, ro);
  ASSERT_TRUE(ref.initialized);
  const filters::NavSolution& a = s.final_solution;
  const filters::NavSolution& b = ref.final_solution;
  const Eigen::Vector3d dp = filters::position_difference_ned(a.state.kin.pos, b.state.kin.pos);
  EXPECT_LT(dp.norm(), 0.02);
  EXPECT_LT((a.state.kin.v_n - b.state.kin.v_n).norm(), 5e-3);
  EXPECT_LT(std::abs(rot::wrap_pi(a.rpy.yaw_rad - b.rpy.yaw_rad)), 0.01 * rot::kDegToRad);
}

TEST(Run, WritesTheNavigationCsvWithTruthErrorsAndASummary) {
  const Fixture f = make_voyage("csv");
  RunOptions opt;
  opt.config = f.cfg;
  const RunSummary s = run_navigation(opt);
  ASSERT_TRUE(s.truth.has_value());
  // RTK (2 / 5 cm) with the paper's IMU: well under the 0.1 m position RMS after 4 minutes.
  EXPECT_LT(s.truth->horizontal_rms_m, 0.1);
  EXPECT_GT(s.truth->epochs, 1000u);
  const auto lines = read_lines(f.dir / "out/nav.csv");
  ASSERT_GT(lines.size(), 200u);  // 1 s rows over ~230 s after alignment
  EXPECT_EQ(lines[0].rfind("t_ns,utc,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps,roll_deg,pitch_deg,heading_deg,", 0), 0u);
  EXPECT_NE(lines[0].find(",mode,valid,alerts,"), std::string::npos);
  EXPECT_NE(lines[0].find(",err_n_m,err_e_m,err_d_m,"), std::string::npos);
  const auto cols = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  for (std::size_t i = 1; i < lines.size(); ++i) ASSERT_EQ(cols(lines[i]), cols(lines[0])) << i;
  EXPECT_NE(lines.back().find("gnss_aided"), std::string::npos);
  std::ostringstream text;
  print_run_summary(text, s);
  EXPECT_NE(text.str().find("accuracy against truth"), std::string::npos);
  EXPECT_NE(text.str().find("horizontal position: RMS"), std::string::npos);
  EXPECT_TRUE(fs::exists(f.dir / "out/track.gpx"));
  EXPECT_TRUE(fs::exists(f.dir / "out/track.kml"));
  EXPECT_TRUE(fs::exists(f.dir / "out/nav.nmea"));
}

TEST(Run, CorruptLinesAreCountedAndTheRunGoesOn) {
  const Fixture f = make_voyage("corrupt");
  // Damage every 20th GGA checksum and append a garbage line.
  const fs::path g = f.dir / "voyage/gnss.nmea";
  auto lines = read_lines(g);
  int damaged = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find("GGA") != std::string::npos && (i % 20) == 0) {
      lines[i][lines[i].size() - 2] = lines[i][lines[i].size() - 2] == '0' ? '1' : '0';
      ++damaged;
    }
  }
  lines.push_back("this is not NMEA");
  {
    std::ofstream o(g);
    for (const auto& l : lines) o << l << "\n";
  }
  RunOptions opt;
  opt.config = f.cfg;
  const RunSummary s = run_navigation(opt);
  EXPECT_TRUE(s.initialized);
  std::uint64_t rejected = 0;
  for (const InputStats& i : s.inputs) {
    if (i.name.find("gnss.nmea") != std::string::npos) rejected = i.rejected;
  }
  EXPECT_GE(rejected, static_cast<std::uint64_t>(damaged + 1));
  EXPECT_LT(s.truth->horizontal_rms_m, 0.1);
}

TEST(Run, ConfigurationErrorsAreUsageErrors) {
  const fs::path d = temp_dir("usage");
  std::ostringstream out, err;
  const std::string voyage = (d / "missing").string();
  const char* argv1[] = {"shipnav", "run", "--set", "output.directory=x"};
  EXPECT_EQ(run_cli(4, argv1, out, err), kExitUsage);  // no IMU configured
  EXPECT_NE(err.str().find("no IMU data"), std::string::npos) << err.str();
  const std::string set = "input.voyage_dir=" + voyage;
  const char* argv2[] = {"shipnav", "run", "--set", set.c_str()};
  EXPECT_EQ(run_cli(4, argv2, out, err), kExitUsage);
  const char* argv3[] = {"shipnav", "run", "--set", "input.imu_csv=/nonexistent/imu.csv", "--set", "input.udp.enabled=true"};
  EXPECT_EQ(run_cli(6, argv3, out, err), kExitUsage);  // UDP needs --realtime
}

TEST(Run, StopFlagEndsTheRunWithOutputsFlushed) {
  const Fixture f = make_voyage("stop");
  std::atomic<bool> stop{false};
  std::uint64_t seen = 0;
  RunOptions opt;
  opt.config = f.cfg;
  opt.stop = &stop;
  opt.on_solution = [&](const filters::NavSolution&) {
    if (++seen == 500) stop.store(true);
  };
  const RunSummary s = run_navigation(opt);
  EXPECT_TRUE(s.interrupted);
  EXPECT_LT(s.solutions, 520u);
  const auto lines = read_lines(f.dir / "out/nav.csv");
  EXPECT_GE(lines.size(), 45u);  // ~50 s of 1 s rows, all on disk
}

TEST(Run, SigtermDuringARealtimeRunFlushesAndExitsZero) {
  const Fixture f = make_voyage("sigterm");
  const std::string bin = std::string(SHIPNAV_BINARY_DIR) + "/app/shipnav";
  const std::string voyage = (f.dir / "voyage").string();
  const std::string out = (f.dir / "out").string();
  // 20x real time: the 240 s voyage would take 12 s; we stop it after ~3 s.
  std::vector<std::string> args = {bin, "run", "--voyage", voyage, "--out", out, "--realtime", "--speed", "20"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  // The CSV is a stream flushed at least once a second: rows appear while the run is going.
  std::size_t rows_while_running = 0;
  for (int i = 0; i < 60 && rows_while_running < 10; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (fs::exists(f.dir / "out/nav.csv")) rows_while_running = read_lines(f.dir / "out/nav.csv").size();
  }
  EXPECT_GE(rows_while_running, 10u);
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const auto lines = read_lines(f.dir / "out/nav.csv");
  EXPECT_GE(lines.size(), rows_while_running);
  EXPECT_LT(lines.size(), 230u);  // stopped before the end
  EXPECT_TRUE(fs::exists(f.dir / "out/track.gpx"));  // written at the end, also when stopped
}

}  // namespace
}  // namespace shipnav::app
