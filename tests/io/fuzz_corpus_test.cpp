// Corpus-driven fuzzing inside the normal suite (so CI runs it under ASan + UBSan): every file of the committed
// corpus (tests/fuzz/corpus/{nmea,csv}) and 100k deterministic random mutations of it go through both parser fuzz
// entry points (tests/fuzz/fuzz_targets.hpp), and the config corpus (tests/fuzz/corpus/config) and 2k mutations of
// it through the config entry point; none may crash, trip a sanitizer, or break an invariant. The libFuzzer
// targets (tests/fuzz/*_fuzz.cpp, clang) explore further from the same corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_targets.hpp"

namespace shipnav::fuzz {
namespace {

struct CorpusFile {
  std::string name;
  std::string bytes;
};

std::vector<CorpusFile> load(const std::string& sub) {
  std::vector<CorpusFile> out;
  const std::filesystem::path dir = std::filesystem::path(SHIPNAV_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / sub;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream f(e.path(), std::ios::binary);
    std::ostringstream ss;
    ss << f.rdbuf();
    out.push_back({sub + "/" + e.path().filename().string(), ss.str()});
  }
  std::sort(out.begin(), out.end(), [](const CorpusFile& a, const CorpusFile& b) { return a.name < b.name; });
  return out;
}

std::string run_both(const std::string& input) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(input.data());
  std::string e = nmea_one_input(p, input.size());
  if (!e.empty()) return "nmea: " + e;
  e = csv_one_input(p, input.size());
  if (!e.empty()) return "csv: " + e;
  return {};
}

/// Escaped copy for failure messages.
std::string show(const std::string& s) { return io::nmea_excerpt(s, 400); }

TEST(FuzzCorpus, CommittedCorpusReplays) {
  const auto nmea = load("nmea");
  const auto csv = load("csv");
  ASSERT_GE(nmea.size(), 5u);
  ASSERT_GE(csv.size(), 4u);
  for (const auto* set : {&nmea, &csv}) {
    for (const CorpusFile& f : *set) {
      EXPECT_EQ(run_both(f.bytes), "") << f.name;
    }
  }
  // The corpus is meaningful input: the NMEA files decode to samples, the CSV files to IMU samples.
  io::NmeaDecodeResult r = io::decode_nmea_text(nmea[0].bytes, nmea[0].name);
  EXPECT_GT(r.report.accepted, 0u) << nmea[0].name;
  const io::ImuCsvResult c = io::read_imu_csv_text(csv.back().bytes, csv.back().name);
  EXPECT_GT(c.samples.size(), 0u) << csv.back().name;
}

TEST(FuzzCorpus, DeterministicMutations) {
  std::vector<CorpusFile> corpus = load("nmea");
  for (auto& f : load("csv")) corpus.push_back(std::move(f));
  const std::vector<std::string> tokens = {
      ",", "*", "$", "\\", "\r\n", "\n", "\r", std::string(1, '\0'), "nan", "inf", "-inf", "1e999", "-", "+", ".",
      "99999999999999999999", "0", "A", "V", "N", "S", "E", "W", "T", "GPGGA", "GNRMC", "HEHDT", "HETHS", "PASHR",
      "VDVBW", "TIROT", std::string("UdPbC\0", 6), "c:", "s:", "n:", "*00", ",,,,", "235959.99", "000000.00",
      "9000.000", "18000.000", "360.0", "\xC3\xA9", "t_ns", "dt_ns", "gyro_x_radps", "dtheta_x_rad", "1e-400",
      "\"", "#", "\t", " ", "1767225600000000000", "1767225600.5"};
  std::mt19937_64 rng(0x5EED'F00D);
  auto uniform = [&rng](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  auto fix_checksums = [](std::string& s) {
    // Recompute every "$...*hh" so the mutated fields reach the decoders instead of stopping at the checksum.
    std::size_t pos = 0;
    while ((pos = s.find('$', pos)) != std::string::npos) {
      const std::size_t star = s.find('*', pos);
      const std::size_t eol = s.find_first_of("\r\n", pos);
      if (star == std::string::npos || (eol != std::string::npos && eol < star) || star + 2 >= s.size()) break;
      unsigned x = 0;
      for (std::size_t i = pos + 1; i < star; ++i) x ^= static_cast<unsigned char>(s[i]);
      static constexpr char kHex[] = "0123456789ABCDEF";
      s[star + 1] = kHex[(x >> 4) & 0xF];
      s[star + 2] = kHex[x & 0xF];
      pos = star + 1;
    }
  };
  const int kIterations = 100000;
  const auto start = std::chrono::steady_clock::now();
  int failures = 0;
  for (int it = 0; it < kIterations && failures < 5; ++it) {
    std::string s = corpus[uniform(corpus.size())].bytes;
    const int n_mut = 1 + static_cast<int>(uniform(4));
    for (int m = 0; m < n_mut; ++m) {
      const std::size_t at = uniform(s.size() + 1);
      switch (uniform(9)) {
        case 0:
          if (!s.empty()) s[std::min(at, s.size() - 1)] ^= static_cast<char>(1u << uniform(8));
          break;
        case 1:
          if (!s.empty()) s[std::min(at, s.size() - 1)] = static_cast<char>(rng() & 0xFF);
          break;
        case 2: s.insert(at, 1, static_cast<char>(rng() & 0xFF)); break;
        case 3: s.erase(std::min(at, s.size()), 1 + uniform(8)); break;
        case 4: {
          const std::size_t from = uniform(s.size() + 1);
          const std::string piece = s.substr(std::min(from, s.size()), 1 + uniform(32));
          s.insert(at, piece);
          break;
        }
        case 5:
        case 6: s.insert(at, tokens[uniform(tokens.size())]); break;
        case 7: s.resize(at); break;
        case 8: {
          const std::string& other = corpus[uniform(corpus.size())].bytes;
          s = s.substr(0, at) + other.substr(uniform(other.size() + 1));
          break;
        }
      }
    }
    if (s.size() > 4096) s.resize(4096);
    if (uniform(2) == 0) fix_checksums(s);
    const std::string e = run_both(s);
    if (!e.empty()) {
      ++failures;
      ADD_FAILURE() << "iteration " << it << ": " << e << "\ninput: " << show(s);
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d mutated inputs through both entry points in %.2f s\n", kIterations, s);
}

TEST(FuzzCorpus, CommittedConfigCorpusReplays) {
  const auto cfg = load("config");
  ASSERT_GE(cfg.size(), 10u);
  std::size_t loaded = 0;
  for (const CorpusFile& f : cfg) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(f.bytes.data());
    EXPECT_EQ(config_one_input(p, f.bytes.size()), "") << f.name;
    try {
      io::load_config_string(f.bytes, f.name);
      ++loaded;
    } catch (const io::ConfigError&) {
    }
  }
  // Meaningful seeds: the shipped configs and the sections of the default file load; the malformed ones do not.
  EXPECT_GE(loaded, 12u);
  EXPECT_LT(loaded, cfg.size());
}

TEST(FuzzCorpus, DeterministicConfigMutations) {
  // YAML parsing + validation + the to_yaml round trip cost about a millisecond per input (more under ASan):
  // 2k mutations, a few seconds.
  const auto corpus = load("config");
  const std::vector<std::string> tokens = {
      ":", ": ", "- ", "\n", "\n  ", "{", "}", "[", "]", ",", "\"", "'", "&a ", "*a", "!!str ", "!!int ", "? ", "#",
      "\t", "~", "null", "true", "no", "nan", ".inf", "-.inf", "1e999", "-1", "0", "0x1F", "1e-400",
      "99999999999999999999", "2026-01-01T00:00:00Z", "---\n", "...\n", std::string(1, '\0'), "\xC3\xA9",
      "imu", "rate_hz", "gnss", "outages", "init", "xy", "dds", "filter", "input", "output", "=", "."};
  std::mt19937_64 rng(0xC0F1'6F00);
  auto uniform = [&rng](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  const int kIterations = 2000;
  const auto start = std::chrono::steady_clock::now();
  int failures = 0;
  for (int it = 0; it < kIterations && failures < 5; ++it) {
    std::string s = corpus[uniform(corpus.size())].bytes;
    const int n_mut = 1 + static_cast<int>(uniform(4));
    for (int m = 0; m < n_mut; ++m) {
      const std::size_t at = uniform(s.size() + 1);
      switch (uniform(7)) {
        case 0:
          if (!s.empty()) s[std::min(at, s.size() - 1)] ^= static_cast<char>(1u << uniform(8));
          break;
        case 1: s.insert(at, 1, static_cast<char>(rng() & 0xFF)); break;
        case 2: s.erase(std::min(at, s.size()), 1 + uniform(16)); break;
        case 3:
        case 4: s.insert(at, tokens[uniform(tokens.size())]); break;
        case 5: {
          // Replace a value: the text after the next ": " up to the end of its line.
          const std::size_t colon = s.find(": ", at);
          if (colon == std::string::npos) break;
          const std::size_t eol = s.find('\n', colon);
          s.replace(colon + 2, (eol == std::string::npos ? s.size() : eol) - colon - 2, tokens[uniform(tokens.size())]);
          break;
        }
        case 6: s.resize(at); break;
      }
    }
    if (s.size() > 16384) s.resize(16384);
    const std::string e = config_one_input(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
    if (!e.empty()) {
      ++failures;
      ADD_FAILURE() << "iteration " << it << ": " << e << "\ninput: " << show(s);
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%d mutated configs through the config entry point in %.2f s\n", kIterations, s);
}

}  // namespace
}  // namespace shipnav::fuzz
