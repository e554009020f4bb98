// Replay regression: the committed voyage tests/data/replay (120 s, under 1 MB) through shipnav::Engine, with the
// initialization inline (deterministic), against the committed golden CSV. A change in the numerics shows up
// here as a diff to review; when it is intended, regenerate the golden file and commit it with the change:
//   SHIPNAV_UPDATE_GOLDEN=1 build/tests/test_app --gtest_filter='ReplayRegression.*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "app/engine.hpp"
#include "io/config.hpp"
#include "io/nav_csv_writer.hpp"
#include "io/recorded_sources.hpp"
#include "io/sample_merge.hpp"

namespace shipnav {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(SHIPNAV_SOURCE_DIR) / "tests/data/replay";

/// Replays the committed voyage through an Engine; writes the solutions at 1 Hz in nav.csv format to `out`.
InitStatus replay_to(const fs::path& out) {
  const io::Config cfg = io::load_config_file((kData / "config.yaml").string());
  io::NavCsvWriter csv(out.string(), false);
  TimeNs next_row_ns = 0;
  EngineCallbacks cb;
  cb.on_state = [&](const filters::NavSolution& s) {
    if (s.t_ns < next_row_ns) return;
    csv.write(s);
    next_row_ns = s.t_ns + 1'000'000'000 - 50'000'000;  // about 1 Hz of the 10 Hz output, whatever the phase
  };
  Engine engine(cfg, cb, {InitExecution::kInline, {}});
  io::SampleMerger merger;
  merger.add(std::make_unique<io::ImuCsvFileSource>((kData / "imu.csv").string(), cfg.input.imu_csv_options));
  for (const char* f : {"gnss.nmea", "heading.nmea"}) {
    merger.add(std::make_unique<io::NmeaFileSource>((kData / f).string(), io::NmeaStreamOptions{}));
  }
  while (auto m = merger.next()) {
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, ImuSample> || std::is_same_v<T, GnssFix> || std::is_same_v<T, HeadingSample>) {
            engine.push(x);
          }
        },
        m->sample);
  }
  engine.finish();
  csv.flush();
  return engine.init_status();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, ',')) f.push_back(x);
  return f;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

TEST(ReplayRegression, TheCommittedVoyageGivesTheGoldenSolution) {
  const fs::path out = fs::temp_directory_path() / ("shipnav_replay_" + std::to_string(::getpid()) + ".csv");
  const InitStatus st = replay_to(out);
  ASSERT_EQ(st.phase, InitPhase::kApplied) << to_string(st.phase) << ": " << st.error;
  const fs::path golden = kData / "golden_nav.csv";
  if (std::getenv("SHIPNAV_UPDATE_GOLDEN") != nullptr) {
    fs::copy_file(out, golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden file rewritten: " << golden;
  }
  const std::vector<std::string> got = lines_of(out);
  const std::vector<std::string> want = lines_of(golden);
  ASSERT_FALSE(want.empty()) << "missing " << golden;
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got.front(), want.front());  // the header: same columns
  const std::vector<std::string> names = split(want.front());
  // Numbers equal within a tolerance that absorbs a different compiler or libm (last printed digits), not a
  // change of the numerics: relative 1e-9 or an absolute floor per value of 1e-9 (sigmas, biases) and
  // 1e-9 deg (~0.1 mm) in latitude / longitude.
  int diffs = 0;
  for (std::size_t i = 1; i < want.size(); ++i) {
    const std::vector<std::string> a = split(got[i]);
    const std::vector<std::string> b = split(want[i]);
    ASSERT_EQ(a.size(), b.size()) << "row " << i;
    for (std::size_t c = 0; c < a.size(); ++c) {
      if (a[c] == b[c]) continue;
      char* ea = nullptr;
      char* eb = nullptr;
      const double va = std::strtod(a[c].c_str(), &ea);
      const double vb = std::strtod(b[c].c_str(), &eb);
      const bool numeric = ea != a[c].c_str() && eb != b[c].c_str();
      const bool close = numeric && std::abs(va - vb) <= 1e-9 * std::max({1.0, std::abs(va), std::abs(vb)});
      if (!close && diffs++ < 10) {
        ADD_FAILURE() << "row " << i << " column " << names[c] << ": got " << a[c] << ", golden " << b[c];
      }
    }
  }
  EXPECT_EQ(diffs, 0);
  fs::remove(out);
}

}  // namespace
}  // namespace shipnav
