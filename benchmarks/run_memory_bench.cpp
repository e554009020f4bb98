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

#include "io/config.hpp"
#include "io/voyage_writer.hpp"
#include "nav/simulator.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;

std::map<int, double> g_peak_mib;

fs::path prepare(int hours) {
  const fs::path dir = fs::temp_directory_path() / ("shipnav_run_memory_" + std::to_string(hours) + "h");
  if (fs::exists(dir / "voyage/imu.csv")) return dir;
  fs::remove_all(dir);
  const shipnav::io::Config cfg = shipnav::io::load_config_string(
      "", "bench",
      {"simulation.duration_s=" + std::to_string(hours * 3600), "imu.rate_hz=200", "gnss.rate_hz=5",
       "gyrocompass.rate_hz=10", "simulation.truth_rate_hz=10"});
  const shipnav::SimulatedVoyage v = shipnav::simulate_voyage(cfg.simulation);
  shipnav::io::write_voyage(v, (dir / "voyage").string());
  return dir;
}

void BM_RunPeakMemory(benchmark::State& state) {
  const int hours = static_cast<int>(state.range(0));
  const fs::path dir = prepare(hours);
  const std::string bin = std::string(SHIPNAV_BINARY_DIR) + "/app/shipnav";
  double wall_s = 0.0;
  long peak_kib = 0;
  for (auto _ : state) {
    std::vector<std::string> args = {bin, "run", "--voyage", (dir / "voyage").string(), "--out", (dir / "out").string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ) != 0) {
      state.SkipWithError("cannot start shipnav");
      return;
    }
    posix_spawn_file_actions_destroy(&fa);
    int status = 0;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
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
