// Embedding shipnav: read a recorded voyage (an IMU CSV and NMEA logs, as `shipnav simulate --out DIR` writes
// them), push every sample into a shipnav::Engine in time order, and write each navigation solution to a CSV
// in the format of `shipnav run`'s nav.csv (without the truth columns).
//
//   embed_engine CONFIG.yaml VOYAGE_DIR OUT.csv [--init]
//
// Without --init the engine runs as `shipnav run` does (the filter converges its own biases), so OUT.csv equals
// the first columns of `shipnav run --voyage VOYAGE_DIR --set output.nav_csv_interval_s=0`'s nav.csv. With
// --init the engine also runs the configured bias initialization on a worker thread and re-seeds the filter
// when it completes (its report is printed).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <type_traits>
#include <variant>

#include "app/engine.hpp"
#include "io/config.hpp"
#include "io/nav_csv_writer.hpp"
#include "io/recorded_sources.hpp"
#include "io/sample_merge.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s CONFIG.yaml VOYAGE_DIR OUT.csv [--init]\n", argv[0]);
    return 2;
  }
  const std::string config_path = argv[1];
  const fs::path voyage = argv[2];
  const std::string out_path = argv[3];
  const bool with_init = argc > 4 && std::string(argv[4]) == "--init";
  try {
    shipnav::io::NavCsvWriter csv(out_path, /*with_truth_errors=*/false);
    shipnav::EngineCallbacks callbacks;
    callbacks.on_state = [&](const shipnav::filters::NavSolution& s) { csv.write(s); };
    callbacks.on_init_report = [](const shipnav::init::InitReport& r) {
      std::printf("initialization done: strategy %s, window %.0f s\n", r.selected.c_str(), r.window_length_s);
    };
    shipnav::EngineOptions options;
    options.init = with_init ? shipnav::InitExecution::kBackground : shipnav::InitExecution::kOff;
    auto engine = shipnav::Engine::from_file(config_path, callbacks, options);

    // The recorded files, merged in time order (the IMU first at equal times, as `shipnav run` does).
    const shipnav::io::InputConfig& in = engine->config().input;
    shipnav::io::SampleMerger merger;
    merger.add(std::make_unique<shipnav::io::ImuCsvFileSource>((voyage / "imu.csv").string(), in.imu_csv_options,
                                                               in.imu_clock_offset_ns));
    shipnav::io::NmeaStreamOptions nmea;
    nmea.parse.checksum = in.nmea_checksum;
    for (const char* f : {"gnss.nmea", "heading.nmea", "speedlog.nmea"}) {
      if (fs::exists(voyage / f)) merger.add(std::make_unique<shipnav::io::NmeaFileSource>((voyage / f).string(), nmea));
    }
    std::size_t pushed = 0;
    while (auto m = merger.next()) {
      std::visit(
          [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, shipnav::ImuSample> || std::is_same_v<T, shipnav::GnssFix> ||
                          std::is_same_v<T, shipnav::HeadingSample> || std::is_same_v<T, shipnav::SpeedLogSample>) {
              engine->push(x);
              ++pushed;
            }
          },
          m->sample);
    }
    engine->finish();
    csv.flush();
    const shipnav::InitStatus st = engine->init_status();
    const auto last = engine->latest_solution();
    std::printf("pushed %zu samples; initialization %s%s%s; last solution at t_ns %lld\n", pushed,
                shipnav::to_string(st.phase), st.error.empty() ? "" : ": ", st.error.c_str(),
                last ? static_cast<long long>(last->t_ns) : -1LL);
    return last ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embed_engine: %s\n", e.what());
    return 1;
  }
}
