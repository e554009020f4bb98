// Issue 9, scenario 7: a burst of corrupted NMEA (bad checksums, truncated lines, garbage bytes) in 10% of the
// GNSS and heading streams, through the real file path (app::run_navigation over a voyage written like
// `shipnav simulate`, read by io::NmeaFileSource).
//
// Pass criteria: no crash; every injected line is rejected by the framing checks (the count equals what was
// injected); the other rejections are the sentences of a GNSS epoch that lost its GGA or its order (counted and
// explained below, never an intact fix); every fix whose GGA is intact and every intact heading line reaches the
// filter unchanged; the solution error against truth stays bounded and close to the clean run's.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "app/run.hpp"
#include "filters/error_state.hpp"
#include "io/config.hpp"
#include "io/nmea_parse.hpp"
#include "io/recorded_sources.hpp"
#include "io/voyage_writer.hpp"
#include "nav/rotation.hpp"
#include "nav/simulator.hpp"

namespace shipnav {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shipnav_nmea_corruption_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

/// Lines of a CR LF file (the voyage writer's line ends), without their breaks.
std::vector<std::string> read_crlf_lines(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find("\r\n", pos);
    if (end == std::string::npos) {
      out.push_back(text.substr(pos));
      break;
    }
    out.push_back(text.substr(pos, end - pos));
    pos = end + 2;
  }
  return out;
}

void write_crlf_lines(const fs::path& p, const std::vector<std::string>& lines) {
  std::ofstream o(p, std::ios::binary | std::ios::trunc);
  for (const auto& l : lines) o << l << "\r\n";
}

enum class Damage { kNone, kChecksum, kTruncated, kByte, kGarbageLine, kInsertedGarbage };

struct Corruption {
  std::vector<std::string> lines;    ///< the damaged file
  std::vector<Damage> damage;        ///< per original line (kInsertedGarbage: a garbage line was put before it)
  std::array<int, 6> by_kind{};      ///< lines injected per kind
  int injected = 0;                  ///< lines of the damaged file that are corrupt (replaced or inserted)
};

/// Random bytes that cannot end a line (no CR / LF) and never look like a sentence start.
std::string garbage(std::mt19937& rng, std::size_t n) {
  std::string g;
  for (std::size_t i = 0; i < n; ++i) {
    char c = 0;
    do {
      c = static_cast<char>(1 + rng() % 255);
    } while (c == '\r' || c == '\n' || (i == 0 && (c == '$' || c == '!' || c == '\\' || c == ' ' || c == '\t')));
    g += c;
  }
  return g;
}

/// Damages exactly round(fraction * lines) lines, in bursts of 1..8 consecutive lines at random places. Each
/// damaged line gets one of five kinds, every one of which the framing checks must catch: one checksum digit
/// changed; the line cut before its checksum; one byte replaced by another (any byte but CR / LF: the XOR
/// changes, or the framing breaks); the whole line replaced by 10..80 random bytes; a random-byte line inserted
/// before an intact one. (Two changed bytes could cancel in the XOR; that is undetectable by NMEA and not part
/// of this scenario.)
Corruption corrupt(const std::vector<std::string>& clean, double fraction, std::uint32_t seed) {
  std::mt19937 rng(seed);
  const std::size_t n = clean.size();
  const std::size_t target = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(n)));
  std::vector<bool> hit(n, false);
  std::size_t marked = 0;
  while (marked < target) {
    const std::size_t start = rng() % n;
    const std::size_t len = 1 + rng() % 8;
    for (std::size_t i = start; i < std::min(n, start + len) && marked < target; ++i) {
      if (!hit[i]) {
        hit[i] = true;
        ++marked;
      }
    }
  }
  Corruption c;
  c.damage.assign(n, Damage::kNone);
  static constexpr char kHex[] = "0123456789ABCDEF";
  for (std::size_t i = 0; i < n; ++i) {
    std::string l = clean[i];
    if (!hit[i]) {
      c.lines.push_back(l);
      continue;
    }
    const auto kind = static_cast<Damage>(1 + rng() % 5);
    const std::size_t star = l.rfind('*');
    switch (kind) {
      case Damage::kChecksum: {
        char& d = l[l.size() - 1 - rng() % 2];
        char r = d;
        while (r == d) r = kHex[rng() % 16];
        d = r;
        break;
      }
      case Damage::kTruncated: l.resize(1 + rng() % (star - 1)); break;  // keeps 1 .. star-1 characters
      case Damage::kByte: {
        char& b = l[rng() % l.size()];
        char r = b;
        while (r == b || r == '\r' || r == '\n') r = static_cast<char>(rng() % 256);
        b = r;
        break;
      }
      case Damage::kGarbageLine: l = garbage(rng, 10 + rng() % 71); break;
      case Damage::kInsertedGarbage: c.lines.push_back(garbage(rng, 10 + rng() % 71)); break;
      case Damage::kNone: break;
    }
    c.damage[i] = kind;
    ++c.by_kind[static_cast<std::size_t>(kind)];
    ++c.injected;
    c.lines.push_back(l);
  }
  return c;
}

bool intact(Damage d) { return d == Damage::kNone || d == Damage::kInsertedGarbage; }

/// Rejection reasons of the framing checks (tokenizer): what a corrupted line must give.
bool is_framing(io::NmeaReject r) {
  using R = io::NmeaReject;
  return r == R::kNoStartDelimiter || r == R::kTooLong || r == R::kBadCharacter || r == R::kMissingChecksum ||
         r == R::kBadChecksumFormat || r == R::kChecksumMismatch || r == R::kBadAddress ||
         r == R::kUnsupportedSentence || r == R::kBadTagBlock || r == R::kTagBlockChecksum;
}

struct Decoded {
  std::vector<GnssFix> gnss;
  std::vector<HeadingSample> heading;
  io::NmeaStreamReport report;
};

/// The reader `shipnav run` uses (line by line, reorder buffer), not the whole-text decoder.
Decoded read_source(const fs::path& p) {
  io::NmeaStreamOptions opt;
  io::NmeaFileSource src(p.string(), opt);
  Decoded d;
  while (auto s = src.next()) {
    if (const auto* g = std::get_if<GnssFix>(&*s)) d.gnss.push_back(*g);
    if (const auto* h = std::get_if<HeadingSample>(&*s)) d.heading.push_back(*h);
  }
  d.report = src.report();
  return d;
}

TEST(NmeaCorruption, TenPercentCorruptLinesAreRejectedAndCountedAndTheSolutionHolds) {
  const fs::path dir = temp_dir("burst");
  const fs::path clean_dir = dir / "clean";
  const fs::path bad_dir = dir / "corrupt";
  // 4 minutes at 50 Hz IMU, 5 Hz GNSS (5 sentences per fix), 10 Hz heading: small files, alignment, a turn.
  const std::vector<std::string> sim = {"simulation.duration_s=240", "simulation.seed=11", "imu.rate_hz=50",
                                        "gnss.rate_hz=5"};
  const io::Config base = io::load_config_string("", "test", sim);
  const SimulatedVoyage voyage = simulate_voyage(base.simulation);
  io::write_voyage(voyage, clean_dir.string());
  io::write_voyage(voyage, bad_dir.string());

  // ---- inject ----
  const std::vector<std::string> gnss_clean = read_crlf_lines(clean_dir / "gnss.nmea");
  const std::vector<std::string> hdg_clean = read_crlf_lines(clean_dir / "heading.nmea");
  ASSERT_EQ(gnss_clean.size(), 5 * voyage.gnss.size());  // GGA RMC VTG GST ZDA per fix
  ASSERT_EQ(hdg_clean.size(), voyage.heading.size());
  const Corruption gc = corrupt(gnss_clean, 0.10, 9001);
  const Corruption hc = corrupt(hdg_clean, 0.10, 9002);
  write_crlf_lines(bad_dir / "gnss.nmea", gc.lines);
  write_crlf_lines(bad_dir / "heading.nmea", hc.lines);

  // ---- the io reader: what is rejected, and that nothing intact is lost ----
  const Decoded gd_clean = read_source(clean_dir / "gnss.nmea");
  const Decoded hd_clean = read_source(clean_dir / "heading.nmea");
  const Decoded gd = read_source(bad_dir / "gnss.nmea");
  const Decoded hd = read_source(bad_dir / "heading.nmea");
  ASSERT_EQ(gd_clean.report.rejected, 0u);
  ASSERT_EQ(hd_clean.report.rejected, 0u);
  ASSERT_EQ(gd_clean.gnss.size(), voyage.gnss.size());
  ASSERT_EQ(hd_clean.heading.size(), voyage.heading.size());

  std::uint64_t g_framing = 0, g_context = 0, h_framing = 0, h_context = 0;
  for (std::size_t i = 0; i < gd.report.rejected_by_reason.size(); ++i) {
    const auto r = static_cast<io::NmeaReject>(i);
    (is_framing(r) ? g_framing : g_context) += gd.report.rejected_by_reason[i];
    (is_framing(r) ? h_framing : h_context) += hd.report.rejected_by_reason[i];
  }
  // Every corrupt line, and only those, fails the framing checks.
  EXPECT_EQ(g_framing, static_cast<std::uint64_t>(gc.injected)) << gd.report.summary();
  EXPECT_EQ(h_framing, static_cast<std::uint64_t>(hc.injected)) << hd.report.summary();
  // Heading lines stand alone (each has its TAG-block time): no other rejection.
  EXPECT_EQ(h_context, 0u) << hd.report.summary();
  EXPECT_EQ(hd.report.lines, hc.lines.size());
  EXPECT_EQ(hd.report.accepted + hd.report.rejected, hd.report.lines);
  EXPECT_EQ(gd.report.accepted + gd.report.rejected, gd.report.lines);

  // GNSS epochs: per fix the lines are GGA, RMC, VTG, GST, ZDA. An epoch whose GGA is corrupt cannot form a fix:
  // its intact VTG / GST are rejected as epoch_without_position (its RMC still dates the stream and counts as
  // accepted). Those, and duplicate_epoch (a VTG, which has no time field, whose own GGA and RMC were lost joins
  // the epoch before, which already has one), are the only context rejections, and each belongs to an epoch
  // whose GGA was lost. No late_for_epoch: the file source emits an epoch when the next one starts (before the
  // fix in io/recorded_sources.cpp, an intact epoch after a damaged one was flushed early and lost its RMC /
  // VTG / GST as late_for_epoch).
  std::size_t epochs_without_gga = 0, epochs_damaged = 0, orphans = 0, lost_velocity = 0, borrowed_vtg = 0;
  std::vector<std::size_t> intact_fix_epochs;
  std::vector<bool> epoch_damaged(voyage.gnss.size(), false);
  for (std::size_t e = 0; e < voyage.gnss.size(); ++e) {
    const Damage* d = &gc.damage[5 * e];
    bool any = false;
    for (int k = 0; k < 5; ++k) any = any || !intact(d[k]);
    epoch_damaged[e] = any;
    epochs_damaged += any ? 1 : 0;
    if (!intact(d[0])) {
      ++epochs_without_gga;
      orphans += (intact(d[2]) ? 1 : 0) + (intact(d[3]) ? 1 : 0);
    } else {
      intact_fix_epochs.push_back(e);
      if (!intact(d[1]) && !intact(d[2])) {
        // VTG has no time field: it joins the epoch in progress. When the next epoch lost its GGA and RMC, its
        // intact VTG therefore joins this one and gives it a velocity (0.2 s newer: the NMEA cannot tell).
        const Damage* n = e + 1 < voyage.gnss.size() ? &gc.damage[5 * (e + 1)] : nullptr;
        if (n && !intact(n[0]) && !intact(n[1]) && intact(n[2])) {
          ++borrowed_vtg;
        } else {
          ++lost_velocity;
        }
      }
    }
  }
  const std::uint64_t without_position = gd.report.rejected_for(io::NmeaReject::kEpochWithoutPosition);
  const std::uint64_t late = gd.report.rejected_for(io::NmeaReject::kLateForEpoch);
  const std::uint64_t duplicate = gd.report.rejected_for(io::NmeaReject::kDuplicateEpoch);
  EXPECT_EQ(g_context, without_position + late + duplicate) << gd.report.summary();
  EXPECT_EQ(late, 0u) << gd.report.summary();
  EXPECT_LE(without_position, orphans);
  EXPECT_LE(duplicate, epochs_without_gga);

  // Nothing intact is lost: one fix per epoch with an intact GGA, at the same time and position (GGA) as in
  // the clean file; one heading per intact heading line, identical.
  ASSERT_EQ(gd.gnss.size(), intact_fix_epochs.size());
  std::size_t fixes_without_velocity = 0, fixes_without_sigma = 0;
  for (std::size_t k = 0; k < intact_fix_epochs.size(); ++k) {
    const GnssFix& a = gd.gnss[k];
    const GnssFix& b = gd_clean.gnss[intact_fix_epochs[k]];
    ASSERT_EQ(a.t_ns, b.t_ns) << k;
    ASSERT_EQ(a.lat_rad, b.lat_rad) << k;
    ASSERT_EQ(a.lon_rad, b.lon_rad) << k;
    ASSERT_EQ(a.h_m, b.h_m) << k;
    if (!a.has_velocity) ++fixes_without_velocity;
    if (a.sigma_pos_ned_m.x() < 0) ++fixes_without_sigma;
    const std::size_t e = intact_fix_epochs[k];
    if (!epoch_damaged[e]) {
      ASSERT_EQ(a.v_n_mps, b.v_n_mps) << k;
      ASSERT_EQ(a.sigma_pos_ned_m, b.sigma_pos_ned_m) << k;
    }
  }
  EXPECT_EQ(fixes_without_velocity, lost_velocity);  // RMC and VTG both corrupt (and no VTG borrowed)
  std::vector<std::size_t> intact_headings;
  for (std::size_t i = 0; i < hdg_clean.size(); ++i) {
    if (intact(hc.damage[i])) intact_headings.push_back(i);
  }
  ASSERT_EQ(hd.heading.size(), intact_headings.size());
  for (std::size_t k = 0; k < intact_headings.size(); ++k) {
    ASSERT_EQ(hd.heading[k].t_ns, hd_clean.heading[intact_headings[k]].t_ns) << k;
    ASSERT_EQ(hd.heading[k].heading_rad, hd_clean.heading[intact_headings[k]].heading_rad) << k;
  }

  // ---- the whole run, clean and corrupt ----
  const auto run = [&](const fs::path& voyage_dir, std::map<TimeNs, filters::NavSolution>* sols) {
    app::RunOptions opt;
    std::vector<std::string> o = sim;
    o.push_back("input.voyage_dir=" + voyage_dir.string());
    o.push_back("output.directory=" + (voyage_dir / "out").string());
    opt.config = io::load_config_string("", "test", o);
    opt.on_solution = [sols](const filters::NavSolution& s) { (*sols)[s.t_ns] = s; };
    return app::run_navigation(opt);
  };
  std::map<TimeNs, filters::NavSolution> sol_clean, sol_bad;
  const app::RunSummary rc = run(clean_dir, &sol_clean);
  const app::RunSummary rb = run(bad_dir, &sol_bad);
  ASSERT_TRUE(rc.initialized) << rc.alignment_status;
  ASSERT_TRUE(rb.initialized) << rb.alignment_status;
  EXPECT_TRUE(rb.problems.empty());
  EXPECT_EQ(rb.gnss_fixes, intact_fix_epochs.size());
  EXPECT_EQ(rb.headings, intact_headings.size());
  std::uint64_t run_g_rejected = 0, run_h_rejected = 0;
  for (const app::InputStats& i : rb.inputs) {
    if (i.name.find("gnss.nmea") != std::string::npos) run_g_rejected = i.rejected;
    if (i.name.find("heading.nmea") != std::string::npos) run_h_rejected = i.rejected;
  }
  EXPECT_EQ(run_g_rejected, gd.report.rejected);
  EXPECT_EQ(run_h_rejected, hd.report.rejected);

  // The solution: RTK (2 / 5 cm) with 10% of the fixes gone still gives the run test's < 0.1 m horizontal RMS,
  // and it stays within a few centimetres of the clean run at every common epoch after alignment.
  ASSERT_TRUE(rc.truth && rb.truth);
  EXPECT_LT(rb.truth->horizontal_rms_m, 0.1);
  EXPECT_LT(rb.truth->horizontal_max_m, 0.3);
  double max_dh_m = 0.0, max_dhdg_deg = 0.0;
  std::size_t common = 0;
  for (const auto& [t, b] : sol_bad) {
    const auto it = sol_clean.find(t);
    if (it == sol_clean.end() || !it->second.valid || !b.valid) continue;
    ++common;
    const Eigen::Vector3d dp = filters::position_difference_ned(it->second.state.kin.pos, b.state.kin.pos);
    max_dh_m = std::max(max_dh_m, dp.head<2>().norm());
    max_dhdg_deg = std::max(max_dhdg_deg, std::abs(rot::wrap_pi(b.rpy.yaw_rad - it->second.rpy.yaw_rad)) * rot::kRadToDeg);
  }
  EXPECT_GT(common, sol_clean.size() * 9 / 10);
  EXPECT_LT(max_dh_m, 0.15);  // 7 cm seen; the clean run's own largest error is 19 cm
  EXPECT_LT(max_dhdg_deg, 0.1);

  const auto kinds = [](const Corruption& c) {
    return fmt::format("checksum {} truncated {} byte {} garbage-line {} inserted {}", c.by_kind[1], c.by_kind[2],
                       c.by_kind[3], c.by_kind[4], c.by_kind[5]);
  };
  std::printf("[reliability] 7/nmea-corruption: injected=%d of %zu GNSS lines (%s) and %d of %zu heading lines (%s), "
              "bursts of 1-8 lines; engine=rejected GNSS %llu (framing %llu = injected, epoch_without_position %llu, "
              "late_for_epoch %llu, duplicate_epoch %llu), heading %llu (framing %llu = injected); fixes %llu of %zu "
              "(= intact GGA; %zu without GST sigmas, %zu without velocity, %zu with the next epoch's VTG), headings %llu of %zu (= intact lines); figure=horizontal RMS %.4f m (clean %.4f m), "
              "max %.4f m (clean %.4f m); max |corrupt - clean| %.4f m horizontal, %.4f deg heading over %zu epochs; "
              "wall %.2f s\n",
              gc.injected, gnss_clean.size(), kinds(gc).c_str(), hc.injected, hdg_clean.size(), kinds(hc).c_str(),
              static_cast<unsigned long long>(gd.report.rejected), static_cast<unsigned long long>(g_framing),
              static_cast<unsigned long long>(without_position), static_cast<unsigned long long>(late),
              static_cast<unsigned long long>(duplicate), static_cast<unsigned long long>(hd.report.rejected),
              static_cast<unsigned long long>(h_framing), static_cast<unsigned long long>(rb.gnss_fixes),
              voyage.gnss.size(), fixes_without_sigma, fixes_without_velocity, borrowed_vtg, static_cast<unsigned long long>(rb.headings), voyage.heading.size(),
              rb.truth->horizontal_rms_m, rc.truth->horizontal_rms_m, rb.truth->horizontal_max_m,
              rc.truth->horizontal_max_m, max_dh_m, max_dhdg_deg, common, rb.wall_s);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace shipnav
