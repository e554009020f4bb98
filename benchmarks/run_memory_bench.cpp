// Peak memory of `shipnav run` as the voyage grows: a 1-hour and a 4-hour voyage (200 Hz IMU, 5 Hz GNSS,
// 10 Hz gyrocompass) are written as files, then `shipnav run` processes each in its own process and the peak
// resident set (wait4 ru_maxrss) is reported. It streams, so the two peaks should be about equal.
//   bench_run_memory_bench --benchmark_counters_tabular=true
// Counters: peak_rss_mib, data_hours, wall_s (of the run), realtime_factor; the 4 h case also prints
// peak_ratio_4h_vs_1h (measured in the same process run).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>


extern char** environ;

namespace {

namespace fs = std::filesystem;

std::map<int, double> g_peak_mib;

/// Runs the shipnav binary with `args` (stdout to /dev/null); returns its exit status and fills *ru.
int spawn_shipnav(std::vector<std::string> args, rusage* ru) {
  const std::string bin = std::string(SHIPNAV_BINARY_DIR) + "/app/shipnav";
  args.insert(args.begin(), bin);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  wait4(pid, &status, 0, ru);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The voyage files, written by `shipnav simulate` in its own process.
/// NOTE: not simulated here: posix_spawn children share the parent's pages until exec, and ru_maxrss of the
/// child would then count a parent holding a 4-hour voyage in memory.
fs::path prepare(int hours) {
  const fs::path dir = fs::temp_directory_path() / ("shipnav_run_memory_" + std::to_string(hours) + "h");
  if (fs::exists(dir / "voyage/imu.csv")) return dir;
  fs::remove_all(dir);
  rusage ru{};
  spawn_shipnav({"simulate", "--out", (dir / "voyage").string(), "--set",
                 "simulation.duration_s=" + std::to_string(hours * 3600), "--set", "imu.rate_hz=200", "--set",
                 "gnss.rate_hz=5", "--set", "gyrocompass.rate_hz=10"},
                &ru);
  return dir;
}

void BM_RunPeakMemory(benchmark::State& state) {
  const int hours = static_cast<int>(state.range(0));
  const fs::path dir = prepare(hours);
  double wall_s = 0.0;
  long peak_kib = 0;
  for (auto _ : state) {
    rusage ru{};
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = spawn_shipnav({"run", "--voyage", (dir / "voyage").string(), "--out", (dir / "out").string()}, &ru);
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rc != 0) {
      state.SkipWithError("shipnav run failed");
      return;
    }
    peak_kib = ru.ru_maxrss;  // Linux: KiB
  }
  const double mib = static_cast<double>(peak_kib) / 1024.0;
  g_peak_mib[hours] = mib;
  state.counters["peak_rss_mib"] = mib;
  state.counters["data_hours"] = hours;
  state.counters["wall_s"] = wall_s;
  state.counters["realtime_factor"] = hours * 3600.0 / wall_s;
  if (g_peak_mib.count(1) && hours != 1) state.counters["peak_ratio_vs_1h"] = mib / g_peak_mib[1];
}

BENCHMARK(BM_RunPeakMemory)->Arg(1)->Arg(4)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
