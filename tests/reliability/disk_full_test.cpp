// Issue 9, scenario 10: the disk fills up while `shipnav run` writes its outputs.
//
// The "disk" is RLIMIT_FSIZE with SIGXFSZ ignored (write(2) then fails with EFBIG at the limit, as on a full
// file system), set in a forked child so that the test process itself is never limited. The child runs
// app::run_navigation over a simulated voyage and sends what it saw back through a pipe.
//
// Pass criteria: the run reports the failure (RunSummary::problems names nav.csv); it keeps navigating and
// publishing (every solution still reaches on_solution, and the final state is bit-identical to a clean run's);
// it loses nothing it had already written (every row on disk is complete and equal to the clean run's row at
// the same position, the header included; no torn row at the end).
#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "app/run.hpp"
#include "io/config.hpp"
#include "io/voyage_writer.hpp"
#include "nav/simulator.hpp"

namespace shipnav {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shipnav_disk_full_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split_lines(const std::string& text, bool* torn_tail) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;
    out.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  *torn_tail = pos < text.size();
  return out;
}

/// What the child reports back (plain data through a pipe).
struct ChildReport {
  std::uint64_t solutions = 0;           ///< on_solution calls
  std::uint64_t after_last_disk_row = 0;  ///< solutions later than the last row that reached nav.csv
  std::int64_t final_t_ns = 0;
  double final_lat_rad = 0, final_lon_rad = 0, final_h_m = 0;
  std::uint64_t summary_solutions = 0;
  int initialized = 0;
  char problems[2048] = {};
};

io::Config make_config(const fs::path& voyage, const fs::path& out) {
  // Every IMU sample is a solution and a CSV row (12,000 rows, about 5 MB): the CSV writer writes out every
  // MiB, so the limit is hit in the middle of the voyage, not at close.
  return io::load_config_string("", "test",
                                {"simulation.duration_s=240", "simulation.seed=11", "imu.rate_hz=50",
                                 "gnss.rate_hz=5", "filter.output_interval_s=0", "output.nav_csv_interval_s=0",
                                 "input.voyage_dir=" + voyage.string(), "output.directory=" + out.string()});
}

TEST(DiskFull, TheRunReportsItKeepsNavigatingAndKeepsWhatItWrote) {
  const fs::path dir = temp_dir("fsize");
  const io::Config clean_cfg = make_config(dir / "voyage", dir / "clean");
  io::write_voyage(simulate_voyage(clean_cfg.simulation), (dir / "voyage").string());

  // ---- the clean run ----
  app::RunOptions clean;
  clean.config = clean_cfg;
  std::uint64_t clean_solutions = 0;
  clean.on_solution = [&](const filters::NavSolution&) { ++clean_solutions; };
  const app::RunSummary cs = app::run_navigation(clean);
  ASSERT_TRUE(cs.initialized) << cs.alignment_status;
  ASSERT_TRUE(cs.problems.empty());
  const std::string clean_csv = read_file(dir / "clean/nav.csv");
  bool clean_torn = false;
  const std::vector<std::string> clean_rows = split_lines(clean_csv, &clean_torn);
  ASSERT_FALSE(clean_torn);
  ASSERT_GT(clean_rows.size(), 10000u);
  ASSERT_GT(clean_csv.size(), 3u << 20);

  // ---- the same run with the file size limited to 1.5 MiB (between the writer's first and second MiB) ----
  const rlim_t limit_bytes = 3u << 19;
  const fs::path out = dir / "full";
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(fds[0]);
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit lim{};
    ::getrlimit(RLIMIT_FSIZE, &lim);
    lim.rlim_cur = limit_bytes;
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) ::_exit(3);
    ChildReport rep;
    try {
      app::RunOptions opt;
      opt.config = make_config(dir / "voyage", out);
      const std::string csv_path = (out / "nav.csv").string();
      std::vector<TimeNs> times;  // solution times, to count those after the last row on disk
      opt.on_solution = [&](const filters::NavSolution& s) {
        ++rep.solutions;
        times.push_back(s.t_ns);
      };
      const app::RunSummary s = app::run_navigation(opt);
      rep.initialized = s.initialized ? 1 : 0;
      rep.summary_solutions = s.solutions;
      rep.final_t_ns = s.final_solution.t_ns;
      rep.final_lat_rad = s.final_solution.state.kin.pos.lat_rad;
      rep.final_lon_rad = s.final_solution.state.kin.pos.lon_rad;
      rep.final_h_m = s.final_solution.state.kin.pos.h_m;
      std::string p;
      for (const auto& x : s.problems) p += x + "\n";
      std::snprintf(rep.problems, sizeof rep.problems, "%s", p.c_str());
      // The last complete row on disk: its t_ns (first column).
      bool torn = false;
      const std::vector<std::string> rows = split_lines(read_file(csv_path), &torn);
      if (rows.size() > 1) {
        const TimeNs last = std::stoll(rows.back().substr(0, rows.back().find(',')));
        rep.after_last_disk_row =
            static_cast<std::uint64_t>(std::count_if(times.begin(), times.end(), [&](TimeNs t) { return t > last; }));
      }
    } catch (const std::exception& e) {
      std::snprintf(rep.problems, sizeof rep.problems, "EXCEPTION %s", e.what());
    }
    const bool ok = ::write(fds[1], &rep, sizeof rep) == static_cast<ssize_t>(sizeof rep);
    ::_exit(ok ? 0 : 4);
  }
  ::close(fds[1]);
  ChildReport rep;
  std::size_t got = 0;
  while (got < sizeof rep) {
    const ssize_t n = ::read(fds[0], reinterpret_cast<char*>(&rep) + got, sizeof rep - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fds[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "child killed by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  ASSERT_EQ(WEXITSTATUS(status), 0);
  ASSERT_EQ(got, sizeof rep);
  const std::string problems = rep.problems;

  // Reported: the CSV names its file and the error; the run still completed.
  EXPECT_EQ(problems.find("EXCEPTION"), std::string::npos) << problems;
  EXPECT_NE(problems.find("nav.csv"), std::string::npos) << problems;
  EXPECT_NE(problems.find("File too large"), std::string::npos) << problems;
  // Kept navigating and publishing: every solution, and the same final state, as without the limit.
  EXPECT_EQ(rep.initialized, 1);
  EXPECT_EQ(rep.solutions, clean_solutions);
  EXPECT_EQ(rep.summary_solutions, cs.solutions);
  EXPECT_EQ(rep.final_t_ns, cs.final_solution.t_ns);
  EXPECT_EQ(rep.final_lat_rad, cs.final_solution.state.kin.pos.lat_rad);
  EXPECT_EQ(rep.final_lon_rad, cs.final_solution.state.kin.pos.lon_rad);
  EXPECT_EQ(rep.final_h_m, cs.final_solution.state.kin.pos.h_m);
  EXPECT_GT(rep.after_last_disk_row, rep.solutions / 2);  // the failure came early in the voyage

  // Nothing already written is lost: the rows on disk are complete, within the limit, and equal to the first
  // rows of the clean run.
  const std::string full_csv = read_file(out / "nav.csv");
  bool torn = false;
  const std::vector<std::string> rows = split_lines(full_csv, &torn);
  EXPECT_LE(full_csv.size(), limit_bytes);
  EXPECT_FALSE(torn) << "the file ends in a partial row: '"
                     << full_csv.substr(full_csv.rfind('\n') == std::string::npos ? 0 : full_csv.rfind('\n') + 1) << "'";
  ASSERT_GT(rows.size(), 1000u);
  ASSERT_LT(rows.size(), clean_rows.size());
  std::size_t equal = 0;
  while (equal < rows.size() && rows[equal] == clean_rows[equal]) ++equal;
  EXPECT_EQ(equal, rows.size()) << "row " << equal << " differs";
  // ... and the report counts exactly the rows that are not on disk.
  const std::string lost = "(" + std::to_string(clean_rows.size() - rows.size()) + " rows not written)";
  EXPECT_NE(problems.find(lost), std::string::npos) << problems << " expected " << lost;
  const auto cols = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  for (const auto& r : rows) ASSERT_EQ(cols(r), cols(rows[0]));

  std::string all_problems = problems;
  while (!all_problems.empty() && all_problems.back() == '\n') all_problems.pop_back();
  for (char& c : all_problems) c = c == '\n' ? '|' : c;
  std::printf("[reliability] 10/disk-full: injected=RLIMIT_FSIZE %llu bytes (SIGXFSZ ignored: EFBIG) while writing "
              "nav.csv of %zu bytes / %zu rows; engine=reported '%s'; kept navigating: %llu of %llu solutions "
              "published (%llu after the last row on disk), final state bit-identical to the clean run; "
              "figure=header + %zu rows (%zu bytes) on disk, all complete and equal to the clean run's first rows, "
              "%zu bytes under the limit\n",
              static_cast<unsigned long long>(limit_bytes), clean_csv.size(), clean_rows.size(),
              all_problems.c_str(), static_cast<unsigned long long>(rep.solutions),
              static_cast<unsigned long long>(clean_solutions), static_cast<unsigned long long>(rep.after_last_disk_row),
              rows.size() - 1, full_csv.size(), static_cast<std::size_t>(limit_bytes - full_csv.size()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shipnav
